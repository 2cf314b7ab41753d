// The transport on Eclipse Cyclone DDS 0.10 (C API). The only file besides type_support.hpp
// and the generated conversions that includes a Cyclone header.
#include <dds/dds.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "cyclonedds/type_support.hpp"
#include "ros_user_data.hpp"
#include "viewplan/transport/ros_discovery.hpp"
#include "viewplan/transport/transport.hpp"

namespace viewplan::transport {

namespace cyclonedds {

void CheckBound(std::size_t length, std::size_t bound, const char* field) {
  if (length > bound) {
    throw TransportError("cyclonedds: field '" + std::string(field) + "' has " +
                         std::to_string(length) + " elements, more than its IDL bound " +
                         std::to_string(bound));
  }
}

namespace {

/// A Cyclone return code that is an error becomes a TransportError naming the call.
dds_entity_t Check(dds_entity_t result, const std::string& what) {
  if (result < 0) {
    throw TransportError("cyclonedds: " + what + " failed: " + dds_strretcode(result));
  }
  return result;
}

/// Owns one Cyclone entity; deleting it deletes its children.
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  Entity& operator=(Entity&& other) noexcept {
    Reset();
    handle_ = std::exchange(other.handle_, 0);
    return *this;
  }
  ~Entity() { Reset(); }
  dds_entity_t get() const { return handle_; }

