#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "numeric.hpp"
#include "viewplan/core/geometry.hpp"
#include "viewplan/core/walking.hpp"

namespace viewplan::core {
namespace {

using testing::NumericJacobian;

Pose2 RandomPose(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> position(-5.0, 5.0);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  return {position(rng), position(rng), angle(rng)};
}

TEST(Geometry, ComposeJacobiansMatchFiniteDifferences) {
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 20; ++trial) {
    const Pose2 a = RandomPose(rng);
    const Pose2 b = RandomPose(rng);
    const auto of_a = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
      return Compose(Pose2::FromVector(v), b).AsVector();
    };
    const auto of_b = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
      return Compose(a, Pose2::FromVector(v)).AsVector();
    };
    EXPECT_TRUE(ComposeJacobianFirst(a, b).isApprox(NumericJacobian(of_a, a.AsVector()), 1e-6));
    EXPECT_TRUE(ComposeJacobianSecond(a, b).isApprox(NumericJacobian(of_b, b.AsVector()), 1e-6));
  }
}

TEST(Geometry, WrapAngleStaysInHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(WrapAngle(3 * M_PI), M_PI);
  EXPECT_DOUBLE_EQ(WrapAngle(-M_PI), M_PI);
  EXPECT_NEAR(WrapAngle(2 * M_PI + 0.1), 0.1, 1e-12);
}

TEST(Walking, HeadJacobianMatchesFiniteDifferences) {
  const WalkConfig walk;
  std::mt19937_64 rng(2);
  for (Foot foot : {Foot::kLeft, Foot::kRight}) {
    const Pose2 X_WF = RandomPose(rng);
    const auto head = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
      return HeadInWorld(walk, Pose2::FromVector(v), foot);
    };
    EXPECT_TRUE(
        HeadJacobian(walk, X_WF, foot).isApprox(NumericJacobian(head, X_WF.AsVector()), 1e-6));
  }
}

TEST(Walking, PaperScheduleHas71InstantsAnd23FootChanges) {
  const WalkConfig walk;
  const std::vector<Instant> instants = Schedule(walk);
  ASSERT_EQ(instants.size(), 71u);
  int foot_changes = 0;
  Foot support = walk.start_side;
  for (const Instant& instant : instants) {
    if (instant.foot_change) {
      ++foot_changes;
      EXPECT_EQ(instant.phase, 0);
      EXPECT_NE(instant.support, support) << "instant " << instant.index;
      EXPECT_DOUBLE_EQ(instant.control.x, 0.30);
      EXPECT_DOUBLE_EQ(std::abs(instant.control.y), 0.20);
      support = instant.support;
    }
  }
  EXPECT_EQ(foot_changes, 23);
  EXPECT_EQ(instants.front().step, 0);
  EXPECT_EQ(instants.back().step, 23);
}

TEST(Walking, WithoutNoiseTheFeetLandOnTheNominalPath) {
  WalkConfig walk;
  walk.step_sigma_xy = 0.0;
  walk.step_sigma_theta = 0.0;
  TrueWalk truth(walk);
  std::mt19937_64 rng(3);
  for (const Instant& instant : Schedule(walk)) truth.Advance(instant, rng);
  EXPECT_NEAR(truth.support_foot().x, 23 * 0.30, 1e-12);
  EXPECT_NEAR(truth.support_foot().y, 1.1, 1e-12);  // 23 changes from the right foot: left
  EXPECT_EQ(truth.support_side(), Foot::kLeft);
  EXPECT_NEAR(truth.head().y(), 1.0, 1e-12);  // the body centre line
  EXPECT_NEAR(truth.head().z(), 1.5, 1e-12);
}

TEST(Walking, TheSameSeedGivesTheSameWalkAndAnotherSeedAnother) {
  const WalkConfig walk;
  const auto final_foot = [&](std::uint64_t seed) {
    TrueWalk truth(walk);
    std::mt19937_64 rng(seed);
    for (const Instant& instant : Schedule(walk)) truth.Advance(instant, rng);
    return truth.support_foot();
  };
  EXPECT_EQ(final_foot(7).x, final_foot(7).x);
  EXPECT_EQ(final_foot(7).theta, final_foot(7).theta);
  EXPECT_NE(final_foot(7).x, final_foot(8).x);
}

// A route of four legs with a left turn at each corner (issue 38's corridor loops): the
// feet go round a rectangle and back to the start, lap after lap, while a walk without a
// route goes straight (the paper's).
TEST(Walking, ARouteTurnsAtTheEndOfEachLegAndClosesItsLoop) {
  WalkConfig walk;
  walk.step_sigma_xy = 0.0;
  walk.step_sigma_theta = 0.0;
  const double quarter = std::numbers::pi / 2.0;
  walk.route = {{10, quarter}, {4, quarter}, {10, quarter}, {4, quarter}};
  EXPECT_EQ(TurnOfStep(walk, 1), 0.0);
  EXPECT_EQ(TurnOfStep(walk, 10), quarter);
  EXPECT_EQ(TurnOfStep(walk, 11), 0.0);
  EXPECT_EQ(TurnOfStep(walk, 14), quarter);
  EXPECT_EQ(TurnOfStep(walk, 28), quarter);
  EXPECT_EQ(TurnOfStep(walk, 38), quarter);  // the second lap's first corner
  walk.steps = 2 * 28 + 1;                   // two laps: an even number of foot changes
  TrueWalk truth(walk);
  std::mt19937_64 rng(3);
  int turns = 0;
  for (const Instant& instant : Schedule(walk)) {
    truth.Advance(instant, rng);
    if (instant.foot_change && instant.control.theta != 0.0) ++turns;
    if (instant.foot_change && instant.step == 10) {  // the first corner: 10 steps ahead
      EXPECT_NEAR(truth.support_foot().x, 10 * 0.30, 1e-12);
      EXPECT_NEAR(truth.support_foot().theta, quarter, 1e-12);
    }
  }
  EXPECT_EQ(turns, 8);
  EXPECT_NEAR(truth.support_foot().x, walk.start_foot.x, 1e-9);  // back at the start
  EXPECT_NEAR(truth.support_foot().y, walk.start_foot.y, 1e-9);
  EXPECT_NEAR(std::abs(truth.support_foot().theta), 0.0, 1e-9);
  walk.route.clear();
  EXPECT_EQ(TurnOfStep(walk, 10), 0.0);
}

}  // namespace
}  // namespace viewplan::core
