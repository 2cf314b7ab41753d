#include "viewplan/imaging/marker_renderer.hpp"

#include <apriltag/apriltag.h>
#include <apriltag/tagStandard41h12.h>
#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "viewplan/imaging/pattern_drawing.hpp"

namespace viewplan::imaging {

namespace {

cv::Vec3d Normalized(const cv::Vec3d& v) { return v / cv::norm(v); }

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
  BlurAndNoise(image, settings_, rng);
  return image;
}

void MarkerRenderer::Draw(cv::Mat& image, const Lens& lens, const cv::Vec3d& offset,
                          const Marker& marker) const {
  const double card = CardEdge(marker.id);
  DrawPattern(image, lens, offset,
              {marker.centre, marker.right, marker.down, card, card, Pattern(marker.id)});
}

}  // namespace viewplan::imaging
