#include "viewplan/imaging/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "viewplan/imaging/pattern_drawing.hpp"

namespace viewplan::imaging {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Each square is drawn as this many cells a side, so that its edges follow the lens's
// curvature between the projected cell corners.
constexpr int kCellsPerSquare = 4;

double CardWidth(const Checkerboard& board) { return (board.squares_x + 2) * board.square; }
double CardHeight(const Checkerboard& board) { return (board.squares_y + 2) * board.square; }

// The card's grey cells: a white border one square wide around alternating squares.
cv::Mat BoardCells(const Checkerboard& board) {
  cv::Mat squares(board.squares_y + 2, board.squares_x + 2, CV_8U, cv::Scalar(255));
  for (int row = 1; row <= board.squares_y; ++row) {
    for (int col = 1; col <= board.squares_x; ++col) {
      squares.at<std::uint8_t>(row, col) = (row + col) % 2 == 0 ? 0 : 255;
    }
  }
  cv::Mat cells;
  cv::resize(squares, cells, cv::Size(), kCellsPerSquare, kCellsPerSquare, cv::INTER_NEAREST);
  return cells;
}

// Whether the whole card of `board` at (rvec, tvec) is in front of the lens and inside the
// image, 2 px from its border.
bool CardInView(const Lens& lens, const Checkerboard& board, const cv::Vec3d& rvec,
                const cv::Vec3d& tvec) {
  cv::Matx33d R;
  cv::Rodrigues(rvec, R);
  std::vector<cv::Point3d> corners;
  for (const double x : {-0.5, 0.5}) {
    for (const double y : {-0.5, 0.5}) {
      const cv::Vec3d p = R * cv::Vec3d(x * CardWidth(board), y * CardHeight(board), 0.0) + tvec;
      if (p[2] < 0.05) return false;
      corners.emplace_back(p[0], p[1], p[2]);
    }
  }
  for (const cv::Point2d& pixel : Project(lens, corners)) {
    if (pixel.x < 2 || pixel.y < 2 || pixel.x > lens.width - 3 || pixel.y > lens.height - 3) {
      return false;
    }
  }
  return true;
}

// A pose of the board that puts all of it in view: about 40 % of the image wide, tilted
// up to 45° about the image axes and 20° about the view, anywhere in view up to the
// image's corners (where the distortion is largest, and an unseen corner would leave it
// to extrapolation).
std::pair<cv::Vec3d, cv::Vec3d> RandomPose(const Lens& lens, const Checkerboard& board,
                                           std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  constexpr double kFraction = 0.4;                           // of the image's width
  const double half_field = lens.width / 2.0 / lens.K(0, 0);  // tan of half the aperture
  const double distance = CardWidth(board) / (2.0 * half_field * kFraction);
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const cv::Vec3d rvec(45.0 * kPi / 180.0 * unit(rng), 45.0 * kPi / 180.0 * unit(rng),
                         20.0 * kPi / 180.0 * unit(rng));
    const double depth = distance * (1.0 + 0.3 * unit(rng));
    const double reach = depth * half_field * (1.0 - kFraction);
    const cv::Vec3d tvec(reach * unit(rng), reach * unit(rng), depth);
    if (CardInView(lens, board, rvec, tvec)) return {rvec, tvec};
  }
  throw std::runtime_error("no pose of the checkerboard fits in the image");
}

// cornerSubPix's half window [px]: under half the shortest distance between neighbouring
// corners, so that no window reaches another corner (a fixed 5 did on boards seen at a
// slant, and biased the corners), at most 5.
int RefinementWindow(const std::vector<cv::Point2f>& corners, const cv::Size& inner) {
  double shortest = 1e9;
  for (int row = 0; row < inner.height; ++row) {
    for (int col = 0; col < inner.width; ++col) {
      const cv::Point2f& corner = corners[static_cast<std::size_t>(row * inner.width + col)];
      if (col + 1 < inner.width) {
        shortest = std::min(
            shortest,
            cv::norm(corners[static_cast<std::size_t>(row * inner.width + col + 1)] - corner));
      }
      if (row + 1 < inner.height) {
        shortest = std::min(
            shortest,
            cv::norm(corners[static_cast<std::size_t>((row + 1) * inner.width + col)] - corner));
      }
    }
  }
  return std::clamp(static_cast<int>(shortest / 2.0) - 1, 2, 5);
}

}  // namespace

std::vector<cv::Point3f> CheckerboardCorners(const Checkerboard& board) {
  std::vector<cv::Point3f> corners;
  const double width = board.squares_x * board.square;
  const double height = board.squares_y * board.square;
  for (int row = 1; row < board.squares_y; ++row) {
    for (int col = 1; col < board.squares_x; ++col) {
      corners.emplace_back(static_cast<float>(col * board.square - width / 2.0),
                           static_cast<float>(row * board.square - height / 2.0), 0.0f);
    }
  }
  return corners;
}

