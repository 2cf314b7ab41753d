// The route follower (issue 38): on a long walk the true walk, the nominal steps plus the
// paper's step errors, drifts off its route as a random walk (its heading error alone
// grows by about 1.7 degrees a step). With `walk.follow_route` the world commands each
// step so that the new foot lands on the route's next footprint, within bounds.
#pragma once

#include "viewplan/core/walking.hpp"

namespace viewplan::core {

/// How far a commanded step may differ from the nominal one, per component (assumption,
/// docs/model.md "The route follower"): a step of a biped, not a jump back to the route.
inline constexpr double kMaxStepCorrectionXY = 0.05;       ///< [m]
inline constexpr double kMaxStepCorrectionTheta = 0.1745;  ///< [rad], 10 degrees

/// The footprints of the nominal walk (start foot, then each nominal step) and the steps
/// that lead from the true foot to them. It steers with the true foot pose: the walking
/// controller's own foot placement is outside the model, and the filters' commands stay
/// independent of their errors (they take the commanded step as the control u of eq. (5)).
class RouteFollower {
 public:
  explicit RouteFollower(const WalkConfig& config);

  /// The command of the walk's `step`-th step (steps 1, 2, ... in order) from the true
  /// support foot `X_WF`: the relative pose of the route's footprint `step` seen from
  /// `X_WF`, bounded to the nominal step ± the corrections above. On the route (X_WF the
  /// previous footprint exactly) it is the nominal step, bit for bit.
  Pose2 Command(const Pose2& X_WF, int step);

 private:
  WalkConfig config_;
  Pose2 footprint_;  ///< the route's footprint of the last step commanded
  Foot side_;        ///< its side
};

}  // namespace viewplan::core
