// Where a camera of the image model takes its images from when it does not render them
// (`--source`, run_settings.hpp's CameraSource): a recorded PNG sequence, a stereo video
// file, or a stereo camera device. The camera still measures them against the simulated
// truth of the instant (to count what they gave) and still commands its view, which
// nothing executes.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "viewplan/core/roles.hpp"
#include "viewplan/services/run_settings.hpp"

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

/// The source `source` names for the camera `role`; nullptr for "render". In a path,
/// "{camera}" stands for the camera's name (video:/data/{camera}.mkv). Throws
/// std::invalid_argument for a video file or device in a build without them
/// (VIEWPLAN_VIDEOIO=OFF, as the container image is), std::runtime_error when it cannot be
/// opened.
std::unique_ptr<ImageSource> OpenImageSource(const CameraSource& source, core::CameraRole role);

/// Both eyes of a side-by-side stereo frame (the left image in its left half, as stereo
/// USB cameras and most stereo videos give them), converted to 8-bit grey. Throws
/// std::runtime_error naming `where` for a frame of odd width or another pixel type.
StereoImages SplitSideBySide(const cv::Mat& frame, const std::string& where);

}  // namespace viewplan::services
