#include "scenario_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "viewplan/core/scenario_yaml.hpp"
#include "viewplan/services/setting_options.hpp"

namespace viewplan::cli {

CLI::App* AddScenarioCommand(CLI::App& app, ScenarioCommandOptions& options) {
  CLI::App* command = app.add_subcommand("scenario", "the scenario format (scenarios/README.md)");
  command->require_subcommand(1);
  options.keys = command->add_subcommand(
      "keys",
      "print every key of the format with its default and meaning, as a Markdown table "
      "(scenarios/README.md's)");
  options.write = command->add_subcommand(
      "write",
      "print --scenario with every --set key set, every key written out (what a sweep "
      "point runs); the values are checked as a file's are");
  services::AddSettingOptions(*options.write, options.settings, {"scenario"},
                              /*from_environment=*/false);
  options.write->add_option("--set", options.sets,
                            "KEY=VALUE: a key by its dotted path (walk.steps=600, "
                            "cameras.tele.max_range=12, landmarks=[{id: 1, position: [1, 2, 0]}])");
  return command;
}

int RunScenarioCommand(const ScenarioCommandOptions& options) {
  if (*options.keys) {
    std::fputs(core::ScenarioKeysMarkdown().c_str(), stdout);
    return 0;
  }
  try {
    const std::string& path = options.settings.scenario_path;
    core::Scenario scenario = services::LoadScenarioFile(path);
    for (const std::string& set : options.sets) {
      const auto equals = set.find('=');
      if (equals == std::string::npos || equals == 0) {
        throw std::invalid_argument("--set wants KEY=VALUE, got '" + set + "'");
      }
      core::SetScenarioValue(scenario, set.substr(0, equals), set.substr(equals + 1),
                             path + " with " + set);
    }
    std::fputs(core::ScenarioYaml(scenario).c_str(), stdout);
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "viewplan scenario write: " << error.what() << "\n";
    return 2;
  }
}

}  // namespace viewplan::cli
