// The hybrid EKF (paper eq. 5; Lorch et al. 2002 via Seara & Schmidt 2005). The robot's
// state is its support foot (x, y, theta) in the world: it stays put between foot changes
// and is carried over to the new foot at a foot change. Landmarks and objects are in the
// state as world positions (objects with a velocity under the constant-velocity model).
//
// Two architectures are built from these pieces (the Estimator in simulation.hpp):
//  - coupled (S1/S2): one state with the robot, landmarks and objects; every observed
//    feature corrects everything;
//  - decoupled (S3): a localization state (robot + landmarks) fed by the wide camera's
//    landmarks, and a tracker state (objects only) fed by the tele camera's objects with
//    the robot pose as a consider parameter: its uncertainty inflates the measurement
//    noise, and it is not corrected.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "viewplan/core/geometry.hpp"
#include "viewplan/core/stereo_camera.hpp"
#include "viewplan/core/walking.hpp"

namespace viewplan::core {

enum class FeatureKind : std::uint8_t { kLandmark = 0, kObject = 1 };

/// Where a feature's state sits in the filter state.
struct FeatureSlot {
  std::uint32_t id = 0;
  FeatureKind kind = FeatureKind::kLandmark;
  int offset = 0;     ///< index of its x
  int dimension = 3;  ///< 3: position; 6: position and velocity [m per instant]
  /// An object taken as static: no motion model moves it, and localization uses it as a
  /// landmark (DESIGN.md §7). Always false for landmarks, which never move anyway.
  bool still = false;
};

/// A Gaussian over [support foot (x, y, theta) when has_robot] + features.
struct FilterState {
  Eigen::VectorXd mean;
  Eigen::MatrixXd covariance;
  bool has_robot = false;
  Foot support = Foot::kRight;
  std::vector<FeatureSlot> features;

  static constexpr int kRobotDimension = 3;

  /// A state holding only the robot.
  static FilterState WithRobot(const Pose2& X_WF, Foot support, const Matrix3d& covariance);
  /// A state without the robot (the S3 object tracker).
  static FilterState WithoutRobot();

  /// Appends a feature, uncorrelated with the rest, and returns its slot. Velocity starts
  /// at zero with `velocity_covariance` when given (constant-velocity objects).
  FeatureSlot& AddFeature(std::uint32_t id, FeatureKind kind, const Vector3d& p_W,
                          const Matrix3d& position_covariance,
                          const std::optional<Matrix3d>& velocity_covariance = std::nullopt);

  struct NewFeature {
    std::uint32_t id = 0;
    FeatureKind kind = FeatureKind::kLandmark;
    Vector3d p_W = Vector3d::Zero();
    Matrix3d position_covariance = Matrix3d::Zero();
    std::optional<Matrix3d> velocity_covariance;
    bool still = false;
  };
  /// Appends features as AddFeature does, growing the covariance once (AddFeature one by
  /// one copies it every time: O(n^3) for a map of n).
  void AddFeatures(const std::vector<NewFeature>& added);

  /// Inserts features as AddFeatures does, the i-th of `added` so that it is the `at[i]`-th
  /// of the features after (`at` ascending), the others keeping their order: a filter
  /// that takes a feature in late holds it where one that had it from the start does, so
  /// the two compute alike (deferred_landmarks.hpp). O(n^2), as AddFeatures.
  void InsertFeatures(const std::vector<NewFeature>& added, const std::vector<int>& at);

  /// The feature with this id, or nullptr.
  const FeatureSlot* Find(std::uint32_t id) const;

