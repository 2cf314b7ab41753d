#include "viewplan/transport/ros_graph.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "viewplan/wire/rmw_dds_common/msg/ParticipantEntitiesInfo.hpp"
#include "viewplan/wire/rmw_dds_common_humble/msg/ParticipantEntitiesInfo.hpp"

namespace viewplan::transport {

namespace {

constexpr const char* kDiscoveryTopic = "ros_discovery_info";

/// A GUID in a Gid of either layout: its 16 bytes, then zeros (Humble's 24).
template <class Gid>
Gid GidOf(const Guid& guid) {
  Gid gid;
  std::fill(gid.data.begin(), gid.data.end(), std::uint8_t{0});
  std::copy(guid.begin(), guid.end(), gid.data.begin());
  return gid;
}

template <class Gid>
std::vector<Gid> GidsOf(const std::vector<Guid>& guids) {
  std::vector<Gid> gids;
  gids.reserve(guids.size());
  for (const Guid& guid : guids) gids.push_back(GidOf<Gid>(guid));
  return gids;
}

bool IsNameCharacter(char c, bool first) {
  const bool letter = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
  return letter || (!first && c >= '0' && c <= '9');
}

bool IsRosName(std::string_view name) {
  if (name.empty()) return false;
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (!IsNameCharacter(name[i], i == 0)) return false;
  }
  return true;
}

}  // namespace

RosDistro ParseRosDistro(std::string_view name) {
  if (name == "humble") return RosDistro::kHumble;
  if (name == "iron") return RosDistro::kIron;
  if (name == "jazzy") return RosDistro::kJazzy;
  if (name == "rolling") return RosDistro::kRolling;
  throw std::invalid_argument("unknown ROS 2 distribution '" + std::string(name) +
                              "' (humble, iron, jazzy or rolling)");
}

const char* RosDistroName(RosDistro distro) {
  switch (distro) {
    case RosDistro::kHumble:
      return "humble";
    case RosDistro::kIron:
      return "iron";
    case RosDistro::kJazzy:
      return "jazzy";
    case RosDistro::kRolling:
      return "rolling";
  }
  return "?";
}

std::size_t GidSize(RosDistro distro) { return distro == RosDistro::kHumble ? 24 : 16; }

void CheckRosNodeName(const RosNodeName& node) {
  if (!IsRosName(node.name)) {
    throw std::invalid_argument("'" + node.name +
                                "' is not a ROS 2 node name ([A-Za-z_][A-Za-z0-9_]*)");
  }
  // The namespace's names are the run settings' to check (ros::CheckNamespace).
  if (node.name_space.empty() || node.name_space.front() != '/') {
    throw std::invalid_argument("ROS 2 namespace '" + node.name_space + "' does not start with /");
  }
}

/// Writes the participant's ParticipantEntitiesInfo in one distro's layout.
class RosGraphPresence::Publisher {
 public:
  virtual ~Publisher() = default;
  virtual void Publish(const Guid& participant, const RosNodeName& node,
                       const std::vector<Guid>& readers, const std::vector<Guid>& writers) = 0;
};

namespace {

template <class Info>
class PublisherOf final : public RosGraphPresence::Publisher {
 public:
  explicit PublisherOf(Participant& participant)
      : writer_(participant.CreateWriter<Info>(kDiscoveryTopic, QosFor(QosProfile::kLatched))) {}

  void Publish(const Guid& participant, const RosNodeName& node, const std::vector<Guid>& readers,
               const std::vector<Guid>& writers) override {
    using Gid = decltype(Info::gid);
    Info info;
    info.gid = GidOf<Gid>(participant);
    auto& entry = info.node_entities_info_seq.emplace_back();
    entry.node_namespace = node.name_space;
    entry.node_name = node.name;
    entry.reader_gid_seq = GidsOf<Gid>(readers);
    entry.writer_gid_seq = GidsOf<Gid>(writers);
    writer_.Write(info);
  }

 private:
  Writer<Info> writer_;
};

}  // namespace

RosGraphPresence::RosGraphPresence(Participant& participant, RosNodeName node, RosDistro distro)
    : participant_(participant), node_(std::move(node)) {
  CheckRosNodeName(node_);
  if (distro == RosDistro::kHumble) {
    publisher_ =
        std::make_unique<PublisherOf<wire::rmw_dds_common_humble::msg::ParticipantEntitiesInfo>>(
            participant_);
  } else {
    publisher_ = std::make_unique<PublisherOf<wire::rmw_dds_common::msg::ParticipantEntitiesInfo>>(
        participant_);
  }
  participant_.SetEndpointObserver([this](const EndpointEvent& event) { OnEndpoint(event); });
  publisher_->Publish(participant_.guid(), node_, readers_, writers_);  // the node, no endpoint yet
}

RosGraphPresence::~RosGraphPresence() { participant_.SetEndpointObserver(nullptr); }

void RosGraphPresence::OnEndpoint(const EndpointEvent& event) {
  if (event.topic == kDiscoveryTopic) return;  // the context's, not the node's (as in rmw)
  std::vector<Guid>& list = event.kind == EndpointEvent::Kind::kWriter ? writers_ : readers_;
  if (event.created) {
    list.push_back(event.guid);
  } else {
    list.erase(std::remove(list.begin(), list.end(), event.guid), list.end());
  }
  publisher_->Publish(participant_.guid(), node_, readers_, writers_);
}

}  // namespace viewplan::transport
