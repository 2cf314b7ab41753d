// The simulated world of a run: the true walk and objects (World) and what a camera sees
// of them (Observe). The world service owns one; the camera services call Observe.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "viewplan/core/ekf.hpp"
#include "viewplan/core/route_follower.hpp"
#include "viewplan/core/scenario.hpp"
#include "viewplan/core/walking.hpp"

namespace viewplan::core {

/// The independent random streams of a run, derived from its seed: the walk's and each
/// camera's, so that a camera in its own process draws the same noise.
std::uint64_t StreamSeed(std::uint64_t run_seed, std::uint64_t stream);
inline constexpr std::uint64_t kWalkStream = 1;
/// Camera c's stream: 2 + c (the paper's wide camera 2, its tele camera 3).
inline constexpr std::uint64_t CameraStream(CameraIndex camera) { return 2 + camera; }

struct TrueFeature {
  std::uint32_t id;
  FeatureKind kind;
  Vector3d position;
};

struct Truth {
  int instant = -1;  ///< -1: the start, before the first instant
  Pose2 X_WF;
  Foot support = Foot::kRight;
  Vector3d head = Vector3d::Zero();
  std::vector<TrueFeature> features;
};

class World {
 public:
  World(const Scenario& scenario, std::uint64_t seed);

  /// The run's instants. With walk.follow_route, each foot change's control is the route
  /// follower's command from the instant before it on (so up to the next instant: the
  /// planners' plan for it takes its step), the nominal step beyond.
  const std::vector<Instant>& schedule() const { return schedule_; }
  /// Moves the truth to the next instant (foot change, object motion) and commands the
  /// step of the instant after it.
  void Advance();
  const Truth& truth() const { return truth_; }

  /// What `camera` sees now from `direction`; see core::Observe.
  std::vector<Observation> Observe(const StereoIntrinsics& camera, const ViewDirection& direction,
                                   std::mt19937_64& rng) const;

 private:
  Scenario scenario_;
  /// The follower commands the step of instant `next` from the truth now.
  void CommandStep(std::size_t next);

  std::vector<Instant> schedule_;
  TrueWalk walk_;
  std::optional<RouteFollower> follower_;
  std::mt19937_64 rng_;
  Truth truth_;
};

/// How far from the true head a camera of `scenario` could measure (ReachOf of its
/// cameras); infinite where one has no max_range or renders images (the image model draws
/// every tag in view, near or far).
double TruthReach(const Scenario& scenario);

/// What the world's truth message carries (issue 38): every object, and each landmark
/// within `reach` of the head, in `truth`'s order; `truth` itself for an infinite reach.
/// No camera measures anything beyond it, so the cameras' observations are the same.
Truth TruthWithinReach(const Truth& truth, double reach);

/// `local` (TruthWithinReach's) with every landmark it left out back at its scenario
/// position (a landmark never moves), in the scenario's order: the whole truth again.
Truth CompletedTruth(const Truth& local, const Scenario& scenario);

/// What `camera` sees of `truth` from `direction` (relative to the true body heading),
/// with the line-of-sight noise drawn from `rng`. A camera service calls this with the
/// truth it received; the in-process World with its own.
std::vector<Observation> Observe(const Truth& truth, const StereoIntrinsics& camera,
                                 const ViewDirection& direction, std::mt19937_64& rng);

}  // namespace viewplan::core
