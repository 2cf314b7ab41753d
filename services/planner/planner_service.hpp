// A planner process: one view-direction planner of the strategy.
// Registered as a service of its kind (service_registry.hpp) by planner_service.cpp.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "viewplan/core/roles.hpp"
#include "viewplan/core/run_record.hpp"
#include "viewplan/core/view_planner.hpp"
#include "viewplan/services/ros_outputs.hpp"
#include "viewplan/services/run_settings.hpp"
#include "viewplan/services/sample_checks.hpp"
#include "viewplan/services/service.hpp"
#include "viewplan/services/wire_convert.hpp"
#include "viewplan/transport/transport.hpp"

namespace viewplan::services {

/// What a planner process does: S3's sl planner (wide camera), S3's ot planner (tele
/// camera), or the S1/S2 task-decision coordinator (both cameras).
enum class PlannerTask { kSelfLocalization, kObjectTracking, kDecide };
PlannerTask ParsePlannerTask(const std::string& name);  // "sl", "ot", "decide"
const char* PlannerTaskName(PlannerTask task);

class PlannerService final : public Service {
 public:
  PlannerService(transport::Participant& participant, const RunSettings& settings,
                 PlannerTask task);
  /// Real time: plans from the newest estimate that came since the last round (a backlog,
  /// after a restart of its own or of the estimator's, is skipped).
  void Poll(std::chrono::steady_clock::time_point now) override;
  bool Finished() const override;
  std::optional<std::string> WaitingFor() const override;
  int last_instant() const override { return next_estimate_ - 1; }

 private:
  void OnEstimate(const msg::Estimate& estimate);
  /// Plans from the estimate that comes next in the run (the prior, then instant 0, ...).
  void PlanFrom(const msg::Estimate& estimate);

  RunSettings settings_;
  SampleChecks checks_;  // of every sample it takes in
  PlannerTask task_;
  core::ViewPlanner planner_;
  std::vector<core::Instant> schedule_;
  core::Plan current_;
  int next_estimate_ = -1;  // -1: the prior
  /// Estimates that came before the one they follow (a reader that matched late gets the
  /// writer's history, and the vendor may hand over newer samples first).
  std::map<int, msg::Estimate> early_estimates_;
  std::optional<msg::Estimate> newest_;  // real time: the one to plan from next
  /// The cameras it commands: sl the wide, ot the tele, decide both.
  core::PerCamera<std::optional<transport::Writer<msg::ViewCommand>>> command_writers_;
  std::string estimate_topic_;
  transport::Reader<msg::Estimate> estimate_reader_;
};

}  // namespace viewplan::services
