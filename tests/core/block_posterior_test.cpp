#include "viewplan/core/block_posterior.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <random>

#include "random_scenes.hpp"

namespace viewplan::core {
namespace {

using testing::ObjectsOnly;
using testing::RandomCoupledState;

/// The full update's block, the filter's way: Joseph form over the whole state, camera frame.
Matrix3d FullUpdateBlock(const FilterState& state, const WalkConfig& walk,
                         const std::vector<ViewedFeatures>& parts,
                         const std::optional<RobotPrior>& consider, int offset) {
  const StackedMeasurement stacked = StackMeasurement(state, walk, parts, consider);
  return PosteriorCovariance(state.covariance, stacked.H, stacked.noise)
      .block<3, 3>(offset, offset);
}

TEST(BlockPosterior, EqualsTheBlockOfTheFullUpdateOnRandomScenes) {
  const WalkConfig walk;
  const StereoIntrinsics wide = MakeIntrinsics(PaperWideCamera());
  const StereoIntrinsics tele = MakeIntrinsics(PaperTeleCamera());
  std::mt19937_64 rng(15);
  for (int trial = 0; trial < 40; ++trial) {
    const int landmarks = 1 + static_cast<int>(rng() % 120);
    const int objects = 1 + static_cast<int>(rng() % 12);
    const FilterState coupled = RandomCoupledState(rng, landmarks, objects);
    const bool tracker = trial % 4 == 3;
    const FilterState state = tracker ? ObjectsOnly(coupled) : coupled;
    std::optional<RobotPrior> consider;
    if (tracker)
      consider = RobotPrior{coupled.robot(), coupled.support, coupled.robot_covariance()};
    // A random subset, seen by one camera or, for a third of the trials, by both (S1).
    std::vector<SeenFeature> items;
    std::vector<ViewedFeatures> parts{{{&wide, 0.3, -0.2}, {}}, {{&tele, 0.3, -0.2}, {}}};
    for (int camera = 0; camera < (trial % 3 == 0 ? 2 : 1); ++camera) {
      for (std::size_t i = 0; i < state.features.size(); ++i) {
        if (rng() % 3 != 0) continue;
        items.push_back({static_cast<int>(i), camera == 0 ? &wide : &tele});
        parts[static_cast<std::size_t>(camera)].feature_indices.push_back(static_cast<int>(i));
      }
    }
    const int offset =
        tracker || trial % 2 == 0 ? state.features[rng() % state.features.size()].offset : 0;
    const BlockPosterior posterior(state, walk, consider, offset, items);
    std::vector<int> all(items.size());
    for (std::size_t k = 0; k < all.size(); ++k) all[k] = static_cast<int>(k);
    const Matrix3d fast = posterior.After(all);
    const Matrix3d full = FullUpdateBlock(state, walk, parts, consider, offset);
    EXPECT_LE((fast - full).norm(), 1e-9 * full.norm()) << "trial " << trial;
    EXPECT_LE((posterior.Before() - state.covariance.block<3, 3>(offset, offset)).norm(), 0.0);
  }
}

TEST(BlockPosterior, MoreObservationsNeverLeaveMoreUncertainty) {
  // The planner's bound rests on this (planner.cpp): P(V u W) <= P(V) in the Loewner order.
  const WalkConfig walk;
  const StereoIntrinsics wide = MakeIntrinsics(PaperWideCamera());
  std::mt19937_64 rng(16);
  for (int trial = 0; trial < 20; ++trial) {
    const FilterState state = RandomCoupledState(rng, 30, 3);
    std::vector<SeenFeature> items;
    for (std::size_t i = 0; i < state.features.size(); ++i)
      items.push_back({static_cast<int>(i), &wide});
    const BlockPosterior posterior(state, walk, std::nullopt, 0, items);
    std::vector<int> fewer, more;
    for (int k = 0; k < static_cast<int>(items.size()); ++k) {
      if (rng() % 2 == 0) more.push_back(k);
    }
    for (const int k : more) {
      if (rng() % 2 == 0) fewer.push_back(k);
    }
    const Matrix3d difference = posterior.After(fewer) - posterior.After(more);
    const Eigen::SelfAdjointEigenSolver<Matrix3d> eigen(difference);
    EXPECT_GE(eigen.eigenvalues().minCoeff(), -1e-15) << "trial " << trial;
  }
}

}  // namespace
}  // namespace viewplan::core
