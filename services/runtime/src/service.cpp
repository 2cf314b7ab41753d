#include "viewplan/services/service.hpp"

#include <algorithm>
#include <exception>
#include <iostream>
#include <thread>

#include "viewplan/services/topics.hpp"
#include "viewplan/wire/viewplan_msgs/msg/RunControl.hpp"
#include "viewplan/wire/viewplan_msgs/msg/ServiceStatus.hpp"

namespace viewplan::services {

namespace {

namespace msg = wire::viewplan_msgs::msg;
using Clock = std::chrono::steady_clock;

/// How long a finished service waits for its samples to be acknowledged before DONE.
constexpr std::chrono::seconds kDoneAcknowledgmentTimeout{2};
constexpr std::chrono::seconds kFailedAcknowledgmentTimeout{1};

class StatusReporter {
 public:
  StatusReporter(transport::Participant& participant, std::string name, const Service& service)
      : name_(std::move(name)),
        service_(service),
        writer_(participant.CreateWriter<msg::ServiceStatus>(topics::kRunStatus,
                                                             topics::StatusWriterQos())) {}

  void Report(std::uint8_t state, const std::string& message = {}) {
    msg::ServiceStatus status;
    status.header.stamp = transport::detail::WallClockNow();
    status.service = name_;
    status.state = state;
    const int last = service_.last_instant();
    status.last_instant = last < 0 ? 0 : static_cast<std::uint32_t>(last);
    status.rejected_samples = service_.rejected_samples();
    status.deadline_misses = service_.deadline_misses();
    status.message = message;
    writer_.Write(status);
  }

 private:
  std::string name_;
  const Service& service_;
  transport::Writer<msg::ServiceStatus> writer_;
};

}  // namespace

std::map<std::string, std::uint64_t> Service::rejected_by_topic() const {
  std::map<std::string, std::uint64_t> counts;
  for (const auto& [topic, rejections] : rejections_) counts[topic] = rejections.count;
  return counts;
}

bool Service::Accept(const std::string& topic, const Rejection& why) {
  if (!why) return true;
  ++rejected_;
  TopicRejections& rejections = rejections_[topic];
  ++rejections.count;
  const auto now = Clock::now();
  if (rejections.count > 1 && now - rejections.last_line < std::chrono::seconds(1)) {
    ++rejections.unlogged;
    return false;
  }
  std::cerr << name_ << ": rejected a sample on " << topic << ": " << *why;
  if (rejections.unlogged > 0) {
    std::cerr << " (and " << rejections.unlogged << " more since the last line)";
  }
  std::cerr << "; " << rejections.count << " rejected on this topic\n";
  rejections.unlogged = 0;
  rejections.last_line = now;
  return false;
}

std::int32_t Service::fewest_ros_subscribers() const {
  std::int32_t fewest = std::numeric_limits<std::int32_t>::max();
  for (const auto& status : ros_writers_) fewest = std::min(fewest, status().matched);
  return fewest;
}

LoopOptions LoopOptionsFor(const std::string& name, const RunSettings& settings) {
  // The recorder subscribes to every ROS 2 topic when it writes run.mcap: it is one more
  // subscriber to wait for, so that the recording, too, holds the run from its first instant.
  const int ros_subscribers = settings.ros_subscribers + (settings.record == Record::kMcap ? 1 : 0);
  return {.name = name,
          .settings = settings,
          .timing_path = TimingPath(settings, name),
          .ros_subscribers = ros_subscribers};
}

namespace {

// One service's life in the run protocol (docs/architecture.md): READY, wait for START,
// run until STOP or ABORT; each phase returns an exit code when it ends the life.
class ServiceLoop {
 public:
  ServiceLoop(transport::Participant& participant, Service& service, const LoopOptions& options,
              const std::atomic<bool>& stop, const std::atomic<int>& signal_number)
      : participant_(participant),
        service_(service),
        options_(options),
        stop_(stop),
        signal_number_(signal_number),
        status_(participant, options.name, service),
        start_deadline_(Clock::now() + options.start_timeout),
        checks_(options.settings) {
    control_reader_.emplace(participant.CreateReader<msg::RunControl>(
        topics::kRunControl, topics::ControlReaderQos(), [this](const msg::RunControl& command) {
          if (service_.Accept(topics::kRunControl, checks_.Control(command))) {
            control_ = command;
          }
        }));
  }

  int Run() {
    try {
      if (const auto code = WaitForSubscribers()) return *code;
      status_.Report(msg::ServiceStatus_Constants::READY);
      if (const auto code = WaitForStart()) return *code;
      service_.Start();
      status_.Report(msg::ServiceStatus_Constants::RUNNING);
      return RunUntilTheEnd();
    } catch (const std::exception& error) {
      return Fail(kExitFailed, error.what());
    }
  }

 private:
  int Fail(int code, const std::string& message) {
    std::cerr << options_.name << ": " << message << "\n";
    status_.Report(msg::ServiceStatus_Constants::FAILED, message);
    // The FAILED sample, which carries the reason to the supervisor, delivered before the
    // process ends: a Fast DDS participant destroyed right after a write can lose it, and
    // the run's message then said only "exited with code 1" (run_video_source's hostile
    // PNG, 1 fresh-clone run in 2). Bounded: a dead reader must not hold a failing service.
    participant_.WaitForAcknowledgments(kFailedAcknowledgmentTimeout);
    return code;
  }
  bool Said(std::uint8_t command) const { return control_ && control_->command == command; }
  std::string StartTimeout() const {
    return std::to_string(options_.start_timeout.count() / 1000) + " s";
  }

