// Stereo video files and devices through OpenCV's cv::VideoCapture (videoio), in a module
// of their own, libviewplan_video_capture.so beside the executables
// (video_capture_module.cpp), that the camera loads only when a run asks for one
// (video_capture_loader.cpp). Linked into the camera, videoio and the FFmpeg, GStreamer...
// libraries it brings made every camera process, geometric ones too, load 256 shared
// libraries instead of 37 and start in 0.27 s instead of 0.03 s (measured with
// `viewplan_camera --dds-vendor`). Built only with VIEWPLAN_VIDEOIO=ON; the container image
// has it OFF (videoio is 179 more Debian packages there, docs/model.md).
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "stereo_image_source.hpp"

namespace viewplan::services {

enum class VideoCaptureKind {
  kFile,    ///< a stereo video file: frame k is instant k
  kDevice,  ///< a stereo camera (V4L2): the newest frame at each instant
};

/// The side-by-side stereo frames of `path`, through the module. Throws std::runtime_error
/// naming it when it cannot be opened, std::invalid_argument when there is no module.
std::unique_ptr<ImageSource> OpenVideoCapture(const std::string& path, VideoCaptureKind kind);

/// The module's one entry point: a new source, or nullptr with the reason in `error`.
using OpenVideoCaptureFunction = ImageSource* (*)(const char* path, int device, char* error,
                                                  std::size_t error_size);
inline constexpr const char* kVideoCaptureModule = "libviewplan_video_capture.so";
inline constexpr const char* kVideoCaptureEntry = "viewplan_open_video_capture";

}  // namespace viewplan::services
