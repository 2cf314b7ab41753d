// From the tags found in the left and right images to points in the stereo centre's
// optical frame: rectify the corners (undistort each eye and turn it into the pair's common
// orientation, rectification.hpp), take the tag's centre where its diagonals cross (the
// image of the square's centre under any perspective), match left and right by id, and
// triangulate from the rectified disparity (this equals cv::triangulatePoints for the
// rectified pair). The stereo centre's frame is the rectified one, halfway between the eyes:
// the scenario's parallel pair, as core::ProjectStereo has it, or a calibration's.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "viewplan/core/camera_calibration.hpp"
#include "viewplan/core/ekf.hpp"
#include "viewplan/core/stereo_camera.hpp"
#include "viewplan/imaging/tag_detector.hpp"

namespace viewplan::imaging {

/// Where the diagonals of an (undistorted) quadrilateral cross; nullopt when they are
/// parallel.
std::optional<cv::Point2d> DiagonalsCrossing(const std::array<cv::Point2d, 4>& corners);

/// The point whose ideal pixels are `left` and `right` in a parallel pair of baseline
/// `baseline` (left camera at x = -baseline/2) with intrinsics K: depth f b / (u_l - u_r).
/// nullopt when the disparity is not positive.
std::optional<core::Vector3d> TriangulateRectified(const cv::Matx33d& K, double baseline,
                                                   const cv::Point2d& left,
                                                   const cv::Point2d& right);

/// What pairing the two images' tags gave.
struct PairingCounts {
  int unpaired = 0;       ///< a tag seen in one image only
  int rejected = 0;       ///< paired, but rows apart, behind min_depth, or no disparity
  int duplicate_ids = 0;  ///< an id found more than once in one image: all of them dropped
};

/// The stereo measurements of one pair of images, through the pair's `calibration`: one per
/// id found once in each image whose rectified centres lie within `max_row_difference` px of
/// the same row and that triangulates more than `min_depth` [m] ahead.
std::vector<core::Observation> PairAndTriangulate(const std::vector<TagDetection>& left,
                                                  const std::vector<TagDetection>& right,
                                                  const core::StereoCalibration& calibration,
                                                  double min_depth, double max_row_difference,
                                                  PairingCounts& counts);

}  // namespace viewplan::imaging
