// The biped step executor (paper §4.1, after Seara & Schmidt and Kühnlenz): where the
// support foot is, when it changes, and where the camera head sits on it.
#pragma once

#include <random>
#include <vector>

#include "viewplan/core/geometry.hpp"

namespace viewplan::core {

enum class Foot { kLeft, kRight };

inline Foot OtherFoot(Foot foot) { return foot == Foot::kLeft ? Foot::kRight : Foot::kLeft; }

/// One leg of a route: `steps` steps straight ahead, the last of which also turns the
/// heading by `turn` (issue 38's corridor loops; the paper walks straight).
struct RouteLeg {
  int steps = 1;
  double turn = 0.0;  ///< [rad], to the left positive

  bool operator==(const RouteLeg&) const = default;
};

/// The walk. Defaults are the paper's values; the ones marked "assumption" fill its gaps
/// (DESIGN.md §2, docs/model.md).
struct WalkConfig {
  /// Support phases, i.e. footprints, including the one the robot starts on.
  int steps = 24;
  /// Forward length of a step [m].
  double step_length = 0.30;
  /// Lateral distance between the feet [m].
  double foot_separation = 0.20;
  /// Where the start foot is, in the world [m, m, rad].
  Pose2 start_foot{0.0, 0.9, 0.0};
  Foot start_side = Foot::kRight;
  /// Measurement instants per support phase. The first instant of the run is the prior,
  /// so a run has steps * measurements_per_step - 1 measurement instants (the paper's 71).
  int measurements_per_step = 3;
  /// Standard deviation of each step's x and y error [m] (paper: covariance 0.005² m²).
  double step_sigma_xy = 0.005;
  /// Standard deviation of each step's heading error [rad]. Assumption: the paper's
  /// "sqrt(3) rad²" is garbled; sqrt(3) degrees per step.
  double step_sigma_theta = 0.030229989403903633;  // sqrt(3) deg
  /// Height of the camera head above the support foot [m] (assumption).
  double head_height = 1.5;
  /// The legs walked in order, again from the first after the last, so that a walk of any
  /// length stays on a closed route; empty: straight ahead (the paper's).
  std::vector<RouteLeg> route;
  /// Steer each step back to the route's footprints (route_follower.hpp); false: the true
  /// walk follows the nominal steps open loop, as in the paper.
  bool follow_route = false;

  bool operator==(const WalkConfig&) const = default;
};

/// One measurement instant.
struct Instant {
  int index = 0;             ///< 0 .. InstantCount() - 1
  int step = 0;              ///< support phase the instant belongs to, 0 = start foot
  int phase = 0;             ///< instant within its support phase
  bool foot_change = false;  ///< gamma of eq. (5): the support foot changed at this instant
  Foot support = Foot::kRight;
  /// u of eq. (5) if foot_change: the commanded step, in the old foot's frame (the nominal
  /// step in Schedule; the route follower's in World::schedule()).
  Pose2 control;
};

/// The run's instants, in order. Instant k belongs to support phase (k + 1) / m; the
/// foot changes at the first instant of each phase after the first.
std::vector<Instant> Schedule(const WalkConfig& config);

/// The nominal step from support foot `from` to the other foot, in `from`'s frame: the
/// control u of eq. (5), turning the heading by `turn` [rad].
Pose2 NominalStep(const WalkConfig& config, Foot from, double turn = 0.0);

/// The turn of the walk's `step`-th step (1 for the first foot change): the route's leg's
/// turn on its last step, else 0.
double TurnOfStep(const WalkConfig& config, int step);

/// The camera head's position in the support foot's frame: above the body centre line,
/// half the foot separation towards the other foot (assumption).
Vector3d HeadInFoot(const WalkConfig& config, Foot support);

/// The head's position in the world for a support foot pose.
Vector3d HeadInWorld(const WalkConfig& config, const Pose2& X_WF, Foot support);

/// d HeadInWorld / d (x, y, theta) of the foot: 3x3.
Matrix3d HeadJacobian(const WalkConfig& config, const Pose2& X_WF, Foot support);

/// Covariance of the step error w: diag(sigma_xy², sigma_xy², sigma_theta²).
Matrix3d StepNoiseCovariance(const WalkConfig& config);

/// The true walk: applies each foot change with a random step error. The generator is
/// passed in, so runs are reproducible for a seed and nothing is global.
class TrueWalk {
 public:
  explicit TrueWalk(const WalkConfig& config);

  /// Moves to `instant`; draws the step error from `rng` at a foot change.
  void Advance(const Instant& instant, std::mt19937_64& rng);

  const Pose2& support_foot() const { return X_WF_; }
  Foot support_side() const { return side_; }
  Vector3d head() const { return HeadInWorld(config_, X_WF_, side_); }

 private:
  WalkConfig config_;
  Pose2 X_WF_;
  Foot side_;
};

}  // namespace viewplan::core
