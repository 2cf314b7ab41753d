// The results folder of `viewplan run` and `viewplan compare`:
//
//   DIR/runs/<strategy>-seed<N>.csv           one row per instant (deterministic)
//   DIR/runs/<strategy>-seed<N>-features.csv  true and estimated feature positions
//   DIR/runs/<strategy>-seed<N>.json          the run's settings, means, deadline misses, compute
//   DIR/summary.json                          per strategy: means, 95 % intervals, counts
//   DIR/report.md                             the table next to the paper's numbers
//   DIR/figures/*.png                         made by tools/report/viewplan_figures.py
//
// Every file is written to a temporary name and renamed, so a reader never sees half a
// file, and a run that failed leaves no file that looks complete.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "viewplan/core/roles.hpp"
#include "viewplan/core/run_record.hpp"
#include "viewplan/core/world.hpp"
#include "viewplan/services/run_settings.hpp"

namespace viewplan::services {

/// Writes `content` to `path` atomically (temporary file in the same folder, rename).
/// Creates the folder. Throws std::runtime_error naming the path on failure.
void WriteFileAtomically(const std::string& path, const std::string& content);

/// "S3-seed7".
std::string RunName(core::Strategy strategy, std::uint64_t seed);

/// Compute time of one stage over a run [s].
struct StageTime {
  double median = 0.0;
  double p90 = 0.0;
  double max = 0.0;
  int samples = 0;
};
StageTime Describe(std::vector<double> seconds);

/// Real time: instants recorded without a camera's measurement or a planner's command
/// (per camera), because the service was down or late.
struct GapCounts {
  core::PerCamera<std::uint64_t> without_measurement;
  core::PerCamera<std::uint64_t> without_command;
};

struct RunReport {
  const RunSettings* settings = nullptr;
  const core::RunResult* result = nullptr;
  /// Per instant: the true and the estimated features (objects and landmarks).
  const std::vector<std::vector<core::TrueFeature>>* true_features = nullptr;
  const std::vector<std::vector<core::TrueFeature>>* estimated_features = nullptr;
  std::uint64_t deadline_misses = 0;
  GapCounts gaps;
  StageTime planning, estimation, measurement;
};

/// The per-instant CSV: the same bytes for the same run, whatever the transport.
std::string RunCsv(const core::RunResult& result);
/// Writes the run's three files into `out_dir`/runs.
void WriteRunFiles(const std::string& out_dir, const RunReport& report);

/// Reads every runs/*.json of `out_dir` and writes summary.json and report.md (with the
/// paper's numbers beside ours for the paper's static and dynamic scenarios). Returns the
/// report's table. Throws std::runtime_error if there is no run or the runs disagree on
/// the scenario.
std::string WriteSummary(const std::string& out_dir);

}  // namespace viewplan::services
