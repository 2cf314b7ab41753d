// Random scenes of any size for the planner's exactness tests: a robot, landmarks and
// objects around it, and a correlated covariance, as after some instants of filtering.
#pragma once

#include <cmath>
#include <random>

#include "viewplan/core/ekf.hpp"

namespace viewplan::testing {

/// A coupled state: the robot and `landmarks` + `objects` features within 8 m of it, heights
/// 0 to 2.5 m, per-axis prior sigmas 5 mm to 5 cm, correlated by a random low-rank term of
/// the size of the priors (symmetric positive definite).
inline core::FilterState RandomCoupledState(std::mt19937_64& rng, int landmarks, int objects) {
  using core::Matrix3d;
  std::uniform_real_distribution<double> position(-8.0, 8.0), height(0.0, 2.5), angle(-3.0, 3.0),
      sigma(0.005, 0.05);
  Matrix3d robot = Matrix3d::Zero();
  robot.diagonal() << std::pow(sigma(rng), 2), std::pow(sigma(rng), 2),
      std::pow(0.3 * sigma(rng), 2);
  core::FilterState state = core::FilterState::WithRobot({position(rng), position(rng), angle(rng)},
                                                         core::Foot::kLeft, robot);
  for (int i = 0; i < landmarks + objects; ++i) {
    const auto kind = i < landmarks ? core::FeatureKind::kLandmark : core::FeatureKind::kObject;
    state.AddFeature(static_cast<std::uint32_t>(i + 1), kind,
                     {position(rng), position(rng), height(rng)},
                     std::pow(sigma(rng), 2) * Matrix3d::Identity());
  }
  const int n = state.dimension();
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd A(n, 4);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < 4; ++c) A(r, c) = 0.01 * normal(rng);
  }
  state.covariance += A * A.transpose();
  return state;
}

/// The S3 tracker's kind of state: the objects of `coupled` only, with its robot as the
/// consider parameter.
inline core::FilterState ObjectsOnly(const core::FilterState& coupled) {
  core::FilterState tracker = core::FilterState::WithoutRobot();
  std::vector<int> offsets;
  for (const core::FeatureSlot& feature : coupled.features) {
    if (feature.kind != core::FeatureKind::kObject) continue;
    tracker.AddFeature(feature.id, feature.kind, coupled.position(feature),
                       coupled.position_covariance(feature));
    offsets.push_back(feature.offset);
  }
  for (std::size_t a = 0; a < offsets.size(); ++a) {  // keep the objects' correlations
    for (std::size_t b = 0; b < offsets.size(); ++b) {
      tracker.covariance.block<3, 3>(3 * static_cast<int>(a), 3 * static_cast<int>(b)) =
          coupled.covariance.block<3, 3>(offsets[a], offsets[b]);
    }
  }
  return tracker;
}

}  // namespace viewplan::testing
