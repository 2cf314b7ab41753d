#include "replay.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <stdexcept>
#include <thread>

#include "viewplan/mcap/reader.hpp"
#include "viewplan/services/ros_outputs.hpp"
#include "viewplan/services/setting_options.hpp"
#include "viewplan/services/wire_convert.hpp"
#include "viewplan/transport/cdr_deserialize.hpp"
#include "viewplan/transport/ros_discovery.hpp"
#include "viewplan/transport/ros_graph.hpp"
#include "viewplan/transport/transport.hpp"
#include "viewplan/wire/ros_types.hpp"

namespace viewplan::cli {

namespace {

namespace ros = services::ros;
namespace msg = services::msg;
using Clock = std::chrono::steady_clock;

/// One channel's writer: the recorded CDR bytes, as the sample they encode.
class Republisher {
 public:
  virtual ~Republisher() = default;
  /// Throws std::invalid_argument for bytes that are not a sample of the type.
  virtual void Publish(const std::uint8_t* data, std::size_t size) = 0;
};

template <class T>
class TypedRepublisher final : public Republisher {
 public:
  TypedRepublisher(transport::Participant& participant, const std::string& topic,
                   const transport::Qos& qos)
      : writer_(participant.CreateWriter<T>(topic, qos)) {}
  void Publish(const std::uint8_t* data, std::size_t size) override {
    T sample = transport::CdrDeserialize<T>(data, size);
    writer_.Write(sample);
  }

