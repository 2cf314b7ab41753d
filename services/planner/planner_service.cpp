#include "planner_service.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>

#include "viewplan/services/service_registry.hpp"
#include "viewplan/services/topics.hpp"

namespace viewplan::services {

PlannerTask ParsePlannerTask(const std::string& name) {
  if (name == "sl") return PlannerTask::kSelfLocalization;
  if (name == "ot") return PlannerTask::kObjectTracking;
  if (name == "decide") return PlannerTask::kDecide;
  throw std::invalid_argument("unknown planner task '" + name + "' (sl, ot or decide)");
}

const char* PlannerTaskName(PlannerTask task) {
  switch (task) {
    case PlannerTask::kSelfLocalization:
      return "sl";
    case PlannerTask::kObjectTracking:
      return "ot";
    case PlannerTask::kDecide:
      return "decide";
  }
  return "?";
}

PlannerInstance ParsePlannerInstance(const std::string& name) {
  static const std::string kObject = "object_";
  if (name.rfind(kObject, 0) != 0) return {ParsePlannerTask(name), std::nullopt};
  const std::string id = name.substr(kObject.size());
  if (id.empty() || id.size() > 9 || id.find_first_not_of("0123456789") != std::string::npos) {
    throw std::invalid_argument("planner task '" + name + "': want object_<id>, an object's id");
  }
  return {PlannerTask::kObjectTracking, static_cast<std::uint32_t>(std::stoul(id))};
}

namespace {

void CheckStrategy(PlannerTask task, std::optional<std::uint32_t> object,
                   const RunSettings& settings) {
  const core::Strategy strategy = settings.strategy;
  const core::StrategyTraits& traits = core::TraitsOf(strategy);
  const bool decoupled = traits.decoupled();
  // S4's object planners are one per object (object_<id>), S3's one of them all (ot).
  const bool s4_object = traits.object_filters == core::ObjectFilters::kOnePerObject &&
                         task == PlannerTask::kObjectTracking;
  if (decoupled == (task == PlannerTask::kDecide) || s4_object != object.has_value()) {
    throw std::invalid_argument(
        std::string("planner task '") +
        (object ? ObjectPlannerName(*object) : PlannerTaskName(task)) +
        "' is not part of strategy " + core::StrategyName(strategy) +
        " (S3 has the sl and ot planners; S1/S2 the 'decide' coordinator; S4 sl and "
        "object_<id> for each moving object)");
  }
  if (!object) return;
  const std::vector<std::uint32_t> moving = core::MovingObjects(settings.scenario);
  if (std::find(moving.begin(), moving.end(), *object) != moving.end()) return;
  throw std::invalid_argument("planner task '" + ObjectPlannerName(*object) +
                              "': the scenario has no moving object " + std::to_string(*object));
}

const char* EstimateTopicOf(PlannerTask task) {
  switch (task) {
    case PlannerTask::kSelfLocalization:
      return topics::kLocalizationEstimate;
    case PlannerTask::kObjectTracking:
      return topics::kTrackerEstimate;
    case PlannerTask::kDecide:
      return topics::kCoupledEstimate;
  }
  return "";
}

std::uint8_t FilterOf(PlannerTask task) {
  switch (task) {
    case PlannerTask::kSelfLocalization:
      return msg::Estimate_Constants::FILTER_LOCALIZATION;
    case PlannerTask::kObjectTracking:
      return msg::Estimate_Constants::FILTER_TRACKER;
    case PlannerTask::kDecide:
      return msg::Estimate_Constants::FILTER_COUPLED;
  }
  return msg::Estimate_Constants::FILTER_COUPLED;
}

std::vector<std::string> PartitionsOf(PlannerTask task) {
  switch (task) {
    case PlannerTask::kSelfLocalization:
      return {topics::kSelfLocalizationPartition};
    case PlannerTask::kObjectTracking:
      return {topics::kObjectTrackingPartition};
    case PlannerTask::kDecide:
      return {};
  }
  return {};
}

}  // namespace

PlannerService::PlannerService(transport::Participant& participant, const RunSettings& settings,
                               PlannerTask task, std::optional<std::uint32_t> object)
    : settings_(settings),
      checks_(settings),
      task_((CheckStrategy(task, object, settings), task)),
      object_(object),
      planner_(settings.scenario, settings.strategy),
      schedule_(core::Schedule(settings.scenario.walk)),
      current_(settings.scenario.cameras.size()),
      command_writers_(settings.scenario.cameras.size()),
      cameras_(core::CameraIntrinsics(settings.scenario)),
      last_bid_(settings.scenario.cameras.size()),
      estimate_topic_(EstimateTopicOf(task)),
      estimate_reader_(participant.CreateReader<msg::Estimate>(
          estimate_topic_, topics::LockstepQos(PartitionsOf(task)),
          [this](const msg::Estimate& estimate) { OnEstimate(estimate); })) {
  if (core::TraitsOf(settings.strategy).planning == core::Planning::kAssigned) {
    bid_writer_.emplace(
        participant.CreateWriter<msg::TaskBid>(topics::kTaskBids, topics::LockstepQos()));
    return;  // the assignment commands the cameras
  }
  for (const core::CameraIndex camera : {core::kWideCamera, core::kTeleCamera}) {
    const bool commands = camera == core::kWideCamera ? task != PlannerTask::kObjectTracking
                                                      : task != PlannerTask::kSelfLocalization;
    if (commands) {
      command_writers_[camera].emplace(participant.CreateWriter<msg::ViewCommand>(
          topics::CameraCommand(core::CameraName(settings.scenario, camera)),
          topics::LockstepQos()));
    }
  }
}

void PlannerService::OnEstimate(const msg::Estimate& estimate) {
  // The prior first, then the estimate after each instant, in order.
  const int index = estimate.prior ? -1 : static_cast<int>(estimate.instant);
  if (!estimate.prior) RecordReceived(TimingEvent::kEstimate, estimate);
  if (!Accept(estimate_topic_, checks_.Estimate(estimate, FilterOf(task_)))) return;
  if (settings_.mode == Mode::kRealtime) {
    // Only the newest counts; an older one (a restarted estimator's backlog) is dropped.
    const auto newest = [](const msg::Estimate& e) {
      return e.prior ? -1 : static_cast<int>(e.instant);
    };
    if (index >= next_estimate_ && (!newest_ || index > newest(*newest_))) newest_ = estimate;
    return;
  }
  if (index < next_estimate_ || early_estimates_.count(index) > 0) {
    Accept(estimate_topic_,
           "a second estimate of " +
               (estimate.prior ? std::string("the prior") : "instant " + std::to_string(index)) +
               " (the first is kept)");
    return;
  }
  if (index > next_estimate_) {
    early_estimates_.emplace(index, estimate);
    return;
  }
  PlanFrom(estimate);
  for (auto next = early_estimates_.find(next_estimate_); next != early_estimates_.end();
       next = early_estimates_.find(next_estimate_)) {
    const msg::Estimate early = std::move(next->second);
    early_estimates_.erase(next);
    PlanFrom(early);
  }
}

void PlannerService::PlanFrom(const msg::Estimate& estimate) {
  const int index = estimate.prior ? -1 : static_cast<int>(estimate.instant);
  const core::FilterState state = FromEstimate(estimate);
  ++next_estimate_;
  const auto next = static_cast<std::size_t>(index + 1);
  if (next >= schedule_.size()) return;  // the run is over: nothing left to plan
  core::Instant instant = schedule_[next];
  instant.control = NextControlOf(estimate);  // the world's command (walk.follow_route)

  const auto started = std::chrono::steady_clock::now();
  const auto elapsed = [&started] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };
  if (bid_writer_) {
    BidFrom(estimate, instant);
    return;
  }
  const auto stamp = StampFor(settings_, instant.index);
  const auto send = [&](core::CameraIndex camera, msg::ViewCommand command) {
    command.header.stamp = stamp;
    command_writers_[camera]->Write(command);
  };
  const core::Scenario& scenario = settings_.scenario;
  core::ViewDirection& current_wide = current_.directions[core::kWideCamera];
  core::ViewDirection& current_tele = current_.directions[core::kTeleCamera];
  switch (task_) {
    case PlannerTask::kSelfLocalization: {
      const core::CameraPlan plan = planner_.PlanSelfLocalization(state, instant, current_wide);
      current_wide = plan.direction;
      send(core::kWideCamera, ToCommand(scenario, core::kWideCamera, instant.index, plan.direction,
                                        std::nullopt, std::nullopt, plan.information_before,
                                        plan.gain, plan.filter_updates, elapsed()));
      break;
    }
    case PlannerTask::kObjectTracking: {
      const core::CameraPlan plan =
          planner_.PlanObjectTracking(state, RobotOf(estimate), instant, current_tele);
      current_tele = plan.direction;
      send(core::kTeleCamera, ToCommand(scenario, core::kTeleCamera, instant.index, plan.direction,
                                        std::nullopt, plan.target, plan.information_before,
                                        plan.gain, plan.filter_updates, elapsed()));
      break;
    }
    case PlannerTask::kDecide: {
      const core::Plan plan = planner_.PlanCoupled(state, instant, current_);
      current_ = plan;
      const double time = elapsed();
      const bool tracking = plan.task == core::Task::kObjectTracking;
      const double gain = tracking ? plan.ot_gain : plan.sl_gain;
      // Both commands carry the one decision's cost (the recorder counts it once).
      for (const core::CameraIndex camera : plan.directions.cameras()) {
        send(camera, ToCommand(scenario, camera, instant.index, plan.directions[camera], plan.task,
                               plan.target, 0.0, gain, plan.filter_updates, time));
      }
      break;
    }
  }
  timing_.Computed(static_cast<std::uint32_t>(instant.index), elapsed());
}

