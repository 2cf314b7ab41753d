// Which runs a compare makes: strategies over seeds, some at a time. `viewplan compare`
// takes them as its options, and `viewplan sweep`, which runs a compare at each point,
// takes the same options and passes them on.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace viewplan::cli {

struct CompareRuns {
  std::vector<std::string> strategies = {"S1", "S2", "S3"};
  int seeds = 20;  ///< per strategy
  std::uint64_t first_seed = 1;
  int jobs = 2;  ///< runs at a time
};

/// Adds --strategies, --seeds, --first-seed and --jobs to `command`; `seeds_per` says what a
/// seed count is per ("strategy", "strategy and point").
void AddCompareRunOptions(CLI::App& command, CompareRuns& runs, const std::string& seeds_per);

/// Those options as `viewplan compare` takes them.
std::vector<std::string> CompareRunArguments(const CompareRuns& runs);

}  // namespace viewplan::cli
