// A participant as a ROS 2 node: what makes `ros2 node list` show a viewplan service and
// `ros2 topic info -v` name the node of each of its endpoints, without linking ROS 2.
//
// ROS 2 (Humble and later) learns which node owns which DDS endpoint from the topic
// `ros_discovery_info` (no `rt/` prefix): every participant publishes there one
// rmw_dds_common/msg/ParticipantEntitiesInfo, its own GUID and, for each of its nodes, the
// node's namespace, name and the GUIDs ("Gids") of its readers and writers; reliable,
// transient-local, keep-last 1, published again whenever an endpoint comes or goes. A
// Gid is the endpoint's 16-byte GUID; Humble's message holds it in 24 bytes (zero-padded),
// Iron's and later's in 16, so the two cannot read each other's: --ros-distro chooses.
//
//   auto participant = CreateDdsParticipant({.domain_id = 17, .name = "camera/wide"});
//   RosGraphPresence node(*participant, {"camera_wide", "/viewplan"}, RosDistro::kJazzy);
//   ... create the service's writers and readers: each is announced as the node's ...
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "viewplan/transport/transport.hpp"

namespace viewplan::transport {

/// The ROS 2 release whose layout of ros_discovery_info a participant publishes.
enum class RosDistro { kHumble, kIron, kJazzy, kRolling };

/// "humble", "iron", "jazzy" or "rolling"; throws std::invalid_argument for anything else.
RosDistro ParseRosDistro(std::string_view name);
const char* RosDistroName(RosDistro distro);
/// The bytes of a Gid on the wire: 24 for Humble, 16 from Iron on.
std::size_t GidSize(RosDistro distro);

/// A ROS 2 node's name ([A-Za-z_][A-Za-z0-9_]*) and namespace ("/" or "/a/b").
struct RosNodeName {
  std::string name;
  std::string name_space = "/";
};

/// Throws std::invalid_argument unless `node` has a valid ROS 2 node name and an absolute
/// namespace (whose names the caller checks: services' ros::CheckNamespace).
void CheckRosNodeName(const RosNodeName& node);

/// One ROS 2 node on `participant`, announced on `ros_discovery_info` for as long as it
/// lives: every writer and reader the participant creates from now on (but the one on
/// ros_discovery_info itself) is the node's, until it is deleted. The participant must
/// outlive it; endpoints created before it are not announced.
class RosGraphPresence {
 public:
  RosGraphPresence(Participant& participant, RosNodeName node, RosDistro distro);
  ~RosGraphPresence();
  RosGraphPresence(const RosGraphPresence&) = delete;
  RosGraphPresence& operator=(const RosGraphPresence&) = delete;

  /// The GUIDs announced now, in creation order.
  const std::vector<Guid>& writers() const { return writers_; }
  const std::vector<Guid>& readers() const { return readers_; }

  class Publisher;  // the ros_discovery_info writer of one distro's layout (ros_graph.cpp)

 private:
  void OnEndpoint(const EndpointEvent& event);

  Participant& participant_;
  RosNodeName node_;
  std::vector<Guid> writers_;
  std::vector<Guid> readers_;
  std::unique_ptr<Publisher> publisher_;
};

}  // namespace viewplan::transport
