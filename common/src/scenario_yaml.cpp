#include "viewplan/core/scenario_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <sstream>
#include <vector>

#include "yaml_map_reader.hpp"

namespace viewplan::core {

namespace {

double Radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

// Scenario files report their errors as ScenarioError.
using MapReader = YamlMapReader<ScenarioError>;

constexpr double kLarge = 1e6;

// walk.route: [{steps: N, turn_deg: A}, ...], each leg N steps, its last turning A degrees.
std::vector<RouteLeg> ReadRoute(MapReader& walk, const std::string& source) {
  const YAML::Node list = walk.Child("route");
  if (!list.IsSequence()) walk.Fail(walk.Path("route"), list, "must be a list");
  std::vector<RouteLeg> route;
  for (std::size_t i = 0; i < list.size(); ++i) {
    MapReader reader(list[i], walk.Path("route") + "[" + std::to_string(i) + "]", source);
    reader.Require("steps");
    RouteLeg leg;
    leg.steps = reader.Integer("steps", 1, 1, 100000);
    leg.turn = Radians(reader.Number("turn_deg", 0.0, -180.0, 180.0));
    reader.RejectUnknownKeys();
    route.push_back(leg);
  }
  return route;
}

void ReadWalk(MapReader& reader, WalkConfig& walk, const std::string& source) {
  walk.steps = reader.Integer("steps", walk.steps, 1, 100000);
  walk.step_length = reader.Number("step_length", walk.step_length, 0.0, 10.0);
  walk.foot_separation = reader.Number("foot_separation", walk.foot_separation, 0.0, 10.0);
  const Vector3d start = reader.Vector("start_foot", walk.start_foot.AsVector(), kLarge);
  walk.start_foot = {start.x(), start.y(), start.z()};
  walk.start_side = reader.Choice("start_side", walk.start_side == Foot::kRight ? "right" : "left",
                                  {"left", "right"}) == "right"
                        ? Foot::kRight
                        : Foot::kLeft;
  walk.measurements_per_step =
      reader.Integer("measurements_per_step", walk.measurements_per_step, 1, 1000);
  walk.step_sigma_xy = reader.Number("step_sigma_xy", walk.step_sigma_xy, 0.0, 10.0);
  walk.step_sigma_theta = Radians(reader.Number(
      "step_sigma_theta_deg", walk.step_sigma_theta * 180.0 / std::numbers::pi, 0.0, 180.0));
  walk.head_height = reader.Number("head_height", walk.head_height, 0.0, 100.0, false);
  if (reader.Has("route")) walk.route = ReadRoute(reader, source);
  walk.follow_route = reader.Choice("follow_route", walk.follow_route ? "true" : "false",
                                    {"true", "false"}) == "true";
  reader.RejectUnknownKeys();
}

void ReadImageModel(MapReader& reader, ImageModelConfig& image) {
  image.marker_size = reader.Number("marker_size", image.marker_size, 0.0, 100.0, false);
  image.blur_sigma = reader.Number("blur_sigma", image.blur_sigma, 0.0, 100.0);
  image.noise_sigma = reader.Number("noise_sigma", image.noise_sigma, 0.0, 255.0);
  image.background = reader.Number("background", image.background, 0.0, 255.0);
  image.max_row_difference =
      reader.Number("max_row_difference", image.max_row_difference, 0.0, 1e4, false);
  image.decimate = reader.Number("decimate", image.decimate, 1.0, 16.0);
  image.min_contrast = reader.Number("min_contrast", image.min_contrast, 0.0, 255.0);
  image.plan_whole_tags = reader.Choice("plan_whole_tags", image.plan_whole_tags ? "true" : "false",
                                        {"true", "false"}) == "true";
  reader.RejectUnknownKeys();
}

// model: geometric | image; distortion: [k1, k2, p1, p2, k3] and image: {...}, which only
// the image model has (a distortion given to the ideal camera would silently do nothing).
void ReadCameraModel(MapReader& reader, StereoCameraConfig& camera, const std::string& source) {
  camera.model =
      reader.Choice("model", CameraModelName(camera.model), {"geometric", "image"}) == "image"
          ? CameraModel::kImage
          : CameraModel::kGeometric;
  for (const char* key : {"distortion", "image"}) {
    if (reader.Has(key) && camera.model != CameraModel::kImage) {
      reader.Fail(reader.Path(key), reader.Child(key), "applies to model: image only");
    }
  }
  if (reader.Has("distortion")) {
    const std::vector<double> values =
        reader.Numbers("distortion", 5, "[k1, k2, p1, p2, k3]", 100.0);
    std::copy(values.begin(), values.end(), camera.distortion.begin());
  }
  if (reader.Has("image")) {
    MapReader image(reader.Child("image"), reader.Path("image"), source);
    ReadImageModel(image, camera.image);
  }
}

// A camera's own pan/tilt range and slew limit, with the planner's key names.
void ReadCameraLimits(MapReader& reader, PanTiltLimits& limits) {
  if (reader.Has("pan_deg")) {
    std::tie(limits.pan_min_deg, limits.pan_max_deg) =
        reader.Interval("pan_deg", {0.0, 0.0}, -180.0, 180.0);
  }
  if (reader.Has("tilt_deg")) {
    std::tie(limits.tilt_min_deg, limits.tilt_max_deg) =
        reader.Interval("tilt_deg", {0.0, 0.0}, -90.0, 90.0);
  }
  if (reader.Has("max_slew_deg")) {
    limits.max_slew_deg = reader.Number("max_slew_deg", 0.0, 0.0, 360.0, false);
  }
}

void ReadCamera(MapReader& reader, StereoCameraConfig& camera, const std::string& source) {
  camera.aperture_deg = reader.Number("aperture_deg", camera.aperture_deg, 0.0, 180.0, false);
  const bool has_lens = reader.Has("focal_length") || reader.Has("pixel_pitch");
  if (has_lens || reader.Has("resolution_px")) {
    // A file that sizes the camera replaces the default sizing entirely.
    camera.focal_length.reset();
    camera.pixel_pitch.reset();
    camera.resolution_px.reset();
  }
  if (reader.Has("focal_length"))
    camera.focal_length = reader.Number("focal_length", 0.0, 0.0, 10.0, false);
  if (reader.Has("pixel_pitch"))
    camera.pixel_pitch = reader.Number("pixel_pitch", 0.0, 0.0, 1.0, false);
  if (reader.Has("resolution_px"))
    camera.resolution_px = reader.Number("resolution_px", 0.0, 1.0, 1e6);
  camera.baseline = reader.Number("baseline", camera.baseline, 0.0, 100.0, false);
  camera.pixel_sigma = reader.Number("pixel_sigma", camera.pixel_sigma, 0.0, 1e4, false);
  camera.min_depth = reader.Number("min_depth", camera.min_depth, 0.0, 1e3);
  if (reader.Has("max_range")) camera.max_range = reader.Number("max_range", 0.0, 0.0, 1e6, false);
  camera.mount_offset = reader.Vector("mount_offset", camera.mount_offset, 10.0);
  ReadCameraLimits(reader, camera.limits);
  ReadCameraModel(reader, camera, source);
  reader.RejectUnknownKeys();
  try {
    MakeIntrinsics(camera);
  } catch (const std::invalid_argument& error) {
    // "cameras.wide: camera 'wide': focal_length and pixel_pitch go together"
    throw ScenarioError(source + ": " + reader.path() + ": " + error.what());
  }
}

// The paper's wide and tele cameras come first, changed by their entries; every other
// entry adds a camera, in the file's order, which must give its sizing.
void ReadCameras(MapReader& cameras, std::vector<StereoCameraConfig>& configs,
                 const std::string& source) {
  for (const std::string& name : cameras.Keys()) {
    const bool paper = name == "wide" || name == "tele";
    if (!paper) {
      if (!ValidCameraName(name)) {
        cameras.Fail(cameras.Path(name), cameras.Child(name),
                     "a camera's name is a lower-case letter, then lower-case letters, digits "
                     "or '_' (it names topics, processes and ROS frames)");
      }
      if (configs.size() == kMaxCameras) {
        cameras.Fail(cameras.Path(name), cameras.Child(name),
                     "at most " + std::to_string(kMaxCameras) + " cameras");
      }
      configs.push_back(StereoCameraConfig{});  // no sizing: the entry must give it
      configs.back().name = name;
    }
    StereoCameraConfig& camera =
        paper ? configs[name == "wide" ? kWideCamera : kTeleCamera] : configs.back();
    MapReader reader(cameras.Child(name), cameras.Path(name), source);
    ReadCamera(reader, camera, source);
  }
}

void ReadFeatures(MapReader& parent, const std::string& key, FeatureKind kind,
                  const std::string& source, std::vector<FeatureSpec>& features,
                  std::set<std::uint32_t>& ids) {
  if (!parent.Has(key)) return;
  const YAML::Node list = parent.Child(key);
  if (!list.IsSequence()) parent.Fail(key, list, "must be a list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    MapReader reader(list[i], key + "[" + std::to_string(i) + "]", source);
    if (!reader.Has("id")) reader.Fail(reader.Path("id"), list[i], "is required");
    FeatureSpec feature;
    feature.kind = kind;
    feature.id = static_cast<std::uint32_t>(reader.Integer("id", 0, 0, 1000000000));
    if (!ids.insert(feature.id).second) {
      reader.Fail(reader.Path("id"), list[i]["id"], "duplicates another feature's id");
    }
    if (!reader.Has("position")) reader.Fail(reader.Path("position"), list[i], "is required");
    feature.position = reader.Vector("position", Vector3d::Zero(), kLarge);
    if (kind == FeatureKind::kObject) {
      feature.velocity_per_step = reader.Vector("velocity_per_step", Vector3d::Zero(), 100.0);
    }
    reader.RejectUnknownKeys();
    features.push_back(feature);
  }
}

void ReadFilter(MapReader& filter, FilterConfig& f) {
  f.robot_position_sigma =
      filter.Number("robot_position_sigma", f.robot_position_sigma, 0.0, 100.0);
  f.robot_heading_sigma = Radians(filter.Number(
      "robot_heading_sigma_deg", f.robot_heading_sigma * 180.0 / std::numbers::pi, 0.0, 180.0));
  f.initial_error =
      filter.Choice("initial_error", f.initial_error == InitialError::kZero ? "zero" : "sampled",
                    {"zero", "sampled"}) == "zero"
          ? InitialError::kZero
          : InitialError::kSampled;
  f.landmark_sigma = filter.Number("landmark_sigma", f.landmark_sigma, 0.0, 100.0);
  f.object_sigma = filter.Number("object_sigma", f.object_sigma, 0.0, 100.0);
  const bool random_walk = f.object_motion.kind == ObjectMotionModel::Kind::kRandomWalk;
  f.object_motion.kind =
      filter.Choice("object_model", random_walk ? "random_walk" : "constant_velocity",
                    {"random_walk", "constant_velocity"}) == "random_walk"
          ? ObjectMotionModel::Kind::kRandomWalk
          : ObjectMotionModel::Kind::kConstantVelocity;
  f.object_motion.random_walk_sigma =
      filter.Number("random_walk_sigma", f.object_motion.random_walk_sigma, 0.0, 100.0);
  f.object_motion.acceleration_sigma =
      filter.Number("acceleration_sigma", f.object_motion.acceleration_sigma, 0.0, 100.0);
  f.object_velocity_sigma =
      filter.Number("object_velocity_sigma", f.object_velocity_sigma, 0.0, 100.0);
  filter.RejectUnknownKeys();
}

void ReadPerception(MapReader& reader, PerceptionConfig& perception) {
  // Only the paper's assumption so far; an online detector is issue 14's open part.
  if (reader.Choice("motion_classification", "truth", {"truth"}) == "truth") {
    perception.motion_classification = MotionClassification::kTruth;
  }
  reader.RejectUnknownKeys();
}

void ReadPlanner(MapReader& planner, Scenario& scenario) {
  ViewGrid& grid = scenario.grid;
  std::tie(grid.pan_min_deg, grid.pan_max_deg) =
      planner.Interval("pan_deg", {grid.pan_min_deg, grid.pan_max_deg}, -180.0, 180.0);
  std::tie(grid.tilt_min_deg, grid.tilt_max_deg) =
      planner.Interval("tilt_deg", {grid.tilt_min_deg, grid.tilt_max_deg}, -90.0, 90.0);
  grid.resolution_deg = planner.Number("resolution_deg", grid.resolution_deg, 0.01, 90.0);
  if (planner.Has("max_slew_deg")) {
    grid.max_slew_deg = planner.Number("max_slew_deg", 0.0, 0.0, 360.0, false);
  }
  grid.visibility_margin_deg =
      planner.Number("visibility_margin_deg", grid.visibility_margin_deg, 0.0, 45.0);
  scenario.nearest_object_hysteresis =
      planner.Number("nearest_object_hysteresis", scenario.nearest_object_hysteresis, 0.0, 1000.0);
  scenario.task_policy =
      planner.Choice("task_policy", "relative_gain", {"relative_gain", "alternate"}) == "alternate"
          ? TaskPolicy::kAlternate
          : TaskPolicy::kRelativeGain;
  scenario.s2_object_views = planner.Choice("s2_object_views", "independent",
                                            {"independent", "both_on_object"}) == "independent"
                                 ? S2ObjectViews::kIndependent
                                 : S2ObjectViews::kBothOnObject;
  AssignmentConfig& assignment = scenario.assignment;
  assignment.rule =
      planner.Choice("camera_assignment", "best_gain", {"best_gain", "s3_wiring"}) == "best_gain"
          ? AssignmentRule::kBestGain
          : AssignmentRule::kS3Wiring;
  assignment.object_weighting =
      planner.Choice("object_weighting", "equal", {"equal", "inverse_distance"}) == "equal"
          ? ObjectWeighting::kEqual
          : ObjectWeighting::kInverseDistance;
  assignment.weight_distance =
      planner.Number("weight_distance", assignment.weight_distance, 0.0, 1000.0, false);
  assignment.hysteresis =
      planner.Number("assignment_hysteresis", assignment.hysteresis, 0.0, 1000.0);
  planner.RejectUnknownKeys();
}

}  // namespace

Scenario ParseScenario(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& error) {
    // The parser quotes the offending byte: of a binary file, keep the message printable.
    std::string why = error.msg;
    for (char& c : why) {
      if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
    }
    throw ScenarioError(source + ":" + std::to_string(error.mark.line + 1) +
                        ": not valid YAML: " + why);
  }
  if (!root || root.IsNull()) throw ScenarioError(source + ": empty scenario");
  Scenario scenario;
  scenario.features.clear();
  MapReader top(root, "", source);
  if (top.Has("name")) {
    const YAML::Node name = top.Child("name");
    if (!name.IsScalar() || name.Scalar().empty())
      top.Fail("name", name, "must be a non-empty text");
    scenario.name = name.Scalar();
  }
  if (top.Has("walk")) {
    MapReader walk(top.Child("walk"), "walk", source);
    ReadWalk(walk, scenario.walk, source);
  }
  if (top.Has("cameras")) {
    MapReader cameras(top.Child("cameras"), "cameras", source);
    ReadCameras(cameras, scenario.cameras, source);
  }
  std::set<std::uint32_t> ids;
  ReadFeatures(top, "landmarks", FeatureKind::kLandmark, source, scenario.features, ids);
  ReadFeatures(top, "objects", FeatureKind::kObject, source, scenario.features, ids);
  if (top.Has("filter")) {
    MapReader filter(top.Child("filter"), "filter", source);
    ReadFilter(filter, scenario.filter);
  }
  if (top.Has("perception")) {
    MapReader perception(top.Child("perception"), "perception", source);
    ReadPerception(perception, scenario.perception);
  }
  if (top.Has("planner")) {
    MapReader planner(top.Child("planner"), "planner", source);
    ReadPlanner(planner, scenario);
  }
  top.RejectUnknownKeys();
  // A feature at the start head would be "seen" from zero distance.
  const Vector3d head =
      HeadInWorld(scenario.walk, scenario.walk.start_foot, scenario.walk.start_side);
  for (const FeatureSpec& feature : scenario.features) {
    if ((feature.position - head).norm() < 1e-6) {
      throw ScenarioError(source + ": feature " + std::to_string(feature.id) +
                          ": position is at the camera head");
    }
  }
  return scenario;
}

