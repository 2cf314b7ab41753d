// Whole runs of the core, in process. A 3° grid keeps them fast; the mechanisms tested
// do not depend on the resolution.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <set>

#include "viewplan/core/geometry.hpp"
#include "viewplan/core/simulation.hpp"

namespace viewplan::core {
namespace {

Scenario Coarse(Scenario scenario) {
  scenario.grid.resolution_deg = 3.0;
  return scenario;
}

double MeanHeadError(const Scenario& scenario, Strategy strategy, int seeds) {
  double sum = 0.0;
  for (int seed = 1; seed <= seeds; ++seed)
    sum += Simulate(scenario, strategy, seed).means.head_error;
  return sum / seeds;
}

TEST(Simulation, ARunIsDeterministicForItsSeed) {
  const Scenario scenario = Coarse(PaperDynamicScenario());
  const RunResult first = Simulate(scenario, Strategy::kS2, 11);
  const RunResult again = Simulate(scenario, Strategy::kS2, 11);
  const RunResult other = Simulate(scenario, Strategy::kS2, 12);
  ASSERT_EQ(first.instants.size(), 71u);
  for (std::size_t i = 0; i < first.instants.size(); ++i) {
    EXPECT_EQ(first.instants[i].head_error, again.instants[i].head_error);
    EXPECT_EQ(first.instants[i].directions[kWideCamera].pan,
              again.instants[i].directions[kWideCamera].pan);
  }
  EXPECT_NE(first.means.head_error, other.means.head_error);
}

// Issue 39, item 5's ablation: with planner.s2_object_views both_on_object, S2's wide
// camera looks where the tele does on every object instant; by default it plans its own
// direction, and does not always take the tele's.
TEST(Simulation, S2BothOnObjectPutsTheWideCameraWhereTheTeleLooks) {
  Scenario scenario = Coarse(PaperDynamicScenario());
  const auto object_instants_apart = [&] {
    int apart = 0, object = 0;
    for (const InstantRecord& instant : Simulate(scenario, Strategy::kS2, 3).instants) {
      if (instant.task != Task::kObjectTracking) continue;
      ++object;
      const ViewDirection& wide = instant.directions[kWideCamera];
      const ViewDirection& tele = instant.directions[kTeleCamera];
      if (wide.pan != tele.pan || wide.tilt != tele.tilt) ++apart;
    }
    EXPECT_GT(object, 0);
    return apart;
  };
  EXPECT_GT(object_instants_apart(), 0);
  scenario.s2_object_views = S2ObjectViews::kBothOnObject;
  EXPECT_EQ(object_instants_apart(), 0);
}

// Issue 20: any number of cameras. Three cameras and two moving objects: every camera
// serves a task, the shoulder camera only within its own limits, and the estimator takes
// every camera's measurement.
TEST(Simulation, S4WithThreeCamerasKeepsEachWithinItsOwnLimits) {
  Scenario scenario = Coarse(PaperMultiObjectScenario());
  StereoCameraConfig shoulder = PaperTeleCamera();
  shoulder.name = "shoulder";
  shoulder.mount_offset = Vector3d(0.0, -0.25, -0.15);
  shoulder.limits.pan_min_deg = -150.0;
  shoulder.limits.pan_max_deg = 0.0;  // to the right only
  scenario.cameras.push_back(shoulder);
  EXPECT_THROW(Simulate(scenario, Strategy::kS3, 3), std::invalid_argument);
  const RunResult run = Simulate(scenario, Strategy::kS4, 3);
  std::set<std::uint32_t> tracked;
  int shoulder_seeing = 0;
  for (const InstantRecord& record : run.instants) {
    ASSERT_EQ(record.directions.size(), 3u);
    ASSERT_EQ(record.duties.size(), 3u);
    EXPECT_LE(record.directions[2].pan, 1e-12);
    EXPECT_GE(record.directions[2].pan, -150.0 * std::numbers::pi / 180.0 - 1e-12);
    for (const CameraDuty& duty : record.duties) {
      if (duty.object) tracked.insert(*duty.object);
    }
    shoulder_seeing += record.observations[2] > 0 ? 1 : 0;
  }
  EXPECT_EQ(tracked, (std::set<std::uint32_t>{100, 101}));
  EXPECT_GT(shoulder_seeing, 10);
  // A third camera helps: the objects are tracked better than with two.
  scenario.cameras.pop_back();
  EXPECT_LT(run.means.object_error, Simulate(scenario, Strategy::kS4, 3).means.object_error);
}

// Issue 20: in the multi-object scene S4 gives each moving object a camera at some
// instants, and the wide camera serves an object too (S3 never points a camera at the
// second object while the first is nearer, and never the wide one at any).
TEST(Simulation, S4AssignsACameraToEveryMovingObjectAndIsDeterministic) {
  const Scenario scenario = Coarse(PaperMultiObjectScenario());
  const RunResult run = Simulate(scenario, Strategy::kS4, 3);
  std::set<std::uint32_t> tracked;
  int wide_on_objects = 0;
  for (const InstantRecord& record : run.instants) {
    for (const CameraIndex camera : record.duties.cameras()) {
      const CameraDuty& duty = record.duties[camera];
      if (duty.task != Task::kObjectTracking) continue;
      ASSERT_TRUE(duty.object.has_value());
      tracked.insert(*duty.object);
      wide_on_objects += camera == kWideCamera ? 1 : 0;
    }
  }
  EXPECT_EQ(tracked, (std::set<std::uint32_t>{100, 101}));
  EXPECT_GT(wide_on_objects, 0);
  const RunResult again = Simulate(scenario, Strategy::kS4, 3);
  ASSERT_EQ(again.instants.size(), run.instants.size());
  for (std::size_t i = 0; i < run.instants.size(); ++i) {
    EXPECT_EQ(again.instants[i].head_error, run.instants[i].head_error);
    EXPECT_EQ(again.instants[i].object_error, run.instants[i].object_error);
    EXPECT_EQ(again.instants[i].duties[kTeleCamera], run.instants[i].duties[kTeleCamera]);
  }
}

TEST(Simulation, S3LocalizationDoesNotDependOnTheObjectModel) {
  // The decoupled localization filter never takes an object's measurement, so nothing
  // about objects can change the robot's estimate.
  Scenario scenario = Coarse(PaperDynamicScenario());
  scenario.filter.object_motion.random_walk_sigma = 0.0;
  const RunResult static_model = Simulate(scenario, Strategy::kS3, 5);
  scenario.filter.object_motion.kind = ObjectMotionModel::Kind::kConstantVelocity;
  const RunResult velocity_model = Simulate(scenario, Strategy::kS3, 5);
  for (std::size_t i = 0; i < static_model.instants.size(); ++i) {
    EXPECT_EQ(static_model.instants[i].head_error, velocity_model.instants[i].head_error) << i;
  }
  EXPECT_NE(static_model.means.object_error, velocity_model.means.object_error);
}

TEST(Simulation, AnUnmodelledMovingObjectCorruptsOnlyTheCoupledFilter) {
  // The mechanism the paper gives for S1/S2's failure: when the filter takes the moving
  // object for (nearly) static, the coupled filter's robot estimate follows the object.
  Scenario dynamic = Coarse(PaperDynamicScenario());
  dynamic.filter.object_motion.random_walk_sigma = 0.0;
  const double s1 = MeanHeadError(dynamic, Strategy::kS1, 4);
  const double s3 = MeanHeadError(dynamic, Strategy::kS3, 4);
  EXPECT_GT(s1, 2.0 * s3) << "S1 " << s1 << " m, S3 " << s3 << " m";
  // With the object standing still the coupled filter is not corrupted: the object is one
  // more landmark to it, as it is to S3's localization (DESIGN.md §7).
  Scenario still = Coarse(PaperStaticScenario());
  still.filter.object_motion.random_walk_sigma = 0.0;
  const double s1_still = MeanHeadError(still, Strategy::kS1, 4);
  const double s3_still = MeanHeadError(still, Strategy::kS3, 4);
  EXPECT_LT(s1_still, 1.5 * s3_still) << "S1 " << s1_still << " m, S3 " << s3_still << " m";
  EXPECT_LT(s1_still, 0.5 * s1) << "the moving object is what corrupts S1";
}

TEST(Simulation, CamerasSeeWhatTheirTasksNeed) {
  const Scenario scenario = Coarse(PaperDynamicScenario());
  const RunResult run = Simulate(scenario, Strategy::kS3, 3);
  int wide_seeing = 0;
  int tele_seeing = 0;
  for (const InstantRecord& record : run.instants) {
    wide_seeing += record.observations[kWideCamera] > 0 ? 1 : 0;
    tele_seeing += record.observations[kTeleCamera] > 0 ? 1 : 0;
    EXPECT_FALSE(record.task.has_value());  // S3 has no task decision
  }
  EXPECT_GT(wide_seeing, 60);  // of 71: landmarks are nearly always in reach
  EXPECT_GT(tele_seeing, 10);
  const RunResult s1 = Simulate(scenario, Strategy::kS1, 3);
  for (const InstantRecord& record : s1.instants) {
    ASSERT_TRUE(record.task.has_value());
    EXPECT_EQ(record.directions[kWideCamera].pan,
              record.directions[kTeleCamera].pan);  // rigidly coupled
    EXPECT_EQ(record.directions[kWideCamera].tilt, record.directions[kTeleCamera].tilt);
  }
}

}  // namespace
}  // namespace viewplan::core

