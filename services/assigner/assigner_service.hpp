// The assignment process of strategy S4 (issue 20): which task each camera serves.
// Registered as a service of its kind (service_registry.hpp) by assigner_service.cpp.
#pragma once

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
/// assignment) and sends each camera its task's direction. It reads nothing but the bids:
/// no filter, no estimate. Lockstep only (a bid that never comes holds it back).
class AssignerService final : public Service {
 public:
  AssignerService(transport::Participant& participant, const RunSettings& settings);
  bool Finished() const override;
  std::optional<std::string> WaitingFor() const override;
  int last_instant() const override { return next_instant_ - 1; }

 private:
  void OnBid(const msg::TaskBid& bid);
  /// The index of the bid's task in `tasks_`, or nothing for a task not of this run.
  std::optional<std::size_t> TaskOf(const msg::TaskBid& bid) const;
  /// Assigns every instant whose bids are all in, in order.
  void AssignPending();
  void Assign(const std::vector<std::optional<msg::TaskBid>>& bids);

  RunSettings settings_;
  SampleChecks checks_;  // of every sample it takes in
  /// The tasks in the order core::ViewPlanner::PlanAssigned bids them: localization (no
  /// object), then the moving objects in the scenario's order.
  std::vector<std::optional<std::uint32_t>> tasks_;
  int instants_ = 0;
  int next_instant_ = 0;
  std::map<std::uint32_t, std::vector<std::optional<msg::TaskBid>>> bids_;  // by instant
  std::vector<int> previous_;  // the last instant's task of each camera
  core::PerCamera<transport::Writer<msg::ViewCommand>> command_writers_;
  transport::Reader<msg::TaskBid> bid_reader_;
};

}  // namespace viewplan::services