  // --ros-subscribers: READY only once every ROS 2 writer has its subscribers.
  std::optional<int> WaitForSubscribers() {
    while (service_.fewest_ros_subscribers() < options_.ros_subscribers) {
      if (stop_) return 128 + signal_number_;
      if (Clock::now() > start_deadline_) {
        return Fail(kExitTimedOut, "fewer than " + std::to_string(options_.ros_subscribers) +
                                       " ROS 2 subscriber(s) matched within " + StartTimeout() +
                                       " (--ros-subscribers)");
      }
      participant_.Dispatch(std::chrono::milliseconds(20));
    }
    return std::nullopt;
  }

  std::optional<int> WaitForStart() {
    while (!Said(msg::RunControl_Constants::START)) {
      if (stop_) return 128 + signal_number_;
      if (Said(msg::RunControl_Constants::ABORT)) {
        return Fail(kExitAborted, "aborted before the start: " + control_->reason);
      }
      if (Said(msg::RunControl_Constants::STOP)) return kExitOk;
      if (Clock::now() > start_deadline_) {
        return Fail(kExitTimedOut, "no START on " + std::string(topics::kRunControl) + " within " +
                                       StartTimeout() +
                                       " (is a `viewplan run` supervising this domain?)");
      }
      participant_.Dispatch(std::chrono::milliseconds(50));
    }
    return std::nullopt;
  }

  // Waits for messages, but not past the service's next time-driven work (the real-time
  // world's next instant): a fixed wait would send instants in bursts of two.
  void DispatchUntilDue() {
    auto wait = std::chrono::milliseconds(20);
    const auto due = service_.NextDue();
    if (due) {
      const auto left = std::chrono::floor<std::chrono::milliseconds>(*due - Clock::now());
      wait = std::clamp(left, std::chrono::milliseconds(0), wait);
    }
    participant_.Dispatch(wait);
    if (due && *due > Clock::now() && *due - Clock::now() < std::chrono::milliseconds(1)) {
      std::this_thread::sleep_until(*due);  // Dispatch() waits in whole milliseconds
    }
  }

  int RunUntilTheEnd() {
    const RunSettings& settings = options_.settings;
    auto stall_limit = settings.timeout;
    if (settings.mode == Mode::kRealtime && settings.rate_hz > 0) {
      stall_limit = std::max(
          stall_limit, std::chrono::milliseconds(static_cast<long>(3000.0 / settings.rate_hz)));
    }
    bool reported_done = false;
    int last_instant = service_.last_instant();
    auto last_progress = Clock::now();
    auto last_report = Clock::now();
    while (true) {
      if (stop_) return 128 + signal_number_;
      DispatchUntilDue();
      const auto now = Clock::now();
      service_.Poll(now);
      if (Said(msg::RunControl_Constants::STOP)) {
        // What came before the STOP and this round had not yet taken (the readers are taken
        // in turn) is the run's too: the recorder's run.mcap must hold it.
        participant_.Dispatch(std::chrono::milliseconds(0));
        // The run is over: now, off the hot path, the timing records go to their file.
        if (!options_.timing_path.empty()) service_.timing().WriteCsv(options_.timing_path);
        service_.Stop();
        return kExitOk;
      }
      if (Said(msg::RunControl_Constants::ABORT)) {
        // Said in its log: what it was waiting for, which may be why another one failed.
        const std::optional<std::string> waiting = service_.WaitingFor();
        return Fail(kExitAborted, "aborted: " + control_->reason +
                                      (waiting ? "; it was waiting for " + *waiting : ""));
      }
      if (service_.Finished() && !reported_done) {
        // Every sample of the run delivered before DONE, which brings the STOP: a recorder
        // that stops before a lost sample is resent records a run without its last
        // instant's poses. A reader that died keeps its writers waiting the whole timeout.
        participant_.WaitForAcknowledgments(kDoneAcknowledgmentTimeout);
        status_.Report(msg::ServiceStatus_Constants::DONE);
        reported_done = true;
      }
      if (service_.last_instant() != last_instant) {
        last_instant = service_.last_instant();
        last_progress = now;
      }
      if (!reported_done && now - last_report > std::chrono::milliseconds(500)) {
        status_.Report(msg::ServiceStatus_Constants::RUNNING);
        last_report = now;
      }
      const std::optional<std::string> waiting = service_.WaitingFor();
      // Real time too: a wait longer than the timeout (and than three instants) means a
      // message is not coming; say which, instead of hanging.
      if (waiting && now - last_progress > stall_limit) {
        return Fail(kExitTimedOut, "timed out after " +
                                       std::to_string(options_.settings.timeout.count()) +
                                       " ms waiting for " + *waiting);
      }
    }
  }

  transport::Participant& participant_;
  Service& service_;
  const LoopOptions& options_;
  const std::atomic<bool>& stop_;
  const std::atomic<int>& signal_number_;
  StatusReporter status_;
  const Clock::time_point start_deadline_;
  std::optional<msg::RunControl> control_;
  const SampleChecks checks_;  ///< run control for another run is rejected
  std::optional<transport::Reader<msg::RunControl>> control_reader_;
};

}  // namespace

int RunService(transport::Participant& participant, Service& service, const LoopOptions& options,
               const std::atomic<bool>& stop, const std::atomic<int>& signal_number) {
  return ServiceLoop(participant, service, options, stop, signal_number).Run();
}

}  // namespace viewplan::services
