// A scenario: the walk, the cameras, the features, the filter's models and the planner's
// grid. Plain structs with defaults (the paper's values and DESIGN.md's assumptions);
// loading them from YAML is scenario_yaml.hpp's job.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "viewplan/core/ekf.hpp"
#include "viewplan/core/planner.hpp"
#include "viewplan/core/roles.hpp"
#include "viewplan/core/stereo_camera.hpp"
#include "viewplan/core/strategy.hpp"
#include "viewplan/core/walking.hpp"

namespace viewplan::core {

/// A landmark or an object in the world.
struct FeatureSpec {
  std::uint32_t id = 0;
  FeatureKind kind = FeatureKind::kLandmark;
  Vector3d position = Vector3d::Zero();           ///< at the start of the run [m]
  Vector3d velocity_per_step = Vector3d::Zero();  ///< true motion [m per robot step]

  bool operator==(const FeatureSpec&) const = default;
};

/// Where the filters' means start (prior_means.hpp).
enum class InitialError {
  /// At the truth, as the paper's figures do: the initial error is zero, whatever the
  /// priors say (so the filters start conservative).
  kZero,
  /// At a draw of each prior about the truth, from the run's seed: the initial error is
  /// what the priors say it is.
  kSampled,
};

/// What the filters assume.
struct FilterConfig {
  InitialError initial_error = InitialError::kZero;
  double robot_position_sigma = 0.02;  ///< prior, x and y of the start foot [m] (paper)
  /// Prior heading uncertainty [rad]. The paper gives none; the robot is taken to know
  /// the heading it starts with (assumption).
  double robot_heading_sigma = 0.0;
  double landmark_sigma = 0.02;     ///< prior per axis [m] (assumption)
  double object_sigma = 0.02;       ///< prior per axis [m] (paper)
  ObjectMotionModel object_motion;  ///< random walk by default, as the paper
  /// Constant-velocity model: prior velocity uncertainty per axis [m per instant].
  double object_velocity_sigma = 0.01;

  bool operator==(const FilterConfig&) const = default;
};

/// How S1 and S2 pick the one task of an instant.
enum class TaskPolicy {
  /// The task with the larger relative predicted gain (v - v')/v, since v_sl and v_ot
  /// have different scales (assumption; the paper cites Seara & Schmidt 2005).
  kRelativeGain,
  /// sl and ot in turn.
  kAlternate,
};

/// Where S2's wide camera looks on the instants its task decision gives the object (an
/// ablation of issue 39, item 5; S1's cameras are rigid, S3's and S4's have their own tasks).
enum class S2ObjectViews {
  /// Each camera plans its own direction for the object task (the paper's S2).
  kIndependent,
  /// The wide camera takes the tele's direction: both cameras follow the object.
  kBothOnObject,
};

/// How S4 weighs one object's tracking task against the others and against localization
/// (its relative gain is multiplied by the weight; localization's weight is 1).
enum class ObjectWeighting {
  /// Every object as much as localization.
  kEqual,
  /// w = min(1, r / d): an object within r of the head as much as localization, one
  /// further away by r / d, d its predicted distance in the ground plane.
  kInverseDistance,
};

/// How S4 assigns the cameras to the tasks.
enum class AssignmentRule {
  /// The assignment of the largest summed weighted gain, with hysteresis.
  kBestGain,
  /// S3's wiring kept: wide to localization, tele to the nearest object (with
  /// nearest_object_hysteresis). An ablation: S4's estimation under S3's assignment.
  kS3Wiring,
};

/// Strategy S4's settings (issue 20): which task each camera serves, each instant.
struct AssignmentConfig {
  AssignmentRule rule = AssignmentRule::kBestGain;
  ObjectWeighting object_weighting = ObjectWeighting::kEqual;  ///< (assumption)
  double weight_distance = 3.0;  ///< r of kInverseDistance [m] (assumption)
  /// The last instant's assignment is kept unless the best one gains more than this much
  /// more, relative (KeepUnlessBeaten in camera_assignment.hpp) (assumption).
  double hysteresis = 0.1;

  bool operator==(const AssignmentConfig&) const = default;
};

/// How the filters tell a static object from a moving one (DESIGN.md §7). A static object
/// is a landmark to every localization filter (S3's included) and stays an object-tracking
/// target; a moving one never reaches S3's localization filter.
enum class MotionClassification {
  /// From the scenario: an object whose true velocity is zero is static (the paper, §3.1:
  /// "we assume that the robot can distinguish between static and dynamic things").
  kTruth,
};

struct PerceptionConfig {
  MotionClassification motion_classification = MotionClassification::kTruth;

  bool operator==(const PerceptionConfig&) const = default;
};

/// Whether the filters take `feature` as a static object (truth classification).
bool ClassifiedStatic(const FeatureSpec& feature);

struct Scenario {
  std::string name = "unnamed";
  WalkConfig walk;
  /// The cameras, each with its name, optics, mount and limits: the paper's wide and tele
  /// cameras, and any others the scenario adds (S4 only).
  std::vector<StereoCameraConfig> cameras{PaperWideCamera(), PaperTeleCamera()};
  std::vector<FeatureSpec> features;
  FilterConfig filter;
  PerceptionConfig perception;
  ViewGrid grid;
  double nearest_object_hysteresis = 0.5;  ///< [m] (assumption)
  TaskPolicy task_policy = TaskPolicy::kRelativeGain;
  S2ObjectViews s2_object_views = S2ObjectViews::kIndependent;
  AssignmentConfig assignment;

  bool operator==(const Scenario&) const = default;
};

/// The ids of the objects the filters take as moving, in the scenario's order: S4's
/// tracking tasks (and trackers, and object planners).
std::vector<std::uint32_t> MovingObjects(const Scenario& scenario);

/// A camera's name names its topics, its process and its ROS frames: a lower-case letter,
/// then lower-case letters, digits or '_'.
bool ValidCameraName(const std::string& name);

/// The most cameras a scenario has: S4's assignment enumerates their subsets.
inline constexpr std::size_t kMaxCameras = 8;

/// The scenario's configuration of `camera`; throws std::out_of_range for one it lacks.
const StereoCameraConfig& CameraConfigOf(const Scenario& scenario, CameraIndex camera);
/// The name of `camera` ("wide", "tele", or one the scenario adds).
const std::string& CameraName(const Scenario& scenario, CameraIndex camera);
/// The camera named `name`, or nothing.
std::optional<CameraIndex> CameraNamed(const Scenario& scenario, const std::string& name);
/// The directions `camera` may take: the planner grid within the camera's own limits.
ViewGrid CameraGrid(const Scenario& scenario, CameraIndex camera);
/// Every camera's intrinsics, in the scenario's order.
PerCamera<StereoIntrinsics> CameraIntrinsics(const Scenario& scenario);

/// Why `strategy` cannot run `scenario`, or nothing: S1-S3 take the paper's two cameras,
/// S1 with one range of directions for both; S4 takes no slew limit (task_bids.hpp).
std::optional<std::string> StrategyRefusal(const Scenario& scenario, Strategy strategy);

/// The paper's scenarios (§4.2). `measurements_per_step` is 3, or 6 for Figs. 14/15.
Scenario PaperStaticScenario(int measurements_per_step = 3);
Scenario PaperDynamicScenario(int measurements_per_step = 3);
Scenario PaperMultiObjectScenario(int measurements_per_step = 3);

}  // namespace viewplan::core
