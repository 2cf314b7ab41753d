// The results folder of `viewplan run` and `viewplan compare`:
//
//   DIR/runs/<strategy>-seed<N>.csv           one row per instant (deterministic)
//   DIR/runs/<strategy>-seed<N>-features.csv  true and estimated feature positions
//   DIR/runs/<strategy>-seed<N>.json          the run's settings, means (per object too),
//                                             deadline misses, compute
//   DIR/summary.json                          per strategy: means, 95 % intervals, counts;
//                                             per object over the runs that measured it
//   DIR/report.md                             the table next to the paper's numbers, and
//                                             the per-object one
//   DIR/figures/*.png                         made by tools/report/viewplan_figures.py
//
// A run's three files are written as it goes by the recorder's RunFiles
// (services/recorder/run_files.hpp). Every file gets its final name by a rename, so a
// reader never sees half a file, and a run that failed leaves no file that looks complete.
#pragma once

#include <cstdint>
#include <string>

#include "viewplan/core/scenario.hpp"

namespace viewplan::services {

/// Writes `content` to `path` atomically (temporary file in the same folder, rename).
/// Creates the folder. Throws std::runtime_error naming the path on failure.
void WriteFileAtomically(const std::string& path, const std::string& content);

/// "S3-seed7".
std::string RunName(core::Strategy strategy, std::uint64_t seed);

/// Reads every runs/*.json of `out_dir` and writes summary.json and report.md (with the
/// paper's numbers beside ours for the paper's static and dynamic scenarios). Returns the
/// report's table. Throws std::runtime_error if there is no run or the runs disagree on
/// the scenario.
std::string WriteSummary(const std::string& out_dir);

}  // namespace viewplan::services
