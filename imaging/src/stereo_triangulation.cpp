#include "viewplan/imaging/stereo_triangulation.hpp"

#include <cmath>
#include <map>

#include "viewplan/imaging/rectification.hpp"

namespace viewplan::imaging {

namespace {

// The centres of the tags found exactly once in an eye's image, by id, in rectified pixels.
std::map<int, cv::Point2d> CentresById(const std::vector<TagDetection>& detections,
                                       const core::EyeCalibration& eye, int& duplicates) {
  std::map<int, int> seen;
  for (const TagDetection& detection : detections) ++seen[detection.id];
  std::map<int, cv::Point2d> centres;
  for (const TagDetection& detection : detections) {
    if (seen[detection.id] > 1) {
      ++duplicates;
      continue;
    }
    const std::vector<cv::Point2d> ideal =
        Rectify(eye, {detection.corners.begin(), detection.corners.end()});
    const auto centre = DiagonalsCrossing({ideal[0], ideal[1], ideal[2], ideal[3]});
    if (centre) centres[detection.id] = *centre;
  }
  return centres;
}

}  // namespace

std::optional<cv::Point2d> DiagonalsCrossing(const std::array<cv::Point2d, 4>& corners) {
  // corners[0] + s (corners[2] - corners[0]) = corners[1] + t (corners[3] - corners[1])
  const cv::Point2d a = corners[2] - corners[0];
  const cv::Point2d b = corners[3] - corners[1];
  const cv::Point2d c = corners[1] - corners[0];
  const double denominator = a.x * b.y - a.y * b.x;
  if (std::abs(denominator) < 1e-12) return std::nullopt;
  const double s = (c.x * b.y - c.y * b.x) / denominator;
  return corners[0] + s * a;
}

std::optional<core::Vector3d> TriangulateRectified(const cv::Matx33d& K, double baseline,
                                                   const cv::Point2d& left,
                                                   const cv::Point2d& right) {
  const double f = K(0, 0);
  const double disparity = left.x - right.x;
  if (!(disparity > 0.0)) return std::nullopt;
  const double z = f * baseline / disparity;
  // Inverse of core::ProjectStereo: u_l = c_x + f (x + b/2) / z, v = c_y + f y / z.
  const double x = (left.x - K(0, 2)) * z / f - baseline / 2.0;
  const double y = ((left.y + right.y) / 2.0 - K(1, 2)) * z / K(1, 1);
  return core::Vector3d(x, y, z);
}

std::vector<core::Observation> PairAndTriangulate(const std::vector<TagDetection>& left,
                                                  const std::vector<TagDetection>& right,
                                                  const core::StereoCalibration& calibration,
                                                  double min_depth, double max_row_difference,
                                                  PairingCounts& counts) {
  const std::map<int, cv::Point2d> in_left =
      CentresById(left, calibration.left, counts.duplicate_ids);
  const std::map<int, cv::Point2d> in_right =
      CentresById(right, calibration.right, counts.duplicate_ids);
  const cv::Matx33d rectified_K = RectifiedCameraMatrixOf(calibration.left);
  std::vector<core::Observation> observations;
  for (const auto& [id, left_centre] : in_left) {
    const auto match = in_right.find(id);
    if (match == in_right.end()) {
      ++counts.unpaired;
      continue;
    }
    const cv::Point2d& right_centre = match->second;
    const auto point =
        std::abs(left_centre.y - right_centre.y) <= max_row_difference
            ? TriangulateRectified(rectified_K, calibration.baseline, left_centre, right_centre)
            : std::nullopt;
    if (!point || !(point->z() > min_depth)) {
      ++counts.rejected;
      continue;
    }
    observations.push_back({static_cast<std::uint32_t>(id), *point});
  }
  for (const auto& [id, centre] : in_right) counts.unpaired += in_left.count(id) == 0 ? 1 : 0;
  return observations;
}

}  // namespace viewplan::imaging
