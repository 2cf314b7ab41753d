#include "viewplan/imaging/rectification.hpp"

#include <opencv2/calib3d.hpp>

namespace viewplan::imaging {

cv::Matx33d CameraMatrixOf(const core::EyeCalibration& eye) { return cv::Matx33d(eye.K.data()); }

cv::Matx33d RectificationOf(const core::EyeCalibration& eye) { return cv::Matx33d(eye.R.data()); }

cv::Matx33d RectifiedCameraMatrixOf(const core::EyeCalibration& eye) {
  const std::array<double, 12>& p = eye.P;
  return cv::Matx33d(p[0], p[1], p[2], p[4], p[5], p[6], p[8], p[9], p[10]);
}

std::vector<cv::Point2d> Rectify(const core::EyeCalibration& eye,
                                 const std::vector<cv::Point2d>& pixels) {
  std::vector<cv::Point2d> rectified;
  if (pixels.empty()) return rectified;
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12);
  cv::undistortPoints(pixels, rectified, CameraMatrixOf(eye), eye.D, RectificationOf(eye),
                      RectifiedCameraMatrixOf(eye), criteria);
  return rectified;
}

}  // namespace viewplan::imaging
