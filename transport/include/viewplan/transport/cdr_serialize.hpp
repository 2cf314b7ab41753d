// A wire sample's bytes as both vendors put them on the wire for these @final types:
// the 4-byte encapsulation header CDR_LE (00 01 00 00), then the classic CDR (XCDR1)
// body, little-endian, each primitive aligned to its size from the start of the body.
// Written from the plain type's fields (ForEachField), as cdr_size.hpp counts them; the
// recorder puts these bytes in run.mcap, whose readers decode them with the schema.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "viewplan/transport/cdr_size.hpp"

namespace viewplan::transport {

namespace detail {

class CdrOut {
 public:
  explicit CdrOut(std::vector<std::uint8_t>& bytes) : bytes_(bytes), body_(bytes.size()) {}

  template <class T>
  void Put(const T& value) {
    if constexpr (std::is_same_v<T, bool>) {
      bytes_.push_back(value ? 1 : 0);
    } else if constexpr (std::is_arithmetic_v<T>) {
      Align(sizeof(T));
      static_assert(std::endian::native == std::endian::little, "CDR_LE from a little-endian host");
      const auto at = bytes_.size();
      bytes_.resize(at + sizeof(T));
      std::memcpy(bytes_.data() + at, &value, sizeof(T));
    } else if constexpr (std::is_base_of_v<std::string, T>) {
      Put(static_cast<std::uint32_t>(value.size() + 1));  // the length counts the NUL
      bytes_.insert(bytes_.end(), value.begin(), value.end());
      bytes_.push_back(0);
    } else if constexpr (CdrStruct<T>) {
      ForEachField(value, [this](const char*, const auto& field) { Put(field); });
    } else {
      // std::vector (a length, then the elements) or std::array (the elements).
      if constexpr (requires { value.capacity(); }) Put(static_cast<std::uint32_t>(value.size()));
      for (const auto& element : value) Put(element);
    }
  }

 private:
  void Align(std::size_t alignment) {
    const std::size_t offset = bytes_.size() - body_;
    bytes_.resize(bytes_.size() + (alignment - offset % alignment) % alignment, 0);
  }
  std::vector<std::uint8_t>& bytes_;
  std::size_t body_;  // where the body starts, the origin of alignment
};

}  // namespace detail

/// `sample`'s serialized payload, encapsulation header included (CdrSize(sample) bytes).
template <class T>
std::vector<std::uint8_t> CdrSerialize(const T& sample) {
  std::vector<std::uint8_t> bytes = {0x00, 0x01, 0x00, 0x00};  // CDR_LE, no options
  bytes.reserve(CdrSize(sample));
  detail::CdrOut(bytes).Put(sample);
  return bytes;
}

}  // namespace viewplan::transport
