// What every service of a run is told: the scenario, the strategy, the seed and how the
// run advances. `viewplan run` passes the same settings to every process it starts.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "viewplan/core/scenario.hpp"

namespace viewplan::services {

enum class Mode {
  /// An instant starts only when every message of the previous one has arrived.
  kLockstep,
  /// The world advances on a clock; a command that is late is a deadline miss.
  kRealtime,
};

struct RunSettings {
  std::string scenario_path;
  core::Scenario scenario;
  core::Strategy strategy = core::Strategy::kS3;
  std::uint64_t seed = 1;
  Mode mode = Mode::kLockstep;
  /// Real-time mode: instants per second.
  double rate_hz = 100.0;
  /// Lockstep: how long a service waits for an expected message before it reports it.
  std::chrono::milliseconds timeout{10000};
  /// ROS 2 namespace of the standard topics (ros_outputs.hpp): rt/<namespace>/...
  std::string ros_namespace = "/viewplan";
  /// Cameras take their direction from rt/<ns>/camera/<name>/external_command
  /// (sensor_msgs/JointState) when one has come; the planners' commands still pace the run.
  bool accept_external_commands = false;
  /// Services wait for this many ROS 2 subscribers on each of their ROS 2 topics before
  /// they report READY (so a viewer sees the whole run); 0: do not wait.
  int ros_subscribers = 0;
  /// Every service records its receive and compute times and writes them to
  /// <timing_dir>/<service>.csv when the run stops (`viewplan bench latency`); empty: off.
  std::string timing_dir;
  /// The estimator's checkpoint file (real time with restarts, checkpoint.hpp); empty: none.
  std::string checkpoint_path;
};

/// Real time: how long after the data of an instant may still be used; older data (a
/// restarted service's backlog, a sample that was held up) is skipped: three instants,
/// and 20 ms for the scheduling of a loaded host.
std::chrono::nanoseconds StaleAfter(const RunSettings& settings);

/// <timing_dir>/<service>.csv, "camera/wide" -> "camera-wide.csv"; empty without a dir.
std::string TimingPath(const RunSettings& settings, const std::string& service);

/// The text of a scenario file; throws std::runtime_error if it cannot be read.
std::string ReadScenarioText(const std::string& path);

/// Reads and validates a scenario file (core::ParseScenario); throws core::ScenarioError
/// naming the file, or std::runtime_error if it cannot be read.
core::Scenario LoadScenarioFile(const std::string& path);

using core::ParseStrategy;  // "S1", "S2", "S3" (scenario.hpp)
/// "lockstep", "realtime" -> the mode; throws std::invalid_argument otherwise.
Mode ParseMode(const std::string& name);
const char* ModeName(Mode mode);

}  // namespace viewplan::services
