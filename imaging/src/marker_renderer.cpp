#include "viewplan/imaging/marker_renderer.hpp"

#include <apriltag/apriltag.h>
#include <apriltag/tagStandard41h12.h>
#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

namespace viewplan::imaging {

namespace {

// Cells are filled at this many times the image resolution, then averaged down: every
// pixel gets the share of its area each cell covers, to 1/16 of a pixel.
constexpr int kSupersampling = 4;
// fillConvexPoly's fractional bits.
constexpr int kShift = 8;

cv::Vec3d Normalized(const cv::Vec3d& v) { return v / cv::norm(v); }

// Whether a point (in the camera's frame) lies within 1.5 times the image's half-diagonal
// of the optical axis, in the undistorted image plane. Beyond the image a distortion
// polynomial may fold back (r (1 + k1 r² + ...) is not monotonic for every lens) and would
// draw a tag that is not in view into it; inside this field, none of the tests' lenses do.
bool InsideLensField(const Lens& lens, const cv::Vec3d& p) {
  const double half_diagonal =
      std::hypot(lens.width / 2.0 / lens.K(0, 0), lens.height / 2.0 / lens.K(1, 1));
  return p[2] > 0.0 && std::hypot(p[0] / p[2], p[1] / p[2]) < 1.5 * half_diagonal;
}

}  // namespace

struct MarkerRenderer::Family {
  apriltag_family_t* tags = tagStandard41h12_create();
  mutable std::map<std::uint32_t, cv::Mat> patterns;
  ~Family() { tagStandard41h12_destroy(tags); }
};

std::uint32_t MarkerIdLimit() {
  apriltag_family_t* tags = tagStandard41h12_create();
  const std::uint32_t limit = tags->ncodes;
  tagStandard41h12_destroy(tags);
  return limit;
}

void CheckMarkerIds(const std::vector<core::FeatureSpec>& features) {
  const std::uint32_t limit = MarkerIdLimit();
  for (const core::FeatureSpec& feature : features) {
    if (feature.id >= limit) {
      throw std::invalid_argument(
          std::string(feature.kind == core::FeatureKind::kObject ? "object" : "landmark") + " id " +
          std::to_string(feature.id) +
          " has no marker for the image model: tagStandard41h12 carries ids 0 to " +
          std::to_string(limit - 1));
    }
  }
}

std::vector<Marker> MarkersFacing(const core::Truth& truth, const core::CameraPose& X_WC) {
  const core::Vector3d up_C = X_WC.R_WC.transpose() * core::Vector3d::UnitZ();
  const cv::Vec3d up(up_C.x(), up_C.y(), up_C.z());
  std::vector<Marker> markers;
  for (const core::TrueFeature& feature : truth.features) {
    const core::Vector3d p_C = core::ToCamera(X_WC, feature.position);
    if (p_C.z() <= 0.0) continue;
    const cv::Vec3d centre(p_C.x(), p_C.y(), p_C.z());
    const cv::Vec3d normal = -Normalized(centre);  // towards the stereo centre
    const cv::Vec3d down = -Normalized(up - up.dot(normal) * normal);
    markers.push_back({feature.id, centre, normal.cross(down), down});
  }
  return markers;
}

MarkerRenderer::MarkerRenderer(const core::ImageModelConfig& settings)
    : settings_(settings), family_(std::make_unique<Family>()) {}

MarkerRenderer::~MarkerRenderer() = default;

const cv::Mat& MarkerRenderer::Pattern(std::uint32_t id) const {
  const auto found = family_->patterns.find(id);
  if (found != family_->patterns.end()) return found->second;
  if (id >= family_->tags->ncodes) {
    throw std::invalid_argument("feature id " + std::to_string(id) +
                                " has no marker: " + family_->tags->name + " carries ids 0 to " +
                                std::to_string(family_->tags->ncodes - 1));
  }
  image_u8_t* tag = apriltag_to_image(family_->tags, static_cast<int>(id));
  cv::Mat cells(tag->height + 2, tag->width + 2, CV_8U, cv::Scalar(255));  // the white card
  cv::Mat(tag->height, tag->width, CV_8U, tag->buf, static_cast<std::size_t>(tag->stride))
      .copyTo(cells(cv::Rect(1, 1, tag->width, tag->height)));
  image_u8_destroy(tag);
  return family_->patterns.emplace(id, cells).first->second;
}

double MarkerRenderer::CardEdge(std::uint32_t id) const {
  // The tag's cells plus one white cell on each side.
  const int n = Pattern(id).rows;
  return settings_.marker_size * n / (n - 2);
}

std::vector<cv::Point2f> MarkerRenderer::CardOutline(const Lens& lens, const cv::Vec3d& offset,
                                                     const Marker& marker) const {
  const double half = CardEdge(marker.id) / 2.0;
  std::vector<cv::Point3d> corners;
  for (const auto& [right, down] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
    const cv::Vec3d p = marker.centre - offset + half * (right * marker.right + down * marker.down);
    if (p[2] <= 1e-3) return {};
    corners.emplace_back(p[0], p[1], p[2]);
  }
  const std::vector<cv::Point2d> pixels = Project(lens, corners);
  return {pixels.begin(), pixels.end()};
}

cv::Mat MarkerRenderer::Render(const Lens& lens, const cv::Vec3d& offset,
                               const std::vector<Marker>& markers, std::mt19937_64& rng) const {
  cv::Mat image(lens.height, lens.width, CV_8U, cv::Scalar(settings_.background));
  std::vector<const Marker*> far_first;
  for (const Marker& marker : markers) far_first.push_back(&marker);
  std::sort(far_first.begin(), far_first.end(), [&](const Marker* a, const Marker* b) {
    return cv::norm(a->centre - offset) > cv::norm(b->centre - offset);
  });
  for (const Marker* marker : far_first) Draw(image, lens, offset, *marker);
  if (settings_.blur_sigma > 0.0) {
    cv::GaussianBlur(image, image, cv::Size(), settings_.blur_sigma, settings_.blur_sigma,
                     cv::BORDER_REPLICATE);
  }
  if (settings_.noise_sigma > 0.0) {
    cv::Mat noisy;
    image.convertTo(noisy, CV_32F);
    cv::Mat noise(image.size(), CV_32F);
    cv::RNG stream(rng());
    stream.fill(noise, cv::RNG::NORMAL, 0.0, settings_.noise_sigma);
    noisy += noise;
    noisy.convertTo(image, CV_8U);  // rounds and saturates
  }
  return image;
}

void MarkerRenderer::Draw(cv::Mat& image, const Lens& lens, const cv::Vec3d& offset,
                          const Marker& marker) const {
  const cv::Mat& cells = Pattern(marker.id);
  const int n = cells.rows;
  const double card = CardEdge(marker.id);
  std::vector<cv::Point3d> corners;  // (n + 1)² cell corners, row by row, in this camera
  for (int row = 0; row <= n; ++row) {
    for (int col = 0; col <= n; ++col) {
      const cv::Vec3d p = marker.centre - offset + (col / double(n) - 0.5) * card * marker.right +
                          (row / double(n) - 0.5) * card * marker.down;
      if (p[2] <= 1e-3) return;  // reaches behind the lens: not drawn
      corners.emplace_back(p[0], p[1], p[2]);
    }
  }
  if (!InsideLensField(lens, marker.centre - offset)) return;
  const std::vector<cv::Point2d> pixels = Project(lens, corners);
  // A tag this much larger than the image is not found anyway, and its corners would not
  // fit fillConvexPoly's fixed-point coordinates.
  const double limit = 8.0 * std::max(image.cols, image.rows);
  for (const cv::Point2d& p : pixels) {
    if (!(std::abs(p.x) < limit && std::abs(p.y) < limit)) return;
  }
  cv::Rect2d bounds = cv::boundingRect(std::vector<cv::Point2f>(pixels.begin(), pixels.end()));
  const cv::Rect roi = cv::Rect(cv::Point(static_cast<int>(std::floor(bounds.x)) - 1,
                                          static_cast<int>(std::floor(bounds.y)) - 1),
                                cv::Point(static_cast<int>(std::ceil(bounds.br().x)) + 2,
                                          static_cast<int>(std::ceil(bounds.br().y)) + 2)) &
                       cv::Rect(0, 0, image.cols, image.rows);
  if (roi.empty()) return;
  cv::Mat fine;
  cv::resize(image(roi), fine, cv::Size(), kSupersampling, kSupersampling, cv::INTER_NEAREST);
  const auto at = [&](int row, int col) {
    const cv::Point2d& p = pixels[static_cast<std::size_t>(row * (n + 1) + col)];
    // Pixel centres are at integer coordinates, in the image as in the fine image, whose
    // pixel k covers [k - 0.5, k + 0.5] / kSupersampling - 0.5 of the region's pixels.
    const auto fine_coordinate = [&](double x) {
      return static_cast<int>(std::lround(((x + 0.5) * kSupersampling - 0.5) * (1 << kShift)));
    };
    return cv::Point(fine_coordinate(p.x - roi.x), fine_coordinate(p.y - roi.y));
  };
  for (int row = 0; row < n; ++row) {
    for (int col = 0; col < n; ++col) {
      const cv::Point quad[4] = {at(row, col), at(row, col + 1), at(row + 1, col + 1),
                                 at(row + 1, col)};
      cv::fillConvexPoly(fine, quad, 4, cv::Scalar(cells.at<std::uint8_t>(row, col)), cv::LINE_8,
                         kShift);
    }
  }
  cv::resize(fine, image(roi), roi.size(), 0, 0, cv::INTER_AREA);
}

}  // namespace viewplan::imaging
