// A PNG of a `--source video:DIR` sequence: decoded to a grey image of the calibration's
// size, or refused with std::runtime_error naming the file; never a crash or a huge
// allocation (the size is checked from the header first).
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "fuzz_file.hpp"
#include "png_encoding.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    viewplan::services::ReadPng(viewplan::fuzz::InputFile(data, size, ".png"), cv::Size(64, 48));
  } catch (const std::runtime_error&) {
  }
  return 0;
}
