// The shell every service executable shares: the run's options, the participant, signal
// handling, and RunService(). A service's main.cpp adds its own options and names itself.
#pragma once

#include <CLI/CLI.hpp>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "viewplan/services/cli_parse.hpp"
#include "viewplan/services/run_settings.hpp"
#include "viewplan/transport/transport.hpp"

namespace viewplan::services {

struct ProcessOptions {
  RunSettings settings;
  std::string out_dir = "results";  // the recorder's
};

/// Adds every run setting (setting_options.hpp) to `app`, each also read from
/// VIEWPLAN_<NAME> when not on the command line.
void AddRunOptions(CLI::App& app, ProcessOptions& options);

/// Loads and checks the settings, joins their domain on the configured DDS vendor as `name`, runs
/// the service `name` (MakeService) until the supervisor stops it or SIGINT/SIGTERM, and
/// returns the process exit code (service.hpp's ExitCode, or 128 + signal).
int RunServiceProcess(const std::string& name, const ProcessOptions& options);

/// What a service process and a service thread of an in-process run share: on
/// `participant`, the faults the settings ask for (RunFaults, which may wrap it), the
/// service's ROS 2 node (transport/ros_graph.hpp: every endpoint created after it is the
/// node's), the service `name` (MakeService) and its loop (RunService). Returns RunService's
/// exit code; throws what they throw.
int RunServiceOn(std::unique_ptr<transport::Participant>& participant, const std::string& name,
                 const RunSettings& settings, const std::string& out_dir,
                 const std::atomic<bool>& stop, const std::atomic<int>& signal_number);

}  // namespace viewplan::services