void PlannerService::BidFrom(const msg::Estimate& estimate, const core::Instant& instant) {
  const auto started = std::chrono::steady_clock::now();
  const core::FilterState state = FromEstimate(estimate);
  // As core::ViewPlanner::PlanAssigned: each task from its own last bid.
  const core::TaskBid bid =
      object_
          ? core::BidForObject(settings_.scenario, cameras_, core::TrackerOf(state, *object_),
                               RobotOf(estimate), instant, last_bid_)
          : core::BidForSelfLocalization(settings_.scenario, cameras_, state, instant, last_bid_);
  last_bid_ = bid.directions;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  msg::TaskBid wire = ToBid(settings_.scenario, bid, instant.index, elapsed);
  wire.header.stamp = StampFor(settings_, instant.index);
  bid_writer_->Write(wire);
  timing_.Computed(static_cast<std::uint32_t>(instant.index), elapsed);
}

void PlannerService::Poll(std::chrono::steady_clock::time_point /*now*/) {
  if (!newest_) return;
  const msg::Estimate estimate = std::move(*newest_);
  newest_.reset();
  next_estimate_ = estimate.prior ? -1 : static_cast<int>(estimate.instant);  // skips the gap
  PlanFrom(estimate);
}

bool PlannerService::Finished() const {
  return next_estimate_ == static_cast<int>(schedule_.size());
}

