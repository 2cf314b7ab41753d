// What the DDS backends put in their entities' USER_DATA for ROS 2's tools.
#pragma once

#include <string>
#include <string_view>

namespace viewplan::transport::detail {

/// The USER_DATA of a DDS endpoint of this type, as the rmw layers of ROS 2 Iron and later
/// write it: "typehash=RIHS01_<64 hex>;" (REP 2011, computed at build time from the IDL:
/// viewplan/wire/ros_types.hpp); empty for a type the IDL does not define.
std::string RosEndpointUserData(std::string_view idl_name);

/// The USER_DATA of a DDS participant, as ROS 2's rmw layers write it: "enclave=/;" (the
/// security enclave; ROS 2 takes a participant without one for a non-ROS application).
std::string RosParticipantUserData();

}  // namespace viewplan::transport::detail
