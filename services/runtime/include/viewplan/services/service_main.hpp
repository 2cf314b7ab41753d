// The shell every service executable shares: the run's options, the participant, signal
// handling, and RunService(). A service's main.cpp adds its own options and names itself.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "viewplan/services/cli_parse.hpp"
#include "viewplan/services/run_settings.hpp"

namespace viewplan::services {

struct ProcessOptions {
  std::string scenario_path = VIEWPLAN_SOURCE_DIR "/scenarios/paper_dynamic.yaml";
  std::string strategy = "S3";
  std::uint64_t seed = 1;
  std::uint32_t domain = 0;
  std::string mode = "lockstep";
  double rate_hz = 100.0;
  double timeout_s = 10.0;
  std::string ros_namespace = "/viewplan";
  bool accept_external_commands = false;
  int ros_subscribers = 0;
  std::string out_dir = "results";  // the recorder's
  std::string timing_dir;           // RunSettings::timing_dir
  std::string checkpoint_path;      // RunSettings::checkpoint_path
};

/// Adds --scenario, --strategy, --seed, --domain, --mode, --rate, --timeout to `app`.
void AddRunOptions(CLI::App& app, ProcessOptions& options);

/// Loads the settings, joins `options.domain` on the configured DDS vendor as `name`, runs
/// the service `name` (MakeService) until the supervisor stops it or SIGINT/SIGTERM, and
/// returns the process exit code (service.hpp's ExitCode, or 128 + signal).
int RunServiceProcess(const std::string& name, const ProcessOptions& options);

}  // namespace viewplan::services
