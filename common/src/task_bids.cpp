#include "viewplan/core/task_bids.hpp"

#include <algorithm>
#include <bit>

#include "viewplan/core/active_set.hpp"
#include "viewplan/core/task_problems.hpp"

namespace viewplan::core {

namespace {

// Every camera plans its own direction for `problem`, within its own limits; then the
// task's measure after each subset of cameras looks, each in its direction (as S2's joint
// prediction).
TaskBid BidWith(PlanningProblem problem, const Scenario& scenario,
                const PerCamera<StereoIntrinsics>& cameras,
                const PerCamera<ViewDirection>& current) {
  TaskBid bid;
  bid.directions = PerCamera<ViewDirection>(cameras.size());
  bid.relative_gains.assign(CameraSet{1} << cameras.size(), 0.0);
  for (const CameraIndex c : cameras.cameras()) {
    problem.camera = &cameras[c];
    const PlanResult result = PlanView(problem, CameraGrid(scenario, c), current[c]);
    bid.directions[c] = result.direction;
    bid.information_before = result.information_before;
    bid.filter_updates += result.covariance_updates;
    bid.relative_gains[CameraSet{1} << c] = RelativeGain(result);
  }
  const double before = bid.information_before;
  for (CameraSet set = 1; set < bid.relative_gains.size(); ++set) {
    if (std::popcount(set) < 2 || before <= 0.0) continue;
    std::vector<CameraView> views;
    for (const CameraIndex c : cameras.cameras()) {
      if (set & (CameraSet{1} << c)) views.push_back({&cameras[c], bid.directions[c]});
    }
    const double after = MeasureAfterViews(problem, views, scenario.grid.visibility_margin_deg);
    bid.relative_gains[set] = std::max(0.0, (before - after) / before);
  }
  return bid;
}

}  // namespace

TaskBid BidForSelfLocalization(const Scenario& scenario, const PerCamera<StereoIntrinsics>& cameras,
                               const FilterState& localization, const Instant& next,
                               const PerCamera<ViewDirection>& current) {
  FilterState predicted =
      ActiveBlockOf(localization, scenario.walk, ReachOf(cameras, scenario.walk));
  PredictState(predicted, scenario, next);
  TaskBid bid =
      BidWith(SelfLocalizationProblem(predicted, scenario.walk), scenario, cameras, current);
  bid.duty = {Task::kSelfLocalization, std::nullopt};
  return bid;
}

TaskBid BidForObject(const Scenario& scenario, const PerCamera<StereoIntrinsics>& cameras,
                     const FilterState& tracker, const RobotPrior& robot, const Instant& next,
                     const PerCamera<ViewDirection>& current) {
  FilterState predicted = tracker;
  PredictState(predicted, scenario, next);
  const RobotPrior predicted_robot = PredictRobot(robot, scenario, next);
  const FeatureSlot& object = predicted.features.front();
  TaskBid bid = BidWith(ObjectTrackingProblem(predicted, scenario.walk, object.id, predicted_robot),
                        scenario, cameras, current);
  bid.duty = {Task::kObjectTracking, object.id};
  const Vector2d head =
      HeadInWorld(scenario.walk, predicted_robot.X_WF, predicted_robot.support).head<2>();
  bid.distance = (predicted.position(object).head<2>() - head).norm();
  bid.weight = ObjectWeight(scenario.assignment, bid.distance);
  return bid;
}

double ObjectWeight(const AssignmentConfig& config, double distance) {
  switch (config.object_weighting) {
    case ObjectWeighting::kEqual:
      return 1.0;
    case ObjectWeighting::kInverseDistance:
      return distance <= config.weight_distance ? 1.0 : config.weight_distance / distance;
  }
  return 1.0;
}

AssignmentProblem ProblemOf(const std::vector<TaskBid>& bids) {
  AssignmentProblem problem;
  problem.cameras = bids.empty() ? 0 : static_cast<int>(bids.front().directions.size());
  for (const TaskBid& bid : bids) {
    std::vector<double>& gains = problem.gains.emplace_back(bid.relative_gains);
    for (double& gain : gains) gain *= bid.weight;
  }
  return problem;
}

namespace {

// S3's wiring: wide to localization (bid 0), tele to the nearest object's bid, kept until
// another object is nearer by more than `hysteresis` [m] (as NearestObjectSelector).
std::vector<int> S3Wiring(const std::vector<TaskBid>& bids, const std::vector<int>& previous,
                          double hysteresis) {
  std::size_t nearest = 0;
  for (std::size_t t = 1; t < bids.size(); ++t) {
    if (nearest == 0 || bids[t].distance < bids[nearest].distance) nearest = t;
  }
  if (previous.size() > kTeleCamera && previous[kTeleCamera] > 0 &&
      static_cast<std::size_t>(previous[kTeleCamera]) < bids.size()) {
    const auto kept = static_cast<std::size_t>(previous[kTeleCamera]);
    if (bids[nearest].distance >= bids[kept].distance - hysteresis) nearest = kept;
  }
  std::vector<int> task_of_camera(bids.front().directions.size(), 0);
  task_of_camera[kTeleCamera] = static_cast<int>(nearest);
  return task_of_camera;
}

}  // namespace

CameraAssignment AssignCameras(const std::vector<TaskBid>& bids, const std::vector<int>& previous,
                               const Scenario& scenario) {
  const AssignmentProblem problem = ProblemOf(bids);
  const Assignment chosen =
      scenario.assignment.rule == AssignmentRule::kS3Wiring
          ? Assignment{S3Wiring(bids, previous, scenario.nearest_object_hysteresis), 0.0}
          : KeepUnlessBeaten(problem, AssignExactly(problem), previous,
                             scenario.assignment.hysteresis);
  CameraAssignment assignment;
  assignment.task_of_camera = chosen.task_of_camera;
  assignment.gain = TotalGain(problem, chosen.task_of_camera);
  const std::size_t cameras = static_cast<std::size_t>(problem.cameras);
  assignment.duties = PerCamera<CameraDuty>(cameras);
  assignment.directions = PerCamera<ViewDirection>(cameras);
  for (const CameraIndex c : CameraIndices(cameras)) {
    const TaskBid& bid = bids[static_cast<std::size_t>(chosen.task_of_camera[c])];
    assignment.duties[c] = bid.duty;
    assignment.directions[c] = bid.directions[c];
  }
  return assignment;
}

}  // namespace viewplan::core
