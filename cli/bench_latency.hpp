// `viewplan bench latency`: the whole system in real time, every service its own process
// on this build's DDS vendor, pinned to a CPU set; per hop and end to end latency with
// percentiles and jitter, deadline misses, CPU per process, compute per instant; and, in
// the same invocation, the raw one-way latency of the same vendor for each hop's payload
// (viewplan_latency_probe), with each hop's ratio to it. docs/benchmarks.md has the tables.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>

#include "viewplan/services/run_settings.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace viewplan::cli {

struct LatencyBenchOptions {
  /// Its scenario, strategy and rate, from the one settings list (the rest are set for
  /// the run it measures).
  services::RunSettings settings;
  double duration_s = 10.0;  ///< of the system run
  double baseline_s = 10.0;  ///< of the raw-DDS baseline
  double warmup_s = 1.0;     ///< instants of the first seconds are not counted
  std::string cpus = "0,1";  ///< like taskset -c: "0,1", "0-1"
  bool load = false;         ///< a busy loop on the last of those CPUs
  bool fifo = false;         ///< SCHED_FIFO for the services, when permitted
  std::string out_dir;       ///< default results/bench-latency-<vendor>
  std::optional<std::uint32_t> domain;
  std::string bin_dir;  ///< where the service executables are
};

/// Adds `viewplan bench latency` and its options (filling `options`) to `app`; returns the
/// `latency` subcommand.
CLI::App* AddBenchLatencyCommand(CLI::App& app, LatencyBenchOptions& options);

/// Runs the benchmark and writes report.md and hops.csv in `out_dir`; prints the report.
/// Returns 0, 1 if the run or the baseline failed, 2 for bad options.
int BenchLatency(const LatencyBenchOptions& options, const std::atomic<bool>& interrupted);

}  // namespace viewplan::cli