 private:
  transport::Writer<T> writer_;
};

using Factory = std::function<std::unique_ptr<Republisher>(
    transport::Participant&, const std::string&, const transport::Qos&)>;

/// What can be replayed, by ROS 2 type name: every type the recorder records.
std::map<std::string, Factory> ReplayableTypes() {
  std::map<std::string, Factory> types;
  const auto add = [&types]<class T>(ros::TypeTag<T>) {
    types[std::string(wire::RosTypeOf(T::kDdsTypeName)->ros_type_name)] =
        [](transport::Participant& participant, const std::string& topic,
           const transport::Qos& qos) -> std::unique_ptr<Republisher> {
      return std::make_unique<TypedRepublisher<T>>(participant, topic, qos);
    };
  };
  for (const auto images : {services::RosImages::kRaw, services::RosImages::kCompressed}) {
    // The type of each topic does not depend on the cameras' names.
    ros::ForEachRosOutput("/viewplan", {"wide"}, images,
                          [&](const std::string&, const transport::Qos&, auto type) { add(type); });
  }
  add(ros::TypeTag<msg::GroundTruth>{});
  add(ros::TypeTag<msg::Estimate>{});
  add(ros::TypeTag<msg::ViewCommand>{});
  add(ros::TypeTag<msg::StereoMeasurement>{});
  add(ros::TypeTag<msg::Tick>{});
  return types;
}

/// The word after the first "`key`:" in `yaml`, or "" (no YAML parser: the field list
/// of rosbag2's profiles is flat, and the first profile's value is the one wanted).
std::string YamlValue(const std::string& yaml, const std::string& key) {
  const std::size_t at = yaml.find(key + ":");
  if (at == std::string::npos) return "";
  const std::size_t begin = yaml.find_first_not_of(' ', at + key.size() + 1);
  if (begin == std::string::npos) return "";
  const std::size_t end = yaml.find_first_of(" \n", begin);
  return yaml.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

/// A channel's offered_qos_profiles (rosbag2's YAML, numbers or names): reliability,
/// durability and depth of its first profile; ROS 2's default for what it does not say.
transport::Qos QosOf(const mcap::Channel& channel) {
  transport::Qos qos = ros::DefaultQos();
  const auto found = channel.metadata.find("offered_qos_profiles");
  if (found == channel.metadata.end()) return qos;
  const std::string& yaml = found->second;
  const std::string reliability = YamlValue(yaml, "reliability");
  if (reliability == "2" || reliability == "best_effort") {
    qos.reliability = transport::Reliability::kBestEffort;
  }
  const std::string durability = YamlValue(yaml, "durability");
  if (durability == "1" || durability == "transient_local") {
    qos.durability = transport::Durability::kTransientLocal;
  }
  const std::string depth = YamlValue(yaml, "depth");
  int value = 0;
  const auto [end, error] = std::from_chars(depth.data(), depth.data() + depth.size(), value);
  if (error == std::errc() && end == depth.data() + depth.size() && value > 0) {
    qos.depth = std::min(value, 400);  // Fast DDS's most per instance
  }
  return qos;
}

/// "/viewplan/robot/pose" -> "rt/viewplan/robot/pose"; a name without "/" in front (a
/// DDS topic that is not ROS 2's) stays.
std::string DdsTopicOf(const std::string& ros_topic) {
  return ros_topic.rfind('/', 0) == 0 ? "rt" + ros_topic : ros_topic;
}

ros::Time TimeOf(std::uint64_t nanoseconds) {
  constexpr std::uint64_t kPerSecond = 1000000000;
  return {static_cast<std::int32_t>(nanoseconds / kPerSecond),
          static_cast<std::uint32_t>(nanoseconds % kPerSecond)};
}

/// Publishes one recording's messages at their recorded times.
class Replayer {
 public:
  Replayer(const ReplayOptions& options, mcap::Reader& reader, transport::Participant& participant)
      : options_(options), reader_(reader), participant_(participant) {}

  /// Makes a writer for every channel it can replay; says which it cannot.
  void MakeWriters();
  /// Publishes every message at its time; false if interrupted.
  bool Play(const std::atomic<bool>& interrupted);

  std::uint64_t published() const { return published_; }
  std::uint64_t rejected() const { return rejected_; }
  std::size_t channels() const { return writers_.size(); }

 private:
  void MakeWriter(const std::map<std::string, Factory>& types, const mcap::Channel& channel);
  void WaitUntil(Clock::time_point due, const std::atomic<bool>& interrupted);
  void Publish(const mcap::MessageView& message);

  const ReplayOptions& options_;
  mcap::Reader& reader_;
  transport::Participant& participant_;
  std::map<std::uint16_t, std::unique_ptr<Republisher>> writers_;
  std::optional<transport::Writer<ros::Clock>> clock_;  // when the recording has no /clock
  bool has_clock_ = false;
  std::uint64_t last_clock_ = 0;
  std::uint64_t published_ = 0, rejected_ = 0;
};

void Replayer::MakeWriters() {
  const std::map<std::string, Factory> types = ReplayableTypes();
  for (const auto& [id, channel] : reader_.channels()) MakeWriter(types, channel);
  if (!has_clock_) {
    clock_.emplace(participant_.CreateWriter<ros::Clock>(ros::kClockTopic, ros::ClockQos()));
  }
}

bool Replayer::Play(const std::atomic<bool>& interrupted) {
  const Clock::time_point start = Clock::now();
  std::optional<std::uint64_t> first;
  bool stopped = false;
  reader_.ForEachMessage([&](const mcap::MessageView& message) {
    if (stopped || (stopped = interrupted.load())) return;
    if (!first) first = message.log_time;
    const double after_s =
        static_cast<double>(message.log_time - std::min(message.log_time, *first)) * 1e-9;
    WaitUntil(start + std::chrono::duration_cast<Clock::duration>(
                          std::chrono::duration<double>(after_s / options_.rate)),
              interrupted);
    Publish(message);
  });
  return !stopped;
}

void Replayer::MakeWriter(const std::map<std::string, Factory>& types,
                          const mcap::Channel& channel) {
  const auto schema = reader_.schemas().find(channel.schema_id);
  const std::string type = schema == reader_.schemas().end() ? "" : schema->second.name;
  const auto factory = types.find(type);
  if (channel.message_encoding != "cdr" || factory == types.end()) {
    std::cerr << "viewplan replay: not replaying " << channel.topic << " (" << type << ", "
              << channel.message_encoding << "): not a type viewplan knows\n";
    return;
  }
  writers_[channel.id] = factory->second(participant_, DdsTopicOf(channel.topic), QosOf(channel));
  has_clock_ = has_clock_ || channel.topic == "/clock";
}

void Replayer::WaitUntil(Clock::time_point due, const std::atomic<bool>& interrupted) {
  while (!interrupted && Clock::now() < due) {
    std::this_thread::sleep_until(std::min(due, Clock::now() + std::chrono::milliseconds(50)));
  }
}

void Replayer::Publish(const mcap::MessageView& message) {
  if (clock_ && message.log_time != last_clock_) {
    ros::Clock now{TimeOf(message.log_time)};
    clock_->Write(now);
    last_clock_ = message.log_time;
  }
  const auto writer = writers_.find(message.channel_id);
  if (writer == writers_.end()) return;
  try {
    writer->second->Publish(message.data, message.size);
    ++published_;
  } catch (const std::invalid_argument& error) {
    if (rejected_++ == 0) {
      std::cerr << "viewplan replay: a message on "
                << reader_.channels().at(message.channel_id).topic << " is not its type's ("
                << error.what() << "); such messages are skipped\n";
    }
  }
}

/// A replay that would wait longer than this (its messages' span over --rate) is refused:
/// a run's recording spans minutes, and a log time years after the first is a broken file.
constexpr double kLongestReplay_s = 24 * 3600.0;

/// Reads the whole file once before a participant exists: a malformed one fails at once,
/// naming the byte (mcap::Reader), and one whose replay would not end in a day is refused.
void CheckBeforeReplay(mcap::Reader& reader, const ReplayOptions& options) {
  std::optional<std::uint64_t> first;
  std::uint64_t latest = 0;
  reader.ForEachMessage([&](const mcap::MessageView& message) {
    if (!first) first = latest = message.log_time;
    latest = std::max(latest, message.log_time);
  });
  const double span_s = first ? static_cast<double>(latest - *first) * 1e-9 : 0.0;
  if (span_s / options.rate > kLongestReplay_s) {
    throw std::runtime_error("mcap: " + options.file + ": a message logged " +
                             std::to_string(span_s) + " s after the first: its replay at --rate " +
                             std::to_string(options.rate) + " would take longer than a day");
  }
}

}  // namespace

CLI::App* AddReplayCommand(CLI::App& app, ReplayOptions& options) {
  CLI::App* command = app.add_subcommand(
      "replay", "publish a recording (run.mcap) again on DDS, with its timing and QoS");
  command->add_option("file", options.file, "the MCAP file (runs/<strategy>-seed<N>.mcap)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--rate", options.rate, "times faster than recorded (0.1 = ten times slower)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command
      ->add_option("--domain", options.domain,
                   "DDS domain id (0-232); default: ROS_DOMAIN_ID, else 0")
      ->check(CLI::Range(0, 232));
  command
      ->add_option("--delay", options.delay_s,
                   "seconds to wait before the first message, for subscribers to match")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command
      ->add_option("--ack-timeout", options.ack_timeout_s,
                   "after the last message, seconds to wait at most for reliable subscribers "
                   "to acknowledge every message before exiting (0: do not wait)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  services::AddSettingOptions(*command, options.settings, {"ros-distro"},
                              /*from_environment=*/false);
  command->add_flag("--quiet", options.quiet, "no summary line");
  return command;
}

int Replay(const ReplayOptions& options, const std::atomic<bool>& interrupted) {
  try {
    mcap::Reader reader(options.file);
    CheckBeforeReplay(reader, options);
    std::uint32_t domain = 0;
    if (options.domain) {
      domain = *options.domain;
    } else if (const auto from_ros = transport::RosDomainIdFromEnvironment()) {
      domain = *from_ros;
    }
    const auto participant = transport::CreateDdsParticipant({domain, "replay", true});
    const transport::RosGraphPresence node(*participant, {"replay", "/"},
                                           options.settings.ros_distro);
    Replayer replayer(options, reader, *participant);
    replayer.MakeWriters();
    const auto start = Clock::now();
    std::this_thread::sleep_for(std::chrono::duration<double>(options.delay_s));
    const bool finished = replayer.Play(interrupted);
    // Else the last messages would go with this process (the writers resend what is lost).
    if (finished && options.ack_timeout_s > 0 &&
        !participant->WaitForAcknowledgments(std::chrono::duration_cast<std::chrono::nanoseconds>(
            std::chrono::duration<double>(options.ack_timeout_s)))) {
      std::cerr << "viewplan replay: a subscriber had not acknowledged every message after "
                << options.ack_timeout_s << " s\n";
    }
    if (!options.quiet) {
      const double took = std::chrono::duration<double>(Clock::now() - start).count();
      std::cout << "viewplan replay: " << replayer.published() << " messages on "
                << replayer.channels() << " topics, domain " << domain << ", in " << took << " s"
                << (finished ? "" : " (interrupted)") << "\n";
    }
    return finished && replayer.rejected() == 0 ? 0 : 1;
  } catch (const std::runtime_error& error) {
    std::cerr << "viewplan replay: " << error.what() << "\n";
    return 2;
  }
}

}  // namespace viewplan::cli
