// `viewplan scenario`: the scenario format at the terminal, from its one field list
// (common/src/scenario_fields.hpp).
//
//   viewplan scenario keys                              every key, its default and meaning
//   viewplan scenario write --scenario F --set K=V ...  F with those keys set, written out
//
// `write` sets fields as `viewplan sweep --set` does (core::SetScenarioValue: a value is
// read as a file's is; a list is replaced whole) and prints every key of the result
// (core::ScenarioYaml), so that a script makes a variant of a scenario without editing
// its text (tools/reliability/soak.sh lengthens a walk with it).
#pragma once

#include <string>
#include <vector>

#include "viewplan/services/run_settings.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace viewplan::cli {

struct ScenarioCommandOptions {
  services::RunSettings settings;  ///< its --scenario, from the one settings list
  std::vector<std::string> sets;   ///< KEY=VALUE, in order
  CLI::App* keys = nullptr;        ///< the subcommands, to tell which was given
  CLI::App* write = nullptr;
};

/// Adds `viewplan scenario` and its subcommands (filling `options`) to `app`; returns it.
CLI::App* AddScenarioCommand(CLI::App& app, ScenarioCommandOptions& options);

/// Prints the table or the scenario on stdout; 0, or 2 (said on stderr, naming the file and
/// the key) for a scenario or a value the format refuses.
int RunScenarioCommand(const ScenarioCommandOptions& options);

}  // namespace viewplan::cli
