// The scenario format's one field list: every key a scenario file may hold, the member it
// fills, its type, its range and what it means, named once here. Every reader and writer
// of the format visits this list: the YAML reader (scenario_yaml.cpp, with its errors
// naming file, line and key), the YAML writer (scenario_yaml_writer.cpp, what `viewplan
// sweep` runs), and the table of keys, defaults and meanings of scenarios/README.md
// (scenario_keys.cpp, checked by a test). After Drake's Serialize(Archive*) with
// DRAKE_NVP (shared/STYLE.md), as RunSettings::VisitSettings is for the run settings.
//
// A new key: a line in the struct's function below, and its use. A visitor `v` has:
//   v.Text(key, member, meaning)                    a non-empty text
//   v.Number(key, member, Range, meaning)           a finite number within the range
//   v.Degrees(key, radians, Range, meaning)         degrees in the file, radians in the struct
//   v.Integer(key, member, min, max, meaning)       a whole number (an int or a uint32)
//   v.Flag(key, member, meaning)                    true or false
//   v.Choice(key, member, choices, meaning)         one of the choices' names
//   v.Vector(key, member, bound, meaning)           [x, y, z] (a Vector3d or a Pose2)
//   v.Interval(key, low, high, min, max, meaning)   [min, max] (doubles or optionals)
//   v.Maybe(key, member, Range, meaning)            an optional number: absent, none
//   v.Distortion(key, member, bound, meaning)       [k1, k2, p1, p2, k3]
//   v.Section(key, meaning, fields)                 a mapping, `fields(v)` its keys
//   v.List(key, member, meaning, fields)            a list of mappings, replaced whole
//   v.Required(key)                                 in a list's item: the key must be there
//   v.OnlyIf(holds, why, fields)                    keys allowed only when `holds`
//   v.ResetTogether(keys, reset)                    reading any of `keys` first calls reset()
//   v.Validate(check)                               after the keys before it are read
//   v.Cameras(key, member, meaning)                 the cameras by name (CameraFields each)
//   v.Features(key, kind, member, meaning)          one kind of the features (FeatureFields)
// The order of the list is the order of reading, and so of the errors of a file with many.
#pragma once

#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "viewplan/core/scenario.hpp"