cv::Mat RenderCheckerboard(const Lens& lens, const core::ImageModelConfig& settings,
                           const Checkerboard& board, const cv::Vec3d& rvec,
                           const cv::Vec3d& tvec) {
  cv::Matx33d R;
  cv::Rodrigues(rvec, R);
  cv::Mat image(lens.height, lens.width, CV_8U, cv::Scalar(settings.background));
  const PlanarPattern card{tvec,
                           R * cv::Vec3d(1.0, 0.0, 0.0),
                           R * cv::Vec3d(0.0, 1.0, 0.0),
                           CardWidth(board),
                           CardHeight(board),
                           BoardCells(board)};
  DrawPattern(image, lens, cv::Vec3d(0.0, 0.0, 0.0), card);
  return image;
}

CalibrationEstimate CalibrateFromRenderings(const Lens& lens,
                                            const core::ImageModelConfig& settings,
                                            const Checkerboard& board, int views,
                                            std::mt19937_64& rng, int k_coefficients) {
  const cv::Size inner(board.squares_x - 1, board.squares_y - 1);
  std::vector<std::vector<cv::Point3f>> object_points;
  std::vector<std::vector<cv::Point2f>> image_points;
  CalibrationEstimate estimate;
  for (int view = 0; view < views; ++view) {
    const auto [rvec, tvec] = RandomPose(lens, board, rng);
    cv::Mat image = RenderCheckerboard(lens, settings, board, rvec, tvec);
    BlurAndNoise(image, settings, rng);
    std::vector<cv::Point2f> corners;
    ++estimate.views_tried;
    if (!cv::findChessboardCorners(image, inner, corners,
                                   cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
      continue;
    }
    const int window = RefinementWindow(corners, inner);
    cv::cornerSubPix(image, corners, cv::Size(window, window), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-4));
    object_points.push_back(CheckerboardCorners(board));
    image_points.push_back(corners);
    ++estimate.views_found;
  }
  if (estimate.views_found < 3) {
    throw std::runtime_error("the checkerboard's corners were found in " +
                             std::to_string(estimate.views_found) + " of " + std::to_string(views) +
                             " views; calibration needs 3");
  }
  cv::Mat K, distortion;
  std::vector<cv::Mat> rvecs, tvecs;
  cv::Mat intrinsic_sigmas, extrinsic_sigmas, view_errors;
  estimate.rms_px = cv::calibrateCamera(
      object_points, image_points, cv::Size(lens.width, lens.height), K, distortion, rvecs, tvecs,
      intrinsic_sigmas, extrinsic_sigmas, view_errors, k_coefficients >= 3 ? 0 : cv::CALIB_FIX_K3);
  for (int i = 0; i < 9; ++i)
    estimate.sigmas[static_cast<std::size_t>(i)] = intrinsic_sigmas.at<double>(i);
  std::vector<cv::Point2f> all;
  for (const auto& corners : image_points) all.insert(all.end(), corners.begin(), corners.end());
  cv::convexHull(all, estimate.covered);
  estimate.lens = lens;
  estimate.lens.K = cv::Matx33d(K);
  for (int i = 0; i < 5; ++i) estimate.lens.distortion[i] = distortion.at<double>(i);
  return estimate;
}

double LargestPixelDifference(const Lens& truth, const Lens& estimate,
                              const std::vector<cv::Point2f>& region) {
  constexpr int kGrid = 41;
  std::vector<cv::Point2d> pixels;
  for (int row = 0; row < kGrid; ++row) {
    for (int col = 0; col < kGrid; ++col) {
      const cv::Point2d pixel(col * (truth.width - 1.0) / (kGrid - 1),
                              row * (truth.height - 1.0) / (kGrid - 1));
      if (region.empty() || cv::pointPolygonTest(region, cv::Point2f(pixel), false) >= 0) {
        pixels.push_back(pixel);
      }
    }
  }
  if (pixels.empty()) return 0.0;
  // Each pixel's ray by the estimate, then where that ray lands through the true lens.
  const std::vector<cv::Point2d> ideal = Undistort(estimate, pixels);
  std::vector<cv::Point3d> rays;
  for (const cv::Point2d& p : ideal) {
    rays.emplace_back((p.x - estimate.K(0, 2)) / estimate.K(0, 0),
                      (p.y - estimate.K(1, 2)) / estimate.K(1, 1), 1.0);
  }
  const std::vector<cv::Point2d> landed = Project(truth, rays);
  double largest = 0.0;
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    largest = std::max(largest, cv::norm(landed[i] - pixels[i]));
  }
  return largest;
}

}  // namespace viewplan::imaging
