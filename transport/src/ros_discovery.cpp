#include "viewplan/transport/ros_discovery.hpp"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <stdexcept>

namespace viewplan::transport {

namespace {

std::string Environment(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr ? value : "";
}

std::vector<std::string> SplitPeers(const std::string& list) {
  std::vector<std::string> peers;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t end = std::min(list.find(';', start), list.size());
    if (end > start) peers.push_back(list.substr(start, end - start));
    start = end + 1;
  }
  return peers;
}

}  // namespace

RosDiscovery RosDiscoveryFromEnvironment() {
  RosDiscovery discovery;
  if (Environment("ROS_LOCALHOST_ONLY") == "1") {  // rcl: it wins, and drops the peers
    discovery.range = RosDiscovery::Range::kLocalhost;
    if (!Environment("ROS_STATIC_PEERS").empty()) {
      discovery.warnings.push_back("ROS_LOCALHOST_ONLY=1: ROS_STATIC_PEERS is ignored");
    }
    return discovery;
  }
  const std::string range = Environment("ROS_AUTOMATIC_DISCOVERY_RANGE");
  if (range.empty() || range == "SUBNET") {
    discovery.range = RosDiscovery::Range::kSubnet;
  } else if (range == "LOCALHOST") {
    discovery.range = RosDiscovery::Range::kLocalhost;
  } else if (range == "OFF") {
    discovery.range = RosDiscovery::Range::kOff;
  } else if (range == "SYSTEM_DEFAULT") {
    discovery.range = RosDiscovery::Range::kSystemDefault;
  } else {
    discovery.range = RosDiscovery::Range::kLocalhost;
    discovery.warnings.push_back("ROS_AUTOMATIC_DISCOVERY_RANGE='" + range +
                                 "' is not SUBNET, LOCALHOST, OFF or SYSTEM_DEFAULT: LOCALHOST");
  }
  discovery.static_peers = SplitPeers(Environment("ROS_STATIC_PEERS"));
  const bool peers_used = discovery.range == RosDiscovery::Range::kSubnet ||
                          discovery.range == RosDiscovery::Range::kLocalhost;
  if (!peers_used && !discovery.static_peers.empty()) {
    discovery.warnings.push_back(std::string("ROS_STATIC_PEERS is ignored with ") +
                                 RangeName(discovery.range));
    discovery.static_peers.clear();
  }
  return discovery;
}

RosDiscovery RosDiscoveryForParticipant() {
  RosDiscovery discovery = RosDiscoveryFromEnvironment();
  static std::once_flag warned;
  std::call_once(warned, [&discovery] {
    for (const std::string& warning : discovery.warnings) {
      std::cerr << "viewplan: " << warning << "\n";
    }
  });
  return discovery;
}

const char* RangeName(RosDiscovery::Range range) {
  switch (range) {
    case RosDiscovery::Range::kSubnet:
      return "SUBNET";
    case RosDiscovery::Range::kLocalhost:
      return "LOCALHOST";
    case RosDiscovery::Range::kOff:
      return "OFF";
    case RosDiscovery::Range::kSystemDefault:
      return "SYSTEM_DEFAULT";
  }
  return "?";
}

std::optional<std::uint32_t> RosDomainIdFromEnvironment() {
  const std::string text = Environment("ROS_DOMAIN_ID");
  if (text.empty()) return std::nullopt;
  std::uint32_t domain = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), domain);
  if (error != std::errc() || end != text.data() + text.size() || domain > 232) {
    throw std::invalid_argument("ROS_DOMAIN_ID: want a domain id 0-232, got '" + text + "'");
  }
  return domain;
}

}  // namespace viewplan::transport
