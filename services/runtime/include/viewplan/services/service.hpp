// What every service has in common: it turns incoming messages into outgoing ones, says
// what it waits for, and runs under one loop that speaks the run protocol:
//
//   STARTING -> READY (endpoints created) -> START from the supervisor -> RUNNING
//   -> DONE (its part of the run is over) -> STOP from the supervisor -> exit 0.
//
// In lockstep mode a service that waits longer than the run's timeout for an expected
// message reports FAILED, naming the topic and the process that should have sent it.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "viewplan/services/run_settings.hpp"
#include "viewplan/services/sample_checks.hpp"
#include "viewplan/services/timing_log.hpp"
#include "viewplan/transport/cdr_size.hpp"
#include "viewplan/transport/transport.hpp"

namespace viewplan::services {

class Service {
 public:
  virtual ~Service() = default;
  /// Called once, when the run starts (RunControl START).
  virtual void Start() {}
  /// Called once, when the run stops (RunControl STOP), before the service exits: for
  /// files that must hold everything the other services sent (the recorder's run.mcap).
  virtual void Stop() {}
  /// Called after every dispatch round: time-driven work (the real-time world).
  virtual void Poll(std::chrono::steady_clock::time_point /*now*/) {}
  /// When Poll() next has time-driven work to do; nothing if it has none.
  virtual std::optional<std::chrono::steady_clock::time_point> NextDue() const {
    return std::nullopt;
  }
  /// Its part of the run is done (it may still be needed by late readers).
  virtual bool Finished() const = 0;
  /// What it waits for now, e.g. "viewplan/camera/tele/measurement of instant 12 from
  /// camera/tele"; nothing when it is not waiting.
  virtual std::optional<std::string> WaitingFor() const = 0;
  /// The last instant it completed, -1 before the first.
  virtual int last_instant() const = 0;
  /// Samples it rejected (malformed, from another run, out of order).
  std::uint64_t rejected_samples() const { return rejected_; }
  /// The same, per topic.
  std::map<std::string, std::uint64_t> rejected_by_topic() const;
  /// Whether a sample that came on `topic` may be used. When `why` says it may not, counts
  /// it and logs "<service>: rejected a sample on <topic>: <why>" to stderr, at most once a
  /// second per topic (a flood of bad samples must not become a flood of log lines).
  bool Accept(const std::string& topic, const Rejection& why);
  /// The name its log lines start with, e.g. "camera/wide".
  void set_name(std::string name) { name_ = std::move(name); }
  const std::string& name() const { return name_; }
  std::uint64_t deadline_misses() const { return deadline_misses_; }
  /// The fewest readers matched by any of its ROS 2 writers (INT32_MAX without any).
  std::int32_t fewest_ros_subscribers() const;
  /// Its receive and compute times, when enabled (the latency benchmark).
  const TimingLog& timing() const { return timing_; }
  /// Starts recording them, with room for a run of `instants` instants.
  void EnableTiming(std::size_t instants) { timing_.Enable(8 * (instants + 1)); }

 protected:
  /// Registers a ROS 2 writer, so that a run can wait for ROS 2 subscribers to match.
  template <class T>
  void WatchRosWriter(const transport::Writer<T>& writer) {
    ros_writers_.push_back([&writer] { return writer.Status(); });
  }
  /// Notes, when timing is on, that `message` (a viewplan_msgs type) has just arrived.
  template <class T>
  void RecordReceived(TimingEvent event, const T& message) noexcept {
    if (timing_.enabled()) {
      timing_.Received(event, message.instant, message.info.send_stamp,
                       transport::CdrSize(message));
    }
  }

  std::uint64_t rejected_ = 0;
  std::uint64_t deadline_misses_ = 0;
  TimingLog timing_;

 private:
  struct TopicRejections {
    std::uint64_t count = 0;
    std::uint64_t unlogged = 0;  // since the last line
    std::chrono::steady_clock::time_point last_line;
  };
  std::string name_ = "service";
  std::map<std::string, TopicRejections> rejections_;
  std::vector<std::function<transport::EndpointStatus()>> ros_writers_;
};

/// Exit codes of a service, also used for its thread in an in-process run.
enum ExitCode : int {
  kExitOk = 0,
  kExitFailed = 1,    ///< an error: the FAILED status says which
  kExitUsage = 2,     ///< bad arguments or configuration
  kExitTimedOut = 3,  ///< lockstep: an expected message did not come
  kExitAborted = 4,   ///< the supervisor sent ABORT
};

/// How a service's loop runs: the run's settings (its mode, timeout and rate, the run
/// control it accepts) and what LoopOptionsFor works out from them for this service.
struct LoopOptions {
  std::string name;  ///< "camera/wide"
  /// The run it belongs to (which must outlive the loop): run control for another strategy
  /// or seed is rejected; a wait for an expected message lasts settings.timeout (real time:
  /// at least 3 instants at settings.rate_hz).
  const RunSettings& settings;
  /// How long to wait for START (the supervisor may still be starting others).
  std::chrono::milliseconds start_timeout{60000};
  /// Where to write the service's TimingLog (CSV) when the run stops; empty: nowhere.
  std::string timing_path;
  /// Report READY only once every ROS 2 writer has matched this many readers (an RViz, a
  /// bag recorder, a test), so that they see the run from its first instant.
  int ros_subscribers = 0;
};

/// The loop of service `name` ("camera/wide") of the run `settings` (which must outlive it).
LoopOptions LoopOptionsFor(const std::string& name, const RunSettings& settings);

/// Runs `service` on `participant` until STOP (exit 0), ABORT, a failure, a timeout, or
/// `stop` becoming true (a signal: returns 128 + `signal_number`). Publishes the
/// service's status on topics::kRunStatus as it goes. `service` must have created its
/// endpoints on the same participant.
int RunService(transport::Participant& participant, Service& service, const LoopOptions& options,
               const std::atomic<bool>& stop, const std::atomic<int>& signal_number);

}  // namespace viewplan::services
