// The inverse of cdr_serialize.hpp: a wire sample from its serialized payload (CDR_LE
// encapsulation, classic CDR body), as `viewplan replay` reads run.mcap's messages.
// Throws std::invalid_argument for bytes that are not a sample of the type: another
// encapsulation, a length that runs past the end, a string without its NUL.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "viewplan/transport/cdr_size.hpp"

namespace viewplan::transport {

namespace detail {

class CdrIn {
 public:
  CdrIn(const std::uint8_t* body, std::size_t size) : body_(body), size_(size) {}

  template <class T>
  void Get(T& value) {
    if constexpr (std::is_same_v<T, bool>) {
      value = Take(1)[0] != 0;
    } else if constexpr (std::is_arithmetic_v<T>) {
      Align(sizeof(T));
      static_assert(std::endian::native == std::endian::little, "CDR_LE on a little-endian host");
      std::memcpy(&value, Take(sizeof(T)), sizeof(T));
    } else if constexpr (std::is_base_of_v<std::string, T>) {
      std::uint32_t length = 0;  // with the NUL
      Get(length);
      if (length == 0) throw std::invalid_argument("cdr: a string without its NUL");
      const auto* text = Take(length);
      if (text[length - 1] != 0) throw std::invalid_argument("cdr: a string without its NUL");
      value.assign(reinterpret_cast<const char*>(text), length - 1);
    } else if constexpr (CdrStruct<T>) {
      ForEachField(value, [this](const char*, auto& field) { Get(field); });
    } else if constexpr (requires { value.capacity(); }) {
      std::uint32_t count = 0;
      Get(count);
      if (count > size_ - offset_) throw std::invalid_argument("cdr: a sequence past the end");
      value.resize(count);
      for (auto& element : value) Get(element);
    } else {
      for (auto& element : value) Get(element);  // std::array
    }
  }

 private:
  void Align(std::size_t alignment) {
    offset_ = AlignTo(offset_, alignment);
    if (offset_ > size_) throw std::invalid_argument("cdr: the sample ends early");
  }
  const std::uint8_t* Take(std::size_t count) {
    if (count > size_ - offset_) throw std::invalid_argument("cdr: the sample ends early");
    const std::uint8_t* at = body_ + offset_;
    offset_ += count;
    return at;
  }
  const std::uint8_t* body_;
  std::size_t size_;
  std::size_t offset_ = 0;
};

}  // namespace detail

/// The sample whose payload is the `size` bytes at `data` (encapsulation header first).
template <class T>
T CdrDeserialize(const std::uint8_t* data, std::size_t size) {
  if (size < 4 || data[0] != 0x00 || data[1] != 0x01) {
    throw std::invalid_argument("cdr: not a CDR_LE payload");
  }
  T sample{};
  detail::CdrIn(data + 4, size - 4).Get(sample);
  return sample;
}

}  // namespace viewplan::transport
