// The vendor-independent half of the transport: the QoS table and Dispatch().
#include "viewplan/transport/transport.hpp"

#include <algorithm>
#include <condition_variable>
#include <mutex>
#include <utility>

namespace viewplan::transport {

Qos QosFor(QosProfile profile, std::vector<std::string> partitions) {
  Qos qos;
  switch (profile) {
    case QosProfile::kRosDefault:
      qos = {Reliability::kReliable, Durability::kVolatile, 10, {}};
      break;
    case QosProfile::kSensorData:
      qos = {Reliability::kBestEffort, Durability::kVolatile, 5, {}};
      break;
    case QosProfile::kLatched:
      qos = {Reliability::kReliable, Durability::kTransientLocal, 1, {}};
      break;
    case QosProfile::kLockstep:
    case QosProfile::kSharedLatched:
      qos = {Reliability::kReliable, Durability::kTransientLocal, 256, {}};
      break;
  }
  qos.partitions = std::move(partitions);
  return qos;
}

std::string Describe(const Qos& qos) {
  std::string text = qos.reliability == Reliability::kReliable ? "reliable" : "best-effort";
  text += qos.durability == Durability::kVolatile ? "/volatile" : "/transient-local";
  text += "/depth " + std::to_string(qos.depth);
  if (!qos.partitions.empty()) {
    text += "/partitions [";
    for (std::size_t i = 0; i < qos.partitions.size(); ++i) {
      text += (i ? ", " : "") + qos.partitions[i];
    }
    text += "]";
  }
  return text;
}

namespace detail {

wire::builtin_interfaces::msg::Time WallClockNow() {
  const auto since_epoch = std::chrono::system_clock::now().time_since_epoch();
  const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(since_epoch);
  const auto nanoseconds =
      std::chrono::duration_cast<std::chrono::nanoseconds>(since_epoch - seconds);
  return {static_cast<std::int32_t>(seconds.count()),
          static_cast<std::uint32_t>(nanoseconds.count())};
}

/// Counts notifications; Dispatch() sleeps until there is at least one.
class CountingNotifier final : public DataNotifier {
 public:
  void Notify() noexcept override {
    {
      std::lock_guard lock(mutex_);
      ++pending_;
    }
    wake_.notify_all();
  }

  /// Asks a waiting WaitUntil() to return true.
  void RequestWake() noexcept {
    {
      std::lock_guard lock(mutex_);
      wake_requested_ = true;
    }
    wake_.notify_all();
  }

  /// Waits until notified or `deadline`; consumes the notifications seen. True if
  /// RequestWake() was called.
  bool WaitUntil(std::chrono::steady_clock::time_point deadline) {
    std::unique_lock lock(mutex_);
    wake_.wait_until(lock, deadline, [this] { return pending_ > 0 || wake_requested_; });
    pending_ = 0;
    return std::exchange(wake_requested_, false);
  }

 private:
  std::mutex mutex_;
  std::condition_variable wake_;
  // Starts at 1 so that the first Dispatch() looks at samples that arrived before it.
  std::uint64_t pending_ = 1;
  bool wake_requested_ = false;
};

class Registry {
 public:
  std::shared_ptr<CountingNotifier> notifier = std::make_shared<CountingNotifier>();

  void Add(std::shared_ptr<ReaderState> state) {
    std::lock_guard lock(mutex_);
    readers_.push_back(std::move(state));
  }
  void Remove(ReaderState* state) {
    state->registered = false;
    std::lock_guard lock(mutex_);
    std::erase_if(readers_, [state](const auto& reader) { return reader.get() == state; });
  }
  /// A copy, so that handlers may create or destroy readers while they are dispatched.
  std::vector<std::shared_ptr<ReaderState>> Snapshot() {
    std::lock_guard lock(mutex_);
    return readers_;
  }

