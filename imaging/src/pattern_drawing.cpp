#include "viewplan/imaging/pattern_drawing.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace viewplan::imaging {

namespace {

// Cells are filled at this many times the image resolution, then averaged down: every
// pixel gets the share of its area each cell covers, to 1/16 of a pixel.
constexpr int kSupersampling = 4;
// fillConvexPoly's fractional bits.
constexpr int kShift = 8;

// Whether a point (in the camera's frame) lies within 1.5 times the image's half-diagonal
// of the optical axis, in the undistorted image plane. Beyond the image a distortion
// polynomial may fold back (r (1 + k1 r² + ...) is not monotonic for every lens) and would
// draw a pattern that is not in view into it; inside this field, none of the tests' lenses do.
bool InsideLensField(const Lens& lens, const cv::Vec3d& p) {
  const double half_diagonal =
      std::hypot(lens.width / 2.0 / lens.K(0, 0), lens.height / 2.0 / lens.K(1, 1));
  return p[2] > 0.0 && std::hypot(p[0] / p[2], p[1] / p[2]) < 1.5 * half_diagonal;
}

// The region of `image` that `pixels` cover, a pixel wider on every side, clipped.
cv::Rect RegionOf(const std::vector<cv::Point2d>& pixels, const cv::Mat& image) {
  cv::Rect2d bounds = cv::boundingRect(std::vector<cv::Point2f>(pixels.begin(), pixels.end()));
  return cv::Rect(cv::Point(static_cast<int>(std::floor(bounds.x)) - 1,
                            static_cast<int>(std::floor(bounds.y)) - 1),
                  cv::Point(static_cast<int>(std::ceil(bounds.br().x)) + 2,
                            static_cast<int>(std::ceil(bounds.br().y)) + 2)) &
         cv::Rect(0, 0, image.cols, image.rows);
}

}  // namespace

void DrawPattern(cv::Mat& image, const Lens& lens, const cv::Vec3d& offset,
                 const PlanarPattern& pattern) {
  const cv::Mat& cells = pattern.cells;
  const int rows = cells.rows;
  const int cols = cells.cols;
  std::vector<cv::Point3d> corners;  // (rows + 1) x (cols + 1) cell corners, in this camera
  for (int row = 0; row <= rows; ++row) {
    for (int col = 0; col <= cols; ++col) {
      const cv::Vec3d p = pattern.centre - offset +
                          (col / double(cols) - 0.5) * pattern.width * pattern.right +
                          (row / double(rows) - 0.5) * pattern.height * pattern.down;
      if (p[2] <= 1e-3) return;  // reaches behind the lens: not drawn
      corners.emplace_back(p[0], p[1], p[2]);
    }
  }
  if (!InsideLensField(lens, pattern.centre - offset)) return;
  const std::vector<cv::Point2d> pixels = Project(lens, corners);
  // A pattern this much larger than the image is not found anyway, and its corners would
  // not fit fillConvexPoly's fixed-point coordinates.
  const double limit = 8.0 * std::max(image.cols, image.rows);
  for (const cv::Point2d& p : pixels) {
    if (!(std::abs(p.x) < limit && std::abs(p.y) < limit)) return;
  }
  const cv::Rect roi = RegionOf(pixels, image);
  if (roi.empty()) return;
  cv::Mat fine;
  cv::resize(image(roi), fine, cv::Size(), kSupersampling, kSupersampling, cv::INTER_NEAREST);
  const auto at = [&](int row, int col) {
    const cv::Point2d& p = pixels[static_cast<std::size_t>(row * (cols + 1) + col)];
    // Pixel centres are at integer coordinates in the image: the region's pixel i covers
    // [i - 0.5, i + 0.5], fine pixels 4i to 4i + 3, so image coordinate x is fine
    // coordinate (x + 0.5) * kSupersampling in OpenCV's fill, whose pixel k covers [k, k + 1]
    // (with a half pixel less here, every pattern was drawn 1/8 px up and left: the
    // calibration check found it; docs/model.md).
    const auto fine_coordinate = [&](double x) {
      return static_cast<int>(std::lround((x + 0.5) * kSupersampling * (1 << kShift)));
    };
    return cv::Point(fine_coordinate(p.x - roi.x), fine_coordinate(p.y - roi.y));
  };
  for (int row = 0; row < rows; ++row) {
    for (int col = 0; col < cols; ++col) {
      const cv::Point quad[4] = {at(row, col), at(row, col + 1), at(row + 1, col + 1),
                                 at(row + 1, col)};
      cv::fillConvexPoly(fine, quad, 4, cv::Scalar(cells.at<std::uint8_t>(row, col)), cv::LINE_8,
                         kShift);
    }
  }
  cv::resize(fine, image(roi), roi.size(), 0, 0, cv::INTER_AREA);
}

void BlurAndNoise(cv::Mat& image, const core::ImageModelConfig& settings, std::mt19937_64& rng) {
  if (settings.blur_sigma > 0.0) {
    cv::GaussianBlur(image, image, cv::Size(), settings.blur_sigma, settings.blur_sigma,
                     cv::BORDER_REPLICATE);
  }
  if (settings.noise_sigma > 0.0) {
    cv::Mat noisy;
    image.convertTo(noisy, CV_32F);
    cv::Mat noise(image.size(), CV_32F);
    cv::RNG stream(rng());
    stream.fill(noise, cv::RNG::NORMAL, 0.0, settings.noise_sigma);
    noisy += noise;
    noisy.convertTo(image, CV_8U);  // rounds and saturates
  }
}

}  // namespace viewplan::imaging
