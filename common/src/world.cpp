#include "viewplan/core/world.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "viewplan/core/active_set.hpp"

namespace viewplan::core {

std::uint64_t StreamSeed(std::uint64_t run_seed, std::uint64_t stream) {
  // splitmix64 of (seed, stream): well-separated streams for nearby seeds.
  std::uint64_t z = run_seed * 0x9E3779B97F4A7C15ull + stream * 0xBF58476D1CE4E5B9ull + 1;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// ----------------------------------------------------------------------------- World

World::World(const Scenario& scenario, std::uint64_t seed)
    : scenario_(scenario),
      schedule_(Schedule(scenario.walk)),
      walk_(scenario.walk),
      rng_(StreamSeed(seed, kWalkStream)) {
  truth_.X_WF = walk_.support_foot();
  truth_.support = walk_.support_side();
  truth_.head = walk_.head();
  for (const FeatureSpec& feature : scenario.features) {
    truth_.features.push_back({feature.id, feature.kind, feature.position});
  }
  if (scenario.walk.follow_route) follower_.emplace(scenario.walk);
  CommandStep(0);
}

void World::CommandStep(std::size_t next) {
  if (!follower_ || next >= schedule_.size() || !schedule_[next].foot_change) return;
  schedule_[next].control = follower_->Command(truth_.X_WF, schedule_[next].step);
}

void World::Advance() {
  const int index = truth_.instant + 1;
  const Instant& instant = schedule_.at(static_cast<std::size_t>(index));
  walk_.Advance(instant, rng_);
  truth_.instant = index;
  truth_.X_WF = walk_.support_foot();
  truth_.support = walk_.support_side();
  truth_.head = walk_.head();
  CommandStep(static_cast<std::size_t>(index) + 1);
  // Instant k happens (k + 1) / m steps after the start.
  const double steps_elapsed =
      static_cast<double>(index + 1) / scenario_.walk.measurements_per_step;
  for (std::size_t i = 0; i < truth_.features.size(); ++i) {
    const FeatureSpec& spec = scenario_.features[i];
    truth_.features[i].position = spec.position + steps_elapsed * spec.velocity_per_step;
  }
}

std::vector<Observation> World::Observe(const StereoIntrinsics& camera,
                                        const ViewDirection& direction,
                                        std::mt19937_64& rng) const {
  return core::Observe(truth_, camera, direction, rng);
}

std::vector<Observation> Observe(const Truth& truth, const StereoIntrinsics& camera,
                                 const ViewDirection& direction, std::mt19937_64& rng) {
  const CameraPose X_WC = CameraPoseInWorld(truth.head, truth.X_WF.theta, direction.pan,
                                            direction.tilt, camera.mount_offset);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<Observation> observations;
  for (const TrueFeature& feature : truth.features) {
    const Vector3d p_C = ToCamera(X_WC, feature.position);
    if (!InFieldOfView(camera, p_C)) continue;
    const Matrix3d noise = X_WC.R_WC.transpose() *
                           TriangulationCovarianceWorld(camera, feature.position - X_WC.p_WC) *
                           X_WC.R_WC;
    const Matrix3d L = noise.llt().matrixL();
    observations.push_back({feature.id, p_C + L * Vector3d(normal(rng), normal(rng), normal(rng))});
  }
  return observations;
}

double TruthReach(const Scenario& scenario) {
  for (const StereoCameraConfig& camera : scenario.cameras) {
    if (camera.model == CameraModel::kImage) return std::numeric_limits<double>::infinity();
  }
  return ReachOf(CameraIntrinsics(scenario), scenario.walk);
}

namespace {

/// `truth` without its features: what both of the next two fill in.
Truth PoseOf(const Truth& truth) {
  return {truth.instant, truth.X_WF, truth.support, truth.head, {}};
}

}  // namespace

Truth TruthWithinReach(const Truth& truth, double reach) {
  if (!std::isfinite(reach)) return truth;
  Truth local = PoseOf(truth);
  for (const TrueFeature& feature : truth.features) {
    if (feature.kind == FeatureKind::kObject || WithinReach(feature.position, truth.head, reach)) {
      local.features.push_back(feature);
    }
  }
  return local;
}

Truth CompletedTruth(const Truth& local, const Scenario& scenario) {
  if (local.features.size() == scenario.features.size()) return local;
  std::unordered_map<std::uint32_t, const TrueFeature*> sent;
  for (const TrueFeature& feature : local.features) sent.emplace(feature.id, &feature);
  Truth whole = PoseOf(local);
  whole.features.reserve(scenario.features.size());
  for (const FeatureSpec& spec : scenario.features) {
    const auto found = sent.find(spec.id);
    whole.features.push_back(found != sent.end() ? *found->second
                                                 : TrueFeature{spec.id, spec.kind, spec.position});
  }
  return whole;
}

}  // namespace viewplan::core