  Pose2 robot() const;
  Matrix3d robot_covariance() const;
  Vector3d position(const FeatureSlot& feature) const;
  Matrix3d position_covariance(const FeatureSlot& feature) const;
  int dimension() const { return static_cast<int>(mean.size()); }
  /// The rows the robot and the features own (their slots are in offset order). The rows
  /// after them, if any, are a compressed filter's ghost block (passive_landmarks.hpp):
  /// predictions and corrections carry them along, and InsertFeatures keeps them last.
  int owned_dimension() const {
    return features.empty() ? (has_robot ? kRobotDimension : 0)
                            : features.back().offset + features.back().dimension;
  }
};

/// The marginal of `state` over its robot (when it has one) and the features at
/// `feature_indices` (indices into state.features, in the order given): their means and
/// covariance blocks, cross-covariances included, copied exactly. A Gaussian's marginal is
/// its sub-block, so whatever only these features and the robot see (a planner's view, an
/// update that measures only them) is the same on it as on the whole state.
FilterState MarginalOf(const FilterState& state, const std::vector<int>& feature_indices);

/// Object motion between instants, as the filter models it.
struct ObjectMotionModel {
  enum class Kind { kRandomWalk, kConstantVelocity };
  Kind kind = Kind::kRandomWalk;
  /// Random walk: standard deviation of an object's displacement per instant and axis [m].
  /// 0 by default: the paper's filter takes objects as static (DESIGN.md §7).
  double random_walk_sigma = 0.0;
  /// Constant velocity: standard deviation of the velocity change per instant and axis
  /// [m per instant per instant].
  double acceleration_sigma = 0.002;

  bool operator==(const ObjectMotionModel&) const = default;
};

/// Eq. (5) with gamma = 1: the support foot changes. x_F <- x_F (+) (u + w), where u is the
/// nominal step in the old foot's frame and w ~ N(0, step_noise); the rest is unchanged.
void PredictFootChange(FilterState& state, const Pose2& control, const Matrix3d& step_noise,
                       Foot new_support);

/// One instant of object motion (landmarks and still objects do not move).
void PredictObjects(FilterState& state, const ObjectMotionModel& model);

/// A stereo observation of one feature: its triangulated position in the camera's
/// optical frame [m]. The noise model is TriangulationCovarianceWorld.
struct Observation {
  std::uint32_t feature_id = 0;
  Vector3d p_C;
};

/// Where a camera was looking: its intrinsics and head angles [rad].
struct View {
  const StereoIntrinsics* camera = nullptr;
  double pan = 0.0;
  double tilt = 0.0;
};

/// The robot pose given from outside, for a state without the robot (consider parameter).
struct RobotPrior {
  Pose2 X_WF;
  Foot support = Foot::kRight;
  Matrix3d covariance = Matrix3d::Zero();
};

/// The measurement model of one feature, linearized: z = R_WC^T (p_W - p_WC(robot)).
struct Linearization {
  Vector3d predicted_p_C;
  Matrix3d H_robot;    ///< d z / d (x, y, theta) of the support foot
  Matrix3d H_feature;  ///< d z / d p_W
  Matrix3d noise;      ///< measurement covariance in the optical frame
};
Linearization Linearize(const WalkConfig& walk, const View& view, const Pose2& X_WF, Foot support,
                        const Vector3d& p_W);

/// Corrects `state` with the observations of one camera. Observations of features not in
/// the state are skipped and counted. Without a robot in the state, `robot` must be given
/// and is used as a consider parameter. Returns the number of observations used.
int Update(FilterState& state, const WalkConfig& walk, const View& view,
           const std::vector<Observation>& observations,
           const std::optional<RobotPrior>& robot = std::nullopt);

/// The stacked Jacobian and noise of observing features of the state, for the planner's
/// covariance-only update. With `robot` (consider parameter), the robot's covariance is
/// folded into the noise, once for all rows (it is common to them).
struct StackedMeasurement {
  Eigen::MatrixXd H;
  Eigen::MatrixXd noise;
  Eigen::VectorXd predicted;  ///< h(x) at the state's mean, the rows' order
};
/// Features (indices into state.features) seen from one view.
struct ViewedFeatures {
  View view;
  std::vector<int> feature_indices;
};
StackedMeasurement StackMeasurement(const FilterState& state, const WalkConfig& walk,
                                    const std::vector<ViewedFeatures>& parts,
                                    const std::optional<RobotPrior>& robot);

/// The covariance after a linear measurement with Jacobian H and noise R (Joseph form,
/// symmetrized): what the planner predicts a view would leave (eqs. 2, 4).
Eigen::MatrixXd PosteriorCovariance(const Eigen::MatrixXd& P, const Eigen::MatrixXd& H,
                                    const Eigen::MatrixXd& noise);

}  // namespace viewplan::core
