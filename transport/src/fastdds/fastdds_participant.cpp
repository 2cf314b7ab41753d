// The transport on eProsima Fast DDS 2.9. The only file besides type_support.hpp and the
// generated conversions that includes a Fast DDS header.
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <algorithm>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include "fastdds/type_support.hpp"
#include "ros_user_data.hpp"
#include "viewplan/transport/ros_discovery.hpp"
#include "viewplan/transport/transport.hpp"

namespace viewplan::transport {

namespace fastdds {

namespace dds = eprosima::fastdds::dds;

void CheckBound(std::size_t length, std::size_t bound, const char* field) {
  if (length > bound) {
    throw TransportError("fastdds: field '" + std::string(field) + "' has " +
                         std::to_string(length) + " elements, more than its IDL bound " +
                         std::to_string(bound));
  }
}

namespace {

/// Keeps the last error Fast DDS logged: its API returns nullptr or a bare return code, and
/// says why only in its log. The default console output stays as it is.
class LastErrorLog final : public dds::LogConsumer {
 public:
  static LastErrorLog& Instance() {
    static LastErrorLog* instance = [] {
      auto consumer = std::make_unique<LastErrorLog>();
      LastErrorLog* raw = consumer.get();
      dds::Log::RegisterConsumer(std::move(consumer));  // the log owns it from here
      return raw;
    }();
    return *instance;
  }

  void Consume(const dds::Log::Entry& entry) override {
    if (entry.kind != dds::Log::Kind::Error) return;
    std::lock_guard lock(mutex_);
    last_error_ = "[" + std::string(entry.context.category ? entry.context.category : "") + "] " +
                  entry.message;
  }

  /// The error logged since the last call, or a generic text.
  std::string Take() {
    dds::Log::Flush();
    std::lock_guard lock(mutex_);
    std::string text = last_error_.empty() ? "(Fast DDS logged no reason)" : last_error_;
    last_error_.clear();
    return text;
  }

