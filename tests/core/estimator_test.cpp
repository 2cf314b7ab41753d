// The estimator of a run: which filter each camera's observations reach (DESIGN.md §7).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "viewplan/core/estimator.hpp"
#include "viewplan/core/world.hpp"

namespace viewplan::core {
namespace {

/// A camera at the start, looking straight at feature `id`, and what it sees of it.
struct Sight {
  ViewDirection toward;
  std::vector<Observation> seen;
};
Sight LookAt(const Scenario& scenario, std::uint32_t id, CameraRole role) {
  const World world(scenario, 1);
  const Truth& truth = world.truth();
  Sight sight;
  for (const TrueFeature& feature : truth.features) {
    if (feature.id != id) continue;
    const Vector3d offset = feature.position - truth.head;
    sight.toward = {std::atan2(offset.y(), offset.x()) - truth.X_WF.theta,
                    std::atan2(offset.z(), offset.head<2>().norm())};
    std::mt19937_64 rng(7);
    const StereoIntrinsics camera =
        MakeIntrinsics(role == CameraRole::kWide ? scenario.wide : scenario.tele);
    sight.seen = Observe(truth, camera, sight.toward, rng);
  }
  std::erase_if(sight.seen, [id](const Observation& seen) { return seen.feature_id != id; });
  return sight;
}

// DESIGN.md §7: a static object is a landmark to S3's localization filter, from both
// cameras, and stays the tracker's target; a moving object never reaches localization.
TEST(Estimator, AStaticObjectIsALandmarkToS3LocalizationAndAMovingOneNeverReachesIt) {
  for (const bool moving : {false, true}) {
    SCOPED_TRACE(moving ? "moving object" : "static object");
    const Scenario scenario = moving ? PaperDynamicScenario() : PaperStaticScenario();
    Estimator estimator(scenario, Strategy::kS3);
    const FeatureSlot* in_localization = estimator.localization().Find(100);
    ASSERT_EQ(in_localization != nullptr, !moving);
    if (in_localization) {
      EXPECT_TRUE(in_localization->still);
    }
    ASSERT_NE(estimator.tracker()->Find(100), nullptr);  // the tracking target either way
    EXPECT_EQ(estimator.tracker()->Find(100)->still, !moving);
    for (const CameraRole role : {CameraRole::kWide, CameraRole::kTele}) {
      SCOPED_TRACE(role == CameraRole::kWide ? "wide camera" : "tele camera");
      const Sight sight = LookAt(scenario, 100, role);
      ASSERT_EQ(sight.seen.size(), 1u) << "the camera must see the object";
      const Eigen::VectorXd localization_before = estimator.localization().mean;
      const Eigen::VectorXd tracker_before = estimator.tracker()->mean;
      estimator.Correct(role, sight.toward, sight.seen);
      EXPECT_EQ(estimator.localization().mean != localization_before, !moving);
      // The tracker takes the tele camera's objects only (issue 20 would change that).
      EXPECT_EQ(estimator.tracker()->mean != tracker_before, role == CameraRole::kTele);
    }
  }
}

}  // namespace
}  // namespace viewplan::core
