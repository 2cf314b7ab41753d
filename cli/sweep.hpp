// `viewplan sweep`: S1/S2/S3 over the cross product of scenario values, each point a
// `viewplan compare` of its own (so over DDS by default, every run its own processes),
// then one table, one summary and a figure per error against the swept value:
//
//   DIR/points/<NN>/          each point's scenario.yaml and compare folder (summary.json, runs/)
//   DIR/references/<LABEL>/   the same for each --also scenario (e.g. constant velocity)
//   DIR/sweep.csv             a row per point (or reference) and strategy
//   DIR/summary.json          the axes, and per point its values and each strategy's errors
//   DIR/figures/              sweep_robot_head_error.png, sweep_object_error.png
//
// Every point's scenario is made and checked before anything runs: a key the format does
// not know, or a value that does not fit it, is an error naming the key (exit 2).
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "compare_runs.hpp"
#include "viewplan/services/run_settings.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace viewplan::cli {

struct SweepOptions {
  /// Its --scenario, the base scenario file, from the one settings list.
  services::RunSettings settings;
  /// KEY=V1,V2,... (sweep_plan.hpp), one per swept key; at least one.
  std::vector<std::string> sets;
  /// LABEL=FILE: another scenario run beside the sweep and drawn as a reference line.
  std::vector<std::string> references;
  CompareRuns runs;  ///< each point's compare's
  std::string transport = "dds";
  std::string out_dir;  ///< default results/<scenario name>-sweep
  bool no_figures = false;
};

/// Adds `viewplan sweep` and its options (filling `options`) to `app`; returns it.
CLI::App* AddSweepCommand(CLI::App& app, SweepOptions& options);

/// Runs the sweep (the `viewplan` executable beside this one runs each compare). Returns 0,
/// 1 if a point failed or the results could not be written, 2 for bad options or scenario
/// values (nothing is then written), 130 when interrupted.
int Sweep(const SweepOptions& options, const std::atomic<bool>& interrupted);

}  // namespace viewplan::cli