 private:
  std::mutex mutex_;
  std::string last_error_;
};

[[noreturn]] void Fail(const std::string& what) {
  throw TransportError("fastdds: " + what + " failed: " + LastErrorLog::Instance().Take());
}

void CheckReturn(const eprosima::fastrtps::types::ReturnCode_t& code, const std::string& what) {
  if (code != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) Fail(what);
}

dds::PublisherQos PublisherQosFor(const Qos& qos) {
  dds::PublisherQos result = dds::PUBLISHER_QOS_DEFAULT;
  for (const std::string& partition : qos.partitions)
    result.partition().push_back(partition.c_str());
  return result;
}

dds::SubscriberQos SubscriberQosFor(const Qos& qos) {
  dds::SubscriberQos result = dds::SUBSCRIBER_QOS_DEFAULT;
  for (const std::string& partition : qos.partitions)
    result.partition().push_back(partition.c_str());
  return result;
}

template <class EndpointQos>
EndpointQos EndpointQosFor(EndpointQos result, const Qos& qos, std::string_view idl_name) {
  const std::string user_data = detail::RosEndpointUserData(idl_name);  // ROS 2's type hash
  result.user_data().data_vec({user_data.begin(), user_data.end()});
  result.reliability().kind = qos.reliability == Reliability::kReliable
                                  ? dds::RELIABLE_RELIABILITY_QOS
                                  : dds::BEST_EFFORT_RELIABILITY_QOS;
  result.durability().kind = qos.durability == Durability::kTransientLocal
                                 ? dds::TRANSIENT_LOCAL_DURABILITY_QOS
                                 : dds::VOLATILE_DURABILITY_QOS;
  result.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  result.history().depth = qos.depth;
  return result;
}

/// A Fast DDS GUID as RTPS orders it: the prefix, then the entity id.
Guid GuidOf(const eprosima::fastrtps::rtps::GUID_t& guid) {
  Guid result;
  const auto after_prefix =
      std::copy(std::begin(guid.guidPrefix.value), std::end(guid.guidPrefix.value), result.begin());
  std::copy(std::begin(guid.entityId.value), std::end(guid.entityId.value), after_prefix);
  return result;
}

const FastDdsType& TypeFor(const detail::PlainType& type) {
  const FastDdsType* found = FindFastDdsType(type.dds_type_name);
  if (found == nullptr) {
    throw TransportError(std::string("fastdds: no type support for ") + type.dds_type_name);
  }
  return *found;
}

/// ROS 2's discovery settings on a participant's QoS, as rmw_fastrtps applies them (Jazzy).
void ApplyDiscovery(const RosDiscovery& discovery, bool shared_memory,
                    dds::DomainParticipantQos& qos) {
  using Range = RosDiscovery::Range;
  namespace rtps = eprosima::fastrtps::rtps;
  auto& builtin = qos.wire_protocol().builtin;
  if (discovery.range == Range::kOff || discovery.range == Range::kLocalhost) {
    builtin.metatrafficMulticastLocatorList.clear();
    // A unicast locator of the defaults, so that no multicast one is added for discovery.
    builtin.metatrafficUnicastLocatorList.push_back(rtps::Locator_t());
  }
  if (discovery.range == Range::kOff) {  // nobody but this participant
    qos.allocation().participants.initial = 1;
    qos.allocation().participants.maximum = 1;
    qos.allocation().participants.increment = 0;
  }
  if (discovery.range == Range::kLocalhost) {
    qos.transport().use_builtin_transports = false;
    qos.transport().user_transports.clear();
    if (shared_memory) {
      qos.transport().user_transports.push_back(
          std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
    }
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    udp->maxInitialPeersRange = 32;  // participants on this host it looks for, as rmw_fastrtps
    qos.transport().user_transports.push_back(udp);
  }
  for (const std::string& peer : discovery.static_peers) {  // SUBNET and LOCALHOST only
    const auto addresses = rtps::IPLocator::resolveNameDNS(peer);
    if (addresses.first.empty()) {
      throw TransportError("fastdds: ROS_STATIC_PEERS: cannot resolve '" + peer + "' (IPv4)");
    }
    rtps::Locator_t locator;  // no port: every participant's, up to maxInitialPeersRange
    rtps::IPLocator::setIPv4(locator, *addresses.first.begin());
    builtin.initialPeersList.push_back(locator);
  }
  if (discovery.range == Range::kLocalhost) {
    rtps::Locator_t localhost;
    rtps::IPLocator::setIPv4(localhost, "127.0.0.1");
    builtin.initialPeersList.push_back(localhost);
  }
  if (discovery.range == Range::kSubnet && !builtin.initialPeersList.empty()) {
    rtps::Locator_t multicast;  // announce on the multicast address as well
    rtps::IPLocator::setIPv4(multicast, 239, 255, 0, 1);
    builtin.initialPeersList.push_back(multicast);
  }
}

constexpr std::uint32_t kMaxDomainId = 232;

/// The DomainParticipant and its topics; writers and readers share it, so it is deleted
/// only after the last of them.
class Core {
 public:
  explicit Core(const ParticipantOptions& options) {
    // Fast DDS 2.9 calls exit() from create_participant when 7400 + 250 * domain + offsets
    // exceeds the UDP port range, instead of returning an error: refuse such ids first.
    if (options.domain_id > kMaxDomainId) {
      throw TransportError("fastdds: domain id " + std::to_string(options.domain_id) +
                           " is out of range 0.." + std::to_string(kMaxDomainId) +
                           " (its RTPS ports would exceed 65535)");
    }
    LastErrorLog::Instance();
    // VIEWPLAN_FASTDDS_LOG=warning or info: Fast DDS's own log, that verbose (to find out
    // why two participants do not match, e.g. a failed DDS Security handshake).
    if (const char* level = std::getenv("VIEWPLAN_FASTDDS_LOG")) {
      const std::string name = level;
      if (name == "warning") dds::Log::SetVerbosity(dds::Log::Warning);
      if (name == "info") dds::Log::SetVerbosity(dds::Log::Info);
    }
    // The factory's default QoS, which is the default profile of the XML file named by
    // FASTRTPS_DEFAULT_PROFILES_FILE (UDP-only transport in containers, DDS Security
    // properties: deploy/). A copy of PARTICIPANT_QOS_DEFAULT would not be: only that
    // object itself stands for the factory's default.
    dds::DomainParticipantFactory* factory = dds::DomainParticipantFactory::get_instance();
    factory->load_profiles();
    dds::DomainParticipantQos qos = factory->get_default_participant_qos();
    qos.name(options.name);
    const std::string user_data = detail::RosParticipantUserData();
    qos.user_data().data_vec({user_data.begin(), user_data.end()});
    if (!options.shared_memory) {
      qos.transport().use_builtin_transports = false;
      qos.transport().user_transports = {
          std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>()};
    }
    ApplyDiscovery(RosDiscoveryForParticipant(), options.shared_memory, qos);
    participant_ = factory->create_participant(options.domain_id, qos);
    if (participant_ == nullptr) {
      Fail("create_participant on domain " + std::to_string(options.domain_id));
    }
  }

  ~Core() {
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }

  dds::DomainParticipant* participant() const { return participant_; }

  /// The topic, created (and its type registered) on first use.
  dds::Topic* TopicFor(const std::string& name, const FastDdsType& type) {
    std::lock_guard lock(mutex_);
    auto found = topics_.find(name);
    if (found != topics_.end()) {
      if (found->second->get_type_name() != type.dds_type_name) {
        throw TransportError("fastdds: topic '" + name + "' has type " +
                             found->second->get_type_name() + " in this participant, not " +
                             std::string(type.dds_type_name));
      }
      return found->second;
    }
    if (registered_types_.insert(std::string(type.dds_type_name)).second) {
      eprosima::fastdds::dds::TopicDataType* vendor_type = type.create_type_support();
      vendor_type->setName(std::string(type.dds_type_name).c_str());  // `//@dds_type_name`
      dds::TypeSupport support(vendor_type);
      CheckReturn(support.register_type(participant_),
                  "register_type " + std::string(type.dds_type_name));
    }
    dds::Topic* topic =
        participant_->create_topic(name, std::string(type.dds_type_name), dds::TOPIC_QOS_DEFAULT);
    if (topic == nullptr) Fail("create_topic '" + name + "'");
    topics_[name] = topic;
    return topic;
  }

 private:
  dds::DomainParticipant* participant_ = nullptr;
  std::mutex mutex_;
  std::map<std::string, dds::Topic*> topics_;
  std::set<std::string> registered_types_;
};

constexpr std::chrono::milliseconds kHeartbeatPeriod{100};

eprosima::fastrtps::Duration_t DurationOf(std::chrono::nanoseconds duration) {
  const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(duration);
  return {static_cast<std::int32_t>(seconds.count()),
          static_cast<std::uint32_t>((duration - seconds).count())};
}

class FastDdsWriter final : public detail::WriterBackend {
 public:
  FastDdsWriter(std::shared_ptr<Core> core, const std::string& topic, const FastDdsType& type,
                const Qos& qos)
      : core_(std::move(core)), type_(type), sample_(type.create_sample(), type.destroy_sample) {
    dds::Topic* dds_topic = core_->TopicFor(topic, type);
    publisher_ = core_->participant()->create_publisher(PublisherQosFor(qos));
    if (publisher_ == nullptr) Fail("create_publisher for topic '" + topic + "'");
    dds::DataWriterQos writer_qos = EndpointQosFor(dds::DATAWRITER_QOS_DEFAULT, qos, type.idl_name);
    // Cyclone's heartbeat interval (100 ms), not Fast DDS's 3 s: a reader acknowledges (and
    // asks again for a lost sample) when a heartbeat comes, and a service waits for the
    // acknowledgments before it says DONE (Participant::WaitForAcknowledgments).
    writer_qos.reliable_writer_qos().times.heartbeatPeriod = DurationOf(kHeartbeatPeriod);
    writer_ = publisher_->create_datawriter(dds_topic, writer_qos);
    if (writer_ == nullptr) {
      Fail("create_datawriter on topic '" + topic + "' with QoS " + Describe(qos));
    }
  }

  ~FastDdsWriter() override {
    publisher_->delete_datawriter(writer_);
    core_->participant()->delete_publisher(publisher_);
  }

  void Write(const void* sample) override {
    type_.to_vendor(sample, sample_.get());
    if (!writer_->write(sample_.get())) Fail("write");
  }

  EndpointStatus Status() const override {
    dds::PublicationMatchedStatus matched;
    dds::OfferedIncompatibleQosStatus incompatible;
    CheckReturn(writer_->get_publication_matched_status(matched), "get_publication_matched_status");
    CheckReturn(writer_->get_offered_incompatible_qos_status(incompatible),
                "get_offered_incompatible_qos_status");
    return {matched.current_count, static_cast<std::int32_t>(incompatible.total_count)};
  }

  Guid guid() const override { return GuidOf(writer_->guid()); }

  bool WaitForAcknowledgments(std::chrono::nanoseconds timeout) override {
    using Code = eprosima::fastrtps::types::ReturnCode_t;
    const Code result = writer_->wait_for_acknowledgments(DurationOf(timeout));
    // Fast DDS 2.9 reports the timeout as RETCODE_ERROR (seen with a stopped reader).
    if (result == Code::RETCODE_TIMEOUT || result == Code::RETCODE_ERROR) return false;
    CheckReturn(result, "wait_for_acknowledgments");
    return true;
  }

 private:
  std::shared_ptr<Core> core_;
  const FastDdsType& type_;
  std::unique_ptr<void, void (*)(void*)> sample_;
  dds::Publisher* publisher_ = nullptr;
  dds::DataWriter* writer_ = nullptr;
};

/// Runs on a Fast DDS thread: only wakes the participant's Dispatch().
class WakeOnData final : public dds::DataReaderListener {
 public:
  explicit WakeOnData(std::shared_ptr<detail::DataNotifier> notifier)
      : notifier_(std::move(notifier)) {}
  void on_data_available(dds::DataReader* /*reader*/) override { notifier_->Notify(); }

 private:
  std::shared_ptr<detail::DataNotifier> notifier_;
};

class FastDdsReader final : public detail::ReaderBackend {
 public:
  FastDdsReader(std::shared_ptr<Core> core, const std::string& topic, const FastDdsType& type,
                const Qos& qos, std::shared_ptr<detail::DataNotifier> notifier)
      : core_(std::move(core)),
        type_(type),
        sample_(type.create_sample(), type.destroy_sample),
        listener_(std::move(notifier)) {
    dds::Topic* dds_topic = core_->TopicFor(topic, type);
    subscriber_ = core_->participant()->create_subscriber(SubscriberQosFor(qos));
    if (subscriber_ == nullptr) Fail("create_subscriber for topic '" + topic + "'");
    reader_ = subscriber_->create_datareader(
        dds_topic, EndpointQosFor(dds::DATAREADER_QOS_DEFAULT, qos, type.idl_name), &listener_,
        dds::StatusMask::data_available());
    if (reader_ == nullptr) {
      Fail("create_datareader on topic '" + topic + "' with QoS " + Describe(qos));
    }
  }

  ~FastDdsReader() override {
    subscriber_->delete_datareader(reader_);  // before the listener goes
    core_->participant()->delete_subscriber(subscriber_);
  }

  bool Take(void* sample) override {
    dds::SampleInfo info;
    while (reader_->take_next_sample(sample_.get(), &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) {
        type_.from_vendor(sample_.get(), sample);
        return true;
      }
    }
    return false;
  }

  EndpointStatus Status() const override {
    dds::SubscriptionMatchedStatus matched;
    dds::RequestedIncompatibleQosStatus incompatible;
    CheckReturn(reader_->get_subscription_matched_status(matched),
                "get_subscription_matched_status");
    CheckReturn(reader_->get_requested_incompatible_qos_status(incompatible),
                "get_requested_incompatible_qos_status");
    return {matched.current_count, static_cast<std::int32_t>(incompatible.total_count)};
  }

  Guid guid() const override { return GuidOf(reader_->guid()); }

 private:
  std::shared_ptr<Core> core_;
  const FastDdsType& type_;
  std::unique_ptr<void, void (*)(void*)> sample_;
  WakeOnData listener_;
  dds::Subscriber* subscriber_ = nullptr;
  dds::DataReader* reader_ = nullptr;
};

class FastDdsParticipant final : public Participant {
 public:
  explicit FastDdsParticipant(const ParticipantOptions& options)
      : Participant(options), core_(std::make_shared<Core>(options)) {}

  std::string_view backend_name() const override { return "fastdds"; }
  Guid guid() const override { return GuidOf(core_->participant()->guid()); }

 protected:
  std::unique_ptr<detail::WriterBackend> CreateWriterBackend(const std::string& topic,
                                                             const detail::PlainType& type,
                                                             const Qos& qos) override {
    return std::make_unique<FastDdsWriter>(core_, topic, TypeFor(type), qos);
  }

  std::unique_ptr<detail::ReaderBackend> CreateReaderBackend(const std::string& topic,
                                                             const detail::PlainType& type,
                                                             const Qos& qos) override {
    return std::make_unique<FastDdsReader>(core_, topic, TypeFor(type), qos, notifier());
  }

 private:
  std::shared_ptr<Core> core_;
};

}  // namespace
}  // namespace fastdds

std::unique_ptr<Participant> CreateDdsParticipant(const ParticipantOptions& options) {
  return std::make_unique<fastdds::FastDdsParticipant>(options);
}

std::string_view DdsVendorName() { return "fastdds"; }

}  // namespace viewplan::transport
