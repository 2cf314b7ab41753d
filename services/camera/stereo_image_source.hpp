// The interface of a source of stereo images (image_source.hpp opens one), on its own: the
// video capture module (video_capture_source.hpp), loaded only when a run asks for video
// files or devices, implements it with nothing of the camera service but this.
#pragma once

#include <opencv2/core.hpp>

namespace viewplan::services {

/// The left and right 8-bit grey images of one instant.
struct StereoImages {
  cv::Mat left;
  cv::Mat right;
};

class ImageSource {
 public:
  virtual ~ImageSource() = default;
  /// The images of `instant` (instants come in increasing order, maybe with gaps in real
  /// time). Throws std::runtime_error naming the file or device when there are none.
  virtual StereoImages Take(int instant) = 0;
};

}  // namespace viewplan::services
