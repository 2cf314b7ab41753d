// A recording given to `viewplan replay`: the reader opens it and reads every message, or
// throws std::runtime_error naming the byte; never a crash, a hang or a read out of bounds.
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "fuzz_file.hpp"
#include "viewplan/mcap/reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    viewplan::mcap::Reader reader(viewplan::fuzz::InputFile(data, size, ".mcap"));
    std::size_t bytes = 0;
    reader.ForEachMessage([&bytes](const viewplan::mcap::MessageView& message) {
      for (std::size_t i = 0; i < message.size; ++i) bytes += message.data[i];  // every byte read
    });
  } catch (const std::runtime_error&) {
  }
  return 0;
}