 private:
  std::mutex mutex_;
  std::vector<std::shared_ptr<ReaderState>> readers_;
};

void Unregister(Registry& registry, ReaderState* state) { registry.Remove(state); }

void EndpointObserverSlot::Report(const EndpointEvent& event) {
  std::lock_guard lock(mutex);
  if (observer) observer(event);
}

EndpointTicket::EndpointTicket(std::shared_ptr<EndpointObserverSlot> slot, EndpointEvent event)
    : slot_(std::move(slot)), event_(std::move(event)) {
  slot_->Report(event_);
}

EndpointTicket& EndpointTicket::operator=(EndpointTicket&& other) noexcept {
  if (this != &other) {
    EndpointTicket gone(std::move(*this));  // reports this one's deletion
    slot_ = std::move(other.slot_);
    event_ = std::move(other.event_);
  }
  return *this;
}

EndpointTicket::~EndpointTicket() {
  if (!slot_) return;  // moved from, or never made
  event_.created = false;
  slot_->Report(event_);
}

}  // namespace detail

Participant::Participant(ParticipantOptions options)
    : options_(std::move(options)), registry_(std::make_shared<detail::Registry>()) {}

Participant::~Participant() = default;

std::shared_ptr<detail::DataNotifier> Participant::notifier() const { return registry_->notifier; }

void Participant::Register(const std::shared_ptr<detail::ReaderState>& state) {
  registry_->Add(state);
  registry_->notifier->Notify();  // it may have matched a transient-local writer already
}

void Participant::Wake() { registry_->notifier->RequestWake(); }

bool Participant::WaitForAcknowledgments(std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::lock_guard lock(writers_->mutex);  // no writer goes while it is waited on
  bool all = true;
  for (detail::WriterBackend* writer : writers_->writers) {
    const auto left = std::max(std::chrono::steady_clock::duration::zero(),
                               deadline - std::chrono::steady_clock::now());
    all = writer->WaitForAcknowledgments(left) && all;
  }
  return all;
}

namespace detail {

WriterEntry::WriterEntry(std::shared_ptr<WriterSet> set, WriterBackend* writer)
    : set_(std::move(set)), writer_(writer) {
  std::lock_guard lock(set_->mutex);
  set_->writers.push_back(writer_);
}

WriterEntry& WriterEntry::operator=(WriterEntry&& other) noexcept {
  if (this != &other) {
    Leave();
    set_ = std::exchange(other.set_, nullptr);
    writer_ = std::exchange(other.writer_, nullptr);
  }
  return *this;
}

WriterEntry::~WriterEntry() { Leave(); }

void WriterEntry::Leave() noexcept {
  if (!set_) return;
  std::lock_guard lock(set_->mutex);
  std::erase(set_->writers, writer_);
  set_.reset();
}

}  // namespace detail

void Participant::SetEndpointObserver(std::function<void(const EndpointEvent&)> observer) {
  std::lock_guard lock(endpoint_observer_->mutex);
  endpoint_observer_->observer = std::move(observer);
}

void Participant::CheckWireType(const detail::PlainType& type) {
  std::lock_guard lock(wire_types_mutex_);
  const auto [entry, inserted] = wire_types_.emplace(type.wire_type_name, type.dds_type_name);
  if (!inserted && entry->second != type.dds_type_name) {
    throw TransportError("DDS type name " + entry->first + " is " + entry->second +
                         " in this participant, so it cannot also be " + type.dds_type_name +
                         " (two layouts of one type: use another participant)");
  }
}

detail::EndpointTicket Participant::Announce(EndpointEvent::Kind kind, const std::string& topic,
                                             Guid guid) {
  return detail::EndpointTicket(endpoint_observer_, {kind, true, topic, guid});
}

std::size_t Participant::Dispatch(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    const bool woken = registry_->notifier->WaitUntil(deadline);
    std::size_t dispatched = 0;
    for (const auto& reader : registry_->Snapshot()) {
      // A handler may have destroyed this reader while this loop was running.
      while (reader->registered && reader->backend->Take(reader->scratch.get())) {
        reader->handler(reader->scratch.get());
        ++dispatched;
      }
    }
    if (dispatched > 0 || woken || std::chrono::steady_clock::now() >= deadline) {
      return dispatched;
    }
  }
}

}  // namespace viewplan::transport
