// What a run leaves per instant and overall (run_record.hpp), from states whose errors
// are known by construction.
#include <gtest/gtest.h>

#include <cmath>

#include "viewplan/core/run_record.hpp"

namespace viewplan::core {
namespace {

/// What the two cameras measured: `wide` features by the wide camera (ids 1, 2, ...) and
/// `tele` by the tele (ids 100, 101, ...).
MeasuredIds Observations(int wide, int tele) {
  MeasuredIds measured(2);
  for (int i = 0; i < wide; ++i) measured[kWideCamera].push_back(static_cast<std::uint32_t>(1 + i));
  for (int i = 0; i < tele; ++i)
    measured[kTeleCamera].push_back(static_cast<std::uint32_t>(100 + i));
  return measured;
}

TEST(RunRecord, ErrorsAndNeesAreThoseOfTheEstimateAgainstTheTruth) {
  const Scenario scenario = PaperDynamicScenario();
  const WalkConfig& walk = scenario.walk;
  Truth truth;
  truth.instant = 4;
  truth.X_WF = {0.3, -0.1, 0.05};
  truth.support = Foot::kLeft;
  truth.head = HeadInWorld(walk, truth.X_WF, truth.support);
  truth.features = {{100, FeatureKind::kObject, Vector3d(2.0, 1.0, 0.8)},
                    {1, FeatureKind::kLandmark, Vector3d(1.0, 4.0, 0.5)}};
  // The foot estimated 0.03 m off in x with variance 0.0004: NEES 0.03² / 0.0004 = 2.25.
  const Matrix3d foot_covariance = Vector3d(4e-4, 9e-4, 1e-4).asDiagonal();
  const FilterState localization = FilterState::WithRobot(
      {truth.X_WF.x + 0.03, truth.X_WF.y, truth.X_WF.theta}, truth.support, foot_covariance);
  FilterState objects = FilterState::WithoutRobot();
  objects.AddFeature(100, FeatureKind::kObject, Vector3d(2.0, 1.2, 0.8),
                     Matrix3d::Identity() * 0.01);  // 0.2 m off in y: NEES 0.04 / 0.01 = 4
  Plan plan(2);
  plan.target = 100;
  plan.directions[kWideCamera] = {0.1, -0.2};
  plan.filter_updates = 17;
  Instant instant;
  instant.index = 4;
  instant.step = 1;

  const InstantRecord record = RecordInstant(walk, instant, truth, localization, objects, plan,
                                             Observations(5, 1), ObjectCameras::kTeleOnly);
  EXPECT_EQ(record.instant, 4);
  EXPECT_NEAR(record.foot_error, 0.03, 1e-12);
  EXPECT_NEAR(record.foot_nees, 2.25, 1e-9);
  EXPECT_NEAR(record.object_error, 0.2, 1e-12);  // the landmark is not an object
  EXPECT_NEAR(record.object_nees, 4.0, 1e-9);
  // The same foot offset moves the head by the same 0.03 m (a translation).
  EXPECT_NEAR(record.head_error, 0.03, 1e-12);
  EXPECT_NEAR(record.v_ot, 3 * std::sqrt(0.01), 1e-12);  // eq. (3): sum of sqrt(e_j)
  EXPECT_EQ(record.directions[kWideCamera].pan, 0.1);
  EXPECT_EQ(record.observations[kWideCamera], 5);
  EXPECT_EQ(record.observations[kTeleCamera], 1);
  EXPECT_EQ(record.planner_updates, 17);
  ASSERT_EQ(record.objects.size(), 1U);  // per object: the tele camera measured 100
  EXPECT_EQ(record.objects[0].id, 100U);
  EXPECT_NEAR(record.objects[0].error, 0.2, 1e-12);
  EXPECT_NEAR(record.objects[0].nees, 4.0, 1e-9);
  EXPECT_TRUE(record.objects[0].measured);
  // No task and a target: S3's wiring.
  EXPECT_EQ(record.duties[kWideCamera], CameraDuty{});
  EXPECT_EQ(record.duties[kTeleCamera], (CameraDuty{Task::kObjectTracking, 100}));
}

TEST(RunRecord, DutiesFollowTheStrategysPlan) {
  Plan coupled(2);  // S1/S2: both cameras on the task of the instant
  coupled.task = Task::kObjectTracking;
  coupled.target = 100;
  EXPECT_EQ(DutiesOf(coupled)[kWideCamera], (CameraDuty{Task::kObjectTracking, 100}));
  coupled.task = Task::kSelfLocalization;
  EXPECT_EQ(DutiesOf(coupled)[kTeleCamera], CameraDuty{});
  PerCamera<CameraDuty> duties(2);
  duties[kWideCamera] = {Task::kObjectTracking, 101};
  Plan assigned(2);  // S4: what the assignment said
  assigned.duties = duties;
  EXPECT_EQ(DutiesOf(assigned)[kWideCamera], (CameraDuty{Task::kObjectTracking, 101}));
  EXPECT_EQ(DutiesOf(assigned)[kTeleCamera], CameraDuty{});
  EXPECT_EQ(DutyName({Task::kObjectTracking, 101}), "ot:101");
  EXPECT_EQ(DutyName({Task::kObjectTracking, std::nullopt}), "ot");
  EXPECT_EQ(DutyName({}), "sl");
}

// S4's objects are in several states: each is looked up in turn.
TEST(RunRecord, ObjectsAreFoundInAnyOfTheStates) {
  WalkConfig walk;
  Truth truth;
  truth.X_WF = walk.start_foot;
  truth.head = HeadInWorld(walk, truth.X_WF, truth.support);
  truth.features = {{100, FeatureKind::kObject, Vector3d(2.0, 1.0, 0.8)},
                    {101, FeatureKind::kObject, Vector3d(3.0, 1.0, 0.8)}};
  const FilterState localization =
      FilterState::WithRobot(truth.X_WF, truth.support, Matrix3d::Identity() * 1e-4);
  FilterState first = FilterState::WithoutRobot(), second = FilterState::WithoutRobot();
  first.AddFeature(100, FeatureKind::kObject, Vector3d(2.0, 1.1, 0.8), Matrix3d::Identity());
  second.AddFeature(101, FeatureKind::kObject, Vector3d(3.0, 1.3, 0.8), Matrix3d::Identity());
  const InstantRecord record =
      RecordInstant(walk, Instant{}, truth, localization, {&first, &second}, Plan(2),
                    Observations(0, 0), ObjectCameras::kEvery);
  EXPECT_NEAR(record.object_error, (0.1 + 0.3) / 2, 1e-12);
  ASSERT_EQ(record.objects.size(), 2U);
  EXPECT_NEAR(record.objects[1].error, 0.3, 1e-12);
  EXPECT_FALSE(record.objects[0].measured || record.objects[1].measured);  // nothing measured
}

// An object counts as measured when a camera whose object measurements its filter takes
// measured it: in S3 the tele camera's (ObjectCameras::kTeleOnly), not the wide camera's.
TEST(RunRecord, AnObjectIsMeasuredByTheCamerasItsFilterTakes) {
  WalkConfig walk;
  Truth truth;
  truth.X_WF = walk.start_foot;
  truth.features = {{100, FeatureKind::kObject, Vector3d(2.0, 1.0, 0.8)}};
  const FilterState localization =
      FilterState::WithRobot(truth.X_WF, truth.support, Matrix3d::Identity() * 1e-4);
  FilterState objects = FilterState::WithoutRobot();
  objects.AddFeature(100, FeatureKind::kObject, Vector3d(2.0, 1.1, 0.8), Matrix3d::Identity());
  MeasuredIds by_wide(2);
  by_wide[kWideCamera] = {3, 100};
  for (const auto& [cameras, measured] :
       {std::pair{ObjectCameras::kEvery, true}, std::pair{ObjectCameras::kTeleOnly, false}}) {
    const InstantRecord record =
        RecordInstant(walk, Instant{}, truth, localization, objects, Plan(2), by_wide, cameras);
    EXPECT_EQ(record.objects.at(0).measured, measured);
    EXPECT_EQ(record.observations[kWideCamera], 2);
  }
}

TEST(RunRecord, TheRunsMeansAreTheMeansOfItsInstants) {
  RunResult run;
  for (const double error : {0.1, 0.2, 0.6}) {
    InstantRecord record;
    record.head_error = error;
    record.foot_error = 2 * error;
    record.object_nees = 10 * error;
    run.instants.push_back(record);
  }
  SummarizeRun(run);
  EXPECT_NEAR(run.means.head_error, 0.3, 1e-12);
  EXPECT_NEAR(run.means.foot_error, 0.6, 1e-12);
  EXPECT_NEAR(run.means.object_nees, 3.0, 1e-12);
  RunResult empty;
  SummarizeRun(empty);
  EXPECT_EQ(empty.means.head_error, 0.0);
}

// Each object's means are over the instants a filter held it; its measured fraction is of
// all the run's instants. An object no filter held is not among them.
TEST(RunRecord, EachObjectsMeansAreOverTheInstantsAFilterHeldIt) {
  RunResult run;
  run.instants.resize(4);
  run.instants[0].objects = {{.id = 100, .error = 0.4, .nees = 2.0, .measured = true}};
  run.instants[1].objects = {{.id = 100, .error = 0.2, .nees = 4.0, .measured = false},
                             {.id = 101, .error = 1.0, .nees = 9.0, .measured = false}};
  run.instants[2].objects = {{.id = 101, .error = 3.0, .nees = 3.0, .measured = true},
                             {.id = 100, .error = 0.3, .nees = 3.0, .measured = true}};
  SummarizeRun(run);
  ASSERT_EQ(run.means.objects.size(), 2U);
  const ObjectMeans& first = run.means.objects[0];
  EXPECT_EQ(first.id, 100U);
  EXPECT_NEAR(first.error, 0.3, 1e-12);
  EXPECT_NEAR(first.nees, 3.0, 1e-12);
  EXPECT_NEAR(first.measured_fraction, 0.5, 1e-12);  // 2 of 4 instants
  const ObjectMeans& second = run.means.objects[1];
  EXPECT_EQ(second.id, 101U);
  EXPECT_NEAR(second.error, 2.0, 1e-12);
  EXPECT_NEAR(second.measured_fraction, 0.25, 1e-12);
}

}  // namespace
}  // namespace viewplan::core
