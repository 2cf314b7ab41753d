// `viewplan replay FILE.mcap`: a recording (the recorder's run.mcap, or any MCAP file of
// the ros2 profile with uncompressed chunks and types viewplan knows) published again on
// DDS with its original timing and each topic's recorded QoS, so that RViz, Foxglove or a
// ROS 2 node can look at a finished run. /clock (rosgraph_msgs/Clock) goes with it: the
// recording's own (a lockstep run's simulation time), or, when it has none, each
// message's log time, so that use_sim_time nodes follow. docs/ros2.md, "Replay".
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

struct ReplayOptions {
  std::string file;
  double rate = 1.0;     ///< times faster than recorded
  double delay_s = 0.0;  ///< to wait after the writers are made, for subscribers to match
  /// To wait at most after the last message for reliable subscribers' acknowledgments.
  double ack_timeout_s = 5.0;
  std::optional<std::uint32_t> domain;  ///< default ROS_DOMAIN_ID, else 0
  /// Its --ros-distro, the layout of its node on ros_discovery_info, from the one settings
  /// list.
  services::RunSettings settings;
  bool quiet = false;
};

/// Adds `viewplan replay` and its options (filling `options`) to `app`.
CLI::App* AddReplayCommand(CLI::App& app, ReplayOptions& options);

/// Publishes the recording; returns 0, 1 if it failed part way, 2 if it cannot be read.
int Replay(const ReplayOptions& options, const std::atomic<bool>& interrupted);

}  // namespace viewplan::cli
