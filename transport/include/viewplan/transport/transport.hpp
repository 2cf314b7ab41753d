// The transport every viewplan service talks through: typed topics over DDS, or over an
// in-memory network inside one process. Service code includes only this header; which DDS
// vendor sits behind CreateDdsParticipant() is chosen when the project is configured
// (VIEWPLAN_DDS=cyclonedds|fastdds), and nothing here names either vendor.
//
//   auto participant = CreateDdsParticipant({.domain_id = 17, .name = "camera/wide"});
//   auto commands = participant->CreateReader<ViewCommand>(
//       "viewplan/camera/wide/command", QosFor(QosProfile::kLockstep),
//       [&](const ViewCommand& command) { Apply(command); });
//   auto measurements = participant->CreateWriter<StereoMeasurement>(
//       "viewplan/camera/wide/measurement", QosFor(QosProfile::kLockstep));
//   while (running) participant->Dispatch(std::chrono::milliseconds(100));
//
// Threading: Dispatch() runs the handlers on the calling thread, one at a time. Writers and
// readers may be used from one thread at a time each; Wake() may be called from any thread.
// A participant must outlive the writers and readers it created.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include "viewplan/wire/builtin_interfaces/msg/Time.hpp"

namespace viewplan::transport {

/// A vendor or configuration error: the message carries the vendor's own words.
class TransportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Reliability { kBestEffort, kReliable };
enum class Durability { kVolatile, kTransientLocal };

/// The QoS of one writer or reader. History is always KEEP_LAST `depth`.
struct Qos {
  Reliability reliability = Reliability::kReliable;
  Durability durability = Durability::kVolatile;
  std::int32_t depth = 10;
  /// DDS partitions of the endpoint's publisher/subscriber; empty means the default
  /// partition. Only for project-internal topics: ROS 2 uses no partitions.
  std::vector<std::string> partitions;

  bool operator==(const Qos&) const = default;
};

/// The project's QoS table: every endpoint uses one of these, on every vendor.
enum class QosProfile {
  kRosDefault,  ///< ROS 2 default: reliable, volatile, keep-last 10.
  kSensorData,  ///< ROS 2 sensor data: best effort, volatile, keep-last 5.
  kLatched,     ///< Reliable, transient-local, keep-last 1 (like ROS 2 /tf_static).
  /// Reliable, transient-local, keep-last 256: nothing of an instant is lost, and a reader
  /// that comes late (a service started again) gets the recent history. A run has 71
  /// instants (143 with 6 per step) and the prior; Fast DDS 2.9 refuses a keep-last depth
  /// above its default 400 samples per instance.
  kLockstep,
  /// Reliable, transient-local, keep-last 256, for the readers of a topic that several
  /// writers share (run control, run status): no writer's last state pushes out another's,
  /// nor a stray writer's samples the START that matters.
  kSharedLatched,
};

/// The QoS of a profile, optionally restricted to DDS partitions.
Qos QosFor(QosProfile profile, std::vector<std::string> partitions = {});

/// "reliable/volatile/depth 10/partitions [a, b]", for messages.
std::string Describe(const Qos& qos);

struct ParticipantOptions {
  /// DDS domain id, 0..232. Runs and tests that share a machine use distinct ids.
  std::uint32_t domain_id = 0;
  /// Participant name, also written into the `info.source` of every stamped sample.
  std::string name = "viewplan";
  /// Whether the vendor may use its shared-memory transport between processes of one
  /// host (Fast DDS does by default). false: UDP only, replacing the transports of any
  /// profile (a Fast DDS 2.9.1 participant restarted after a kill could be left deaf on
  /// shared memory: docs/reliability.md). Cyclone here uses no shared memory either way.
  bool shared_memory = true;
};

/// A DDS entity's GUID as the vendor announces it in discovery: the 12-byte prefix of its
/// participant, then the 4-byte entity id (RTPS order). In-process: unique, made up.
using Guid = std::array<std::uint8_t, 16>;

/// A writer or reader that a participant created or deleted (SetEndpointObserver).
struct EndpointEvent {
  enum class Kind { kWriter, kReader };
  Kind kind = Kind::kWriter;
  bool created = true;  ///< false: deleted
  std::string topic;
  Guid guid{};
};

/// What an endpoint knows about its peers.
struct EndpointStatus {
  std::int32_t matched = 0;  ///< Peers currently matched.
  /// Peers seen on the same topic and partition whose QoS could not match ours (total).
  std::int32_t incompatible_qos = 0;
};

namespace detail {

/// How a backend handles a message type it does not know at compile time.
struct PlainType {
  const char* dds_type_name;   // the IDL name, which the vendors' tables are keyed on
  const char* wire_type_name;  // the DDS type name on the wire: mostly the same
  void* (*create)();
  void (*destroy)(void*);
  void (*copy)(const void* from, void* to);
  void (*move)(void* from, void* to);
};

template <class T>
const PlainType& PlainTypeOf() {
  static const PlainType kType{
      T::kDdsTypeName,
      T::kWireTypeName,
      []() -> void* { return new T(); },
      [](void* sample) { delete static_cast<T*>(sample); },
      [](const void* from, void* to) { *static_cast<T*>(to) = *static_cast<const T*>(from); },
      [](void* from, void* to) { *static_cast<T*>(to) = std::move(*static_cast<T*>(from)); }};
  return kType;
}

/// A sample of any wire type, owned.
using SamplePtr = std::unique_ptr<void, void (*)(void*)>;

class WriterBackend {
 public:
  virtual ~WriterBackend() = default;
  /// Writes `sample`, a pointer to the plain type the backend was created for.
  virtual void Write(const void* sample) = 0;
  virtual EndpointStatus Status() const = 0;
  virtual Guid guid() const = 0;
  /// Blocks until every matched reliable reader acknowledged all written samples, or until
  /// `timeout`; false on the timeout.
  virtual bool WaitForAcknowledgments(std::chrono::nanoseconds timeout) = 0;
};

class ReaderBackend {
 public:
  virtual ~ReaderBackend() = default;
  /// Moves the oldest unread sample into `sample` (the plain type); false when none.
  virtual bool Take(void* sample) = 0;
  virtual EndpointStatus Status() const = 0;
  virtual Guid guid() const = 0;
};

/// Wakes Dispatch(); backends call Notify() from whatever thread data arrives on.
class DataNotifier {
 public:
  virtual ~DataNotifier() = default;
  virtual void Notify() noexcept = 0;
};

class Registry;  // readers with handlers, for Dispatch()
struct ReaderState;

/// The observer of a participant's endpoints (Participant::SetEndpointObserver), shared
/// with the tickets that report a deletion.
struct EndpointObserverSlot {
  std::recursive_mutex mutex;  // an observer may create or delete an endpoint itself
  std::function<void(const EndpointEvent&)> observer;
  void Report(const EndpointEvent& event);
};

/// Held by a Writer or Reader: reports its creation when made, its deletion when it goes.
class EndpointTicket {
 public:
  EndpointTicket() = default;
  EndpointTicket(std::shared_ptr<EndpointObserverSlot> slot, EndpointEvent event);
  EndpointTicket(EndpointTicket&&) noexcept = default;
  EndpointTicket& operator=(EndpointTicket&& other) noexcept;
  ~EndpointTicket();

