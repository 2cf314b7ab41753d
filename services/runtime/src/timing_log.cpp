#include "viewplan/services/timing_log.hpp"

#include <time.h>

#include <cstdio>
#include <string>

#include "viewplan/services/results.hpp"

namespace viewplan::services {

const char* TimingEventName(TimingEvent event) {
  switch (event) {
    case TimingEvent::kTruth:
      return "truth";
    case TimingEvent::kCommand:
      return "command";
    case TimingEvent::kMeasurement:
      return "measurement";
    case TimingEvent::kEstimate:
      return "estimate";
    case TimingEvent::kBid:
      return "bid";
    case TimingEvent::kCompute:
      return "compute";
    case TimingEvent::kDeadlineMiss:
      return "deadline_miss";
  }
  return "?";
}

std::int64_t WallClockNanoseconds() noexcept {
  timespec now{};
  clock_gettime(CLOCK_REALTIME, &now);  // the clock of transport::detail::WallClockNow()
  return static_cast<std::int64_t>(now.tv_sec) * 1'000'000'000 + now.tv_nsec;
}

std::int64_t Nanoseconds(const wire::builtin_interfaces::msg::Time& stamp) noexcept {
  return static_cast<std::int64_t>(stamp.sec) * 1'000'000'000 + stamp.nanosec;
}

void TimingLog::Enable(std::size_t capacity) {
  capacity_ = capacity;
  records_.reserve(capacity);
}

void TimingLog::Add(const Record& record) noexcept {
  if (records_.size() >= capacity_) {
    if (capacity_ > 0) ++dropped_;
    return;  // never grow on the hot path
  }
  records_.push_back(record);
}

void TimingLog::Received(TimingEvent event, std::uint32_t instant,
                         const wire::builtin_interfaces::msg::Time& send_stamp,
                         std::size_t bytes) noexcept {
  if (!enabled()) return;
  Add({event, instant, Nanoseconds(send_stamp), WallClockNanoseconds(),
       static_cast<std::uint32_t>(bytes), 0.0});
}

void TimingLog::Computed(std::uint32_t instant, double seconds) noexcept {
  Add({TimingEvent::kCompute, instant, 0, 0, 0, seconds});
}

void TimingLog::DeadlineMissed(std::uint32_t instant) noexcept {
  Add({TimingEvent::kDeadlineMiss, instant, 0, 0, 0, 0.0});
}

void TimingLog::WriteCsv(const std::string& path) const {
  std::string text = "event,instant,send_ns,receive_ns,bytes,value\n";
  text.reserve(text.size() + records_.size() * 64);
  char line[160];
  for (const Record& record : records_) {
    std::snprintf(line, sizeof line, "%s,%u,%lld,%lld,%u,%.9g\n", TimingEventName(record.event),
                  record.instant, static_cast<long long>(record.send_ns),
                  static_cast<long long>(record.receive_ns), record.bytes, record.value);
    text += line;
  }
  WriteFileAtomically(path, text);
}

}  // namespace viewplan::services
