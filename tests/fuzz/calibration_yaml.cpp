// A camera_info calibration file (the door of `cameras.<name>.calibration`): parses or
// throws std::invalid_argument / std::runtime_error with a reason; never a crash or a hang.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "viewplan/core/camera_calibration.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    viewplan::core::ParseEyeCalibration(std::string(reinterpret_cast<const char*>(data), size),
                                        "fuzz");
  } catch (const std::invalid_argument&) {
  } catch (const std::runtime_error&) {
  }
  return 0;
}
