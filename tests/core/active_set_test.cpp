// The active set and its block (issue 38): which features the planners and the estimate
// on the wire keep, and that the block is the whole state's sub-block, exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "random_scenes.hpp"
#include "viewplan/core/active_set.hpp"
#include "viewplan/core/scenario.hpp"

namespace viewplan::core {
namespace {

TEST(ActiveSet, TheReachIsTheFarthestCameraWithItsMountAndTheMargin) {
  PerCamera<StereoIntrinsics> cameras = CameraIntrinsics(PaperDynamicScenario());
  EXPECT_TRUE(std::isinf(ReachOf(cameras)));  // the paper's cameras see every distance
  cameras[kWideCamera].max_range = 4.9;
  EXPECT_TRUE(std::isinf(ReachOf(cameras)));  // the tele still does
  cameras[kTeleCamera].max_range = 15.4;
  cameras[kWideCamera].mount_offset = Vector3d(0.0, 0.3, 0.4);
  EXPECT_DOUBLE_EQ(ReachOf(cameras), 15.4 + kActiveSetMargin);
  cameras[kWideCamera].max_range = 15.0;
  EXPECT_DOUBLE_EQ(ReachOf(cameras), 15.0 + 0.5 + kActiveSetMargin);
}

TEST(ActiveSet, TheLocalizationEstimateKeepsWhatItsPlannerCanMeasure) {
  // S3's sl planner points the wide camera only: its estimate needs no landmark beyond the
  // wide camera's reach. The coordinator (S1/S2) and S4's bids plan both cameras.
  PerCamera<StereoIntrinsics> cameras = CameraIntrinsics(PaperDynamicScenario());
  EXPECT_TRUE(std::isinf(LocalizationReach(cameras, Strategy::kS3)));
  cameras[kWideCamera].max_range = 4.9;
  cameras[kTeleCamera].max_range = 15.4;
  const double wide = 4.9 + cameras[kWideCamera].mount_offset.norm() + kActiveSetMargin;
  EXPECT_DOUBLE_EQ(ReachOf(cameras[kWideCamera]), wide);
  EXPECT_DOUBLE_EQ(LocalizationReach(cameras, Strategy::kS3), wide);
  for (const Strategy both : {Strategy::kS1, Strategy::kS2, Strategy::kS4}) {
    EXPECT_DOUBLE_EQ(LocalizationReach(cameras, both), ReachOf(cameras));
  }
  EXPECT_GT(ReachOf(cameras), wide);
}

TEST(ActiveSet, ObjectsAlwaysAndLandmarksInReachFromTheHead) {
  const WalkConfig walk;
  FilterState state = FilterState::WithRobot({0.0, 0.9, 0.0}, Foot::kRight, Matrix3d::Identity());
  const Vector3d p_WH = HeadInWorld(walk, state.robot(), state.support);
  const Matrix3d prior = 0.01 * Matrix3d::Identity();
  state.AddFeature(1, FeatureKind::kLandmark, p_WH + Vector3d(2.9, 0.0, 0.0), prior);
  state.AddFeature(2, FeatureKind::kLandmark, p_WH + Vector3d(0.0, -3.1, 0.0), prior);
  state.AddFeature(3, FeatureKind::kObject, p_WH + Vector3d(40.0, 0.0, 0.0), prior);
  state.AddFeature(4, FeatureKind::kLandmark, p_WH + Vector3d(1.0, 1.0, -1.0), prior);
  EXPECT_EQ(ActiveFeatures(state, walk, 3.0), (std::vector<int>{0, 2, 3}));
  EXPECT_EQ(ActiveFeatures(state, walk, INFINITY), (std::vector<int>{0, 1, 2, 3}));
  FilterState tracker = FilterState::WithoutRobot();
  tracker.AddFeature(3, FeatureKind::kObject, Vector3d(40.0, 0.0, 0.0), prior);
  EXPECT_EQ(ActiveFeatures(tracker, walk, 3.0), (std::vector<int>{0}));
}

TEST(ActiveSet, TheBlockIsTheWholeStatesSubBlockBitForBit) {
  const WalkConfig walk;
  std::mt19937_64 rng(38);
  for (int scene = 0; scene < 20; ++scene) {
    const FilterState state = testing::RandomCoupledState(rng, 1 + static_cast<int>(rng() % 60),
                                                          static_cast<int>(rng() % 5));
    const FilterState block = ActiveBlockOf(state, walk, 5.0);
    const std::vector<int> active = ActiveFeatures(state, walk, 5.0);
    ASSERT_EQ(block.features.size(), active.size());
    ASSERT_EQ(block.dimension(), 3 + 3 * static_cast<int>(active.size()));
    EXPECT_EQ(block.mean.head<3>(), state.mean.head<3>());
    EXPECT_EQ(block.robot_covariance(), state.robot_covariance());
    for (std::size_t a = 0; a < active.size(); ++a) {
      const FeatureSlot& in_block = block.features[a];
      const FeatureSlot& in_state = state.features[static_cast<std::size_t>(active[a])];
      EXPECT_EQ(in_block.id, in_state.id);
      EXPECT_EQ(block.position(in_block), state.position(in_state));
      const Eigen::MatrixXd robot_cross = block.covariance.block(0, in_block.offset, 3, 3);
      EXPECT_EQ(robot_cross, state.covariance.block(0, in_state.offset, 3, 3));
      for (std::size_t b = 0; b < active.size(); ++b) {
        const FeatureSlot& other = block.features[b];
        const FeatureSlot& other_in_state = state.features[static_cast<std::size_t>(active[b])];
        const Eigen::MatrixXd cross = block.covariance.block(in_block.offset, other.offset, 3, 3);
        EXPECT_EQ(cross, state.covariance.block(in_state.offset, other_in_state.offset, 3, 3));
      }
    }
  }
  const FilterState state = testing::RandomCoupledState(rng, 10, 2);
  const FilterState whole = ActiveBlockOf(state, walk, INFINITY);
  EXPECT_EQ(whole.mean, state.mean);
  EXPECT_EQ(whole.covariance, state.covariance);
}

}  // namespace
}  // namespace viewplan::core
