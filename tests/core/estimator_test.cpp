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
Sight LookAt(const Scenario& scenario, std::uint32_t id, CameraIndex camera) {
  const World world(scenario, 1);
  const Truth& truth = world.truth();
  Sight sight;
  for (const TrueFeature& feature : truth.features) {
    if (feature.id != id) continue;
    const Vector3d offset = feature.position - truth.head;
    sight.toward = {std::atan2(offset.y(), offset.x()) - truth.X_WF.theta,
                    std::atan2(offset.z(), offset.head<2>().norm())};
    std::mt19937_64 rng(7);
    sight.seen = Observe(truth, MakeIntrinsics(scenario.cameras[camera]), sight.toward, rng);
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
    Estimator estimator(scenario, Strategy::kS3, 1);
    const FeatureSlot* in_localization = estimator.localization().Find(100);
    ASSERT_EQ(in_localization != nullptr, !moving);
    if (in_localization) {
      EXPECT_TRUE(in_localization->still);
    }
    ASSERT_NE(estimator.tracker()->Find(100), nullptr);  // the tracking target either way
    EXPECT_EQ(estimator.tracker()->Find(100)->still, !moving);
    for (const CameraIndex camera : {kWideCamera, kTeleCamera}) {
      SCOPED_TRACE(camera == kWideCamera ? "wide camera" : "tele camera");
      const Sight sight = LookAt(scenario, 100, camera);
      ASSERT_EQ(sight.seen.size(), 1u) << "the camera must see the object";
      const Eigen::VectorXd localization_before = estimator.localization().mean;
      const Eigen::VectorXd tracker_before = estimator.tracker()->mean;
      estimator.Correct(camera, sight.toward, sight.seen);
      EXPECT_EQ(estimator.localization().mean != localization_before, !moving);
      // The tracker takes the tele camera's objects only (issue 20 would change that).
      EXPECT_EQ(estimator.tracker()->mean != tracker_before, camera == kTeleCamera);
    }
  }
}

// Issue 20: S4 keeps one tracker per moving object, each holding that object alone; any
// camera's sighting of an object reaches its tracker, and never the robot.
TEST(Estimator, S4TrackersTakeEveryCamerasObjectAndNeverCorrectTheRobot) {
  const Scenario scenario = PaperMultiObjectScenario();
  Estimator estimator(scenario, Strategy::kS4, 1);
  ASSERT_EQ(estimator.object_trackers().size(), 2u);
  for (const FilterState& tracker : estimator.object_trackers()) {
    EXPECT_FALSE(tracker.has_robot);
    EXPECT_EQ(tracker.features.size(), 1u);
  }
  EXPECT_EQ(estimator.localization().Find(100), nullptr);
  EXPECT_EQ(estimator.localization().Find(101), nullptr);
  for (const CameraIndex camera : {kWideCamera, kTeleCamera}) {
    for (const auto& [object, tracker] : {std::pair{100u, 0u}, {101u, 1u}}) {
      SCOPED_TRACE(testing::Message() << "object " << object << " seen by camera " << camera);
      const Sight sight = LookAt(scenario, object, camera);
      ASSERT_EQ(sight.seen.size(), 1u) << "the camera must see the object";
      const FilterState localization_before = estimator.localization();
      const FilterState other_before = estimator.object_trackers()[1 - tracker];
      const Eigen::VectorXd mine_before = estimator.object_trackers()[tracker].mean;
      estimator.Correct(camera, sight.toward, sight.seen);
      // Bit for bit: the robot and the other object are not touched.
      EXPECT_EQ(estimator.localization().mean, localization_before.mean);
      EXPECT_EQ(estimator.localization().covariance, localization_before.covariance);
      EXPECT_EQ(estimator.object_trackers()[1 - tracker].mean, other_before.mean);
      EXPECT_NE(estimator.object_trackers()[tracker].mean, mine_before);
    }
  }
}

// S4's trackers travel joined (one tracker estimate, one checkpoint) and come apart
// exactly: a planner of one object plans from the very tracker the estimator holds.
TEST(Estimator, S4TrackersJoinAndComeApartBitForBit) {
  Scenario scenario = PaperMultiObjectScenario();
  scenario.filter.object_motion.kind = ObjectMotionModel::Kind::kConstantVelocity;  // 6-dim
  Estimator estimator(scenario, Strategy::kS4, 1);
  for (const auto& [object, camera] :
       {std::pair{100u, kTeleCamera}, std::pair{101u, kWideCamera}}) {
    const Sight sight = LookAt(scenario, object, camera);
    estimator.Correct(camera, sight.toward, sight.seen);
  }
  const std::optional<FilterState> joined = estimator.tracker_estimate();
  ASSERT_TRUE(joined.has_value());
  EXPECT_EQ(joined->dimension(), 12);
  for (const FilterState& tracker : estimator.object_trackers()) {
    const FilterState apart = TrackerOf(*joined, tracker.features.front().id);
    EXPECT_EQ(apart.mean, tracker.mean);
    EXPECT_EQ(apart.covariance, tracker.covariance);
    EXPECT_EQ(apart.features.front().offset, 0);
    EXPECT_EQ(apart.features.front().dimension, tracker.features.front().dimension);
  }
  EXPECT_THROW(TrackerOf(*joined, 1), std::invalid_argument);  // a landmark
  Estimator resumed(scenario, Strategy::kS4, 1);
  resumed.Restore(estimator.localization(), joined);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(resumed.object_trackers()[k].covariance, estimator.object_trackers()[k].covariance);
  }
  EXPECT_THROW(resumed.Restore(estimator.localization(), std::nullopt), std::invalid_argument);
}

// S4's localization filter takes the landmarks of every camera, the tele camera's too
// (S3's takes only its static objects from it).
TEST(Estimator, S4LocalizationTakesEveryCamerasLandmarks) {
  const Scenario scenario = PaperDynamicScenario();
  for (const Strategy strategy : {Strategy::kS3, Strategy::kS4}) {
    Estimator estimator(scenario, strategy, 1);
    const Sight sight = LookAt(scenario, 3, kTeleCamera);
    ASSERT_EQ(sight.seen.size(), 1u) << "the tele camera must see landmark 3";
    const Eigen::VectorXd before = estimator.localization().mean;
    estimator.Correct(kTeleCamera, sight.toward, sight.seen);
    EXPECT_EQ(estimator.localization().mean != before, strategy == Strategy::kS4)
        << StrategyName(strategy);
  }
}

}  // namespace
}  // namespace viewplan::core
