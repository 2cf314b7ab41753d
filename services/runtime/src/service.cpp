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
  LoopOptions loop;
  loop.name = name;
  loop.mode = settings.mode;
  loop.timeout = settings.timeout;
  loop.rate_hz = settings.rate_hz;
  loop.settings = &settings;
  loop.ros_subscribers = settings.ros_subscribers;
  loop.timing_path = TimingPath(settings, name);
  return loop;
}

int RunService(transport::Participant& participant, Service& service, const LoopOptions& options,
               const std::atomic<bool>& stop, const std::atomic<int>& signal_number) {
  StatusReporter status(participant, options.name, service);
  std::optional<msg::RunControl> control;
  std::optional<SampleChecks> checks;
  if (options.settings != nullptr) checks.emplace(*options.settings);
  auto control_reader = participant.CreateReader<msg::RunControl>(
      topics::kRunControl, topics::ControlReaderQos(), [&](const msg::RunControl& command) {
        if (!checks || service.Accept(topics::kRunControl, checks->Control(command))) {
          control = command;
        }
      });
  const auto fail = [&](int code, const std::string& message) {
    std::cerr << options.name << ": " << message << "\n";
    status.Report(msg::ServiceStatus_Constants::FAILED, message);
    return code;
  };

  try {
    const auto start_deadline = Clock::now() + options.start_timeout;
    while (service.fewest_ros_subscribers() < options.ros_subscribers) {
      if (stop) return 128 + signal_number;
      if (Clock::now() > start_deadline) {
        return fail(kExitTimedOut, "fewer than " + std::to_string(options.ros_subscribers) +
                                       " ROS 2 subscriber(s) matched within " +
                                       std::to_string(options.start_timeout.count() / 1000) +
                                       " s (--ros-subscribers)");
      }
      participant.Dispatch(std::chrono::milliseconds(20));
    }
    status.Report(msg::ServiceStatus_Constants::READY);
    while (!control || control->command != msg::RunControl_Constants::START) {
      if (stop) return 128 + signal_number;
      if (control && control->command == msg::RunControl_Constants::ABORT) {
        return fail(kExitAborted, "aborted before the start: " + control->reason);
      }
      if (control && control->command == msg::RunControl_Constants::STOP) return kExitOk;
      if (Clock::now() > start_deadline) {
        return fail(kExitTimedOut, "no START on " + std::string(topics::kRunControl) + " within " +
                                       std::to_string(options.start_timeout.count() / 1000) +
                                       " s (is a `viewplan run` supervising this domain?)");
      }
      participant.Dispatch(std::chrono::milliseconds(50));
    }

    service.Start();
    status.Report(msg::ServiceStatus_Constants::RUNNING);
    auto stall_limit = options.timeout;
    if (options.mode == Mode::kRealtime && options.rate_hz > 0) {
      stall_limit = std::max(
          stall_limit, std::chrono::milliseconds(static_cast<long>(3000.0 / options.rate_hz)));
    }
    bool reported_done = false;
    int last_instant = service.last_instant();
    auto last_progress = Clock::now();
    auto last_report = Clock::now();
    while (true) {
      if (stop) return 128 + signal_number;
      // Wait for messages, but not past the service's next time-driven work (the real-time
      // world's next instant): a fixed wait would send instants in bursts of two.
      auto wait = std::chrono::milliseconds(20);
      const auto due = service.NextDue();
      if (due) {
        const auto left = std::chrono::floor<std::chrono::milliseconds>(*due - Clock::now());
        wait = std::clamp(left, std::chrono::milliseconds(0), wait);
      }
      participant.Dispatch(wait);
      if (due && *due > Clock::now() && *due - Clock::now() < std::chrono::milliseconds(1)) {
        std::this_thread::sleep_until(*due);  // Dispatch() waits in whole milliseconds
      }
      const auto now = Clock::now();
      service.Poll(now);
      if (control && control->command == msg::RunControl_Constants::STOP) {
        // The run is over: now, off the hot path, the timing records go to their file.
        if (!options.timing_path.empty()) service.timing().WriteCsv(options.timing_path);
        return kExitOk;
      }
      if (control && control->command == msg::RunControl_Constants::ABORT) {
        // Said in its log: what it was waiting for, which may be why another one failed.
        const std::optional<std::string> waiting = service.WaitingFor();
        return fail(kExitAborted, "aborted: " + control->reason +
                                      (waiting ? "; it was waiting for " + *waiting : ""));
      }
      if (service.Finished() && !reported_done) {
        status.Report(msg::ServiceStatus_Constants::DONE);
        reported_done = true;
      }
      if (service.last_instant() != last_instant) {
        last_instant = service.last_instant();
        last_progress = now;
      }
      if (!reported_done && now - last_report > std::chrono::milliseconds(500)) {
        status.Report(msg::ServiceStatus_Constants::RUNNING);
        last_report = now;
      }
      const std::optional<std::string> waiting = service.WaitingFor();
      // Real time too: a wait longer than the timeout (and than three instants) means a
      // message is not coming; say which, instead of hanging.
      if (waiting && now - last_progress > stall_limit) {
        return fail(kExitTimedOut, "timed out after " + std::to_string(options.timeout.count()) +
                                       " ms waiting for " + *waiting);
      }
    }
  } catch (const std::exception& error) {
    return fail(kExitFailed, error.what());
  }
}

}  // namespace viewplan::services
