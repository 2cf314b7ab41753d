#include "viewplan/core/walking.hpp"

#include <cmath>

namespace viewplan::core {

std::vector<Instant> Schedule(const WalkConfig& config) {
  const int per_step = config.measurements_per_step;
  const int count = config.steps * per_step - 1;
  std::vector<Instant> instants;
  instants.reserve(static_cast<std::size_t>(count));
  Foot support = config.start_side;
  for (int index = 0; index < count; ++index) {
    Instant instant;
    instant.index = index;
    instant.step = (index + 1) / per_step;
    instant.phase = (index + 1) % per_step;
    instant.foot_change = instant.phase == 0;
    if (instant.foot_change) {
      instant.control = NominalStep(config, support, TurnOfStep(config, instant.step));
      support = OtherFoot(support);
    }
    instant.support = support;
    instants.push_back(instant);
  }
  return instants;
}

Pose2 NominalStep(const WalkConfig& config, Foot from, double turn) {
  // From the right foot the left one lands to the left (+y), and the other way round.
  const double lateral = from == Foot::kRight ? config.foot_separation : -config.foot_separation;
  return {config.step_length, lateral, turn};
}

double TurnOfStep(const WalkConfig& config, int step) {
  int lap = 0;
  for (const RouteLeg& leg : config.route) lap += leg.steps;
  if (lap == 0 || step < 1) return 0.0;
  int within = (step - 1) % lap;  // the step's place in the lap, 0 .. lap - 1
  for (const RouteLeg& leg : config.route) {
    if (within < leg.steps) return within == leg.steps - 1 ? leg.turn : 0.0;
    within -= leg.steps;
  }
  return 0.0;  // not reached: within < lap
}

Vector3d HeadInFoot(const WalkConfig& config, Foot support) {
  const double towards_body = support == Foot::kRight ? 0.5 : -0.5;
  return {0.0, towards_body * config.foot_separation, config.head_height};
}

Vector3d HeadInWorld(const WalkConfig& config, const Pose2& X_WF, Foot support) {
  return Vector3d(X_WF.x, X_WF.y, 0.0) + RotationZ(X_WF.theta) * HeadInFoot(config, support);
}

Matrix3d HeadJacobian(const WalkConfig& config, const Pose2& X_WF, Foot support) {
  const Vector3d offset = HeadInFoot(config, support);
  const double c = std::cos(X_WF.theta);
  const double s = std::sin(X_WF.theta);
  Matrix3d jacobian = Matrix3d::Zero();
  jacobian(0, 0) = 1.0;
  jacobian(1, 1) = 1.0;
  jacobian(0, 2) = -s * offset.x() - c * offset.y();
  jacobian(1, 2) = c * offset.x() - s * offset.y();
  return jacobian;
}

Matrix3d StepNoiseCovariance(const WalkConfig& config) {
  const double xy = config.step_sigma_xy * config.step_sigma_xy;
  return Vector3d(xy, xy, config.step_sigma_theta * config.step_sigma_theta).asDiagonal();
}

TrueWalk::TrueWalk(const WalkConfig& config)
    : config_(config), X_WF_(config.start_foot), side_(config.start_side) {}

void TrueWalk::Advance(const Instant& instant, std::mt19937_64& rng) {
  if (!instant.foot_change) return;
  std::normal_distribution<double> normal(0.0, 1.0);
  const Pose2 error{config_.step_sigma_xy * normal(rng), config_.step_sigma_xy * normal(rng),
                    config_.step_sigma_theta * normal(rng)};
  const Pose2 actual{instant.control.x + error.x, instant.control.y + error.y,
                     instant.control.theta + error.theta};
  X_WF_ = Compose(X_WF_, actual);
  side_ = instant.support;
}

}  // namespace viewplan::core