 private:
  void Reset() {
    if (handle_ > 0) dds_delete(handle_);
    handle_ = 0;
  }
  dds_entity_t handle_ = 0;
};

struct QosDeleter {
  void operator()(dds_qos_t* qos) const { dds_delete_qos(qos); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

QosPtr EndpointQos(const Qos& qos, std::string_view idl_name) {
  QosPtr result(dds_create_qos());
  const std::string user_data = detail::RosEndpointUserData(idl_name);  // ROS 2's type hash
  if (!user_data.empty()) dds_qset_userdata(result.get(), user_data.data(), user_data.size());
  dds_qset_reliability(result.get(),
                       qos.reliability == Reliability::kReliable ? DDS_RELIABILITY_RELIABLE
                                                                 : DDS_RELIABILITY_BEST_EFFORT,
                       DDS_MSECS(100));
  dds_qset_durability(result.get(), qos.durability == Durability::kTransientLocal
                                        ? DDS_DURABILITY_TRANSIENT_LOCAL
                                        : DDS_DURABILITY_VOLATILE);
  dds_qset_history(result.get(), DDS_HISTORY_KEEP_LAST, qos.depth);
  // Cyclone keeps a transient-local writer's historical data (what a late reader gets) by
  // the durability-service QoS, whose default is keep-last 1; Fast DDS uses the history
  // depth (the contract test holds both to it). Without this a reader that matched after
  // the first two samples lost the first: a real-time run's tick 0, in 2 of 20 loaded runs.
  dds_qset_durability_service(result.get(), 0, DDS_HISTORY_KEEP_LAST, qos.depth,
                              DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  return result;
}

QosPtr PartitionQos(const Qos& qos) {
  QosPtr result(dds_create_qos());
  std::vector<const char*> names;
  for (const std::string& partition : qos.partitions) names.push_back(partition.c_str());
  if (!names.empty()) {
    dds_qset_partition(result.get(), static_cast<uint32_t>(names.size()), names.data());
  }
  return result;
}

/// Incompatible-QoS events other than a partition mismatch. Cyclone reports a peer in
/// another partition as incompatible (policy PARTITION); Fast DDS and the in-memory
/// transport do not, and another partition is isolation, not a conflict. Cyclone 0.10
/// calls no listener for a writer's offered-incompatible status, so both sides poll it:
/// each read adds the change since the previous read unless its last policy was PARTITION
/// (events of several policies between two reads count as the last one).
class IncompatibleQosCount {
 public:
  template <class Status>
  std::int32_t Add(const Status& status) {
    if (status.last_policy_id != DDS_PARTITION_QOS_POLICY_ID) {
      count_ += status.total_count_change;
    }
    return count_;
  }

 private:
  std::atomic<std::int32_t> count_{0};
};

/// The GUID Cyclone announces for an entity.
Guid GuidOf(dds_entity_t entity) {
  dds_guid_t guid{};
  Check(dds_get_guid(entity, &guid), "dds_get_guid");
  Guid result;
  std::copy(std::begin(guid.v), std::end(guid.v), result.begin());
  return result;
}

struct ListenerDeleter {
  void operator()(dds_listener_t* listener) const { dds_delete_listener(listener); }
};
using ListenerPtr = std::unique_ptr<dds_listener_t, ListenerDeleter>;

const CycloneType& TypeFor(const detail::PlainType& type) {
  const CycloneType* found = FindCycloneType(type.dds_type_name);
  if (found == nullptr) {
    throw TransportError(std::string("cyclonedds: no type support for ") + type.dds_type_name);
  }
  return *found;
}

class CycloneWriter final : public detail::WriterBackend {
 public:
  CycloneWriter(dds_entity_t participant, const std::string& topic, const CycloneType& type,
                const Qos& qos)
      : type_(type), sample_(type.sample_size / sizeof(std::max_align_t) + 1) {
    const std::string where = "topic '" + topic + "' (" + std::string(type.dds_type_name) + ")";
    topic_ = Entity(
        Check(dds_create_topic(participant, type.descriptor, topic.c_str(), nullptr, nullptr),
              "dds_create_topic for " + where));
    publisher_ = Entity(Check(dds_create_publisher(participant, PartitionQos(qos).get(), nullptr),
                              "dds_create_publisher for " + where));
    writer_ = Entity(Check(dds_create_writer(publisher_.get(), topic_.get(),
                                             EndpointQos(qos, type.idl_name).get(), nullptr),
                           "dds_create_writer on " + where + " with QoS " + Describe(qos)));
  }

  ~CycloneWriter() override {
    // Children first: the writer, then its publisher and topic.
    writer_ = Entity();
    publisher_ = Entity();
    topic_ = Entity();
  }

  void Write(const void* sample) override {
    std::fill(sample_.begin(), sample_.end(), std::max_align_t{});
    arena_.Clear();
    type_.to_vendor(sample, sample_.data(), arena_);
    Check(dds_write(writer_.get(), sample_.data()), "dds_write");
  }

  EndpointStatus Status() const override {
    dds_publication_matched_status_t matched{};
    dds_offered_incompatible_qos_status_t incompatible{};
    Check(dds_get_publication_matched_status(writer_.get(), &matched),
          "dds_get_publication_matched_status");
    Check(dds_get_offered_incompatible_qos_status(writer_.get(), &incompatible),
          "dds_get_offered_incompatible_qos_status");
    return {static_cast<std::int32_t>(matched.current_count), incompatible_qos_.Add(incompatible)};
  }

  Guid guid() const override { return GuidOf(writer_.get()); }

  bool WaitForAcknowledgments(std::chrono::nanoseconds timeout) override {
    const dds_return_t result = dds_wait_for_acks(writer_.get(), timeout.count());
    if (result == DDS_RETCODE_TIMEOUT) return false;
    Check(result, "dds_wait_for_acks");
    return true;
  }

 private:
  mutable IncompatibleQosCount incompatible_qos_;
  const CycloneType& type_;
  std::vector<std::max_align_t> sample_;  // the C struct dds_write() reads
  Arena arena_;
  Entity topic_;
  Entity publisher_;
  Entity writer_;
};

class CycloneReader final : public detail::ReaderBackend {
 public:
  CycloneReader(dds_entity_t participant, const std::string& topic, const CycloneType& type,
                const Qos& qos, std::shared_ptr<detail::DataNotifier> notifier)
      : type_(type), notifier_(std::move(notifier)) {
    const std::string where = "topic '" + topic + "' (" + std::string(type.dds_type_name) + ")";
    topic_ = Entity(
        Check(dds_create_topic(participant, type.descriptor, topic.c_str(), nullptr, nullptr),
              "dds_create_topic for " + where));
    subscriber_ = Entity(Check(dds_create_subscriber(participant, PartitionQos(qos).get(), nullptr),
                               "dds_create_subscriber for " + where));
    ListenerPtr listener(dds_create_listener(notifier_.get()));
    dds_lset_data_available(listener.get(), &CycloneReader::OnDataAvailable);
    const dds_entity_t reader = dds_create_reader(
        subscriber_.get(), topic_.get(), EndpointQos(qos, type.idl_name).get(), listener.get());
    reader_ = Entity(Check(reader, "dds_create_reader on " + where + " with QoS " + Describe(qos)));
  }

  ~CycloneReader() override {
    reader_ = Entity();  // waits for a listener call in progress
    subscriber_ = Entity();
    topic_ = Entity();
  }

  bool Take(void* sample) override {
    while (true) {
      void* loaned[1] = {nullptr};
      dds_sample_info_t info{};
      const dds_return_t count = Check(dds_take(reader_.get(), loaned, &info, 1, 1), "dds_take");
      if (count == 0) return false;
      const bool valid = info.valid_data;
      if (valid) type_.from_vendor(loaned[0], sample);
      dds_return_loan(reader_.get(), loaned, count);
      if (valid) return true;  // otherwise an instance-state change: look further
    }
  }

  EndpointStatus Status() const override {
    dds_subscription_matched_status_t matched{};
    dds_requested_incompatible_qos_status_t incompatible{};
    Check(dds_get_subscription_matched_status(reader_.get(), &matched),
          "dds_get_subscription_matched_status");
    Check(dds_get_requested_incompatible_qos_status(reader_.get(), &incompatible),
          "dds_get_requested_incompatible_qos_status");
    return {static_cast<std::int32_t>(matched.current_count), incompatible_qos_.Add(incompatible)};
  }

  Guid guid() const override { return GuidOf(reader_.get()); }

 private:
  // Runs on a Cyclone thread: only wakes the participant's Dispatch().
  static void OnDataAvailable(dds_entity_t /*reader*/, void* notifier) {
    static_cast<detail::DataNotifier*>(notifier)->Notify();
  }

  mutable IncompatibleQosCount incompatible_qos_;
  const CycloneType& type_;
  std::shared_ptr<detail::DataNotifier> notifier_;
  Entity topic_;
  Entity subscriber_;
  Entity reader_;
};

/// The configuration fragment for ROS 2's discovery settings, as rmw_cyclonedds writes it
/// (Jazzy), but for one thing: with SUBNET, multicast is for discovery only and user data
/// goes by unicast (AllowMulticast spdp). Over loopback multicast each fragment of a large
/// estimate went to every process of the domain, and floor_1000 at 100 Hz missed 14-16 % of
/// its deadlines instead of 9 % (docs/benchmarks.md, "Sending the data by unicast"); a
/// participant's locators tell its peers where to send, so ROS 2's nodes interoperate.
/// Empty for SYSTEM_DEFAULT: Cyclone's own configuration, untouched.
std::string DiscoveryFragment(const RosDiscovery& discovery) {
  using Range = RosDiscovery::Range;
  if (discovery.range == Range::kSystemDefault) return "";
  const bool localhost = discovery.range == Range::kLocalhost;
  // RosDiscoveryFromEnvironment keeps static peers only where ROS 2 uses them.
  const bool peers = !discovery.static_peers.empty();
  const bool no_multicast = localhost || discovery.range == Range::kOff;
  std::string xml = "<CycloneDDS><Domain><General><AllowMulticast>";
  xml += no_multicast ? "false" : "spdp";
  xml += "</AllowMulticast></General>";
  if (!peers && !no_multicast) return xml + "</Domain></CycloneDDS>";  // SUBNET without peers
  if (discovery.range == Range::kOff) {
    // A tag no other process has: nobody is discovered, not even on this host.
    xml += "<Discovery><ParticipantIndex>none</ParticipantIndex><Tag>ros_discovery_off_" +
           std::to_string(::getpid()) + "</Tag>";
  } else {
    xml +=
        "<Discovery><ParticipantIndex>auto</ParticipantIndex>"
        "<MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>";
  }
  if (localhost || peers) {
    xml += "<Peers>";
    if (localhost) xml += "<Peer address=\"localhost\"/>";
    for (const std::string& peer : discovery.static_peers)
      xml += "<Peer address=\"" + peer + "\"/>";
    xml += "</Peers>";
  }
  return xml + "</Discovery></Domain></CycloneDDS>";
}

std::mutex& DomainMutex() {
  static std::mutex mutex;
  return mutex;
}

/// A domain this process made with a configuration of its own (ConfigureDomain), deleted
/// with its last participant, as Cyclone deletes a domain it made implicitly. Left to the end
/// of the process, its threads ran on after OpenSSL's exit handler had cleaned up, and DDS
/// Security's crypto crashed them.
class ConfiguredDomain {
 public:
  explicit ConfiguredDomain(dds_entity_t handle) : handle_(handle) {}
  ConfiguredDomain(const ConfiguredDomain&) = delete;
  ConfiguredDomain& operator=(const ConfiguredDomain&) = delete;
  ~ConfiguredDomain() {
    std::lock_guard lock(DomainMutex());  // not while ConfigureDomain makes it again
    dds_delete(handle_);
  }

 private:
  dds_entity_t handle_;
};

/// Cyclone reads its configuration once per domain and process, when the domain is made:
/// the first participant of a domain makes it with the discovery fragment, then
/// CYCLONEDDS_URI (which may refine it: rmw_cyclonedds's order); later ones share it (null
/// when Cyclone's own configuration applies). The environment is the process's, so every
/// participant asks for the same.
std::shared_ptr<ConfiguredDomain> ConfigureDomain(std::uint32_t domain_id) {
  const RosDiscovery discovery = RosDiscoveryForParticipant();
  const std::string fragment = DiscoveryFragment(discovery);
  if (fragment.empty()) return nullptr;
  static std::map<std::uint32_t, std::weak_ptr<ConfiguredDomain>> configured;
  std::lock_guard lock(DomainMutex());
  std::weak_ptr<ConfiguredDomain>& entry = configured[domain_id];
  if (std::shared_ptr<ConfiguredDomain> domain = entry.lock()) return domain;
  const char* uri = std::getenv("CYCLONEDDS_URI");
  const std::string config = fragment + "," + (uri != nullptr ? uri : "");
  const dds_entity_t domain = dds_create_domain(domain_id, config.c_str());
  if (domain == DDS_RETCODE_PRECONDITION_NOT_MET) return nullptr;  // made already, implicitly
  Check(domain, "dds_create_domain " + std::to_string(domain_id) + " for " +
                    RangeName(discovery.range) + " discovery");
  auto made = std::make_shared<ConfiguredDomain>(domain);
  entry = made;
  return made;
}

class CycloneParticipant final : public Participant {
 public:
  explicit CycloneParticipant(const ParticipantOptions& options)
      : Participant(options), domain_(ConfigureDomain(options.domain_id)) {
    QosPtr qos(dds_create_qos());
    const std::string user_data = detail::RosParticipantUserData();
    dds_qset_userdata(qos.get(), user_data.data(), user_data.size());
    participant_ =
        Entity(Check(dds_create_participant(options.domain_id, qos.get(), nullptr),
                     "dds_create_participant on domain " + std::to_string(options.domain_id)));
  }

  std::string_view backend_name() const override { return "cyclonedds"; }
  Guid guid() const override { return GuidOf(participant_.get()); }

 protected:
  std::unique_ptr<detail::WriterBackend> CreateWriterBackend(const std::string& topic,
                                                             const detail::PlainType& type,
                                                             const Qos& qos) override {
    return std::make_unique<CycloneWriter>(participant_.get(), topic, TypeForTopic(topic, type),
                                           qos);
  }

  std::unique_ptr<detail::ReaderBackend> CreateReaderBackend(const std::string& topic,
                                                             const detail::PlainType& type,
                                                             const Qos& qos) override {
    return std::make_unique<CycloneReader>(participant_.get(), topic, TypeForTopic(topic, type),
                                           qos, notifier());
  }

 private:
  /// Cyclone 0.10 (XTypes) lets one participant use a topic name with several types; the
  /// other backends do not, and a second type on a topic is a mistake here: refuse it.
  const CycloneType& TypeForTopic(const std::string& topic, const detail::PlainType& type) {
    std::lock_guard lock(mutex_);
    const auto [entry, inserted] = topic_types_.emplace(topic, type.dds_type_name);
    if (!inserted && entry->second != type.dds_type_name) {
      throw TransportError("cyclonedds: topic '" + topic + "' has type " + entry->second +
                           " in this participant, not " + type.dds_type_name);
    }
    return TypeFor(type);
  }

  std::shared_ptr<ConfiguredDomain> domain_;  // deleted after participant_ (declared before it)
  Entity participant_;
  std::mutex mutex_;
  std::map<std::string, std::string> topic_types_;
};

}  // namespace
}  // namespace cyclonedds

std::unique_ptr<Participant> CreateDdsParticipant(const ParticipantOptions& options) {
  return std::make_unique<cyclonedds::CycloneParticipant>(options);
}

std::string_view DdsVendorName() { return "cyclonedds"; }

}  // namespace viewplan::transport