std::string WithValue(const std::string& yaml_text, const std::string& dotted_key,
                      const std::string& value, const std::string& source) {
  YAML::Node root;
  YAML::Node parsed_value;
  try {
    root = YAML::Load(yaml_text);
    parsed_value = YAML::Load(value);
  } catch (const YAML::Exception& error) {
    throw ScenarioError(source + ": " + dotted_key + " = '" + value +
                        "': not valid YAML: " + error.msg);
  }
  std::vector<std::string> path;
  std::stringstream keys(dotted_key);
  for (std::string key; std::getline(keys, key, '.');) path.push_back(key);
  if (dotted_key.empty() || dotted_key.back() == '.' ||
      std::any_of(path.begin(), path.end(), [](const std::string& k) { return k.empty(); })) {
    throw ScenarioError(source + ": '" + dotted_key + "' is not a dotted key (like filter.x)");
  }
  if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  // yaml-cpp nodes are handles: `node` walks the tree that `root` owns.
  YAML::Node node = root;
  std::string walked;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    walked += (i ? "." : "") + path[i];
    if (!node.IsMap()) throw ScenarioError(source + ": " + walked + " is not a mapping");
    if (!node[path[i]]) node[path[i]] = YAML::Node(YAML::NodeType::Map);
    node.reset(node[path[i]]);
  }
  if (!node.IsMap()) {
    throw ScenarioError(source + ": " + (walked.empty() ? "the document" : walked) +
                        " is not a mapping");
  }
  node[path.back()] = parsed_value;
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

}  // namespace viewplan::core
