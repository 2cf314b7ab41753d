#include "compare_runs.hpp"

#include "viewplan/services/cli_parse.hpp"
#include "viewplan/services/joined.hpp"

namespace viewplan::cli {

void AddCompareRunOptions(CLI::App& command, CompareRuns& runs, const std::string& seeds_per) {
  command.add_option("--seeds", runs.seeds, "seeds per " + seeds_per)
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  command.add_option("--first-seed", runs.first_seed, "first seed")
      ->check(services::NotNegative())
      ->capture_default_str();
  command.add_option("--jobs", runs.jobs, "runs at a time")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  command.add_option("--strategies", runs.strategies, "strategies to run")
      ->delimiter(',')
      ->check(CLI::IsMember({"S1", "S2", "S3", "S4"}))
      ->capture_default_str();
}

std::vector<std::string> CompareRunArguments(const CompareRuns& runs) {
  return {"--seeds",      std::to_string(runs.seeds),
          "--first-seed", std::to_string(runs.first_seed),
          "--jobs",       std::to_string(runs.jobs),
          "--strategies", services::Joined(runs.strategies, ",")};
}

}  // namespace viewplan::cli
