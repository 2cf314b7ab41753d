// The assignment process of strategy S4 (issue 20): which task each camera serves.
// Registered as a service of its kind (service_registry.hpp) by assigner_service.cpp.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "viewplan/core/roles.hpp"
#include "viewplan/services/run_settings.hpp"
#include "viewplan/services/sample_checks.hpp"
#include "viewplan/services/service.hpp"
#include "viewplan/services/wire_convert.hpp"
#include "viewplan/transport/transport.hpp"

namespace viewplan::services {

/// Waits for the bid of every task (localization, and each moving object's tracking) for
/// an instant, then assigns the cameras (core::AssignCameras, against its last instant's
/// assignment) and sends each camera its task's direction. It reads nothing but the bids
/// (and, in real time, the world's ticks, for the deadline): no filter, no estimate.
///
/// Real time: the assignment of instant k is due 0.6 of a period after the tick of k - 1
/// came (the world sends k's truth a period after it), or once a later tick came when that
/// one was lost; instant 0's when its own tick comes. (With every bid held up past it, on
/// plaza_3_cameras at 100 Hz, 0.9 left 42-49 of 71 instants' commands late at the
/// cameras, 0.6 18-21, 12 of them the start's, as without faults; without faults both
/// counted 10-17 late bids in 2 100 instants.)
/// At its deadline a task whose bid for k has not come counts a late bid and is assigned
/// from its last bid, the newest it has sent (its directions and gains as it predicted them
/// for another instant: a planner that fell behind skips to the newest estimate); the
/// commands say which tasks were late (ViewCommand.late_tasks). No instant is due before
/// every task has bid once: a task that never bid has nothing to be assigned from.
class AssignerService final : public Service {
 public:
  AssignerService(transport::Participant& participant, const RunSettings& settings);
  bool Finished() const override;
  std::optional<std::string> WaitingFor() const override;
  int last_instant() const override { return next_instant_ - 1; }
  std::optional<std::chrono::steady_clock::time_point> NextDue() const override;
  void Poll(std::chrono::steady_clock::time_point now) override;

 private:
  void OnBid(const msg::TaskBid& bid);
  void OnTick(const msg::Tick& tick);
  /// The index of the bid's task in `tasks_`, or nothing for a task not of this run.
  std::optional<std::size_t> TaskOf(const msg::TaskBid& bid) const;
  /// Assigns every instant whose bids are all in, in order.
  void AssignPending();
  /// Real time, at the deadline of next_instant_: assigns it with the bids it has, each late
  /// task's from its last bid.
  void AssignDue();
  /// `late_tasks`: bit t set when task t's bid is its last, not this instant's.
  void Assign(const std::vector<std::optional<msg::TaskBid>>& bids, std::uint32_t late_tasks = 0);

  RunSettings settings_;
  SampleChecks checks_;  // of every sample it takes in
  /// The tasks in the order core::ViewPlanner::PlanAssigned bids them: localization (no
  /// object), then the moving objects in the scenario's order.
  std::vector<std::optional<std::uint32_t>> tasks_;
  int instants_ = 0;
  int next_instant_ = 0;
  std::map<std::uint32_t, std::vector<std::optional<msg::TaskBid>>> bids_;  // by instant
  std::vector<int> previous_;                           // the last instant's task of each camera
  std::vector<std::optional<msg::TaskBid>> last_bids_;  // each task's newest bid
  std::uint64_t late_bids_ = 0;                         // of every task, so far
  std::map<std::uint32_t, std::chrono::steady_clock::time_point> ticks_;  // when each came
  core::PerCamera<transport::Writer<msg::ViewCommand>> command_writers_;
  transport::Reader<msg::TaskBid> bid_reader_;
  std::optional<transport::Reader<msg::Tick>> tick_reader_;  // real time
};

}  // namespace viewplan::services
