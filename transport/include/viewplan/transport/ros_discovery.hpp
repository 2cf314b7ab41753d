// ROS 2's discovery settings, read from the environment the way rcl reads them (Iron and
// later), so that a viewplan participant finds, and is found by, the same peers as a ROS 2
// node started beside it. CreateDdsParticipant() applies them on both vendors the way the
// rmw layers do (docs/ros2.md "Discovery settings"):
//
//   ROS_AUTOMATIC_DISCOVERY_RANGE  SUBNET (unset or empty: the default), LOCALHOST, OFF or
//                                  SYSTEM_DEFAULT; anything else is taken as LOCALHOST,
//                                  with a warning, as rcl does
//   ROS_STATIC_PEERS               hosts to discover besides, separated by ';'
//                                  (LOCALHOST and SUBNET only)
//   ROS_LOCALHOST_ONLY=1           the older switch: LOCALHOST, static peers ignored
//   ROS_DOMAIN_ID                  the domain when none is given (RosDomainIdFromEnvironment)
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace viewplan::transport {

struct RosDiscovery {
  enum class Range {
    kSubnet,         ///< the vendor's multicast discovery, and the static peers
    kLocalhost,      ///< this host only: no multicast, localhost and the static peers
    kOff,            ///< no other participant at all, not even on this host
    kSystemDefault,  ///< the vendor's own configuration, untouched (static peers ignored)
  };
  Range range = Range::kSubnet;
  std::vector<std::string> static_peers;
  /// What was not as ROS 2 expects (an unknown range, ignored peers), for a warning.
  std::vector<std::string> warnings;

  bool operator==(const RosDiscovery&) const = default;
};

/// The settings of the variables above in this process's environment.
RosDiscovery RosDiscoveryFromEnvironment();

/// The same, for a participant about to be made: its warnings are printed (stderr, once
/// per process).
RosDiscovery RosDiscoveryForParticipant();

/// "SUBNET", "LOCALHOST", "OFF" or "SYSTEM_DEFAULT".
const char* RangeName(RosDiscovery::Range range);

/// ROS_DOMAIN_ID, if set and not empty. Throws std::invalid_argument naming the variable
/// unless it is a whole number 0-232.
std::optional<std::uint32_t> RosDomainIdFromEnvironment();

}  // namespace viewplan::transport
