// The run as ROS 2 sees it, in DIR/runs/<strategy>-seed<N>.mcap: an MCAP file of the ros2
// profile, as `ros2 bag record -s mcap` would write it (docs/ros2.md, "Recording"). One
// channel per topic, named as ROS 2 names it (/viewplan/robot/pose, /tf); its schema the
// type's `ros2msg` text (viewplan/wire/ros_types.hpp); its messages the CDR bytes as on
// the wire (transport/cdr_serialize.hpp), logged at their receive time (CLOCK_REALTIME,
// ns), as rosbag2 logs them; channel metadata `offered_qos_profiles` (rosbag2's YAML)
// and `topic_type_hash` (REP 2011).
//
// Written under a temporary name (NAME.mcap.tmp.PID) and renamed by Finish(); an
// unfinished recording removes its file when destroyed.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "viewplan/mcap/writer.hpp"
#include "viewplan/transport/cdr_serialize.hpp"
#include "viewplan/transport/transport.hpp"

namespace viewplan::services {

/// "rt/viewplan/robot/pose" -> "/viewplan/robot/pose", "rt/tf" -> "/tf" (ROS 2's name of
/// a DDS topic); a topic without the "rt/" prefix keeps its name.
std::string RosTopicName(const std::string& dds_topic);

/// `qos` as rosbag2 writes a topic's offered_qos_profiles: a YAML list of one profile,
/// enums as rmw's numbers (history 1 keep-last, reliability 1 reliable / 2 best effort,
/// durability 1 transient local / 2 volatile), infinite durations as Humble's rosbag2.
std::string OfferedQosProfiles(const transport::Qos& qos);

class McapRecording {
 public:
  /// Starts `path` (its temporary file). Throws std::runtime_error naming it if it cannot.
  explicit McapRecording(std::string path);
  ~McapRecording();
  McapRecording(const McapRecording&) = delete;
  McapRecording& operator=(const McapRecording&) = delete;

  /// Logs `sample` of `dds_topic` (written with `qos`) at the present time.
  template <class T>
  void Add(const std::string& dds_topic, const transport::Qos& qos, const T& sample) {
    if (finished_) return;  // a sample that comes after the end is not part of the run
    Write(ChannelOf(dds_topic, qos, T::kDdsTypeName), transport::CdrSerialize(sample));
  }
  /// Writes the summary and renames the file to `path`. Throws std::runtime_error.
  void Finish();
  const std::string& path() const { return path_; }

 private:
  std::uint16_t ChannelOf(const std::string& dds_topic, const transport::Qos& qos,
                          std::string_view dds_type_name);
  void Write(std::uint16_t channel, const std::vector<std::uint8_t>& bytes);

  std::string path_, temporary_;
  mcap::Writer writer_;
  std::map<std::string, std::uint16_t> channels_;      // by DDS topic
  std::map<std::string_view, std::uint16_t> schemas_;  // by DDS type name
  bool finished_ = false;
};

}  // namespace viewplan::services
