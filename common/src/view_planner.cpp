#include "viewplan/core/view_planner.hpp"

#include "viewplan/core/active_set.hpp"
#include "viewplan/core/task_bids.hpp"
#include "viewplan/core/task_problems.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <stdexcept>

namespace viewplan::core {

ViewPlanner::ViewPlanner(const Scenario& scenario, Strategy strategy)
    : scenario_(scenario),
      strategy_(strategy),
      cameras_(CameraIntrinsics(scenario)),
      localization_reach_(LocalizationReach(cameras_, strategy, scenario.walk)),
      selector_(scenario.nearest_object_hysteresis) {
  if (const auto refusal = StrategyRefusal(scenario, strategy)) {
    throw std::invalid_argument(*refusal);
  }
}

namespace {

CameraPlan CameraPlanOf(const PlanResult& result) {
  return {result.direction, result.information_before, result.gain, std::nullopt,
          result.covariance_updates};
}

}  // namespace

CameraPlan ViewPlanner::PlanSelfLocalization(const FilterState& localization, const Instant& next,
                                             const ViewDirection& current) const {
  FilterState predicted = ActiveBlockOf(localization, scenario_.walk, localization_reach_);
  PredictState(predicted, scenario_, next);
  PlanningProblem sl = SelfLocalizationProblem(predicted, scenario_.walk);
  sl.camera = &cameras_[kWideCamera];
  return CameraPlanOf(PlanView(sl, CameraGrid(scenario_, kWideCamera), current));
}

CameraPlan ViewPlanner::PlanObjectTracking(const FilterState& tracker, const RobotPrior& robot,
                                           const Instant& next, const ViewDirection& current) {
  FilterState predicted = tracker;
  PredictState(predicted, scenario_, next);
  const RobotPrior predicted_robot = PredictRobot(robot, scenario_, next);
  const std::optional<std::uint32_t> target = selector_.Select(
      predicted,
      HeadInWorld(scenario_.walk, predicted_robot.X_WF, predicted_robot.support).head<2>());
  if (!target) return {current, 0.0, 0.0, std::nullopt, 0};
  PlanningProblem ot = ObjectTrackingProblem(predicted, scenario_.walk, *target, predicted_robot);
  ot.camera = &cameras_[kTeleCamera];
  CameraPlan plan = CameraPlanOf(PlanView(ot, CameraGrid(scenario_, kTeleCamera), current));
  plan.target = target;
  return plan;
}

Plan ViewPlanner::PlanCoupled(const FilterState& joint, const Instant& next, const Plan& current) {
  FilterState predicted = ActiveBlockOf(joint, scenario_.walk, localization_reach_);
  PredictState(predicted, scenario_, next);
  const WalkConfig& walk = scenario_.walk;
  const PlanningProblem sl = SelfLocalizationProblem(predicted, walk);

  Plan plan(cameras_.size());
  plan.target = selector_.Select(predicted,
                                 HeadInWorld(walk, predicted.robot(), predicted.support).head<2>());
  std::optional<PlanningProblem> ot;
  if (plan.target) ot = ObjectTrackingProblem(predicted, walk, *plan.target, std::nullopt);
  const StereoIntrinsics& wide_camera = cameras_[kWideCamera];
  const StereoIntrinsics& tele_camera = cameras_[kTeleCamera];
  const ViewDirection& current_wide = current.directions[kWideCamera];
  const ViewDirection& current_tele = current.directions[kTeleCamera];
  // S1's coupled cameras turn as the wide one does, within its limits.
  const auto plan_with = [&](PlanningProblem problem, CameraIndex camera, bool coupled,
                             const ViewDirection& from) {
    problem.camera = &cameras_[camera];
    problem.coupled_camera = coupled ? &tele_camera : nullptr;
    const PlanResult result = PlanView(problem, CameraGrid(scenario_, camera), from);
    plan.filter_updates += result.covariance_updates;
    return result;
  };
  // One task for both cameras, by the task-decision policy.
  const auto decide = [&](double sl_relative, double ot_relative) {
    if (!ot) return Task::kSelfLocalization;
    if (scenario_.task_policy == TaskPolicy::kAlternate) {
      return decisions_ % 2 == 0 ? Task::kSelfLocalization : Task::kObjectTracking;
    }
    return ot_relative > sl_relative ? Task::kObjectTracking : Task::kSelfLocalization;
  };
  if (TraitsOf(strategy_).rigid_cameras) {
    // Rigidly coupled: one direction, planned with both cameras' measurements.
    const PlanResult for_sl = plan_with(sl, kWideCamera, true, current_wide);
    std::optional<PlanResult> for_ot;
    if (ot) for_ot = plan_with(*ot, kWideCamera, true, current_wide);
    plan.sl_gain = for_sl.gain;
    plan.ot_gain = for_ot ? for_ot->gain : 0.0;
    plan.task = decide(RelativeGain(for_sl), for_ot ? RelativeGain(*for_ot) : 0.0);
    plan.directions[kWideCamera] =
        plan.task == Task::kObjectTracking ? for_ot->direction : for_sl.direction;
    plan.directions[kTeleCamera] = plan.directions[kWideCamera];
  } else {
    // S2: each camera plans its own direction for the task of the instant.
    // `wide_follows_tele`: the ablation of S2ObjectViews::kBothOnObject, the gain of the
    // views it takes.
    const auto both_for = [&](const PlanningProblem& problem, bool wide_follows_tele) {
      const PlanResult tele = plan_with(problem, kTeleCamera, false, current_tele);
      const ViewDirection wide =
          wide_follows_tele ? tele.direction
                            : plan_with(problem, kWideCamera, false, current_wide).direction;
      const double after =
          MeasureAfterViews(problem, {{&wide_camera, wide}, {&tele_camera, tele.direction}},
                            scenario_.grid.visibility_margin_deg);
      const double before = tele.information_before;
      return std::tuple{wide, tele.direction, before - after,
                        before > 0.0 ? (before - after) / before : 0.0};
    };
    const auto [sl_wide, sl_tele, sl_gain, sl_relative] = both_for(sl, false);
    plan.sl_gain = sl_gain;
    ViewDirection ot_wide, ot_tele;
    double ot_relative = 0.0;
    if (ot) {
      std::tie(ot_wide, ot_tele, plan.ot_gain, ot_relative) =
          both_for(*ot, scenario_.s2_object_views == S2ObjectViews::kBothOnObject);
    }
    plan.task = decide(sl_relative, ot_relative);
    const bool tracking = plan.task == Task::kObjectTracking;
    plan.directions[kWideCamera] = tracking ? ot_wide : sl_wide;
    plan.directions[kTeleCamera] = tracking ? ot_tele : sl_tele;
  }
  ++decisions_;
  return plan;
}

Plan ViewPlanner::PlanAssigned(const Estimator& estimator, const Instant& next) {
  // Each task plans from its own last bid (task_bids.hpp): its planner knows nothing else.
  const std::size_t tasks = 1 + estimator.object_trackers().size();
  if (bid_directions_.size() != tasks) {
    bid_directions_.assign(tasks, PerCamera<ViewDirection>(cameras_.size()));
  }
  std::vector<TaskBid> bids{BidForSelfLocalization(scenario_, cameras_, estimator.localization(),
                                                   next, bid_directions_[0])};
  for (std::size_t t = 1; t < tasks; ++t) {
    bids.push_back(BidForObject(scenario_, cameras_, estimator.object_trackers()[t - 1],
                                estimator.robot(), next, bid_directions_[t]));
  }
  for (std::size_t t = 0; t < tasks; ++t) bid_directions_[t] = bids[t].directions;
  const CameraAssignment assigned = AssignCameras(bids, assignment_, scenario_);
  assignment_ = assigned.task_of_camera;
  Plan plan;
  plan.directions = assigned.directions;
  plan.duties = assigned.duties;
  for (const TaskBid& bid : bids) plan.filter_updates += bid.filter_updates;
  return plan;
}

PerCamera<CameraDuty> DutiesOf(const Plan& plan) {
  if (plan.duties) return *plan.duties;
  PerCamera<CameraDuty> duties(plan.directions.size());
  if (plan.task) {
    const CameraDuty both{*plan.task,
                          *plan.task == Task::kObjectTracking ? plan.target : std::nullopt};
    duties[kWideCamera] = both;
    duties[kTeleCamera] = both;
  } else {
    duties[kTeleCamera] = {Task::kObjectTracking, plan.target};
  }
  return duties;
}

Plan ViewPlanner::PlanFor(const Estimator& estimator, const Instant& next, const Plan& current) {
  const Planning planning = TraitsOf(strategy_).planning;
  if (planning == Planning::kAssigned) return PlanAssigned(estimator, next);
  if (planning == Planning::kCoupled) return PlanCoupled(estimator.localization(), next, current);
  // Each planner alone, with its own criterion (eqs. 2 and 4).
  const CameraPlan wide =
      PlanSelfLocalization(estimator.localization(), next, current.directions[kWideCamera]);
  const CameraPlan tele = PlanObjectTracking(*estimator.tracker(), estimator.robot(), next,
                                             current.directions[kTeleCamera]);
  Plan plan(cameras_.size());
  plan.directions[kWideCamera] = wide.direction;
  plan.sl_gain = wide.gain;
  plan.directions[kTeleCamera] = tele.direction;
  plan.ot_gain = tele.gain;
  plan.target = tele.target;
  plan.filter_updates = wide.filter_updates + tele.filter_updates;
  return plan;
}

}  // namespace viewplan::core
