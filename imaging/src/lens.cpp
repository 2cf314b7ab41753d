#include "viewplan/imaging/lens.hpp"

#include <cmath>
#include <opencv2/calib3d.hpp>

namespace viewplan::imaging {

Lens LensOf(const core::StereoIntrinsics& intrinsics, const Distortion& distortion) {
  const double centre = intrinsics.image_size / 2.0;
  Lens lens;
  lens.K = cv::Matx33d(intrinsics.focal_px, 0.0, centre,  //
                       0.0, intrinsics.focal_px, centre,  //
                       0.0, 0.0, 1.0);
  lens.distortion = distortion;
  lens.width = core::PixelColumns(intrinsics);
  lens.height = lens.width;
  return lens;
}

std::vector<cv::Point2d> Project(const Lens& lens, const std::vector<cv::Point3d>& points) {
  std::vector<cv::Point2d> pixels;
  if (points.empty()) return pixels;
  cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), lens.K, lens.distortion,
                    pixels);
  return pixels;
}

std::vector<cv::Point2d> Undistort(const Lens& lens, const std::vector<cv::Point2d>& pixels) {
  std::vector<cv::Point2d> ideal;
  if (pixels.empty()) return ideal;
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12);
  cv::undistortPoints(pixels, ideal, lens.K, lens.distortion, cv::noArray(), lens.K, criteria);
  return ideal;
}

}  // namespace viewplan::imaging
