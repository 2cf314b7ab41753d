#include "viewplan/core/planner.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

namespace viewplan::core {

namespace {

double Radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

int GridCount(double min, double max, double resolution) {
  return static_cast<int>(std::floor((max - min) / resolution + 1e-9)) + 1;
}

/// Indices (into predicted.features) of the usable features `camera` would see.
std::vector<int> VisibleFeatures(const PlanningProblem& problem, const StereoIntrinsics& camera,
                                 const ViewDirection& direction) {
  const FilterState& state = *problem.predicted;
  const Pose2 X_WF = state.has_robot ? state.robot() : problem.consider->X_WF;
  const Foot support = state.has_robot ? state.support : problem.consider->support;
  const CameraPose X_WC = CameraPoseInWorld(HeadInWorld(*problem.walk, X_WF, support), X_WF.theta,
                                            direction.pan, direction.tilt);
  std::vector<int> visible;
  for (std::size_t i = 0; i < state.features.size(); ++i) {
    const FeatureSlot& feature = state.features[i];
    if (problem.usable && !problem.usable(feature)) continue;
    if (InFieldOfView(camera, ToCamera(X_WC, state.position(feature)))) {
      visible.push_back(static_cast<int>(i));
    }
  }
  return visible;
}

/// What the cameras would see in `direction`: the first camera's visible features and,
/// for rigidly coupled cameras, the second's (a feature seen by both is observed twice).
struct VisibleSets {
  std::vector<int> first;
  std::vector<int> coupled;
  auto operator<=>(const VisibleSets&) const = default;
};

VisibleSets Visible(const PlanningProblem& problem, const ViewDirection& direction) {
  VisibleSets sets{VisibleFeatures(problem, *problem.camera, direction), {}};
  if (problem.coupled_camera != nullptr) {
    sets.coupled = VisibleFeatures(problem, *problem.coupled_camera, direction);
  }
  return sets;
}

double MeasureAfter(const PlanningProblem& problem, const ViewDirection& direction,
                    const VisibleSets& visible) {
  std::vector<ViewedFeatures> parts{
      {{problem.camera, direction.pan, direction.tilt}, visible.first}};
  if (problem.coupled_camera != nullptr) {
    parts.push_back({{problem.coupled_camera, direction.pan, direction.tilt}, visible.coupled});
  }
  const StackedMeasurement stacked =
      StackMeasurement(*problem.predicted, *problem.walk, parts, problem.consider);
  return problem.measure(
      PosteriorCovariance(problem.predicted->covariance, stacked.H, stacked.noise));
}

}  // namespace

std::vector<ViewDirection> GridDirections(const ViewGrid& grid) {
  if (!(grid.resolution_deg > 0.0) || grid.pan_max_deg < grid.pan_min_deg ||
      grid.tilt_max_deg < grid.tilt_min_deg) {
    throw std::invalid_argument("view grid: empty or non-positive resolution");
  }
  const int pans = GridCount(grid.pan_min_deg, grid.pan_max_deg, grid.resolution_deg);
  const int tilts = GridCount(grid.tilt_min_deg, grid.tilt_max_deg, grid.resolution_deg);
  std::vector<ViewDirection> directions;
  directions.reserve(static_cast<std::size_t>(pans * tilts));
  for (int i = 0; i < pans; ++i) {
    for (int j = 0; j < tilts; ++j) {
      directions.push_back({Radians(grid.pan_min_deg + i * grid.resolution_deg),
                            Radians(grid.tilt_min_deg + j * grid.resolution_deg)});
    }
  }
  return directions;
}

double MeasureAfterViews(const PlanningProblem& problem, const std::vector<CameraView>& views) {
  std::vector<ViewedFeatures> parts;
  for (const CameraView& view : views) {
    parts.push_back({{view.camera, view.direction.pan, view.direction.tilt},
                     VisibleFeatures(problem, *view.camera, view.direction)});
  }
  const StackedMeasurement stacked =
      StackMeasurement(*problem.predicted, *problem.walk, parts, problem.consider);
  return problem.measure(
      PosteriorCovariance(problem.predicted->covariance, stacked.H, stacked.noise));
}

PlanResult PlanView(const PlanningProblem& problem, const ViewGrid& grid,
                    const ViewDirection& current, PlannerMode mode) {
  if (problem.predicted == nullptr || problem.walk == nullptr || problem.camera == nullptr ||
      !problem.measure) {
    throw std::invalid_argument("PlanView: incomplete problem");
  }
  if (!problem.predicted->has_robot && !problem.consider) {
    throw std::invalid_argument("PlanView: a state without the robot needs `consider`");
  }
  PlanResult result;
  result.information_before = problem.measure(problem.predicted->covariance);
  std::map<VisibleSets, double> after_by_visible_set;
  bool have_best = false;
  double best_motion = 0.0;

  for (const ViewDirection& direction : GridDirections(grid)) {
    const double pan_change = std::abs(direction.pan - current.pan);
    const double tilt_change = std::abs(direction.tilt - current.tilt);
    if (grid.max_slew_deg) {
      const double limit = Radians(*grid.max_slew_deg) + 1e-12;
      if (pan_change > limit || tilt_change > limit) continue;
    }
    ++result.candidates;
    const VisibleSets visible = Visible(problem, direction);
    double after = 0.0;
    if (mode == PlannerMode::kNaivePerCell) {
      after = MeasureAfter(problem, direction, visible);
    } else {
      auto found = after_by_visible_set.find(visible);
      if (found == after_by_visible_set.end()) {
        found =
            after_by_visible_set.emplace(visible, MeasureAfter(problem, direction, visible)).first;
      }
      after = found->second;
    }
    const double gain = result.information_before - after;
    const double motion = std::hypot(pan_change, tilt_change);
    const double tolerance = 1e-9 * std::max(std::abs(result.gain), std::abs(gain)) + 1e-15;
    const bool better = !have_best || gain > result.gain + tolerance;
    const bool tie = have_best && std::abs(gain - result.gain) <= tolerance;
    // Directions come pan-major in increasing order, so among equal motions the first one
    // seen has the smaller pan, then the smaller tilt.
    if (better || (tie && motion < best_motion - 1e-12)) {
      result.direction = direction;
      result.gain = gain;
      result.information_after = after;
      best_motion = motion;
      have_best = true;
    }
  }
  result.distinct_visible_sets = mode == PlannerMode::kNaivePerCell
                                     ? result.candidates
                                     : static_cast<int>(after_by_visible_set.size());
  return result;
}

}  // namespace viewplan::core
