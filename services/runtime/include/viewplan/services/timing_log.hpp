// Per-message receive times and per-instant compute times of one service, for the latency
// benchmark (`viewplan bench latency`, docs/benchmarks.md). Recording is cheap: a record
// is written into storage reserved up front (no allocation, no I/O, no lock); the file is
// written once, at the end of the run. A log that is not enabled records nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "viewplan/wire/builtin_interfaces/msg/Time.hpp"

namespace viewplan::services {

/// What a record is about. Receive events are named after the message received.
enum class TimingEvent : std::uint8_t {
  kTruth,        ///< a camera received the world's truth of an instant
  kCommand,      ///< a camera received its planner's command for an instant
  kMeasurement,  ///< the estimator received a camera's measurement
  kEstimate,     ///< a planner received the estimator's estimate
  kBid,          ///< S4's assigner received a task planner's bid
  kCompute,      ///< the service's own work for an instant (value: seconds)
  kDeadlineMiss  ///< a camera measured an instant without that instant's command
};

const char* TimingEventName(TimingEvent event);

/// CLOCK_REALTIME now in nanoseconds: the clock of MessageInfo.send_stamp.
std::int64_t WallClockNanoseconds() noexcept;
std::int64_t Nanoseconds(const wire::builtin_interfaces::msg::Time& stamp) noexcept;

class TimingLog {
 public:
  struct Record {
    TimingEvent event;
    std::uint32_t instant;
    std::int64_t send_ns;     ///< the sender's stamp (receive events), else 0
    std::int64_t receive_ns;  ///< when the handler got it (receive events), else 0
    std::uint32_t bytes;      ///< the sample's CDR size (receive events), else 0
    double value;             ///< seconds (kCompute), else 0
  };

  /// Reserves room for `capacity` records; 0 leaves the log disabled.
  void Enable(std::size_t capacity);
  bool enabled() const { return capacity_ > 0; }

  /// A message sent at `send_stamp` arrives now.
  void Received(TimingEvent event, std::uint32_t instant,
                const wire::builtin_interfaces::msg::Time& send_stamp, std::size_t bytes) noexcept;
  void Computed(std::uint32_t instant, double seconds) noexcept;
  void DeadlineMissed(std::uint32_t instant) noexcept;

  /// Records that did not fit (the run was longer than the log was sized for).
  std::uint64_t dropped() const { return dropped_; }
  const std::vector<Record>& records() const { return records_; }

  /// Writes `path` as CSV: event,instant,send_ns,receive_ns,bytes,value (one row a record),
  /// atomically. Throws std::runtime_error naming the file if it cannot.
  void WriteCsv(const std::string& path) const;

 private:
  void Add(const Record& record) noexcept;

  std::vector<Record> records_;
  std::size_t capacity_ = 0;
  std::uint64_t dropped_ = 0;
};

}  // namespace viewplan::services
