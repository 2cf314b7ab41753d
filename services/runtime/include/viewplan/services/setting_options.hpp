// The readers and writers of RunSettings' one field list (RunSettings::VisitSettings):
// command-line options (with the environment behind them), the arguments of a child
// process, the environment of a container, and the values as text for the run's JSON.
#pragma once

#include <CLI/CLI.hpp>
#include <map>
#include <string>
#include <vector>

#include "viewplan/services/run_settings.hpp"

namespace viewplan::services {

/// Which settings a command line takes: by name, as in VisitSettings.
using SettingNames = std::vector<std::string>;
/// Every setting: what a service process takes.
SettingNames AllSettings();
/// What `viewplan run` takes from its user (it picks the domain itself unless told, and
/// sets the timing folder and the checkpoint for its services).
SettingNames RunCommandSettings();
/// What `viewplan compare` passes on to each of its runs (it sets strategy and seed).
SettingNames CompareCommandSettings();

/// "ros-namespace" -> "VIEWPLAN_ROS_NAMESPACE".
std::string EnvironmentName(const std::string& setting);

/// Adds --<name> for each of `names` to `app`, parsed into `settings` (a bad value is a
/// CLI::ValidationError naming the option, so exit 2). With `from_environment`, an option
/// not on the command line is read from VIEWPLAN_<NAME> if that is set (a container's
/// settings, docs/deploy.md).
void AddSettingOptions(CLI::App& app, RunSettings& settings, const SettingNames& names,
                       bool from_environment);

/// The command-line arguments that give `settings`' values of `names` to a process that
/// reads them with AddSettingOptions: "--name value" each; a false flag and an empty text
/// are left out (they are the defaults).
std::vector<std::string> SettingArguments(const RunSettings& settings, const SettingNames& names);

/// VIEWPLAN_<NAME>=value for every setting, what AddSettingOptions(from_environment) reads.
std::vector<std::string> SettingEnvironment(const RunSettings& settings);

/// Every setting's value as its option takes it, by name (the run's JSON).
std::map<std::string, std::string> SettingValues(const RunSettings& settings);

/// Loads the scenario of `settings.scenario_path` and checks the values no option type
/// can (domain 0-232, rate and timeout above 0, 0-1000 subscribers, a valid ROS
/// namespace). Throws std::invalid_argument naming where the value came from (SourceOf),
/// or core::ScenarioError.
void LoadAndCheckSettings(RunSettings& settings);

/// Remembers this process's command line, so that an error about a setting can name where
/// its value came from (VIEWPLAN_CLI_PARSE calls it before parsing).
void RememberCommandLine(int argc, const char* const* argv);

/// Where a setting's value came from, as an error should name it: its option ("--seed")
/// when the command line gives it or nothing else does, else the environment variable a
/// service read it from ("VIEWPLAN_SEED"; for the domain, ROS_DOMAIN_ID where
/// VIEWPLAN_DOMAIN is not set).
std::string SourceOf(const std::string& setting);

}  // namespace viewplan::services
