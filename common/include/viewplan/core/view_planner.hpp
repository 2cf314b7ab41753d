// The view planners of a run: S3's sl and ot planners, S1/S2's task-decision coordinator
// and S4's task planners with their assignment (task_bids.hpp), over core::PlanView
// (planner.hpp) on the grid of directions.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "viewplan/core/estimator.hpp"
#include "viewplan/core/information.hpp"
#include "viewplan/core/planner.hpp"
#include "viewplan/core/roles.hpp"
#include "viewplan/core/scenario.hpp"

namespace viewplan::core {

/// One camera's view planned for one task (S3's planners each make one).
struct CameraPlan {
  ViewDirection direction;
  double information_before = 0.0;      ///< v^s of the task
  double gain = 0.0;                    ///< predicted decrease of v
  std::optional<std::uint32_t> target;  ///< the object the ot task looks after
  int filter_updates = 0;               ///< covariance updates computed
};

/// The directions planned for the next instant.
struct Plan {
  Plan() = default;
  /// `cameras` cameras, each looking straight ahead: where a run starts.
  explicit Plan(std::size_t cameras) : directions(cameras) {}

  PerCamera<ViewDirection> directions;  ///< each camera's
  std::optional<Task> task;             ///< S1/S2: the task both cameras serve
  std::optional<std::uint32_t> target;  ///< the object the ot task looks after
  double sl_gain = 0.0;                 ///< predicted decrease of v_sl
  double ot_gain = 0.0;                 ///< predicted decrease of v_ot
  int filter_updates = 0;               ///< covariance updates computed
  /// S4: the task each camera is assigned (S1-S3's follow from the strategy: DutiesOf).
  std::optional<PerCamera<CameraDuty>> duties;
};

/// What each camera serves under `plan`: S4's assignment, S1/S2's task of the instant for
/// both, or S3's wiring (wide: sl; tele: ot of the plan's target), for `plan`'s cameras.
PerCamera<CameraDuty> DutiesOf(const Plan& plan);

/// The view planners. Each entry point sees only what its process receives: in S3 the sl
/// planner the localization filter, the ot planner the tracker and the robot pose; in
/// S1/S2 the task-decision coordinator the joint filter. Each predicts the state it is
/// given to `next` (PredictState) before planning.
class ViewPlanner {
 public:
  ViewPlanner(const Scenario& scenario, Strategy strategy);

  /// S3's sl planner: the wide camera's view for `next` (eqs. 1, 2).
  CameraPlan PlanSelfLocalization(const FilterState& localization, const Instant& next,
                                  const ViewDirection& current) const;
  /// S3's ot planner: the tele camera's view for `next` on the nearest object (eqs. 3, 4),
  /// with the robot pose as a consider parameter. Without objects it keeps `current`.
  CameraPlan PlanObjectTracking(const FilterState& tracker, const RobotPrior& robot,
                                const Instant& next, const ViewDirection& current);
  /// S1/S2's task-decision coordinator: one task for both cameras, and their views.
  Plan PlanCoupled(const FilterState& joint, const Instant& next, const Plan& current);
  /// S4: every task's bid, for each of the scenario's cameras (localization and each of
  /// `estimator`'s object trackers), each planned from that task's own last bid, and the cameras
  /// assigned to them, with hysteresis against the last call's assignment.
  Plan PlanAssigned(const Estimator& estimator, const Instant& next);

  /// Whichever of the above the strategy uses, from an estimator in this process.
  Plan PlanFor(const Estimator& estimator, const Instant& next, const Plan& current);

 private:
  Scenario scenario_;
  Strategy strategy_;
  PerCamera<StereoIntrinsics> cameras_;
  /// LocalizationReach: the sl planner and the coordinator plan over the active
  /// block of this reach (active_set.hpp)
  double localization_reach_;
  NearestObjectSelector selector_;
  int decisions_ = 0;
  std::vector<int> assignment_;  ///< S4: the last instant's task of each camera
  std::vector<PerCamera<ViewDirection>> bid_directions_;  ///< S4: each task's last bid
};

}  // namespace viewplan::core
