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
/// camera), or the S1/S2 task-decision coordinator (both cameras). Under S4 the sl planner
/// and one ot planner per moving object bid for the cameras instead (core/task_bids.hpp),
/// and the assignment process commands them.
enum class PlannerTask { kSelfLocalization, kObjectTracking, kDecide };
PlannerTask ParsePlannerTask(const std::string& name);  // "sl", "ot", "decide"
const char* PlannerTaskName(PlannerTask task);

/// A planner instance: "sl", "ot", "decide", or S4's "object_<id>" (ot of that object).
struct PlannerInstance {
  PlannerTask task = PlannerTask::kSelfLocalization;
  std::optional<std::uint32_t> object;
};
PlannerInstance ParsePlannerInstance(const std::string& name);

class PlannerService final : public Service {
 public:
  PlannerService(transport::Participant& participant, const RunSettings& settings, PlannerTask task,
                 std::optional<std::uint32_t> object = std::nullopt);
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
  /// S4: the task's bid for `instant`, from the estimate before it.
  void BidFrom(const msg::Estimate& estimate, const core::Instant& instant);

  RunSettings settings_;
  SampleChecks checks_;  // of every sample it takes in
  PlannerTask task_;
  std::optional<std::uint32_t> object_;  // S4's ot planners: the object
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
  /// S4: the cameras, the directions of its last bid, and where it bids.
  core::PerCamera<core::StereoIntrinsics> cameras_;
  core::PerCamera<core::ViewDirection> last_bid_;
  std::optional<transport::Writer<msg::TaskBid>> bid_writer_;
  std::string estimate_topic_;
  transport::Reader<msg::Estimate> estimate_reader_;
};

}  // namespace viewplan::services
