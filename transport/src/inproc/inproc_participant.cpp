// The in-memory transport: the same API and the same matching rules as DDS (topic type,
// partitions, reliability and durability request/offer, keep-last depth, transient-local
// history), for tests and for running every service inside one process.
#include <algorithm>
#include <atomic>
#include <deque>
#include <list>
#include <map>
#include <mutex>

#include "viewplan/transport/transport.hpp"

namespace viewplan::transport {

namespace {

using detail::PlainType;
using detail::SamplePtr;

SamplePtr CopyOf(const PlainType& type, const void* sample) {
  SamplePtr copy(type.create(), type.destroy);
  type.copy(sample, copy.get());
  return copy;
}

bool PartitionsIntersect(const Qos& a, const Qos& b) {
  static const std::vector<std::string> kDefault{""};
  const auto& left = a.partitions.empty() ? kDefault : a.partitions;
  const auto& right = b.partitions.empty() ? kDefault : b.partitions;
  return std::any_of(left.begin(), left.end(), [&right](const std::string& partition) {
    return std::find(right.begin(), right.end(), partition) != right.end();
  });
}

/// DDS request/offer: a reader gets no more than a writer offers.
bool QosCompatible(const Qos& writer, const Qos& reader) {
  const bool reliability_ok = writer.reliability == Reliability::kReliable ||
                              reader.reliability == Reliability::kBestEffort;
  const bool durability_ok = writer.durability == Durability::kTransientLocal ||
                             reader.durability == Durability::kVolatile;
  return reliability_ok && durability_ok;
}

void PushKeepLast(std::deque<SamplePtr>& queue, SamplePtr sample, std::int32_t depth) {
  queue.push_back(std::move(sample));
  while (queue.size() > static_cast<std::size_t>(std::max(depth, 1))) queue.pop_front();
}

struct WriterEndpoint {
  Qos qos;
  std::deque<SamplePtr> history;  // last `depth` samples, kept only when transient-local
  std::int32_t incompatible_qos = 0;
};

struct ReaderEndpoint {
  Qos qos;
  std::shared_ptr<detail::DataNotifier> notifier;
  std::deque<SamplePtr> queue;
  std::int32_t incompatible_qos = 0;
};

struct Topic {
  const PlainType* type = nullptr;
  std::list<WriterEndpoint*> writers;
  std::list<ReaderEndpoint*> readers;
};

}  // namespace

class InProcessNetwork {
 public:
  std::mutex mutex;
  std::map<std::pair<std::uint32_t, std::string>, Topic> topics;
  std::uint32_t participants_made = 0;  // numbers the participants' made-up GUIDs

  /// The topic, created on first use; throws if it exists with another type.
  Topic& TopicFor(std::uint32_t domain_id, const std::string& name, const PlainType& type) {
    Topic& topic = topics[{domain_id, name}];
    if (topic.type == nullptr) topic.type = &type;
    if (std::string_view(topic.type->dds_type_name) != type.dds_type_name) {
      throw TransportError("inproc: topic '" + name + "' on domain " + std::to_string(domain_id) +
                           " has type " + topic.type->dds_type_name + ", not " +
                           type.dds_type_name);
    }
    return topic;
  }
};

namespace {

/// A made-up GUID in RTPS's layout: the participant's number in the last 4 bytes of the
/// prefix, then an entity id (RTPS's entity kinds: 0xc1 participant, 0x03 writer, 0x04
/// reader, each numbered from 1).
Guid MadeUpGuid(std::uint32_t participant, std::uint32_t entity, std::uint8_t kind) {
  Guid guid{};
  guid[0] = 0x01;  // not a vendor's: vendor ids start the prefix and 0x01 0x0f is not one
  guid[1] = 0x0f;
  for (int i = 0; i < 4; ++i) {
    guid[8 + i] = static_cast<std::uint8_t>(participant >> (24 - 8 * i));
    if (i < 3) guid[12 + i] = static_cast<std::uint8_t>(entity >> (16 - 8 * i));
  }
  guid[15] = kind;
  return guid;
}

class InProcessWriter final : public detail::WriterBackend {
 public:
  InProcessWriter(std::shared_ptr<InProcessNetwork> network, Topic& topic, const Qos& qos,
                  Guid guid)
      : network_(std::move(network)), topic_(topic), guid_(guid) {
    endpoint_.qos = qos;
    std::lock_guard lock(network_->mutex);
    for (ReaderEndpoint* reader : topic_.readers) {
      if (PartitionsIntersect(qos, reader->qos) && !QosCompatible(qos, reader->qos)) {
        ++endpoint_.incompatible_qos;
        ++reader->incompatible_qos;
      }
    }
    topic_.writers.push_back(&endpoint_);
  }

  ~InProcessWriter() override {
    std::lock_guard lock(network_->mutex);
    topic_.writers.remove(&endpoint_);
  }

  void Write(const void* sample) override {
    std::lock_guard lock(network_->mutex);
    for (ReaderEndpoint* reader : topic_.readers) {
      if (!Matches(*reader)) continue;
      PushKeepLast(reader->queue, CopyOf(*topic_.type, sample), reader->qos.depth);
      reader->notifier->Notify();
    }
    if (endpoint_.qos.durability == Durability::kTransientLocal) {
      PushKeepLast(endpoint_.history, CopyOf(*topic_.type, sample), endpoint_.qos.depth);
    }
  }

