// AprilTag detection (Debian's libapriltag 3.3, family tagStandard41h12) on 8-bit grey
// images: the id and the four corners of each tag found, in distorted pixels.
#pragma once

#include <array>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "viewplan/core/stereo_camera.hpp"

namespace viewplan::imaging {

struct TagDetection {
  int id = -1;
  int hamming = 0;               ///< bits the decoder corrected (0 to 2)
  double decision_margin = 0.0;  ///< libapriltag's decoding quality
  /// The tag's black-border corners, counter-clockwise in the image as libapriltag gives
  /// them, starting at the tag's bottom-left; a pixel's centre at integer coordinates, as
  /// in OpenCV.
  std::array<cv::Point2d, 4> corners;
};

class TagDetector {
 public:
  /// Takes the image model's `decimate` (libapriltag's quad_decimate; 1: outlines searched
  /// at full resolution) and `min_contrast` (its min_white_black_diff).
  explicit TagDetector(const core::ImageModelConfig& settings = {});
  ~TagDetector();
  TagDetector(const TagDetector&) = delete;
  TagDetector& operator=(const TagDetector&) = delete;

  /// Every tag in `image` (CV_8U, one channel). Single-threaded; the corners are refined
  /// at full resolution whatever the decimation.
  std::vector<TagDetection> Detect(const cv::Mat& image) const;

 private:
  struct Library;
  std::unique_ptr<Library> library_;
};

}  // namespace viewplan::imaging
