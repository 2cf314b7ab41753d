// The calibration check's parts (imaging/calibration.hpp): rendered checkerboard corners
// are where the lens projects them, and the lens estimated from rendered views agrees with
// the one that rendered them (tools/calibration_check runs the whole check, test
// imaging_calibration_check).
#include "viewplan/imaging/calibration.hpp"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace viewplan::imaging {
namespace {

Lens WideLens(const Distortion& distortion) {
  return LensOf(core::MakeIntrinsics(core::PaperWideCamera()), distortion);
}

// The mean offset and the mean distance of the corners OpenCV finds in a noise-free
// rendering from the lens's projection of the board's true corners.
struct CornerErrors {
  cv::Point2d mean_offset;
  double mean_distance = 0.0;
};
CornerErrors FindCorners(const Lens& lens, const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
  core::ImageModelConfig settings;
  const Checkerboard board;
  const cv::Mat image = RenderCheckerboard(lens, settings, board, rvec, tvec);
  const cv::Size inner(board.squares_x - 1, board.squares_y - 1);
  std::vector<cv::Point2f> found;
  EXPECT_TRUE(cv::findChessboardCorners(image, inner, found, cv::CALIB_CB_ADAPTIVE_THRESH));
  cv::cornerSubPix(image, found, cv::Size(3, 3), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-4));
  std::vector<cv::Point2f> truth;
  cv::projectPoints(CheckerboardCorners(board), rvec, tvec, cv::Mat(lens.K),
                    std::vector<double>(lens.distortion.begin(), lens.distortion.end()), truth);
  EXPECT_EQ(found.size(), truth.size());
  // The board's corners have one order up to a half turn: take the closer.
  CornerErrors forward, reversed;
  const std::size_t n = truth.size();
  for (std::size_t i = 0; i < n && found.size() == n; ++i) {
    const cv::Point2d f(found[i]), r(found[n - 1 - i]);
    const cv::Point2d t(truth[i]);
    forward.mean_offset += (f - t) / double(n);
    forward.mean_distance += cv::norm(f - t) / double(n);
    reversed.mean_offset += (r - t) / double(n);
    reversed.mean_distance += cv::norm(r - t) / double(n);
  }
  return forward.mean_distance <= reversed.mean_distance ? forward : reversed;
}

TEST(Checkerboard, RenderedCornersAreWhereTheLensProjectsThem) {
  // A drawing that misplaced the fill grid by half a fine pixel put every corner 1/8 px up
  // and left (mean offset -0.12, -0.12 px): this fails on it.
  for (const Distortion& distortion : {Distortion{}, Distortion{-0.15, 0.03, 0.0005, -0.0005, 0}}) {
    const CornerErrors errors =
        FindCorners(WideLens(distortion), {0.3, -0.2, 0.1}, {0.01, 0.0, 1.0});
    EXPECT_LT(std::abs(errors.mean_offset.x), 0.05) << "px";
    EXPECT_LT(std::abs(errors.mean_offset.y), 0.05) << "px";
    EXPECT_LT(errors.mean_distance, 0.12) << "px";
  }
}

TEST(Calibration, RecoversTheLensThatRenderedTheViews) {
  const Lens lens = WideLens({-0.15, 0.03, 0.0005, -0.0005, 0.0});
  std::mt19937_64 rng(1);
  const CalibrationEstimate estimate =
      CalibrateFromRenderings(lens, core::ImageModelConfig{}, Checkerboard{}, 30, rng);
  EXPECT_GE(estimate.views_found, 20);
  EXPECT_LT(estimate.rms_px, 0.2);
  // Each parameter within 3 of its standard deviations; k3 is held at 0 (two radial terms).
  const double want[] = {lens.K(0, 0), lens.K(1, 1), lens.K(0, 2), lens.K(1, 2),
                         -0.15,        0.03,         0.0005,       -0.0005};
  const double got[] = {estimate.lens.K(0, 0),       estimate.lens.K(1, 1),
                        estimate.lens.K(0, 2),       estimate.lens.K(1, 2),
                        estimate.lens.distortion[0], estimate.lens.distortion[1],
                        estimate.lens.distortion[2], estimate.lens.distortion[3]};
  for (std::size_t i = 0; i < 8; ++i) {
    ASSERT_GT(estimate.sigmas[i], 0.0) << i;
    EXPECT_LT(std::abs(got[i] - want[i]), 3.0 * estimate.sigmas[i]) << "parameter " << i;
  }
  EXPECT_EQ(estimate.lens.distortion[4], 0.0);
  // And an ideal lens is far from it: the difference is the distortion's, many pixels.
  EXPECT_GT(LargestPixelDifference(WideLens({}), estimate.lens, estimate.covered), 5.0);
  EXPECT_LT(LargestPixelDifference(lens, estimate.lens, estimate.covered), 2.0);
}

TEST(Calibration, EqualLensesDifferByNothing) {
  const Lens lens = WideLens({-0.15, 0.03, 0.0005, -0.0005, 0.0});
  EXPECT_LT(LargestPixelDifference(lens, lens), 1e-6);
}

}  // namespace
}  // namespace viewplan::imaging
