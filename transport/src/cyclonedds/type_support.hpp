// Cyclone DDS side of the generated conversions (cmake/viewplan_idlgen.py): how a plain
// wire struct becomes an idlc-generated C struct for dds_write(), and back after dds_take().
#pragma once

#include <dds/dds.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace viewplan::transport::cyclonedds {

/// Scratch memory for one write: sequences of strings and structs need C arrays that live
/// until dds_write() returns. Strings and primitive sequences borrow the plain sample's.
class Arena {
 public:
  template <class T>
  T* Allocate(std::size_t count) {
    if (count == 0) return nullptr;
    blocks_.push_back(std::make_unique<std::byte[]>(count * sizeof(T)));  // zeroed
    return reinterpret_cast<T*>(blocks_.back().get());
  }
  void Clear() { blocks_.clear(); }

 private:
  std::vector<std::unique_ptr<std::byte[]>> blocks_;
};

/// Cyclone does not modify a sample it writes, so strings are lent, not copied.
inline char* BorrowString(const std::string& text) { return const_cast<char*>(text.c_str()); }
inline std::string CopyString(const char* text) { return text != nullptr ? text : ""; }

template <class Sequence, class T>
void SetSequence(Sequence& sequence, T* buffer, std::size_t length) {
  sequence._buffer = buffer;
  sequence._length = static_cast<std::uint32_t>(length);
  sequence._maximum = static_cast<std::uint32_t>(length);
  sequence._release = false;  // the plain sample or the arena owns the buffer
}

template <class Sequence, class T>
void BorrowSequence(Sequence& sequence, const T* data, std::size_t length) {
  SetSequence(sequence, const_cast<T*>(data), length);
}

/// Throws TransportError for a bounded sequence or string longer than its IDL bound.
void CheckBound(std::size_t length, std::size_t bound, const char* field);

/// A bounded string into idlc's char array (bound + 1), after CheckBound.
template <std::size_t N>
void CopyToChars(const std::string& text, char (&out)[N]) {
  std::memcpy(out, text.data(), text.size());
  out[text.size()] = '\0';
}

/// idlc's descriptor under another type name (`//@dds_type_name` in the IDL), without its
/// XTypes type information, which names the IDL's own type.
inline dds_topic_descriptor_t RenamedDescriptor(const dds_topic_descriptor_t& descriptor,
                                                const char* type_name) {
  return {descriptor.m_size,
          descriptor.m_align,
          descriptor.m_flagset & ~static_cast<std::uint32_t>(DDS_TOPIC_XTYPES_METADATA),
          descriptor.m_nkeys,
          type_name,
          descriptor.m_keys,
          descriptor.m_nops,
          descriptor.m_ops,
          descriptor.m_meta,
          {nullptr, 0},
          {nullptr, 0},
          descriptor.restrict_data_representation};
}

/// One wire type as Cyclone sees it.
struct CycloneType {
  std::string_view idl_name;       // the plain type's kDdsTypeName: the table's key
  std::string_view dds_type_name;  // on the wire (the descriptor's): mostly the same
  const dds_topic_descriptor_t* descriptor;
  std::size_t sample_size;  // sizeof the idlc-generated C struct
  void (*to_vendor)(const void* plain, void* sample, Arena& arena);
  void (*from_vendor)(const void* sample, void* plain);
};

/// The type with this IDL name (a plain type's kDdsTypeName), or nullptr (generated from idl/).
const CycloneType* FindCycloneType(std::string_view idl_name);

}  // namespace viewplan::transport::cyclonedds
