// Strategy S4 (issue 20): each task's planner bids for the cameras, and the assignment
// decides from the bids alone which task each camera serves this instant.
//
// A bid is what one task's planner predicts for every camera: the direction it would point
// that camera (eq. 2 or 4, each camera planned on its own, as S2's cameras are), and the
// task's relative gain (v - v')/v from every set of cameras, each at its direction (the
// joint prediction, as S2's). The tasks are self-localization and the tracking of each
// moving object; an object's gains are weighed (ObjectWeighting), localization's weigh 1.
// Each task plans from its own last bid's directions (ties go to the smallest motion from
// them), not from where the cameras were assigned: its planner sees only its filter. So S4
// takes no slew limit (a bid planned from elsewhere might not be reachable).
// The assignment maximizes the summed weighted gain (camera_assignment.hpp), keeping the
// last instant's assignment unless beaten by the scenario's hysteresis. In a distributed
// run each planner would be its own process and the assignment its own: a bid is all that
// passes between them.
#pragma once

#include <cstdint>
#include <vector>

#include "viewplan/core/camera_assignment.hpp"
#include "viewplan/core/estimator.hpp"
#include "viewplan/core/roles.hpp"
#include "viewplan/core/scenario.hpp"

namespace viewplan::core {

struct TaskBid {
  CameraDuty duty;        ///< the task (and its object)
  double weight = 1.0;    ///< what the assignment multiplies the gains by
  double distance = 0.0;  ///< ot: the object's predicted distance from the head, ground plane [m]
  double information_before = 0.0;      ///< v^s of the task, predicted to the instant
  PerCamera<ViewDirection> directions;  ///< where the task would point each camera
  /// (v - v')/v from each subset of cameras (bit c: camera c); [0] is 0.
  std::vector<double> relative_gains;
  int filter_updates = 0;  ///< covariance updates computed
};

/// The sl planner's bid for `next`, from the localization filter (predicted here).
TaskBid BidForSelfLocalization(const Scenario& scenario, const PerCamera<StereoIntrinsics>& cameras,
                               const FilterState& localization, const Instant& next,
                               const PerCamera<ViewDirection>& current);

/// One object's planner's bid for `next`, from its tracker (holding that object alone)
/// and the robot pose, its consider parameter; both predicted here.
TaskBid BidForObject(const Scenario& scenario, const PerCamera<StereoIntrinsics>& cameras,
                     const FilterState& tracker, const RobotPrior& robot, const Instant& next,
                     const PerCamera<ViewDirection>& current);

/// The weight of an object's gains under `config`, the object `distance` [m] from the head
/// in the ground plane.
double ObjectWeight(const AssignmentConfig& config, double distance);

/// The assignment problem of `bids`: gains[t][S] = bids[t].weight * relative_gains[S].
AssignmentProblem ProblemOf(const std::vector<TaskBid>& bids);

/// What the cameras do this instant: each its task, and the direction that task's bid gave.
struct CameraAssignment {
  std::vector<int> task_of_camera;  ///< an index into the bids, per camera
  PerCamera<CameraDuty> duties;
  PerCamera<ViewDirection> directions;
  double gain = 0.0;  ///< the summed weighted gain
};

/// The cameras' tasks by `scenario.assignment.rule`: the best assignment of the cameras to
/// `bids` (AssignExactly), unless `previous` (the last instant's task_of_camera; empty at
/// the start) is within the hysteresis of it; or S3's wiring. bids[0] is localization's.
CameraAssignment AssignCameras(const std::vector<TaskBid>& bids, const std::vector<int>& previous,
                               const Scenario& scenario);

}  // namespace viewplan::core
