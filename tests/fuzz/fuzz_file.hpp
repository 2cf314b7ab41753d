// The fuzz targets' input as a file, for the parsers that read one (the MCAP reader, the
// PNG reader): written to the fuzz process's own file in /dev/shm, which is memory.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

namespace viewplan::fuzz {

inline std::string InputFile(const std::uint8_t* data, std::size_t size, const char* suffix) {
  const std::string path = "/dev/shm/viewplan_fuzz_" + std::to_string(getpid()) + suffix;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace viewplan::fuzz
