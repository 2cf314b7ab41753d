// The calibration check (issue 17): render a printed checkerboard through a camera's lens
// from many poses, find its corners (cv::findChessboardCorners, cv::cornerSubPix),
// estimate the intrinsics and distortion back (cv::calibrateCamera), and say how far the
// estimated lens is from the scenario's, in pixels. tools/calibration_check runs it.
#pragma once

#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <random>
#include <vector>

#include "viewplan/core/stereo_camera.hpp"
#include "viewplan/imaging/lens.hpp"

namespace viewplan::imaging {

/// A printed checkerboard: squares_x by squares_y squares of `square` metres, on a white
/// card one square wider on every side. One count odd and one even: its corners then
/// have one order only (OpenCV's advice), though calibration does not need it.
struct Checkerboard {
  int squares_x = 9;
  int squares_y = 6;
  double square = 0.04;  ///< [m]
};

/// What the check found.
struct CalibrationEstimate {
  Lens lens;            ///< the estimated intrinsics and distortion, at the image's size
  double rms_px = 0.0;  ///< cv::calibrateCamera's reprojection error
  int views_found = 0;  ///< views whose every corner was found
  int views_tried = 0;
  /// The estimate's standard deviations (cv::calibrateCameraExtended): fx, fy, cx, cy
  /// [px], k1, k2, p1, p2, k3 (0 for a coefficient held fixed).
  std::array<double, 9> sigmas{};
  /// The convex hull of every corner found: where the views constrain the lens (outside
  /// it, the polynomial is extrapolated).
  std::vector<cv::Point2f> covered;
};

/// Renders `views` views of `board` through `lens` with the blur and noise of `settings`,
/// from poses drawn from `rng` (the board filling about half the image, tilted up to 35°,
/// anywhere in view), and calibrates from the views whose corners are all found, with
/// `k_coefficients` radial terms (2: k3 fixed at 0, as ROS's camera_calibration does by
/// default; 3: k3 estimated too). Throws std::runtime_error if fewer than 3 views are.
CalibrationEstimate CalibrateFromRenderings(const Lens& lens,
                                            const core::ImageModelConfig& settings,
                                            const Checkerboard& board, int views,
                                            std::mt19937_64& rng, int k_coefficients = 2);

/// One view: `board` at rotation `rvec`, translation `tvec` (OpenCV's, board to camera)
/// through `lens`; the grey background of `settings`, no blur or noise.
cv::Mat RenderCheckerboard(const Lens& lens, const core::ImageModelConfig& settings,
                           const Checkerboard& board, const cv::Vec3d& rvec, const cv::Vec3d& tvec);

/// The board's inner corners on its plane (z = 0), row by row, as findChessboardCorners
/// orders them, centred on the board.
std::vector<cv::Point3f> CheckerboardCorners(const Checkerboard& board);

/// The largest distance [px], over a grid across the image (within `region` when it is
/// given), between a pixel and where the ray that `estimate` gives it lands through
/// `truth`: 0 for equal lenses, and what a calibration error costs in the image, whatever
/// mix of coefficients causes it.
double LargestPixelDifference(const Lens& truth, const Lens& estimate,
                              const std::vector<cv::Point2f>& region = {});

}  // namespace viewplan::imaging
