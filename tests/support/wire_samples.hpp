// Test samples for any wire type: every field filled, deterministically from a seed, with
// non-trivial content (UTF-8 and long strings, empty and long sequences, integer limits,
// the largest, smallest and subnormal doubles; never NaN, so == stays meaningful).
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace viewplan::testing {

template <class T>
concept WireStruct = requires(T& value) {
  ForEachField(value, [](const char*, auto&) {});
};

class SampleFiller {
 public:
  explicit SampleFiller(std::uint32_t seed) : state_(seed * 2654435761u + 1u) {}

  template <class T>
  void Fill(T& value) {
    if constexpr (std::is_same_v<T, bool>) {
      value = (Next() & 1u) != 0;
    } else if constexpr (std::is_integral_v<T>) {
      const T choices[] = {std::numeric_limits<T>::max(), std::numeric_limits<T>::min(), T{0}, T{1},
                           static_cast<T>(Next())};
      value = choices[Next() % 5];
    } else if constexpr (std::is_floating_point_v<T>) {
      const T choices[] = {std::numeric_limits<T>::max(),
                           std::numeric_limits<T>::lowest(),
                           std::numeric_limits<T>::denorm_min(),
                           std::numeric_limits<T>::min(),
                           T{-0.0},
                           static_cast<T>(3.141592653589793 * Next())};
      value = choices[Next() % 6];
    } else if constexpr (std::is_same_v<T, std::string>) {
      const std::string choices[] = {"", "camera/wide", "UTF-8: Grüße, 視点, ✓",
                                     std::string(2000, 'x') + "|end", "tab\tand \"quotes\""};
      value = choices[Next() % 5];
    } else if constexpr (requires { T::kBound; }) {  // wire::BoundedString<N>: up to N
      const std::string choices[] = {"", "camera/wide", "UTF-8: Grüße, 視点, ✓",
                                     std::string(T::kBound - 4, 'x') + "|end"};
      value = choices[Next() % 4];
    } else if constexpr (WireStruct<T>) {
      ForEachField(value, [this](const char*, auto& field) { Fill(field); });
    } else {
      FillContainer(value);
    }
  }

 private:
  template <class E, std::size_t N>
  void FillContainer(std::array<E, N>& array) {
    for (E& element : array) Fill(element);
  }
  template <class E>
  void FillContainer(std::vector<E>& vector) {
    constexpr std::size_t kLengths[] = {0, 1, 3, 17};
    vector.resize(kLengths[Next() % 4]);
    for (std::size_t i = 0; i < vector.size(); ++i) {
      E element{};
      Fill(element);
      vector[i] = element;  // also right for std::vector<bool>
    }
  }

  std::uint32_t Next() {
    state_ = state_ * 1664525u + 1013904223u;
    return state_ >> 8;
  }

  std::uint32_t state_;
};

/// A sample of T whose content depends on `seed` (equal seeds, equal samples).
template <class T>
T MakeSample(std::uint32_t seed) {
  T sample{};
  SampleFiller(seed).Fill(sample);
  return sample;
}

/// A readable dump of any wire value, for test failure messages.
template <class T>
std::string ToText(const T& value) {
  if constexpr (std::is_same_v<T, bool>) {
    return value ? "true" : "false";
  } else if constexpr (std::is_integral_v<T>) {
    return std::to_string(value);
  } else if constexpr (std::is_floating_point_v<T>) {
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", static_cast<double>(value));
    return text;
  } else if constexpr (std::is_base_of_v<std::string, T>) {  // and wire::BoundedString
    return "\"" +
           (value.size() > 40 ? value.substr(0, 40) + "...(" + std::to_string(value.size()) + ")"
                              : static_cast<const std::string&>(value)) +
           "\"";
  } else if constexpr (WireStruct<T>) {
    std::string text = "{";
    ForEachField(value, [&text](const char* name, const auto& field) {
      text += std::string(text.size() > 1 ? ", " : "") + name + ": " + ToText(field);
    });
    return text + "}";
  } else {
    std::string text = "[";
    for (const auto& element : value) {
      text += std::string(text.size() > 1 ? ", " : "") +
              ToText(static_cast<const typename T::value_type&>(element));
    }
    return text + "]";
  }
}

/// Whether T goes on the wire under another type's name (`//@dds_type_name`: Humble's
/// ros_discovery_info), so that one participant cannot use it beside that type.
template <class T>
constexpr bool IsRenamed() {
  return std::string_view(T::kWireTypeName) != T::kDdsTypeName;
}

/// "viewplan_msgs/msg/Tick": a topic-name-safe label of a wire type.
template <class T>
std::string TypeLabel() {
  std::string name = T::kDdsTypeName;
  std::string label;
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (name.compare(i, 2, "::") == 0) {
      label += '/';
      ++i;
    } else {
      label += name[i];
    }
  }
  const auto dds = label.find("dds_/");
  if (dds != std::string::npos) label.erase(dds, 5);
  if (!label.empty() && label.back() == '_') label.pop_back();
  return label;
}

}  // namespace viewplan::testing