std::optional<std::string> PlannerService::WaitingFor() const {
  if (Finished()) return std::nullopt;
  const std::string which =
      next_estimate_ < 0 ? std::string("the prior") : "instant " + std::to_string(next_estimate_);
  return estimate_topic_ + " of " + which + " (from estimator)";
}

namespace {

std::unique_ptr<Service> MakePlanner(const ServiceContext& context) {
  const PlannerInstance instance = ParsePlannerInstance(context.instance);
  return std::make_unique<PlannerService>(context.participant, context.settings, instance.task,
                                          instance.object);
}

// The planners of the strategy's planning: sl and ot (S3); the task-decision coordinator
// (S1/S2); sl and one "object_<id>" per moving object (S4, whose assignment is the
// assigner's).
std::vector<ServiceSpec> PlannerRoster(core::Strategy strategy, const core::Scenario& scenario) {
  const auto planner = [](const std::string& task) -> ServiceSpec {
    return {"planner/" + task, "viewplan_planner", {"--task", task}};
  };
  switch (core::TraitsOf(strategy).planning) {
    case core::Planning::kPerCamera:
      return {planner("sl"), planner("ot")};
    case core::Planning::kAssigned: {
      std::vector<ServiceSpec> planners = {planner("sl")};
      for (const std::uint32_t object : core::MovingObjects(scenario)) {
        planners.push_back(planner(ObjectPlannerName(object)));
      }
      return planners;
    }
    case core::Planning::kCoupled:
      break;
  }
  return {planner("decide")};
}

// Runs when the executable that links this file starts (service_registry.hpp).
const ServiceRegistration kRegistration{"planner",
                                        {"sl", "ot", "decide", "object_<id>"},
                                        MakePlanner,
                                        RunStage::kPlanning,
                                        PlannerRoster};

}  // namespace

}  // namespace viewplan::services
