// One camera's lens in pixels: the pinhole intrinsics of core::StereoIntrinsics plus the
// Brown-Conrady distortion OpenCV uses (k1, k2, p1, p2, k3), the paper's ideal camera when
// the coefficients are zero. Projection and its inverse go through OpenCV (calib3d), so a
// calibration from OpenCV or ROS (camera_info's plumb_bob) means the same here.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <vector>

#include "viewplan/core/stereo_camera.hpp"

namespace viewplan::imaging {

/// [k1, k2, p1, p2, k3], OpenCV's order and ROS's plumb_bob D.
using Distortion = std::array<double, 5>;

struct Lens {
  cv::Matx33d K;  ///< focal length and principal point [px]
  Distortion distortion{};
  int width = 0;  ///< [px]
  int height = 0;
};

/// The lens of one camera of the stereo pair: the principal point at the image centre, as
/// core::ProjectStereo has it; the image is the intrinsics' size rounded up to whole pixels.
Lens LensOf(const core::StereoIntrinsics& intrinsics, const Distortion& distortion);

/// Distorted pixels of points given in this camera's own frame (z ahead); cv::projectPoints.
std::vector<cv::Point2d> Project(const Lens& lens, const std::vector<cv::Point3d>& points);

/// The ideal (undistorted) pixels of distorted ones: cv::undistortPoints with a termination
/// criterion, iterated until the step is below 1e-12 px or after 100 iterations, back into pixels
/// through K.
std::vector<cv::Point2d> Undistort(const Lens& lens, const std::vector<cv::Point2d>& pixels);

}  // namespace viewplan::imaging
