// Fast DDS side of the generated conversions (cmake/viewplan_idlgen.py): how a plain wire
// struct becomes a fastddsgen-generated class and back.
#pragma once

#include <fastdds/dds/topic/TopicDataType.hpp>

#include <cstddef>
#include <string>
#include <string_view>

namespace viewplan::transport::fastdds {

/// Throws TransportError for a bounded sequence or string longer than its IDL bound.
void CheckBound(std::size_t length, std::size_t bound, const char* field);

/// One wire type as Fast DDS sees it.
struct FastDdsType {
  std::string_view idl_name;       // the plain type's kDdsTypeName: the table's key
  std::string_view dds_type_name;  // registered under this name: mostly the same
  eprosima::fastdds::dds::TopicDataType* (*create_type_support)();
  void* (*create_sample)();  // a fastddsgen-generated object
  void (*destroy_sample)(void* sample);
  void (*to_vendor)(const void* plain, void* sample);
  void (*from_vendor)(const void* sample, void* plain);
};

/// The type with this IDL name (a plain type's kDdsTypeName), or nullptr (generated from idl/).
const FastDdsType* FindFastDdsType(std::string_view idl_name);

}  // namespace viewplan::transport::fastdds
