// Small filter states for the core tests.
#pragma once

#include <random>

#include "viewplan/core/ekf.hpp"

namespace viewplan::testing {

using core::FeatureKind;
using core::FilterState;
using core::Foot;
using core::Matrix3d;
using core::Pose2;
using core::Vector3d;

/// The paper's layout: robot at the start foot, landmarks (1,4) (2,-2) (6,4) (7,-2) and
/// the object (5.5,4), all at z = 0.5, with the paper's prior position variances. The
/// paper gives no heading variance; these tests use one step's (sqrt(3) deg)², so that
/// the prior is positive definite.
inline FilterState PaperState(const Pose2& X_WF = {0.0, 0.9, 0.0}, bool with_object = true) {
  const double variance = 0.02 * 0.02;
  const double heading_sigma = 0.030229989403903633;
  Matrix3d robot = Matrix3d::Zero();
  robot.diagonal() << variance, variance, heading_sigma * heading_sigma;
  FilterState state = FilterState::WithRobot(X_WF, Foot::kRight, robot);
  const Vector3d landmarks[] = {{1, 4, 0.5}, {2, -2, 0.5}, {6, 4, 0.5}, {7, -2, 0.5}};
  std::uint32_t id = 1;
  for (const Vector3d& p : landmarks) {
    state.AddFeature(id++, FeatureKind::kLandmark, p, variance * Matrix3d::Identity());
  }
  if (with_object) {
    state.AddFeature(100, FeatureKind::kObject, {5.5, 4, 0.5}, variance * Matrix3d::Identity());
  }
  return state;
}

/// A random scene: robot somewhere, `count` features around it, random SPD covariance.
inline FilterState RandomState(std::mt19937_64& rng, int count) {
  std::uniform_real_distribution<double> position(-6.0, 6.0);
  std::uniform_real_distribution<double> height(0.0, 2.0);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  std::uniform_real_distribution<double> small(0.005, 0.05);
  Matrix3d robot = Matrix3d::Zero();
  robot.diagonal() << std::pow(small(rng), 2), std::pow(small(rng), 2), std::pow(small(rng), 2);
  FilterState state =
      FilterState::WithRobot({position(rng), position(rng), angle(rng)}, Foot::kLeft, robot);
  for (int i = 0; i < count; ++i) {
    state.AddFeature(static_cast<std::uint32_t>(i + 1),
                     i % 3 == 2 ? FeatureKind::kObject : FeatureKind::kLandmark,
                     {position(rng), position(rng), height(rng)},
                     std::pow(small(rng), 2) * Matrix3d::Identity());
  }
  // Correlate everything a little, keeping it symmetric positive definite.
  const int n = state.dimension();
  Eigen::MatrixXd A = Eigen::MatrixXd::Random(n, n) * 1e-3;
  state.covariance += A * A.transpose();
  return state;
}

}  // namespace viewplan::testing
