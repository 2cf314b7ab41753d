#include "ros_user_data.hpp"

#include "viewplan/wire/ros_types.hpp"

namespace viewplan::transport::detail {

std::string RosEndpointUserData(std::string_view dds_type_name) {
  const wire::RosType* type = wire::RosTypeOf(dds_type_name);
  if (type == nullptr) return "";
  return "typehash=" + std::string(type->type_hash) + ";";
}

}  // namespace viewplan::transport::detail
