// The active set of a filter (issue 38, DESIGN.md §7 "scale comes from locality"): the
// robot, every object, and the landmarks that some camera could measure at the next
// instant, given the cameras' ranges. Its marginal, the active block, is what the planners
// plan over and what the estimate carries on the wire: a Gaussian's marginal is its
// sub-block, and no camera can measure a landmark beyond its range in any direction
// (InFieldOfView), so planning over the active block is exactly planning over the whole
// state (tests/core/planner_exactness_test.cpp) at a cost set by what is in reach, not by
// the map. Where a camera has no max_range (the paper's files), everything is active and
// nothing changes.
#pragma once

#include <vector>

#include "viewplan/core/ekf.hpp"
#include "viewplan/core/roles.hpp"
#include "viewplan/core/stereo_camera.hpp"
#include "viewplan/core/strategy.hpp"
#include "viewplan/core/walking.hpp"

namespace viewplan::core {

/// [m] The most the head's estimate moves from one instant to the next: what the active
/// set's reach adds to the cameras' own, since the planners plan the next instant from the
/// state of this one. Only a support change moves it: the head sits half the foot
/// separation towards the body (HeadInFoot, o = (0, ±sep / 2)), so in the old foot's frame
/// a nominal step that turns by t moves it by (step, 0) + (I - R(t)) o. The bound is the
/// largest of that over the route's turns, with the route follower's corrections added
/// when it steers, and a slack of 1 cm: 0.31 m on the paper's straight walk, 0.50 m on the
/// floors' (90° corners, with the follower).
double HeadMotionBound(const WalkConfig& walk);

/// How far from the head `camera` may measure at the next instant: its max_range plus the
/// length of its mount offset, plus HeadMotionBound(walk); infinite without a max_range.
double ReachOf(const StereoIntrinsics& camera, const WalkConfig& walk);
/// How far from the head any of `cameras` may measure at the next instant (the largest of
/// their ReachOf).
double ReachOf(const PerCamera<StereoIntrinsics>& cameras, const WalkConfig& walk);

/// How far from the head the localization (or coupled) filter may take a landmark's
/// measurement at the next instant: the reach of the cameras whose landmarks it takes
/// (StrategyTraits::landmark_cameras). In S3 that is the wide camera's (the tele gives it
/// static objects only), which is also the one camera its sl planner points; S1/S2's
/// coordinator and S4 take and plan every camera. So this one reach bounds both what the
/// estimator takes in (DeferredLandmarks: a landmark beyond it stays at its prior) and what
/// the estimate on the wire carries the covariance of: a landmark no camera of the planner
/// can measure changes none of its gains (its rows of the update are those of a feature not
/// seen).
double LocalizationReach(const PerCamera<StereoIntrinsics>& cameras, Strategy strategy,
                         const WalkConfig& walk);

/// Whether a landmark at `p_W` is within `reach` of the head at `p_WH`: the one test of
/// the active set and of the landmarks held out of the filter (deferred_landmarks.hpp).
inline bool WithinReach(const Vector3d& p_W, const Vector3d& p_WH, double reach) {
  return (p_W - p_WH).squaredNorm() <= reach * reach;
}

/// The indices (into state.features, in order) of its active features: every object, and
/// each landmark no farther than `reach` from the head of the state's robot. Every feature
/// for a state without the robot (a tracker holds objects only) or an infinite reach.
std::vector<int> ActiveFeatures(const FilterState& state, const WalkConfig& walk, double reach);

/// Whether `active` (ActiveFeatures of `state`) is the whole state: every feature, and no
/// ghost rows after them (passive_landmarks.hpp), so that its marginal is `state` itself.
inline bool ActiveIsWhole(const FilterState& state, const std::vector<int>& active) {
  return active.size() == state.features.size() && state.dimension() == state.owned_dimension();
}

/// The marginal over the robot and ActiveFeatures (MarginalOf), or `state` itself, copied,
/// when that is all of it (ActiveIsWhole).
FilterState ActiveBlockOf(const FilterState& state, const WalkConfig& walk, double reach);

}  // namespace viewplan::core
