#include "mcap_recording.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "viewplan/wire/ros_types.hpp"

namespace viewplan::services {

std::string RosTopicName(const std::string& dds_topic) {
  return dds_topic.rfind("rt/", 0) == 0 ? dds_topic.substr(2) : dds_topic;
}

std::string OfferedQosProfiles(const transport::Qos& qos) {
  const bool reliable = qos.reliability == transport::Reliability::kReliable;
  const bool latched = qos.durability == transport::Durability::kTransientLocal;
  const std::string infinite = "\n    sec: 2147483647\n    nsec: 4294967295";
  return "- history: 1\n  depth: " + std::to_string(qos.depth) +
         "\n  reliability: " + (reliable ? "1" : "2") + "\n  durability: " + (latched ? "1" : "2") +
         "\n  deadline:" + infinite + "\n  lifespan:" + infinite +
         "\n  liveliness: 1\n  liveliness_lease_duration:" + infinite +
         "\n  avoid_ros_namespace_conventions: false";
}

namespace {

/// The temporary name of `path`, in its folder, which is made if missing.
std::string TemporaryFor(const std::string& path) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  return path + ".tmp." + std::to_string(getpid());
}

}  // namespace

McapRecording::McapRecording(std::string path)
    : path_(std::move(path)), temporary_(TemporaryFor(path_)), writer_(temporary_) {}

McapRecording::~McapRecording() {
  if (!finished_) std::remove(temporary_.c_str());
}

std::uint16_t McapRecording::ChannelOf(const std::string& dds_topic, const transport::Qos& qos,
                                       std::string_view dds_type_name) {
  const auto found = channels_.find(dds_topic);
  if (found != channels_.end()) return found->second;
  const wire::RosType* type = wire::RosTypeOf(dds_type_name);
  if (type == nullptr) {
    throw std::logic_error("mcap: no ROS 2 type for " + std::string(dds_type_name));
  }
  auto schema = schemas_.find(dds_type_name);
  if (schema == schemas_.end()) {
    const std::uint16_t id =
        writer_.AddSchema(std::string(type->ros_type_name), "ros2msg", std::string(type->ros2msg));
    schema = schemas_.emplace(dds_type_name, id).first;
  }
  const std::uint16_t channel =
      writer_.AddChannel(schema->second, RosTopicName(dds_topic), "cdr",
                         {{"offered_qos_profiles", OfferedQosProfiles(qos)},
                          {"topic_type_hash", std::string(type->type_hash)}});
  channels_.emplace(dds_topic, channel);
  return channel;
}

void McapRecording::Write(std::uint16_t channel, const std::vector<std::uint8_t>& bytes) {
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  const auto time =
      static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(now).count());
  writer_.Write(channel, time, time, bytes.data(), bytes.size());
}

void McapRecording::Finish() {
  if (finished_) return;
  writer_.Finish();
  std::filesystem::rename(temporary_, path_);
  finished_ = true;
}

}  // namespace viewplan::services