 private:
  std::shared_ptr<EndpointObserverSlot> slot_;
  EndpointEvent event_;
};

/// Stamps `info` if the message type carries viewplan's MessageInfo.
template <class T>
concept HasMessageInfo = requires(T message) {
  message.info.sequence_number;
  message.info.send_stamp;
  message.info.source;
};

wire::builtin_interfaces::msg::Time WallClockNow();

/// A participant's live writers, for Participant::WaitForAcknowledgments().
struct WriterSet {
  std::mutex mutex;
  std::vector<WriterBackend*> writers;
};

/// Keeps one writer in its participant's WriterSet while it lives (a Writer's member).
class WriterEntry {
 public:
  WriterEntry() = default;
  WriterEntry(std::shared_ptr<WriterSet> set, WriterBackend* writer);
  WriterEntry(WriterEntry&& other) noexcept { *this = std::move(other); }
  WriterEntry& operator=(WriterEntry&& other) noexcept;
  WriterEntry(const WriterEntry&) = delete;
  WriterEntry& operator=(const WriterEntry&) = delete;
  ~WriterEntry();

 private:
  void Leave() noexcept;

  std::shared_ptr<WriterSet> set_;
  WriterBackend* writer_ = nullptr;
};

}  // namespace detail

template <class T>
class Writer {
 public:
  /// Writes `sample`. For viewplan_msgs types, first sets `sample.info`: the next sequence
  /// number of this writer (1, 2, ...), the send time (wall clock) and the participant
  /// name. Returns the sequence number (0 for types without MessageInfo).
  /// Throws TransportError if the vendor refuses the sample.
  std::uint64_t Write(T& sample) {
    std::uint64_t sequence = 0;
    if constexpr (detail::HasMessageInfo<T>) {
      sequence = ++last_sequence_;
      sample.info.sequence_number = sequence;
      sample.info.source = source_;
      sample.info.send_stamp = detail::WallClockNow();
    }
    backend_->Write(&sample);
    return sequence;
  }

  /// Writes `sample` unchanged (a relay, a replay, a test).
  void WriteAsIs(const T& sample) { backend_->Write(&sample); }

