#include "viewplan/core/route_follower.hpp"

#include <algorithm>
#include <cmath>

namespace viewplan::core {

namespace {

/// `b` seen from `a`: the pose d with Compose(a, d) = b.
Pose2 Between(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.theta);
  const double s = std::sin(a.theta);
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  return {c * dx + s * dy, -s * dx + c * dy, WrapAngle(b.theta - a.theta)};
}

/// `nominal` corrected by `correction`, at most `bound` either way.
double Corrected(double nominal, double correction, double bound) {
  return nominal + std::clamp(correction, -bound, bound);
}

bool SamePose(const Pose2& a, const Pose2& b) {
  return a.x == b.x && a.y == b.y && a.theta == b.theta;
}

}  // namespace

RouteFollower::RouteFollower(const WalkConfig& config)
    : config_(config), footprint_(config.start_foot), side_(config.start_side) {}

Pose2 RouteFollower::Command(const Pose2& X_WF, int step) {
  const Pose2 nominal = NominalStep(config_, side_, TurnOfStep(config_, step));
  const bool on_route = SamePose(X_WF, footprint_);
  footprint_ = Compose(footprint_, nominal);
  side_ = OtherFoot(side_);
  if (on_route) return nominal;  // the start: nothing to steer, and no rounding either
  const Pose2 wanted = Between(X_WF, footprint_);
  return {
      Corrected(nominal.x, wanted.x - nominal.x, kMaxStepCorrectionXY),
      Corrected(nominal.y, wanted.y - nominal.y, kMaxStepCorrectionXY),
      Corrected(nominal.theta, WrapAngle(wanted.theta - nominal.theta), kMaxStepCorrectionTheta)};
}

}  // namespace viewplan::core
