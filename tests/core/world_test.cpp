// The simulated world: the truth of a run and what a camera sees of it (world.hpp).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <random>
#include <set>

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