namespace viewplan::core {
namespace {}  // namespace
}  // namespace viewplan::core

namespace viewplan::core {
namespace {

TEST(Simulation, RigidMotionOfTheWholeWorldLeavesTheErrorsUnchanged) {
  // Move the start foot and every feature (and its motion) by one rotation about z and
  // a translation: steps, views and noise are all relative, so errors must not change.
  const Scenario scenario = Coarse(PaperDynamicScenario());
  Scenario moved = scenario;
  const double angle = -1.1;
  const Vector3d shift(-4.0, 7.0, 0.0);
  const Matrix3d R = RotationZ(angle);
  const Vector3d start =
      R * Vector3d(scenario.walk.start_foot.x, scenario.walk.start_foot.y, 0) + shift;
  moved.walk.start_foot = {start.x(), start.y(), scenario.walk.start_foot.theta + angle};
  for (FeatureSpec& feature : moved.features) {
    feature.position = R * feature.position + shift;
    feature.velocity_per_step = R * feature.velocity_per_step;
  }
  for (Strategy strategy : {Strategy::kS1, Strategy::kS3}) {
    const RunResult original = Simulate(scenario, strategy, 21);
    const RunResult transformed = Simulate(moved, strategy, 21);
    EXPECT_NEAR(transformed.means.head_error, original.means.head_error, 1e-9)
        << StrategyName(strategy);
    EXPECT_NEAR(transformed.means.object_error, original.means.object_error, 1e-9)
        << StrategyName(strategy);
  }
}

}  // namespace
}  // namespace viewplan::core

namespace viewplan::core {
namespace {

TEST(Simulation, ObjectNeesShowsAnOverconfidentTrackerWhenTheModelIsTooNarrow) {
  // A filter that takes the moving object for static is overconfident about it; one with
  // a random walk as wide as the motion is not.
  Scenario scenario = Coarse(PaperDynamicScenario());
  scenario.filter.object_motion.random_walk_sigma = 0.0;
  const double narrow = Simulate(scenario, Strategy::kS1, 2).means.object_nees;
  scenario.filter.object_motion.random_walk_sigma = 0.01;
  const double matched = Simulate(scenario, Strategy::kS1, 2).means.object_nees;
  EXPECT_GT(narrow, 10.0 * matched);
  EXPECT_LT(matched, 3.0 * 3.0);  // around its expectation of 3
  EXPECT_GT(matched, 0.0);
}

}  // namespace
}  // namespace viewplan::core