  EndpointStatus Status() const override {
    std::lock_guard lock(network_->mutex);
    EndpointStatus status;
    status.incompatible_qos = endpoint_.incompatible_qos;
    for (ReaderEndpoint* reader : topic_.readers) status.matched += Matches(*reader) ? 1 : 0;
    return status;
  }

  Guid guid() const override { return guid_; }

  /// Write() puts each sample in the matched readers' queues before it returns.
  bool WaitForAcknowledgments(std::chrono::nanoseconds /*timeout*/) override { return true; }

 private:
  bool Matches(const ReaderEndpoint& reader) const {
    return PartitionsIntersect(endpoint_.qos, reader.qos) &&
           QosCompatible(endpoint_.qos, reader.qos);
  }

  std::shared_ptr<InProcessNetwork> network_;
  Topic& topic_;  // topics are never removed from the network's map
  WriterEndpoint endpoint_;
  Guid guid_;
};

class InProcessReader final : public detail::ReaderBackend {
 public:
  InProcessReader(std::shared_ptr<InProcessNetwork> network, Topic& topic, const Qos& qos,
                  std::shared_ptr<detail::DataNotifier> notifier, Guid guid)
      : network_(std::move(network)), topic_(topic), guid_(guid) {
    endpoint_.qos = qos;
    endpoint_.notifier = std::move(notifier);
    std::lock_guard lock(network_->mutex);
    for (WriterEndpoint* writer : topic_.writers) {
      if (!PartitionsIntersect(writer->qos, qos)) continue;
      if (!QosCompatible(writer->qos, qos)) {
        ++endpoint_.incompatible_qos;
        ++writer->incompatible_qos;
        continue;
      }
      if (qos.durability == Durability::kTransientLocal) {
        for (const SamplePtr& old : writer->history) {
          PushKeepLast(endpoint_.queue, CopyOf(*topic_.type, old.get()), qos.depth);
        }
      }
    }
    topic_.readers.push_back(&endpoint_);
  }

  ~InProcessReader() override {
    std::lock_guard lock(network_->mutex);
    topic_.readers.remove(&endpoint_);
  }

  bool Take(void* sample) override {
    std::lock_guard lock(network_->mutex);
    if (endpoint_.queue.empty()) return false;
    topic_.type->move(endpoint_.queue.front().get(), sample);
    endpoint_.queue.pop_front();
    return true;
  }

  EndpointStatus Status() const override {
    std::lock_guard lock(network_->mutex);
    EndpointStatus status;
    status.incompatible_qos = endpoint_.incompatible_qos;
    for (WriterEndpoint* writer : topic_.writers) {
      status.matched += PartitionsIntersect(writer->qos, endpoint_.qos) &&
                                QosCompatible(writer->qos, endpoint_.qos)
                            ? 1
                            : 0;
    }
    return status;
  }

  Guid guid() const override { return guid_; }

 private:
  std::shared_ptr<InProcessNetwork> network_;
  Topic& topic_;
  ReaderEndpoint endpoint_;
  Guid guid_;
};

class InProcessParticipant final : public Participant {
 public:
  InProcessParticipant(std::shared_ptr<InProcessNetwork> network, ParticipantOptions options)
      : Participant(std::move(options)), network_(std::move(network)) {
    std::lock_guard lock(network_->mutex);
    number_ = ++network_->participants_made;
  }

  std::string_view backend_name() const override { return "inproc"; }
  Guid guid() const override { return MadeUpGuid(number_, 1, 0xc1); }

 protected:
  std::unique_ptr<detail::WriterBackend> CreateWriterBackend(const std::string& topic,
                                                             const PlainType& type,
                                                             const Qos& qos) override {
    Topic& entry = LockedTopic(topic, type);
    return std::make_unique<InProcessWriter>(network_, entry, qos,
                                             MadeUpGuid(number_, ++endpoints_made_, 0x03));
  }

  std::unique_ptr<detail::ReaderBackend> CreateReaderBackend(const std::string& topic,
                                                             const PlainType& type,
                                                             const Qos& qos) override {
    Topic& entry = LockedTopic(topic, type);
    return std::make_unique<InProcessReader>(network_, entry, qos, notifier(),
                                             MadeUpGuid(number_, ++endpoints_made_, 0x04));
  }

 private:
  Topic& LockedTopic(const std::string& topic, const PlainType& type) {
    std::lock_guard lock(network_->mutex);
    return network_->TopicFor(options().domain_id, topic, type);
  }

  std::shared_ptr<InProcessNetwork> network_;
  std::uint32_t number_ = 0;
  std::atomic<std::uint32_t> endpoints_made_{0};
};

}  // namespace

std::shared_ptr<InProcessNetwork> CreateInProcessNetwork() {
  return std::make_shared<InProcessNetwork>();
}

std::unique_ptr<Participant> CreateInProcessParticipant(std::shared_ptr<InProcessNetwork> network,
                                                        const ParticipantOptions& options) {
  if (!network) throw TransportError("inproc: no network given");
  return std::make_unique<InProcessParticipant>(std::move(network), options);
}

}  // namespace viewplan::transport