  EndpointStatus Status() const { return backend_->Status(); }
  const std::string& topic() const { return topic_; }
  Guid guid() const { return backend_->guid(); }

  /// Waits until every matched reliable reader has acknowledged all that this writer wrote
  /// (a process about to exit, whose last samples would otherwise go with it), at most
  /// `timeout`; false if some were still unacknowledged then. Best-effort readers never
  /// acknowledge and are not waited for.
  bool WaitForAcknowledgments(std::chrono::nanoseconds timeout) {
    return backend_->WaitForAcknowledgments(timeout);
  }

 private:
  friend class Participant;
  Writer(std::string topic, std::string source, std::unique_ptr<detail::WriterBackend> backend,
         detail::EndpointTicket ticket, std::shared_ptr<detail::WriterSet> writers)
      : topic_(std::move(topic)),
        source_(std::move(source)),
        backend_(std::move(backend)),
        ticket_(std::move(ticket)),
        entry_(std::move(writers), backend_.get()) {}

  std::string topic_;
  std::string source_;
  std::unique_ptr<detail::WriterBackend> backend_;
  // Declared after the backend, so it goes first: the deletion is reported just before the
  // entity is deleted, as the rmw layers update the graph.
  detail::EndpointTicket ticket_;
  detail::WriterEntry entry_;  // after the backend too: out of the set before it goes
  std::uint64_t last_sequence_ = 0;
};

namespace detail {
struct ReaderState {
  ReaderState(std::string topic_name, std::unique_ptr<ReaderBackend> reader_backend,
              SamplePtr scratch_sample)
      : topic(std::move(topic_name)),
        backend(std::move(reader_backend)),
        scratch(std::move(scratch_sample)) {}

  std::string topic;
  std::unique_ptr<ReaderBackend> backend;
  EndpointTicket ticket;  // after the backend, so it goes first (as Writer::ticket_)
  /// Called by Dispatch() with each sample (a pointer to the plain type); may be empty.
  std::function<void(const void*)> handler;
  SamplePtr scratch;  // reused by Dispatch()
  /// Cleared when the Reader goes, so that a Dispatch() in progress skips it.
  std::atomic<bool> registered{true};
};
}  // namespace detail

template <class T>
class Reader {
 public:
  Reader(Reader&&) noexcept = default;
  Reader& operator=(Reader&&) noexcept = default;
  ~Reader();

  /// The oldest unread sample, or nothing when there is none.
  std::optional<T> Take() {
    T sample;
    if (!state_->backend->Take(&sample)) return std::nullopt;
    return sample;
  }

  EndpointStatus Status() const { return state_->backend->Status(); }
  const std::string& topic() const { return state_->topic; }
  Guid guid() const { return state_->backend->guid(); }

 private:
  friend class Participant;
  Reader(std::shared_ptr<detail::ReaderState> state, std::shared_ptr<detail::Registry> registry)
      : state_(std::move(state)), registry_(std::move(registry)) {}

  std::shared_ptr<detail::ReaderState> state_;
  std::shared_ptr<detail::Registry> registry_;
};

class Participant {
 public:
  virtual ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  /// A writer of T on `topic`. Throws TransportError with the vendor's reason on failure
  /// (e.g. the topic exists in this participant with another type).
  template <class T>
  Writer<T> CreateWriter(const std::string& topic, const Qos& qos) {
    CheckWireType(detail::PlainTypeOf<T>());
    auto backend = CreateWriterBackend(topic, detail::PlainTypeOf<T>(), qos);
    detail::EndpointTicket ticket = Announce(EndpointEvent::Kind::kWriter, topic, backend->guid());
    return Writer<T>(topic, options_.name, std::move(backend), std::move(ticket), writers_);
  }

  /// A reader of T on `topic`. With a handler, Dispatch() calls it for each sample and
  /// Take() should not be used; without one, poll with Take().
  template <class T>
  Reader<T> CreateReader(const std::string& topic, const Qos& qos,
                         std::function<void(const T&)> on_sample = nullptr) {
    CheckWireType(detail::PlainTypeOf<T>());
    auto state = std::make_shared<detail::ReaderState>(
        topic, CreateReaderBackend(topic, detail::PlainTypeOf<T>(), qos),
        detail::SamplePtr(new T(), detail::PlainTypeOf<T>().destroy));
    state->ticket = Announce(EndpointEvent::Kind::kReader, topic, state->backend->guid());
    if (on_sample) {
      state->handler = [handler = std::move(on_sample)](const void* sample) {
        handler(*static_cast<const T*>(sample));
      };
      Register(state);
    }
    return Reader<T>(std::move(state), registry_);
  }

