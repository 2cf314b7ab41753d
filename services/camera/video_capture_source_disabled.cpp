// VIEWPLAN_VIDEOIO=OFF: no video files or devices (video_capture_source.hpp).
#include <stdexcept>

#include "video_capture_source.hpp"

namespace viewplan::services {

std::unique_ptr<ImageSource> OpenVideoCapture(const std::string& path, VideoCaptureKind kind) {
  throw std::invalid_argument(
      std::string(kind == VideoCaptureKind::kFile ? "video file " : "device ") + path +
      ": this build reads no video files or devices (it was configured with "
      "VIEWPLAN_VIDEOIO=OFF, as the container image is); a directory of PNGs (video:DIR) it "
      "reads");
}

}  // namespace viewplan::services
