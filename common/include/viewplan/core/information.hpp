// The task information measures of the paper (eqs. 1 and 3) and the choice of the object
// the ot task looks after.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "viewplan/core/ekf.hpp"
#include "viewplan/core/walking.hpp"

namespace viewplan::core {

/// Eq. (1): v_sl = 1/2 * sum_{j=1,2} sqrt(e_j), e_j the eigenvalues of the covariance of
/// the robot's position in the ground plane. The position is the camera head's (what the
/// paper plots): its covariance is J P_robot J^T with J the head's Jacobian.
double SelfLocalizationMeasure(const Matrix3d& robot_covariance, const WalkConfig& walk,
                               const Pose2& X_WF, Foot support);

/// Eq. (3): v_ot = sum_{j=1..3} sqrt(e_j), e_j the eigenvalues of an object's 3x3
/// position covariance.
double ObjectTrackingMeasure(const Matrix3d& position_covariance);

/// Picks the object nearest to the robot (estimated distance in the ground plane), and
/// keeps it until another one is nearer by more than `hysteresis` [m].
class NearestObjectSelector {
 public:
  explicit NearestObjectSelector(double hysteresis = 0.5) : hysteresis_(hysteresis) {}

  /// The object to track, or nothing when `state` has no object.
  std::optional<std::uint32_t> Select(const FilterState& state, const Vector2d& robot_xy);

 private:
  double hysteresis_;
  std::optional<std::uint32_t> current_;
};

}  // namespace viewplan::core
