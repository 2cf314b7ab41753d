#include "assigner_service.hpp"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <stdexcept>
#include <string>

#include "assigner_checkpoint.hpp"
#include "viewplan/core/task_bids.hpp"
#include "viewplan/services/service_registry.hpp"
#include "viewplan/services/topics.hpp"

namespace viewplan::services {

namespace {

std::vector<std::optional<std::uint32_t>> TasksOf(const core::Scenario& scenario) {
  std::vector<std::optional<std::uint32_t>> tasks{std::nullopt};
  for (const std::uint32_t object : core::MovingObjects(scenario)) tasks.push_back(object);
  return tasks;
}

std::string TaskName(const std::optional<std::uint32_t>& object) {
  return object ? ObjectPlannerName(*object) : std::string("sl");
}

}  // namespace

AssignerService::AssignerService(transport::Participant& participant, const RunSettings& settings)
    : settings_(settings),
      checks_(settings),
      tasks_(TasksOf(settings.scenario)),
      instants_(static_cast<int>(core::Schedule(settings.scenario.walk).size())),
      command_writers_(core::PerCamera<transport::Writer<msg::ViewCommand>>::Made(
          settings.scenario.cameras.size(),
          [&](core::CameraIndex camera) {
            return participant.CreateWriter<msg::ViewCommand>(
                topics::CameraCommand(core::CameraName(settings.scenario, camera)),
                topics::LockstepQos());
          })),
      bid_reader_(
          participant.CreateReader<msg::TaskBid>(topics::kTaskBids, topics::LockstepQos(),
                                                 [this](const msg::TaskBid& bid) { OnBid(bid); })) {
  if (core::TraitsOf(settings.strategy).planning != core::Planning::kAssigned) {
    throw std::invalid_argument(std::string("the assigner is S4's; this run is ") +
                                core::StrategyName(settings.strategy));
  }
  last_bids_.resize(tasks_.size());
  if (!settings.checkpoint_path.empty()) {
    if (const auto checkpoint = ReadAssignerCheckpoint(settings.checkpoint_path, settings)) {
      // Started again: on from the last assignment its last life sent.
      next_instant_ = checkpoint->instant + 1;
      previous_ = checkpoint->task_of_camera;
      std::cerr << "assigner: resumed from " << settings.checkpoint_path << " after instant "
                << checkpoint->instant << "\n";
    }
  }
  if (settings.mode == Mode::kRealtime) {
    tick_reader_.emplace(participant.CreateReader<msg::Tick>(
        topics::kTick, topics::LockstepQos(), [this](const msg::Tick& tick) { OnTick(tick); }));
  }
}

void AssignerService::OnTick(const msg::Tick& tick) {
  if (!Accept(topics::kTick, checks_.Tick(tick))) return;
  ticks_.try_emplace(tick.instant, std::chrono::steady_clock::now());
  // Only the tick before the next instant to assign is of use, and those after it.
  ticks_.erase(ticks_.begin(),
               ticks_.lower_bound(static_cast<std::uint32_t>(std::max(0, next_instant_ - 1))));
}

std::optional<std::chrono::steady_clock::time_point> AssignerService::NextDue() const {
  if (settings_.mode != Mode::kRealtime || Finished()) return std::nullopt;
  for (const auto& last : last_bids_) {
    if (!last) return std::nullopt;  // a task that never bid has nothing to be assigned from
  }
  if (next_instant_ == 0) {  // no tick before it: due when its own comes
    const auto first = ticks_.lower_bound(0);
    if (first == ticks_.end()) return std::nullopt;
    return first->second;
  }
  const auto before = static_cast<std::uint32_t>(next_instant_ - 1);
  const auto tick = ticks_.find(before);
  if (tick != ticks_.end()) {
    const std::chrono::duration<double> period(0.6 / settings_.rate_hz);
    return tick->second + std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
  }
  // Lost from the history: due since a later one came; not yet come: not due.
  const auto later = ticks_.upper_bound(before);
  if (later != ticks_.end()) return later->second;
  return std::nullopt;
}

void AssignerService::Poll(std::chrono::steady_clock::time_point now) {
  for (auto due = NextDue(); due && now >= *due; due = NextDue()) {
    AssignDue();
    AssignPending();  // the instants after it whose bids are all in
  }
}

std::optional<std::size_t> AssignerService::TaskOf(const msg::TaskBid& bid) const {
  for (std::size_t t = 0; t < tasks_.size(); ++t) {
    const bool same = bid.has_object ? tasks_[t] && *tasks_[t] == bid.object_id : !tasks_[t];
    if (same) return t;
  }
  return std::nullopt;
}

void AssignerService::OnBid(const msg::TaskBid& bid) {
  RecordReceived(TimingEvent::kBid, bid);
  if (!Accept(topics::kTaskBids, checks_.Bid(bid))) return;
  const std::optional<std::size_t> task = TaskOf(bid);
  if (!task) {
    Accept(topics::kTaskBids, "a bid for object " + std::to_string(bid.object_id) +
                                  ", not a moving object of the scenario");
    return;
  }
  // The task's newest word, what a late bid of it is assigned from (real time).
  std::optional<msg::TaskBid>& last = last_bids_[*task];
  if (!last || last->instant < bid.instant) last = bid;
  const auto pending = bids_.find(bid.instant);
  const bool late = static_cast<int>(bid.instant) < next_instant_;
  if (late || (pending != bids_.end() && pending->second[*task])) {
    if (settings_.mode == Mode::kRealtime) return;  // its instant was assigned without it
    Accept(topics::kTaskBids, "a second bid of " + TaskName(tasks_[*task]) + " for instant " +
                                  std::to_string(bid.instant) + " (the first is kept)");
    return;
  }
  auto& of_instant = bids_[bid.instant];
  of_instant.resize(tasks_.size());  // empty when new
  of_instant[*task] = bid;
  AssignPending();
}

void AssignerService::AssignPending() {
  while (next_instant_ < instants_) {
    const auto found = bids_.find(static_cast<std::uint32_t>(next_instant_));
    if (found == bids_.end()) return;
    for (const auto& bid : found->second) {
      if (!bid) return;
    }
    Assign(found->second);
    bids_.erase(found);
    ++next_instant_;
  }
}

void AssignerService::AssignDue() {
  std::vector<std::optional<msg::TaskBid>> bids(tasks_.size());
  const auto found = bids_.find(static_cast<std::uint32_t>(next_instant_));
  std::uint32_t late_tasks = 0;
  for (std::size_t t = 0; t < tasks_.size(); ++t) {
    if (found != bids_.end() && found->second[t]) {
      bids[t] = found->second[t];
      continue;
    }
    bids[t] = last_bids_[t];  // there is one: NextDue waits for every task's first bid
    if (t < 32) late_tasks |= 1U << t;
    if (late_bids_++ == 0) {
      std::cerr << "assigner: planner/" << TaskName(tasks_[t]) << "'s bid for instant "
                << next_instant_ << " was late at its deadline: assigned from its bid of instant "
                << bids[t]->instant << ", as is every late bid (the run's .json counts them)\n";
    }
  }
  Assign(bids, late_tasks);
  if (found != bids_.end()) bids_.erase(found);
  ++next_instant_;
}

void AssignerService::Assign(const std::vector<std::optional<msg::TaskBid>>& wire,
                             std::uint32_t late_tasks) {
  const auto started = std::chrono::steady_clock::now();
  std::vector<core::TaskBid> bids;
  int filter_updates = 0;
  double planning_time = 0.0;
  for (const auto& bid : wire) {
    bids.push_back(FromBid(settings_.scenario, *bid));  // checked in OnBid
    filter_updates += bids.back().filter_updates;
    planning_time += bid->planning_time;
  }
  const core::CameraAssignment assigned = core::AssignCameras(bids, previous_, settings_.scenario);
  previous_ = assigned.task_of_camera;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const auto stamp = StampFor(settings_, next_instant_);
  // Every command carries the instant's whole planning cost: the bids' and the assignment's
  // (the recorder counts it once, as S1/S2's coordinator's).
  for (const core::CameraIndex camera : command_writers_.cameras()) {
    const core::TaskBid& bid = bids[static_cast<std::size_t>(assigned.task_of_camera[camera])];
    msg::ViewCommand command =
        ToCommand(settings_.scenario, camera, next_instant_, assigned.directions[camera],
                  bid.duty.task, bid.duty.object, bid.information_before, assigned.gain,
                  filter_updates, planning_time + elapsed);
    command.late_tasks = late_tasks;
    command.header.stamp = stamp;
    command_writers_[camera].Write(command);
  }
  timing_.Computed(static_cast<std::uint32_t>(next_instant_), elapsed);
  if (!settings_.checkpoint_path.empty()) {
    WriteAssignerCheckpoint(settings_.checkpoint_path, settings_, {next_instant_, previous_});
  }
}

bool AssignerService::Finished() const { return next_instant_ == instants_; }

std::optional<std::string> AssignerService::WaitingFor() const {
  if (Finished()) return std::nullopt;
  const auto found = bids_.find(static_cast<std::uint32_t>(next_instant_));
  std::string missing;
  for (std::size_t t = 0; t < tasks_.size(); ++t) {
    if (found != bids_.end() && found->second[t]) continue;
    if (!missing.empty()) missing += ", ";
    missing += "planner/" + TaskName(tasks_[t]);
    if (settings_.mode == Mode::kRealtime) {  // what a deadline would assign it from
      missing += last_bids_[t]
                     ? " [newest bid: instant " + std::to_string(last_bids_[t]->instant) + "]"
                     : " [no bid yet]";
    }
  }
  return std::string(topics::kTaskBids) + " of instant " + std::to_string(next_instant_) +
         " (from " + missing + ")";
}

namespace {

std::unique_ptr<Service> MakeAssigner(const ServiceContext& context) {
  return std::make_unique<AssignerService>(context.participant, context.settings);
}

// S4's assignment of the cameras to the planners' tasks, in the runs whose cameras are assigned.
std::vector<ServiceSpec> AssignerRoster(core::Strategy strategy, const core::Scenario&) {
  if (core::TraitsOf(strategy).planning != core::Planning::kAssigned) return {};
  return {{"assigner", "viewplan_assigner", {}}};
}

// Runs when the executable that links this file starts (service_registry.hpp).
const ServiceRegistration kRegistration{
    "assigner", {}, MakeAssigner, RunStage::kAssignment, AssignerRoster};

}  // namespace

}  // namespace viewplan::services
