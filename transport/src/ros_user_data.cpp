#include "ros_user_data.hpp"

#include "viewplan/wire/ros_types.hpp"

namespace viewplan::transport::detail {

std::string RosEndpointUserData(std::string_view idl_name) {
  const wire::RosType* type = wire::RosTypeOf(idl_name);
  if (type == nullptr) return "";
  return "typehash=" + std::string(type->type_hash) + ";";
}

std::string RosParticipantUserData() { return "enclave=/;"; }

}  // namespace viewplan::transport::detail
