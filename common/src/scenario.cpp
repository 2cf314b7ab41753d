#include "viewplan/core/scenario.hpp"

#include <algorithm>
#include <stdexcept>

namespace viewplan::core {

std::vector<std::uint32_t> MovingObjects(const Scenario& scenario) {
  std::vector<std::uint32_t> moving;
  for (const FeatureSpec& feature : scenario.features) {
    if (feature.kind == FeatureKind::kObject && !ClassifiedStatic(feature))
      moving.push_back(feature.id);
  }
  return moving;
}

bool ValidCameraName(const std::string& name) {
  if (name.empty() || name.front() < 'a' || name.front() > 'z') return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

const StereoCameraConfig& CameraConfigOf(const Scenario& scenario, CameraIndex camera) {
  return scenario.cameras.at(camera);
}

const std::string& CameraName(const Scenario& scenario, CameraIndex camera) {
  return CameraConfigOf(scenario, camera).name;
}

std::optional<CameraIndex> CameraNamed(const Scenario& scenario, const std::string& name) {
  for (const CameraIndex camera : CameraIndices(scenario.cameras.size())) {
    if (scenario.cameras[camera].name == name) return camera;
  }
  return std::nullopt;
}

ViewGrid CameraGrid(const Scenario& scenario, CameraIndex camera) {
  const PanTiltLimits& limits = CameraConfigOf(scenario, camera).limits;
  ViewGrid grid = scenario.grid;
  grid.pan_min_deg = limits.pan_min_deg.value_or(grid.pan_min_deg);
  grid.pan_max_deg = limits.pan_max_deg.value_or(grid.pan_max_deg);
  grid.tilt_min_deg = limits.tilt_min_deg.value_or(grid.tilt_min_deg);
  grid.tilt_max_deg = limits.tilt_max_deg.value_or(grid.tilt_max_deg);
  if (limits.max_slew_deg) grid.max_slew_deg = limits.max_slew_deg;
  return grid;
}

PerCamera<StereoIntrinsics> CameraIntrinsics(const Scenario& scenario) {
  return PerCamera<StereoIntrinsics>::Made(scenario.cameras.size(), [&](CameraIndex camera) {
    return MakeIntrinsics(CameraConfigOf(scenario, camera));
  });
}

std::optional<std::string> StrategyRefusal(const Scenario& scenario, Strategy strategy) {
  const StrategyTraits& traits = TraitsOf(strategy);
  if (!traits.any_camera_count && scenario.cameras.size() != 2) {
    return std::string(StrategyName(strategy)) +
           " takes the paper's two cameras (wide and tele); "
           "the scenario has " +
           std::to_string(scenario.cameras.size()) + ": only S4 takes more";
  }
  if (traits.rigid_cameras) {
    // S1's cameras are fixed to each other: they turn as one, within one range.
    const ViewGrid wide = CameraGrid(scenario, kWideCamera);
    const ViewGrid tele = CameraGrid(scenario, kTeleCamera);
    if (wide.pan_min_deg != tele.pan_min_deg || wide.pan_max_deg != tele.pan_max_deg ||
        wide.tilt_min_deg != tele.tilt_min_deg || wide.tilt_max_deg != tele.tilt_max_deg ||
        wide.max_slew_deg != tele.max_slew_deg) {
      return "S1 couples the two cameras: they take one pan/tilt range and slew limit "
             "(cameras.wide and cameras.tele give different ones)";
    }
  }
  if (traits.planning != Planning::kAssigned) return std::nullopt;
  for (const CameraIndex camera : CameraIndices(scenario.cameras.size())) {
    if (CameraGrid(scenario, camera).max_slew_deg) {
      return "S4 plans each task from its own last bid and takes no slew limit (planner."
             "max_slew_deg or cameras." +
             scenario.cameras[camera].name + ".max_slew_deg is set)";
    }
  }
  return std::nullopt;
}

bool ClassifiedStatic(const FeatureSpec& feature) {
  return feature.kind == FeatureKind::kObject && feature.velocity_per_step.isZero(0.0);
}

namespace {

constexpr double kFeatureHeight = 0.5;  // assumption: landmarks and objects at z = 0.5 m

Scenario PaperBase(const std::string& name, int measurements_per_step) {
  Scenario scenario;
  scenario.name = name;
  scenario.walk.measurements_per_step = measurements_per_step;
  // The paper's filter takes objects as static (DESIGN.md §7; scenarios/paper_dynamic.yaml
  // gives the reasons): no random walk.
  scenario.filter.object_motion.random_walk_sigma = 0.0;
  std::uint32_t id = 1;
  for (const auto& [x, y] : {std::pair{1.0, 4.0}, {2.0, -2.0}, {6.0, 4.0}, {7.0, -2.0}}) {
    scenario.features.push_back(
        {id++, FeatureKind::kLandmark, {x, y, kFeatureHeight}, Vector3d::Zero()});
  }
  return scenario;
}

}  // namespace

Scenario PaperStaticScenario(int measurements_per_step) {
  Scenario scenario = PaperBase("paper_static", measurements_per_step);
  // The object stands still: a landmark to every localization filter and still the
  // tracking target (the paper: "this object is also treated as a landmark").
  scenario.features.push_back(
      {100, FeatureKind::kObject, {5.5, 4.0, kFeatureHeight}, Vector3d::Zero()});
  return scenario;
}

Scenario PaperDynamicScenario(int measurements_per_step) {
  Scenario scenario = PaperBase("paper_dynamic", measurements_per_step);
  scenario.features.push_back(
      {100, FeatureKind::kObject, {5.5, 4.0, kFeatureHeight}, {-0.03, 0.0, 0.0}});
  return scenario;
}

Scenario PaperMultiObjectScenario(int measurements_per_step) {
  Scenario scenario = PaperDynamicScenario(measurements_per_step);
  scenario.name = "paper_multi_object";
  // A second object walks from (3, -2) towards the robot's path (+y); its speed is not
  // given: the first object's, 0.03 m per step (assumption). A static object at (8, -2)
  // serves as a landmark.
  scenario.features.push_back(
      {101, FeatureKind::kObject, {3.0, -2.0, kFeatureHeight}, {0.0, 0.03, 0.0}});
  // Landmarks first, as in the scenario files.
  scenario.features.insert(
      scenario.features.begin() + 4,
      {5, FeatureKind::kLandmark, {8.0, -2.0, kFeatureHeight}, Vector3d::Zero()});
  return scenario;
}

}  // namespace viewplan::core
