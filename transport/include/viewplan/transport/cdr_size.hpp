// How many bytes a wire sample takes on the wire: its classic CDR (XCDR1) encoding, which
// both vendors use for these @final types, plus the 4-byte encapsulation header. Computed
// from the plain type's fields (ForEachField), without serializing or allocating; the
// latency benchmark uses it to give its raw-DDS baseline the payload of each hop.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

namespace viewplan::transport {

namespace detail {

template <class T>
concept CdrStruct = requires(const T& value) {
  ForEachField(value, [](const char*, const auto&) {});
};

inline std::size_t AlignTo(std::size_t offset, std::size_t alignment) {
  return (offset + alignment - 1) / alignment * alignment;
}

/// The offset after `value` encoded at `offset` (from the start of the CDR body).
template <class T>
std::size_t CdrEnd(const T& value, std::size_t offset) {
  if constexpr (std::is_arithmetic_v<T>) {
    return AlignTo(offset, sizeof(T)) + sizeof(T);
  } else if constexpr (std::is_base_of_v<std::string, T>) {
    return AlignTo(offset, 4) + 4 + value.size() + 1;  // length, characters, NUL
  } else if constexpr (CdrStruct<T>) {
    ForEachField(value,
                 [&offset](const char*, const auto& field) { offset = CdrEnd(field, offset); });
    return offset;
  } else {
    // std::vector (a length, then the elements) or std::array (the elements).
    if constexpr (requires { value.capacity(); }) offset = AlignTo(offset, 4) + 4;
    using Element = std::decay_t<decltype(*value.begin())>;
    if constexpr (std::is_arithmetic_v<Element>) {
      if (value.size() == 0) return offset;
      return AlignTo(offset, sizeof(Element)) + value.size() * sizeof(Element);
    } else {
      for (const Element& element : value) offset = CdrEnd(element, offset);
      return offset;
    }
  }
}

}  // namespace detail

/// Bytes of `sample`'s serialized payload (encapsulation header included).
template <class T>
std::size_t CdrSize(const T& sample) {
  return 4 + detail::CdrEnd(sample, 0);
}

}  // namespace viewplan::transport
