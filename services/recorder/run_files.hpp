// One run's three files in DIR/runs (results.hpp), written while the run goes: each
// recorded instant's rows are appended to the two CSVs at once, so that the recorder's
// memory does not grow with the run's length (a 30-minute run at 100 Hz has 180 000
// instants, about 0.75 kB of rows each).
//
// Until Finish() the CSVs have temporary names (NAME.csv.tmp.PID); Finish() renames them
// and then writes NAME.json, so a run counts as written when its .json exists. An
// unfinished RunFiles removes its temporary files when destroyed; a killed recorder
// leaves them, under names no reader takes for a run's.
#pragma once

#include <cstdint>
#include <fstream>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "instant_ranges.hpp"
#include "viewplan/core/roles.hpp"
#include "viewplan/core/run_record.hpp"
#include "viewplan/core/world.hpp"
#include "viewplan/services/run_settings.hpp"
#include "viewplan/services/stage_times.hpp"

namespace viewplan::services {

/// Real time: instants recorded without a camera's measurement or a planner's command
/// (per camera, sized by the recorder), because the service was down or late.
struct GapCounts {
  core::PerCamera<std::uint64_t> without_measurement;
  core::PerCamera<std::uint64_t> without_command;
};

/// Real time: every instant that was not a fully measured one, by cause. Not estimated:
/// the estimator predicted through it (Estimate.predicted_through: behind, or restarted,
/// by more than its topics' history), or no estimate of it came (a sample lost); estimated
/// but not recorded (the recorder fell behind); estimated without a camera's measurement
/// (Estimate.cameras_measured: the camera down, late or lost).
struct UnmeasuredInstants {
  UnmeasuredInstants() = default;
  explicit UnmeasuredInstants(std::size_t cameras) : estimated_without(cameras) {}
  InstantRanges predicted_through, estimate_lost, recorder_behind;
  core::PerCamera<InstantRanges> estimated_without;
  /// Of them, those not recorded at all (the run's means are of the others): no estimate
  /// came, or the recorder fell behind.
  std::uint64_t not_estimated() const { return predicted_through.count() + estimate_lost.count(); }
  std::uint64_t not_recorded() const { return not_estimated() + recorder_behind.count(); }
};

/// What a run's .json tells beside its means, known at the run's end.
struct RunStatistics {
  std::uint64_t deadline_misses = 0;
  GapCounts gaps;
  UnmeasuredInstants unmeasured;
  /// S4 in real time: per task (planner/sl, planner/object_<id>), the instants assigned
  /// from its last bid, its bid of the instant being late (ViewCommand.late_tasks).
  std::vector<std::pair<std::string, std::uint64_t>> late_bids;
  StageTime planning, estimation, measurement;
};

/// The per-instant CSV of a whole run: the same bytes for the same run, whatever the
/// transport (RunFiles writes these bytes row by row).
/// Its columns name `scenario`'s cameras. A strategy with a tracker per object (S4) has no
/// one tracked object: instead of `v_ot` it has `v_ot_<id>`, eq. (3) of each moving
/// object's tracker, in the scenario's order.
std::string RunCsv(const core::Scenario& scenario, core::Strategy strategy,
                   const core::RunResult& result);

class RunFiles {
 public:
  /// By feature id: the true and the estimated position of its last row.
  using LastRows = std::unordered_map<std::uint32_t, std::pair<core::Vector3d, core::Vector3d>>;

  /// Opens the CSVs' temporary files in `out_dir`/runs and writes their headers. Throws
  /// std::runtime_error naming the file if it cannot.
  RunFiles(const std::string& out_dir, const RunSettings& settings);
  ~RunFiles();
  RunFiles(const RunFiles&) = delete;
  RunFiles& operator=(const RunFiles&) = delete;

  /// Appends the next instant: its record, and the true and the estimated features
  /// (an estimated feature of an id listed twice: the first counts). The landmarks in
  /// `passive` (estimated outside the estimate's active block: the maps of issue 38) get a
  /// row only where their true or estimated position differs from their last row, so a
  /// landmark held at its prior has one row until it comes within reach; every other
  /// feature a row each instant.
  void Add(const core::InstantRecord& record, const std::vector<core::TrueFeature>& truth,
           const std::vector<core::TrueFeature>& estimated,
           const std::vector<core::TrueFeature>& passive = {});
  /// Renames the CSVs and writes the .json. Throws std::runtime_error on a write failure.
  void Finish(const RunStatistics& statistics);
  std::size_t instants() const { return totals_.instants(); }

 private:
  struct Stream {
    std::string path, temporary;
    std::ofstream file;
  };
  void Open(Stream& stream, const std::string& path, const std::string& header);
  void Close(Stream& stream);

  RunSettings settings_;
  /// The objects with a v_ot column each (S4's moving objects); empty: the one v_ot column.
  std::vector<std::uint32_t> per_object_v_ot_;
  std::string base_;  // DIR/runs/<strategy>-seed<N>
  Stream csv_, features_;
  core::RunTotals totals_;
  /// Each passive landmark's last row: its true and estimated position.
  LastRows passive_rows_;
  bool finished_ = false;
};

}  // namespace viewplan::services
