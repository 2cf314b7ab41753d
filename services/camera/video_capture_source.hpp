// Stereo video files and devices through OpenCV's cv::VideoCapture (videoio). Built from
// video_capture_source.cpp, or from video_capture_source_disabled.cpp when
// VIEWPLAN_VIDEOIO is OFF (the container image: videoio brings 179 more Debian packages
// there, docs/model.md).
#pragma once

#include <memory>
#include <string>

#include "image_source.hpp"

namespace viewplan::services {

enum class VideoCaptureKind {
  kFile,    ///< a stereo video file: frame k is instant k
  kDevice,  ///< a stereo camera (V4L2): the newest frame at each instant
};

/// The side-by-side stereo frames of `path`. Throws std::runtime_error naming it when it
/// cannot be opened, std::invalid_argument in a build without videoio.
std::unique_ptr<ImageSource> OpenVideoCapture(const std::string& path, VideoCaptureKind kind);

}  // namespace viewplan::services
