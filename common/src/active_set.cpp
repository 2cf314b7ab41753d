#include "viewplan/core/active_set.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "viewplan/core/route_follower.hpp"

namespace viewplan::core {

double HeadMotionBound(const WalkConfig& walk) {
  constexpr double kSlack = 0.01;  // [m]
  double largest_turn = 0.0;
  for (const RouteLeg& leg : walk.route) largest_turn = std::max(largest_turn, std::abs(leg.turn));
  if (walk.follow_route) largest_turn += kMaxStepCorrectionTheta;
  largest_turn = std::min(largest_turn, std::numbers::pi);
  // The nominal step's |(step, 0) + (I - R(t)) o| over the turns up to the largest, the sign
  // of o taken towards the step (the other foot's is the same at -t).
  const double a = 0.5 * walk.foot_separation;
  double farthest = 0.0;
  constexpr int kTurns = 360;
  for (int i = 0; i <= kTurns; ++i) {
    const double t = largest_turn * i / kTurns;
    farthest =
        std::max(farthest, std::hypot(walk.step_length + a * std::sin(t), a * (1.0 - std::cos(t))));
  }
  // The follower's correction of the foot's position, along and across the step.
  if (walk.follow_route) farthest += std::numbers::sqrt2 * kMaxStepCorrectionXY;
  return farthest + kSlack;
}

namespace {

/// How far from the head `camera` measures now: its max_range plus its mount offset's
/// length; infinite without a max_range.
double RangeOf(const StereoIntrinsics& camera) {
  if (!std::isfinite(camera.max_range)) return std::numeric_limits<double>::infinity();
  return camera.max_range + camera.mount_offset.norm();
}

/// The largest RangeOf of the cameras `takes` accepts, plus HeadMotionBound once (0 for
/// none).
template <class Takes>
double FarthestReach(const PerCamera<StereoIntrinsics>& cameras, const WalkConfig& walk,
                     Takes takes) {
  double range = 0.0;
  bool any = false;
  for (const CameraIndex camera : cameras.cameras()) {
    if (!takes(camera)) continue;
    range = std::max(range, RangeOf(cameras[camera]));
    any = true;
  }
  return any ? range + HeadMotionBound(walk) : 0.0;
}

}  // namespace

double ReachOf(const StereoIntrinsics& camera, const WalkConfig& walk) {
  return RangeOf(camera) + HeadMotionBound(walk);
}

double ReachOf(const PerCamera<StereoIntrinsics>& cameras, const WalkConfig& walk) {
  return FarthestReach(cameras, walk, [](CameraIndex) { return true; });
}

double LocalizationReach(const PerCamera<StereoIntrinsics>& cameras, Strategy strategy,
                         const WalkConfig& walk) {
  // The farthest of the cameras whose landmarks it takes.
  return FarthestReach(cameras, walk, [strategy](CameraIndex camera) {
    return TakesLandmarksOf(TraitsOf(strategy).landmark_cameras, camera);
  });
}

std::vector<int> ActiveFeatures(const FilterState& state, const WalkConfig& walk, double reach) {
  std::vector<int> active;
  active.reserve(state.features.size());
  const bool every = !state.has_robot || !std::isfinite(reach);
  const Vector3d p_WH =
      state.has_robot ? HeadInWorld(walk, state.robot(), state.support) : Vector3d::Zero();
  for (std::size_t i = 0; i < state.features.size(); ++i) {
    const FeatureSlot& feature = state.features[i];
    if (every || feature.kind == FeatureKind::kObject ||
        WithinReach(state.position(feature), p_WH, reach)) {
      active.push_back(static_cast<int>(i));
    }
  }
  return active;
}

FilterState ActiveBlockOf(const FilterState& state, const WalkConfig& walk, double reach) {
  const std::vector<int> active = ActiveFeatures(state, walk, reach);
  return ActiveIsWhole(state, active) ? state : MarginalOf(state, active);
}

}  // namespace viewplan::core
