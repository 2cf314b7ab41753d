// The active set and its block (issue 38): which features the planners and the estimate
// on the wire keep, and that the block is the whole state's sub-block, exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "random_scenes.hpp"
#include "viewplan/core/active_set.hpp"
#include "viewplan/core/route_follower.hpp"
#include "viewplan/core/scenario.hpp"

namespace viewplan::core {
namespace {

TEST(ActiveSet, TheReachIsTheFarthestCameraWithItsMountAndTheHeadsMotion) {
  const WalkConfig walk = PaperDynamicScenario().walk;
  const double motion = HeadMotionBound(walk);
  PerCamera<StereoIntrinsics> cameras = CameraIntrinsics(PaperDynamicScenario());
  EXPECT_TRUE(std::isinf(ReachOf(cameras, walk)));  // the paper's cameras see every distance
  cameras[kWideCamera].max_range = 4.9;
  EXPECT_TRUE(std::isinf(ReachOf(cameras, walk)));  // the tele still does
  cameras[kTeleCamera].max_range = 15.4;
  cameras[kWideCamera].mount_offset = Vector3d(0.0, 0.3, 0.4);
  EXPECT_DOUBLE_EQ(ReachOf(cameras, walk), 15.4 + motion);
  cameras[kWideCamera].max_range = 15.0;
  EXPECT_DOUBLE_EQ(ReachOf(cameras, walk), 15.0 + 0.5 + motion);
}

TEST(ActiveSet, TheLocalizationEstimateKeepsWhatItsPlannerCanMeasure) {
  // S3's sl planner points the wide camera only: its estimate needs no landmark beyond the
  // wide camera's reach. The coordinator (S1/S2) and S4's bids plan both cameras.
  const WalkConfig walk = PaperDynamicScenario().walk;
  PerCamera<StereoIntrinsics> cameras = CameraIntrinsics(PaperDynamicScenario());
  EXPECT_TRUE(std::isinf(LocalizationReach(cameras, Strategy::kS3, walk)));
  cameras[kWideCamera].max_range = 4.9;
  cameras[kTeleCamera].max_range = 15.4;
  const double wide = 4.9 + cameras[kWideCamera].mount_offset.norm() + HeadMotionBound(walk);
  EXPECT_DOUBLE_EQ(ReachOf(cameras[kWideCamera], walk), wide);
  EXPECT_DOUBLE_EQ(LocalizationReach(cameras, Strategy::kS3, walk), wide);
  for (const Strategy both : {Strategy::kS1, Strategy::kS2, Strategy::kS4}) {
    EXPECT_DOUBLE_EQ(LocalizationReach(cameras, both, walk), ReachOf(cameras, walk));
  }
  EXPECT_GT(ReachOf(cameras, walk), wide);
}

// The bound the reach adds holds for every step the filters can predict: from either foot,
// at any heading, nominal steps turning by anything up to the route's largest turn, and
// each component corrected by the follower up to its bounds; and it is tight.
TEST(ActiveSet, NoPredictedStepMovesTheHeadFartherThanTheBound) {
  WalkConfig walk = PaperDynamicScenario().walk;
  walk.route = {{40, 0.5 * std::numbers::pi}, {3, -0.7 * std::numbers::pi}, {10, 0.3}};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const bool follow : {false, true}) {
    walk.follow_route = follow;
    const double bound = HeadMotionBound(walk);
    const double corrections = follow ? 1.0 : 0.0;
    double farthest = 0.0;
    for (const Foot from : {Foot::kRight, Foot::kLeft}) {
      const Foot to = from == Foot::kRight ? Foot::kLeft : Foot::kRight;
      for (int turn = -70; turn <= 70; ++turn) {
        for (int corner = 0; corner < 27; ++corner) {  // each correction -, 0 or + its bound
          Pose2 control = NominalStep(walk, from, 0.01 * turn * std::numbers::pi);
          control.x += corrections * (corner % 3 - 1) * kMaxStepCorrectionXY;
          control.y += corrections * (corner / 3 % 3 - 1) * kMaxStepCorrectionXY;
          control.theta += corrections * (corner / 9 - 1) * kMaxStepCorrectionTheta;
          const Pose2 foot{10.0 * unit(rng), 10.0 * unit(rng), std::numbers::pi * unit(rng)};
          const double moved =
              (HeadInWorld(walk, Compose(foot, control), to) - HeadInWorld(walk, foot, from))
                  .norm();
          farthest = std::max(farthest, moved);
          ASSERT_LE(moved, bound) << "turn " << turn << "% of pi, corner " << corner;
        }
      }
    }
    EXPECT_GT(farthest, bound - 0.02) << (follow ? "following" : "open loop");
  }
  walk.route.clear();  // a straight walk: the step's length
  walk.follow_route = false;
  EXPECT_NEAR(HeadMotionBound(walk), walk.step_length + 0.01, 1e-12);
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
