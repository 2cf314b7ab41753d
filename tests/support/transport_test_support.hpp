// Helpers shared by the transport tests.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "viewplan/transport/transport.hpp"

namespace viewplan::testing {

/// The DDS domain id CTest gave this test (VIEWPLAN_TEST_DOMAIN), or `fallback`.
inline std::uint32_t TestDomain(std::uint32_t fallback) {
  const char* value = std::getenv("VIEWPLAN_TEST_DOMAIN");
  return value != nullptr && *value != '\0' ? static_cast<std::uint32_t>(std::atoi(value))
                                            : fallback;
}

/// Polls `reader` until `count` samples arrived or `timeout` passed. Samples for which
/// `ignore` is true while nothing has been kept yet are dropped (leading probes).
template <class T>
std::vector<T> TakeUntil(transport::Reader<T>& reader, std::size_t count,
                         std::chrono::milliseconds timeout = std::chrono::seconds(10),
                         const std::function<bool(const T&)>& ignore = nullptr) {
  std::vector<T> received;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (received.size() < count && std::chrono::steady_clock::now() < deadline) {
    auto sample = reader.Take();
    if (!sample) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    } else if (!(received.empty() && ignore && ignore(*sample))) {
      received.push_back(std::move(*sample));
    }
  }
  return received;
}

}  // namespace viewplan::testing