namespace viewplan::core::scenario_fields {

/// [min, max], or (min, max] when !min_inclusive.
struct Range {
  double min = 0.0;
  double max = 0.0;
  bool min_inclusive = true;
};
inline constexpr double kLarge = 1e6;  ///< the bound of a position's coordinates [m]

template <class Enum>
using Choices = std::vector<std::pair<std::string, Enum>>;

inline double Radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

template <class V>
void RouteLegFields(V& v, RouteLeg& leg) {
  v.Required("steps");
  v.Integer("steps", leg.steps, 1, 100000, "steps of the leg");
  v.Degrees("turn_deg", leg.turn, {-180.0, 180.0},
            "the heading's turn at the leg's last step (left positive) [deg]");
}

template <class V>
void WalkFields(V& v, WalkConfig& walk) {
  v.Integer("steps", walk.steps, 1, 100000, "support phases (footprints), the start foot included");
  v.Number("step_length", walk.step_length, {0.0, 10.0}, "forward step [m]");
  v.Number("foot_separation", walk.foot_separation, {0.0, 10.0},
           "lateral distance between the feet [m]");
  v.Vector("start_foot", walk.start_foot, kLarge, "start foot x, y [m] and heading [rad]");
  v.Choice("start_side", walk.start_side,
           Choices<Foot>{{"left", Foot::kLeft}, {"right", Foot::kRight}},
           "the start foot's side: `left` or `right`");
  v.Integer("measurements_per_step", walk.measurements_per_step, 1, 1000,
            "instants per support phase; a run has steps × this − 1");
  v.Number("step_sigma_xy", walk.step_sigma_xy, {0.0, 10.0}, "step error per axis [m]");
  v.Degrees("step_sigma_theta_deg", walk.step_sigma_theta, {0.0, 180.0},
            "step heading error [deg] (√3°)");
  v.Number("head_height", walk.head_height, {0.0, 100.0, false}, "head above the support foot [m]");
  v.List("route", walk.route,
         "a closed route, as a list of legs: each leg's `steps` ahead, the last of which also "
         "turns the heading by `turn_deg`; walked in order and again from the first, so a walk "
         "of any length stays on it (issue 38's floor loops). None: straight ahead, as in the "
         "paper",
         [](auto& sub, RouteLeg& leg) { RouteLegFields(sub, leg); });
  v.Flag("follow_route", walk.follow_route,
         "`true`: the world commands each step so that the foot lands on the route's next "
         "footprint (within 5 cm and 10° of the nominal step; docs/model.md, \"The route "
         "follower\"), and every filter and planner predicts with that command; `false`: the "
         "true walk follows the nominal steps open loop, as in the paper, and a long walk "
         "drifts off its route");
}

template <class V>
void ImageModelFields(V& v, ImageModelConfig& image) {
  v.Number("marker_size", image.marker_size, {0.0, 100.0, false}, "the tag's edge [m]");
  v.Number("blur_sigma", image.blur_sigma, {0.0, 100.0}, "the lens blur [px]");
  v.Number("noise_sigma", image.noise_sigma, {0.0, 255.0}, "the sensor noise [grey levels]");
  v.Number("background", image.background, {0.0, 255.0}, "the scene's grey level");
  v.Number("max_row_difference", image.max_row_difference, {0.0, 1e4, false},
           "a left/right pair further apart in rows is refused [px]");
  v.Number("decimate", image.decimate, {1.0, 16.0},
           "the detector's outline search on an image this many times smaller: 2 is about 4× "
           "faster and loses the smallest tags");
  v.Number("min_contrast", image.min_contrast, {0.0, 255.0},
           "the detector searches for outlines only where a tile's neighbourhood spans this "
           "much [grey levels]; libapriltag's own default, 5, is under the image noise's span "
           "and makes it 7× slower for the same detections");
  v.Flag("plan_whole_tags", image.plan_whole_tags,
         "the planners count a feature as visible only when its whole tag fits in the image: "
         "the tag's half-diagonal at the feature's estimated range is added to "
         "`planner.visibility_margin_deg`; false plans for points, as the geometric model");
}

template <class V>
void CameraLimitFields(V& v, PanTiltLimits& limits) {
  const char* instead =
      "; none: the planner's (S1, whose cameras turn as one, refuses a wide "
      "and a tele camera with different ones)";
  v.Interval(
      "pan_deg", limits.pan_min_deg, limits.pan_max_deg, -180.0, 180.0,
      std::string("this camera's own range of pan, in place of `planner.pan_deg`") + instead);
  v.Interval(
      "tilt_deg", limits.tilt_min_deg, limits.tilt_max_deg, -90.0, 90.0,
      std::string("this camera's own range of tilt, in place of `planner.tilt_deg`") + instead);
  v.Maybe("max_slew_deg", limits.max_slew_deg, {0.0, 360.0, false},
          "this camera's own slew limit, in place of `planner.max_slew_deg` (S4 takes none)");
}

template <class V>
void CameraFields(V& v, StereoCameraConfig& camera) {
  v.Number("aperture_deg", camera.aperture_deg, {0.0, 180.0, false},
           "full field of view, both axes [deg]");
  // A file that sizes the camera replaces the default sizing entirely.
  v.ResetTogether({"focal_length", "pixel_pitch", "resolution_px"}, [&camera] {
    camera.focal_length.reset();
    camera.pixel_pitch.reset();
    camera.resolution_px.reset();
  });
  v.Maybe("focal_length", camera.focal_length, {0.0, 10.0, false},
          "[m], given with `pixel_pitch`, and/or `resolution_px`; the three must agree");
  v.Maybe("pixel_pitch", camera.pixel_pitch, {0.0, 1.0, false}, "[m]");
  v.Maybe("resolution_px", camera.resolution_px, {1.0, 1e6}, "image width = height [px]");
  v.Number("baseline", camera.baseline, {0.0, 100.0, false}, "[m]");
  v.Number("pixel_sigma", camera.pixel_sigma, {0.0, 1e4, false},
           "measurement noise per pixel coordinate [px]");
  v.Number("min_depth", camera.min_depth, {0.0, 1e3}, "nothing closer is measured [m]");
  v.Maybe("max_range", camera.max_range, {0.0, 1e6, false},
          "nothing farther from the camera's stereo centre is measured or planned for [m] "
          "(issue 38; a number above the camera's `min_depth`); none: every distance, as in "
          "the paper. docs/model.md gives a rule for choosing it from the optics");
  v.Vector("mount_offset", camera.mount_offset, 10.0,
           "where the camera's pan/tilt centre sits, from the head, in the body frame (x "
           "ahead, y left, z up) [m]; it turns about its own centre");
  CameraLimitFields(v, camera.limits);
  v.Choice(
      "model", camera.model,
      Choices<CameraModel>{{"geometric", CameraModel::kGeometric}, {"image", CameraModel::kImage}},
      "`geometric`: the paper's ideal camera; `image`: the camera renders its two images "
      "and measures the AprilTags it finds in them (docs/model.md, \"The image model\")");
  // A distortion given to the ideal camera would silently do nothing.
  v.OnlyIf(camera.model == CameraModel::kImage, "applies to model: image only", [&](auto& only) {
    only.Distortion(
        "distortion", camera.distortion, 100.0,
        "image model only: lens distortion [k1, k2, p1, p2, k3] (OpenCV's order, ROS's plumb_bob)");
    only.Section("image", "image model only: the scene and sensor of its images",
                 [&](auto& sub) { ImageModelFields(sub, camera.image); });
  });
  v.Validate([&camera] { MakeIntrinsics(camera); });
}

template <class V>
void FeatureFields(V& v, FeatureSpec& feature) {
  v.Required("id");
  v.Integer("id", feature.id, 0, 1000000000, "unique among the landmarks and objects");
  v.Required("position");
  v.Vector("position", feature.position, kLarge, "at the start of the run [m]");
  if (feature.kind == FeatureKind::kObject) {  // a landmark's velocity is an unknown key
    v.Vector("velocity_per_step", feature.velocity_per_step, 100.0,
             "true motion [m per robot step]");
  }
}

template <class V>
void FilterFields(V& v, FilterConfig& filter) {
  v.Number("robot_position_sigma", filter.robot_position_sigma, {0.0, 100.0},
           "prior on the start foot's x and y [m]");
  v.Degrees("robot_heading_sigma_deg", filter.robot_heading_sigma, {0.0, 180.0},
            "prior on the start heading [deg]");
  v.Choice(
      "initial_error", filter.initial_error,
      Choices<InitialError>{{"zero", InitialError::kZero}, {"sampled", InitialError::kSampled}},
      "where the filters' means start: `zero`, at the truth (the paper's figures); "
      "`sampled`, at a draw of each prior about the truth, from the run's seed (the "
      "robot's start foot and every landmark's and object's position; an object's "
      "velocity starts at 0 either way)");
  v.Number("landmark_sigma", filter.landmark_sigma, {0.0, 100.0}, "prior per axis [m]");
  v.Number("object_sigma", filter.object_sigma, {0.0, 100.0}, "prior per axis [m]");
  using Kind = ObjectMotionModel::Kind;
  v.Choice("object_model", filter.object_motion.kind,
           Choices<Kind>{{"random_walk", Kind::kRandomWalk},
                         {"constant_velocity", Kind::kConstantVelocity}},
           "the filters' model of an object's motion: `random_walk` or `constant_velocity`");
  v.Number("random_walk_sigma", filter.object_motion.random_walk_sigma, {0.0, 100.0},
           "object displacement per instant and axis [m]; 0, the paper's filter, takes "
           "objects as static");
  v.Number("acceleration_sigma", filter.object_motion.acceleration_sigma, {0.0, 100.0},
           "constant velocity: velocity change per instant [m/instant]");
  v.Number("object_velocity_sigma", filter.object_velocity_sigma, {0.0, 100.0},
           "constant velocity: prior on the velocity [m/instant]");
}

template <class V>
void PerceptionFields(V& v, PerceptionConfig& perception) {
  v.Choice("motion_classification", perception.motion_classification,
           Choices<MotionClassification>{{"truth", MotionClassification::kTruth}},
           "how the filters tell static objects (landmarks to every localization filter) from "
           "moving ones: `truth`, from the scenario's velocities (the paper's assumption); an "
           "online detector is not built yet");
}

template <class V>
void AssignmentFields(V& v, AssignmentConfig& assignment) {
  v.Choice("camera_assignment", assignment.rule,
           Choices<AssignmentRule>{{"best_gain", AssignmentRule::kBestGain},
                                   {"s3_wiring", AssignmentRule::kS3Wiring}},
           "S4: `best_gain`, or `s3_wiring` (wide: localization, tele: the nearest object; an "
           "ablation)");
  v.Choice("object_weighting", assignment.object_weighting,
           Choices<ObjectWeighting>{{"equal", ObjectWeighting::kEqual},
                                    {"inverse_distance", ObjectWeighting::kInverseDistance}},
           "S4: how an object's tracking gain is weighed against localization's (weight 1): "
           "`equal` (1) or `inverse_distance` (min(1, r/d), d the object's predicted distance "
           "from the head)");
  v.Number("weight_distance", assignment.weight_distance, {0.0, 1000.0, false},
           "S4, `inverse_distance`: r [m]");
  v.Number("assignment_hysteresis", assignment.hysteresis, {0.0, 1000.0},
           "S4: the last instant's camera assignment is kept unless the best one gains this "
           "much more (relative)");
}

template <class V>
void PlannerFields(V& v, Scenario& scenario) {
  ViewGrid& grid = scenario.grid;
  v.Interval("pan_deg", grid.pan_min_deg, grid.pan_max_deg, -180.0, 180.0,
             "candidate pans, relative to the body [deg]");
  v.Interval("tilt_deg", grid.tilt_min_deg, grid.tilt_max_deg, -90.0, 90.0,
             "candidate tilts, relative to the body [deg]");
  v.Number("resolution_deg", grid.resolution_deg, {0.01, 90.0}, "grid step [deg]");
  v.Maybe("max_slew_deg", grid.max_slew_deg, {0.0, 360.0, false},
          "largest pan or tilt change per instant [deg]; none: unlimited");
  v.Number("visibility_margin_deg", grid.visibility_margin_deg, {0.0, 45.0},
           "the planner counts a feature as visible only this far inside the image [deg]");
  v.Number("nearest_object_hysteresis", scenario.nearest_object_hysteresis, {0.0, 1000.0},
           "S3: the tele camera's object changes only for one this much nearer [m]");
  v.Choice("task_policy", scenario.task_policy,
           Choices<TaskPolicy>{{"relative_gain", TaskPolicy::kRelativeGain},
                               {"alternate", TaskPolicy::kAlternate}},
           "S1/S2 task decision: `relative_gain` or `alternate`");
  v.Choice("s2_object_views", scenario.s2_object_views,
           Choices<S2ObjectViews>{{"independent", S2ObjectViews::kIndependent},
                                  {"both_on_object", S2ObjectViews::kBothOnObject}},
           "S2 on object instants: `independent` (each camera plans its own direction), or "
           "`both_on_object` (the wide camera takes the tele's; an ablation, docs/results.md)");
  AssignmentFields(v, scenario.assignment);
}

/// The whole format, in the order it is read.
template <class V>
void ScenarioFields(V& v, Scenario& scenario) {
  v.Text("name", scenario.name, "label in results");
  v.Section("walk", "", [&](auto& sub) { WalkFields(sub, scenario.walk); });
  v.Cameras("cameras", scenario.cameras,
            "`wide` and `tele` are the paper's cameras (wide 60° / 2 mm, tele 30° / 20 mm, "
            "both a 6 µm pitch), changed by their entries; any other name adds a camera after "
            "them, in the file's order (at most 8 cameras in all; issue 20, S4 only: S1-S3 "
            "refuse more than two). A name is a lower-case letter, then lower-case letters, "
            "digits or `_` (it names the camera's topics, process and ROS frames). An added "
            "camera has no sizing of its own: give `focal_length` with `pixel_pitch`, or "
            "`resolution_px`");
  v.Features("landmarks", FeatureKind::kLandmark, scenario.features, "the static features");
  v.Features("objects", FeatureKind::kObject, scenario.features, "the objects, moving or standing");
  v.Section("filter", "", [&](auto& sub) { FilterFields(sub, scenario.filter); });
  v.Section("perception", "", [&](auto& sub) { PerceptionFields(sub, scenario.perception); });
  v.Section("planner", "", [&](auto& sub) { PlannerFields(sub, scenario); });
}

}  // namespace viewplan::core::scenario_fields
