// The fuzz targets' input as a file, for the parsers that read one (the MCAP reader, the
// PNG reader): written to the fuzz process's own file in /dev/shm, which is memory, and
// removed when the process exits.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

namespace viewplan::fuzz {

/// The process's input file, named by its pid and `suffix`; removed at exit.
class InputPath {
 public:
  explicit InputPath(const char* suffix)
      : path_("/dev/shm/viewplan_fuzz_" + std::to_string(getpid()) + suffix) {}
  ~InputPath() { unlink(path_.c_str()); }
  InputPath(const InputPath&) = delete;
  InputPath& operator=(const InputPath&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

inline std::string InputFile(const std::uint8_t* data, std::size_t size, const char* suffix) {
  static const InputPath input(suffix);  // one target, one suffix
  std::ofstream(input.path(), std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return input.path();
}

}  // namespace viewplan::fuzz
