// PNG bytes of an 8-bit grey image, and PNG files read back, with libpng. Not OpenCV's imgcodecs:
// in the container image that module brings 88 more Debian packages (GDAL, OpenEXR, ...) where
// libpng is one (docs/ros2.md, "Images").
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

namespace viewplan::services {

/// Throws std::invalid_argument unless `image` is 8-bit with one channel (ROS's "mono8").
void RequireMono8(const cv::Mat& image);

/// The PNG bytes of `image` (CV_8UC1, any stride), zlib's fastest level: a rendered image
/// is mostly noise, which no level compresses much, and level 6 took 10x as long (0.8 s
/// for a tele image). Throws std::invalid_argument for another type, std::runtime_error if
/// libpng fails.
std::vector<std::uint8_t> EncodePng(const cv::Mat& image);

/// The 8-bit grey image of the PNG file `path` (a colour one is converted to grey); throws
/// std::runtime_error naming the file if it cannot be read or decoded, or, with `size`, if
/// it is not that size (known from its header, before a pixel is allocated: a hostile
/// header may claim a million pixels square).
cv::Mat ReadPng(const std::string& path, std::optional<cv::Size> size = std::nullopt);

/// Writes `bytes` to `path`; throws std::runtime_error if it cannot.
void WriteFile(const std::vector<std::uint8_t>& bytes, const std::string& path);

}  // namespace viewplan::services
