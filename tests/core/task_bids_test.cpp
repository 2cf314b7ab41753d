// Strategy S4's bids and assignment (task_bids.hpp): what each task's planner offers, and
// which task each camera takes from them.
#include "viewplan/core/task_bids.hpp"

#include <gtest/gtest.h>

#include "viewplan/core/task_problems.hpp"

namespace viewplan::core {
namespace {

TaskBid Bid(CameraDuty duty, std::vector<double> gains, double pan, double distance = 0.0) {
  TaskBid bid;
  bid.duty = duty;
  bid.relative_gains = std::move(gains);
  bid.directions = PerCamera<ViewDirection>(2);
  for (ViewDirection& direction : bid.directions) direction = {pan, 0.0};
  bid.distance = distance;
  return bid;
}

TEST(TaskBids, ObjectsWeighByTheScenariosRule) {
  AssignmentConfig config;
  EXPECT_EQ(ObjectWeight(config, 0.5), 1.0);
  EXPECT_EQ(ObjectWeight(config, 50.0), 1.0);
  config.object_weighting = ObjectWeighting::kInverseDistance;
  config.weight_distance = 3.0;
  EXPECT_EQ(ObjectWeight(config, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(ObjectWeight(config, 6.0), 0.5);
}

TEST(TaskBids, TheProblemWeighsEachTasksGains) {
  std::vector<TaskBid> bids{Bid({}, {0.0, 0.2, 0.4, 0.5}, 0.0),
                            Bid({Task::kObjectTracking, 7}, {0.0, 0.6, 0.8, 0.9}, 1.0)};
  bids[1].weight = 0.5;
  const AssignmentProblem problem = ProblemOf(bids);
  EXPECT_EQ(problem.cameras, 2);
  EXPECT_EQ(problem.gains[0], bids[0].relative_gains);
  EXPECT_EQ(problem.gains[1], (std::vector<double>{0.0, 0.3, 0.4, 0.45}));
}

TEST(TaskBids, EachCameraTakesItsTasksDirectionAndTheHysteresisHoldsTheLastAssignment) {
  Scenario scenario = PaperDynamicScenario();
  // Wide (bit 0) serves the object best, tele (bit 1) localization: 0.9 + 0.6.
  const std::vector<TaskBid> bids{Bid({}, {0.0, 0.1, 0.6, 0.65}, 0.25),
                                  Bid({Task::kObjectTracking, 100}, {0.0, 0.9, 0.3, 0.95}, -0.5)};
  const CameraAssignment best = AssignCameras(bids, {}, scenario);
  EXPECT_EQ(best.task_of_camera, (std::vector<int>{1, 0}));
  EXPECT_EQ(best.duties[kWideCamera], (CameraDuty{Task::kObjectTracking, 100}));
  EXPECT_EQ(best.duties[kTeleCamera], CameraDuty{});
  EXPECT_EQ(best.directions[kWideCamera].pan, -0.5);
  EXPECT_EQ(best.directions[kTeleCamera].pan, 0.25);
  EXPECT_DOUBLE_EQ(best.gain, 1.5);
  // S3's wiring (wide sl, tele ot) gains 0.1 + 0.3: kept only while within the margin.
  scenario.assignment.hysteresis = 10.0;
  EXPECT_EQ(AssignCameras(bids, {0, 1}, scenario).task_of_camera, (std::vector<int>{0, 1}));
  scenario.assignment.hysteresis = 1.0;
  EXPECT_EQ(AssignCameras(bids, {0, 1}, scenario).task_of_camera, (std::vector<int>{1, 0}));
}

TEST(TaskBids, S3WiringSendsTheTeleCameraToTheNearestObjectWithHysteresis) {
  Scenario scenario = PaperMultiObjectScenario();
  scenario.assignment.rule = AssignmentRule::kS3Wiring;
  scenario.nearest_object_hysteresis = 0.5;
  const std::vector<double> none(4, 0.0);
  const std::vector<TaskBid> bids{Bid({}, none, 0.0),
                                  Bid({Task::kObjectTracking, 100}, none, 1.0, 4.0),
                                  Bid({Task::kObjectTracking, 101}, none, 2.0, 3.8)};
  EXPECT_EQ(AssignCameras(bids, {}, scenario).task_of_camera, (std::vector<int>{0, 2}));
  // 101 is nearer, by less than the hysteresis: the tele camera stays with 100.
  EXPECT_EQ(AssignCameras(bids, {0, 1}, scenario).task_of_camera, (std::vector<int>{0, 1}));
  EXPECT_EQ(AssignCameras({bids[0]}, {}, scenario).task_of_camera, (std::vector<int>{0, 0}));
}

// A real bid: each camera's gain is its own plan's, and a pair of cameras gains at least
// what either gains alone.
TEST(TaskBids, AnObjectsBidHoldsEachCamerasPlanAndTheJointGains) {
  const Scenario scenario = PaperMultiObjectScenario();
  const Estimator estimator(scenario, Strategy::kS4, 1);
  const PerCamera<StereoIntrinsics> cameras = CameraIntrinsics(scenario);
  const Instant next{};
  const TaskBid bid = BidForObject(scenario, cameras, estimator.object_trackers()[1],
                                   estimator.robot(), next, PerCamera<ViewDirection>(2));
  EXPECT_EQ(bid.duty, (CameraDuty{Task::kObjectTracking, 101}));
  ASSERT_EQ(bid.relative_gains.size(), 4u);
  EXPECT_EQ(bid.relative_gains[0], 0.0);
  EXPECT_GT(bid.relative_gains[1], 0.0);
  EXPECT_GT(bid.relative_gains[2], bid.relative_gains[1]) << "the tele camera measures better";
  EXPECT_GE(bid.relative_gains[3], bid.relative_gains[2] - 1e-12);
  EXPECT_LE(bid.relative_gains[3], 1.0);
  // The object starts at (3, -2), the head above the start foot at (0, 0.9).
  const Vector2d head =
      HeadInWorld(scenario.walk, scenario.walk.start_foot, scenario.walk.start_side).head<2>();
  EXPECT_NEAR(bid.distance, (Vector2d(3.0, -2.0) - head).norm(), 1e-9);
  // The tele camera's gain is PlanView's, for the tele camera alone.
  FilterState predicted = estimator.object_trackers()[1];
  PredictState(predicted, scenario, next);
  PlanningProblem alone = ObjectTrackingProblem(predicted, scenario.walk, 101,
                                                PredictRobot(estimator.robot(), scenario, next));
  alone.camera = &cameras[kTeleCamera];
  const PlanResult tele = PlanView(alone, scenario.grid, {});
  EXPECT_EQ(bid.relative_gains[2], RelativeGain(tele));
  EXPECT_EQ(bid.directions[kTeleCamera].pan, tele.direction.pan);
}

}  // namespace
}  // namespace viewplan::core
