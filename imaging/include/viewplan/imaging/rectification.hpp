// From an eye's raw (distorted) pixels to the rectified pixels of its stereo pair, through
// the eye's calibration (core::EyeCalibration: K, D, R, P), as ROS's image_geometry and
// stereo_image_proc do: undistort with K and D, rotate by R into the pair's common
// orientation, project with P's 3 x 3. In rectified pixels both eyes share one camera
// matrix and corresponding points share a row, so depth is f' b / disparity
// (stereo_triangulation.hpp). With the scenario's lens (R = I, P = [K | Tx]) this is plain
// undistortion (lens.hpp's Undistort), to the last bit.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "viewplan/core/camera_calibration.hpp"

namespace viewplan::imaging {

/// The eye's raw camera matrix K, its rotation R and its rectified camera matrix (P's 3 x 3).
cv::Matx33d CameraMatrixOf(const core::EyeCalibration& eye);
cv::Matx33d RectificationOf(const core::EyeCalibration& eye);
cv::Matx33d RectifiedCameraMatrixOf(const core::EyeCalibration& eye);

/// The rectified pixels of raw ones: cv::undistortPoints with K, D, R and P's 3 x 3, iterated
/// as lens.hpp's Undistort is (to a step below 1e-12 px or 100 iterations).
std::vector<cv::Point2d> Rectify(const core::EyeCalibration& eye,
                                 const std::vector<cv::Point2d>& pixels);

}  // namespace viewplan::imaging