  /// Waits up to `timeout` for samples on the readers that have handlers, then takes every
  /// available sample of each and calls its handler on this thread. Returns how many
  /// samples were dispatched: 0 means the timeout passed (or Wake() was called) with none.
  std::size_t Dispatch(std::chrono::milliseconds timeout);

  /// Makes a Dispatch() that is waiting in another thread return. Thread-safe.
  void Wake();

  /// Waits until every matched reliable reader has acknowledged all that this participant's
  /// writers wrote, at most `timeout` in all; false if some were still unacknowledged then.
  /// A service calls it before it says it is done: the run's end (STOP) may otherwise reach
  /// a reader before a last sample that the network lost and the writer has yet to resend.
  bool WaitForAcknowledgments(std::chrono::nanoseconds timeout);

  const ParticipantOptions& options() const { return options_; }
  /// "cyclonedds", "fastdds" or "inproc".
  virtual std::string_view backend_name() const = 0;
  /// The participant's own GUID (its entity id is RTPS's participant id, 0x000001c1).
  virtual Guid guid() const = 0;

  /// Calls `observer` (on the thread that creates or deletes it) for every writer and
  /// reader of this participant created or deleted from now on; nullptr stops it. For
  /// ROS 2's graph (ros_graph.hpp). Not called for the endpoints that exist already.
  void SetEndpointObserver(std::function<void(const EndpointEvent&)> observer);

 protected:
  explicit Participant(ParticipantOptions options);
  /// The notifier that backends of this participant call when data arrives.
  std::shared_ptr<detail::DataNotifier> notifier() const;

  virtual std::unique_ptr<detail::WriterBackend> CreateWriterBackend(const std::string& topic,
                                                                     const detail::PlainType& type,
                                                                     const Qos& qos) = 0;
  virtual std::unique_ptr<detail::ReaderBackend> CreateReaderBackend(const std::string& topic,
                                                                     const detail::PlainType& type,
                                                                     const Qos& qos) = 0;

 private:
  // The fault decorator (faults.hpp) creates its backends through the participant it wraps
  // and shares that participant's registry, so that the wrapped backends wake its Dispatch().
  friend class FaultInjectingParticipant;

  void Register(const std::shared_ptr<detail::ReaderState>& state);
  /// Two IDL types with one wire name (Humble's and Iron's ros_discovery_info) cannot both
  /// be used in one participant: a vendor registers a type name once. Throws TransportError.
  void CheckWireType(const detail::PlainType& type);
  detail::EndpointTicket Announce(EndpointEvent::Kind kind, const std::string& topic, Guid guid);

  ParticipantOptions options_;
  std::shared_ptr<detail::Registry> registry_;
  std::shared_ptr<detail::EndpointObserverSlot> endpoint_observer_ =
      std::make_shared<detail::EndpointObserverSlot>();
  std::shared_ptr<detail::WriterSet> writers_ = std::make_shared<detail::WriterSet>();
  std::mutex wire_types_mutex_;
  std::map<std::string, std::string, std::less<>> wire_types_;  // wire name -> IDL name
};

namespace detail {
void Unregister(Registry& registry, ReaderState* state);
}  // namespace detail

template <class T>
Reader<T>::~Reader() {
  if (state_ && registry_) detail::Unregister(*registry_, state_.get());
}

/// A participant on the DDS vendor this build was configured with. Throws TransportError
/// with the vendor's message if the vendor refuses (bad domain id, bad configuration).
std::unique_ptr<Participant> CreateDdsParticipant(const ParticipantOptions& options);

/// "cyclonedds" or "fastdds": the vendor behind CreateDdsParticipant() in this build.
std::string_view DdsVendorName();

/// A network inside one process. Participants created on the same network and domain id
/// see each other's topics with DDS semantics (QoS matching, partitions, keep-last,
/// transient-local); nothing leaves the process. Thread-safe.
class InProcessNetwork;
std::shared_ptr<InProcessNetwork> CreateInProcessNetwork();
std::unique_ptr<Participant> CreateInProcessParticipant(std::shared_ptr<InProcessNetwork> network,
                                                        const ParticipantOptions& options);

/// Polls `endpoint.Status().matched` until it reaches `count`; false after `timeout`.
///
/// Matching is seen from one side at a time: a writer that has matched a remote reader may
/// still be unknown to that reader for a few milliseconds, and a reader drops data from a
/// writer it does not know. So a volatile sample written right after WaitForMatched() on
/// the writer alone can be lost; when the first sample matters, wait for a sign of life
/// from the far side (a status message, an echo) or use a transient-local topic.
template <class Endpoint>
bool WaitForMatched(const Endpoint& endpoint, std::int32_t count,
                    std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (endpoint.Status().matched < count) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

}  // namespace viewplan::transport
