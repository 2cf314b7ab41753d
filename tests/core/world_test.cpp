// The simulated world: the truth of a run and what a camera sees of it (world.hpp).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <set>

#include "viewplan/core/route_follower.hpp"
#include "viewplan/core/world.hpp"

namespace viewplan::core {
namespace {

TEST(World, TheTruthIsDeterministicForItsSeedAndDiffersBetweenSeeds) {
  const Scenario scenario = PaperDynamicScenario();
  World first(scenario, 3), again(scenario, 3), other(scenario, 4);
  ASSERT_EQ(first.schedule().size(), 71u);
  for (int k = 0; k < 30; ++k) {
    first.Advance();
    again.Advance();
    other.Advance();
  }
  EXPECT_EQ(first.truth().instant, 29);
  EXPECT_EQ(first.truth().X_WF.x, again.truth().X_WF.x);
  EXPECT_EQ(first.truth().X_WF.y, again.truth().X_WF.y);
  EXPECT_NE(first.truth().X_WF.x, other.truth().X_WF.x);  // the step noise (walk stream)
}

// A corridor loop of 40 by 20 steps, walked for `steps` steps; follow_route as given.
Scenario LoopWalk(int steps, bool follow_route) {
  Scenario scenario = PaperStaticScenario();
  scenario.walk.steps = steps;
  scenario.walk.route = {{40, std::numbers::pi / 2}, {20, std::numbers::pi / 2}};
  scenario.walk.route.insert(scenario.walk.route.end(), scenario.walk.route.begin(),
                             scenario.walk.route.end());
  scenario.walk.follow_route = follow_route;
  return scenario;
}

// The route's footprints: the start foot, then each nominal step (no error).
std::vector<Pose2> RouteFootprints(const WalkConfig& walk) {
  std::vector<Pose2> footprints{walk.start_foot};
  Foot side = walk.start_side;
  for (int step = 1; step < walk.steps; ++step) {
    footprints.push_back(
        Compose(footprints.back(), NominalStep(walk, side, TurnOfStep(walk, step))));
    side = OtherFoot(side);
  }
  return footprints;
}

// The largest distance of the true foot from the route's footprint of its step.
double LargestDeparture(const Scenario& scenario, std::uint64_t seed) {
  World world(scenario, seed);
  const std::vector<Pose2> route = RouteFootprints(scenario.walk);
  double largest = 0.0;
  while (world.truth().instant + 1 < static_cast<int>(world.schedule().size())) {
    world.Advance();
    const Instant& instant = world.schedule()[static_cast<std::size_t>(world.truth().instant)];
    const Pose2& footprint = route.at(static_cast<std::size_t>(instant.step));
    largest = std::max(largest, std::hypot(world.truth().X_WF.x - footprint.x,
                                           world.truth().X_WF.y - footprint.y));
  }
  return largest;
}

TEST(RouteFollower, OnTheRouteItCommandsTheNominalStepBitForBit) {
  const WalkConfig walk = LoopWalk(200, true).walk;
  RouteFollower follower(walk);
  Pose2 foot = walk.start_foot;
  Foot side = walk.start_side;
  for (int step = 1; step < walk.steps; ++step) {
    const Pose2 nominal = NominalStep(walk, side, TurnOfStep(walk, step));
    const Pose2 command = follower.Command(foot, step);
    ASSERT_EQ(command.x, nominal.x) << "step " << step;
    ASSERT_EQ(command.y, nominal.y) << "step " << step;
    ASSERT_EQ(command.theta, nominal.theta) << "step " << step;
    foot = Compose(foot, command);
    side = OtherFoot(side);
  }
}

TEST(RouteFollower, ItStepsBackTowardsTheRouteByAtMostItsBounds) {
  const WalkConfig walk = LoopWalk(10, true).walk;
  const Pose2 nominal = NominalStep(walk, walk.start_side, 0.0);
  // A little off (1 cm to the right, 1.1 degrees to the left): the footprint exactly.
  RouteFollower near(walk);
  const Pose2 off{walk.start_foot.x, walk.start_foot.y - 0.01, 0.02};
  const Pose2 landed = Compose(off, near.Command(off, 1));
  const Pose2 footprint = Compose(walk.start_foot, nominal);
  EXPECT_NEAR(landed.x, footprint.x, 1e-12);
  EXPECT_NEAR(landed.y, footprint.y, 1e-12);
  EXPECT_NEAR(landed.theta, footprint.theta, 1e-12);
  // Far off: the nominal step plus the largest correction, towards the route.
  RouteFollower far(walk);
  const Pose2 lost{walk.start_foot.x - 3.0, walk.start_foot.y + 2.0, -1.0};
  const Pose2 command = far.Command(lost, 1);
  EXPECT_NEAR(command.x, nominal.x + kMaxStepCorrectionXY, 1e-12);
  EXPECT_NEAR(command.theta, nominal.theta + kMaxStepCorrectionTheta, 1e-12);
  EXPECT_NEAR(std::abs(command.y - nominal.y), kMaxStepCorrectionXY, 1e-12);
}

TEST(World, TheRouteFollowerKeepsALongWalkOnItsRouteWhereOpenLoopDriftsOff) {
  // 1 000 steps, five laps, with the paper's step errors.
  for (const std::uint64_t seed : {1, 2, 3}) {
    EXPECT_LT(LargestDeparture(LoopWalk(1000, true), seed), 0.1) << "seed " << seed;
    EXPECT_GT(LargestDeparture(LoopWalk(1000, false), seed), 2.0) << "seed " << seed;
  }
}

TEST(World, ItsScheduleIsTheNominalOneWithoutTheFollowerAndItsCommandsWithIt) {
  for (const bool follow : {false, true}) {
    const Scenario scenario = LoopWalk(100, follow);
    World world(scenario, 5);
    const std::vector<Instant> nominal = Schedule(scenario.walk);
    int steered = 0;
    while (world.truth().instant + 1 < static_cast<int>(nominal.size())) {
      world.Advance();
      const auto k = static_cast<std::size_t>(world.truth().instant);
      const Pose2& commanded = world.schedule()[k].control;
      if (!follow) {
        ASSERT_EQ(commanded.x, nominal[k].control.x);
        ASSERT_EQ(commanded.theta, nominal[k].control.theta);
        continue;
      }
      ASSERT_LE(std::abs(commanded.x - nominal[k].control.x), kMaxStepCorrectionXY + 1e-15);
      ASSERT_LE(std::abs(commanded.y - nominal[k].control.y), kMaxStepCorrectionXY + 1e-15);
      ASSERT_LE(std::abs(WrapAngle(commanded.theta - nominal[k].control.theta)),
                kMaxStepCorrectionTheta + 1e-15);
      if (nominal[k].foot_change && commanded.theta != nominal[k].control.theta) ++steered;
    }
    if (follow) {
      EXPECT_GT(steered, 90);  // each step after the first is corrected
    }
  }
}

TEST(World, ACameraSeesExactlyTheFeaturesInItsFieldOfViewNearWhereTheyAre) {
  const Scenario scenario = PaperStaticScenario();
  const World world(scenario, 1);
  const Truth& truth = world.truth();
  // The paper's wide camera at the head, and one mounted off it (issue 20).
  StereoCameraConfig mounted = scenario.cameras[kWideCamera];
  mounted.mount_offset = Vector3d(-0.2, 0.4, 0.1);
  for (const StereoCameraConfig& config : {scenario.cameras[kWideCamera], mounted}) {
    const StereoIntrinsics wide = MakeIntrinsics(config);
    std::mt19937_64 rng(9);
    std::size_t seen_in_all = 0;
    for (const double pan : {-1.2, -0.6, 0.0, 0.6, 1.2}) {
      SCOPED_TRACE("pan " + std::to_string(pan) + ", mount y " +
                   std::to_string(config.mount_offset.y()));
      const ViewDirection direction{pan, -0.3};
      const CameraPose X_WC = CameraPoseInWorld(truth.head, truth.X_WF.theta, direction.pan,
                                                direction.tilt, config.mount_offset);
      std::set<std::uint32_t> in_view;
      for (const TrueFeature& feature : truth.features) {
        if (InFieldOfView(wide, ToCamera(X_WC, feature.position))) in_view.insert(feature.id);
      }
      std::set<std::uint32_t> seen;
      for (const Observation& observation : Observe(truth, wide, direction, rng)) {
        seen.insert(observation.feature_id);
        for (const TrueFeature& feature : truth.features) {
          if (feature.id != observation.feature_id) continue;
          // The triangulation noise, in the camera frame: within its ellipsoid (a squared
          // Mahalanobis distance of 30 has a chi-square(3) probability below 1e-5).
          const Matrix3d noise = X_WC.R_WC.transpose() *
                                 TriangulationCovarianceWorld(wide, feature.position - X_WC.p_WC) *
                                 X_WC.R_WC;
          const Vector3d error = observation.p_C - ToCamera(X_WC, feature.position);
          EXPECT_LT(error.dot(noise.ldlt().solve(error)), 30.0);
        }
      }
      EXPECT_EQ(seen, in_view);
      seen_in_all += seen.size();
    }
    EXPECT_GE(seen_in_all, 4u);  // the test looks at something
  }
}

// Issue 38: the world's truth message carries what a camera could measure (every object,
// the landmarks within reach of the head); what any camera observes from it, in any
// direction, is what it observes from the whole truth, noise draw for noise draw; and the
// recorder's completion gives the whole truth back, in order.
TEST(World, TheTruthWithinReachGivesTheSameObservationsAndCompletesToTheWhole) {
  Scenario scenario = PaperDynamicScenario();
  scenario.cameras[kWideCamera].max_range = 2.0;
  scenario.cameras[kTeleCamera].max_range = 3.0;
  for (std::uint32_t k = 0; k < 40; ++k) {  // a row of landmarks, from near to far
    scenario.features.push_back(
        {1000 + k, FeatureKind::kLandmark, {0.5 * k - 4.0, 2.0, 1.2}, Vector3d::Zero()});
  }
  World world(scenario, 5);
  for (int i = 0; i < 30; ++i) world.Advance();
  const double reach = TruthReach(scenario);
  ASSERT_TRUE(std::isfinite(reach));
  const Truth local = TruthWithinReach(world.truth(), reach);
  ASSERT_LT(local.features.size(), world.truth().features.size());
  const PerCamera<StereoIntrinsics> cameras = CameraIntrinsics(scenario);
  for (const CameraIndex camera : CameraIndices(cameras.size())) {
    for (double pan = -2.5; pan <= 2.5; pan += 0.25) {
      std::mt19937_64 whole_rng(11), local_rng(11);
      const std::vector<Observation> whole =
          Observe(world.truth(), cameras[camera], {pan, -0.1}, whole_rng);
      const std::vector<Observation> seen = Observe(local, cameras[camera], {pan, -0.1}, local_rng);
      ASSERT_EQ(whole.size(), seen.size());
      for (std::size_t k = 0; k < whole.size(); ++k) {
        EXPECT_EQ(whole[k].feature_id, seen[k].feature_id);
        EXPECT_EQ(whole[k].p_C, seen[k].p_C);
      }
    }
  }
  const Truth completed = CompletedTruth(local, scenario);
  ASSERT_EQ(completed.features.size(), world.truth().features.size());
  for (std::size_t k = 0; k < completed.features.size(); ++k) {
    EXPECT_EQ(completed.features[k].id, world.truth().features[k].id);
    EXPECT_EQ(completed.features[k].position, world.truth().features[k].position);
  }
  // The paper's cameras see every distance: the message is the whole truth.
  EXPECT_TRUE(std::isinf(TruthReach(PaperDynamicScenario())));
}

}  // namespace
}  // namespace viewplan::core
