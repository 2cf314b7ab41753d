#include "viewplan/imaging/image_camera.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>

namespace viewplan::imaging {

ImageCounts& ImageCounts::operator+=(const ImageCounts& other) {
  visible += other.visible;
  measured += other.measured;
  missed += other.missed;
  false_ids += other.false_ids;
  occluded += other.occluded;
  cut += other.cut;
  pairing.unpaired += other.pairing.unpaired;
  pairing.rejected += other.pairing.rejected;
  pairing.duplicate_ids += other.pairing.duplicate_ids;
  return *this;
}

ImageCamera::ImageCamera(const core::StereoCameraConfig& config,
                         std::optional<core::StereoCalibration> calibration)
    : intrinsics_(core::MakeIntrinsics(config)),
      settings_(config.image),
      lens_(LensOf(intrinsics_, config.distortion)),
      calibration_(
          calibration ? std::move(*calibration)
                      : core::StereoCalibrationOf(intrinsics_, config.distortion,
                                                  {config.name + "_left", config.name + "_right"})),
      renderer_(config.image),
      detector_(config.image) {}

std::vector<core::Observation> ImageCamera::Measure(const cv::Mat& left, const cv::Mat& right,
                                                    PairingCounts& counts) const {
  for (const cv::Mat* image : {&left, &right}) {
    if (image->cols != calibration_.left.width || image->rows != calibration_.left.height) {
      throw std::runtime_error(
          "an image of " + std::to_string(image->cols) + "x" + std::to_string(image->rows) +
          " px, but the camera's calibration is for " + std::to_string(calibration_.left.width) +
          "x" + std::to_string(calibration_.left.height));
    }
  }
  return PairAndTriangulate(detector_.Detect(left), detector_.Detect(right), calibration_,
                            intrinsics_.min_depth, settings_.max_row_difference, counts);
}

std::array<cv::Vec3d, 2> ImageCamera::EyeOffsets() const {
  const double half_baseline = intrinsics_.baseline / 2.0;
  return {cv::Vec3d(-half_baseline, 0.0, 0.0), cv::Vec3d(half_baseline, 0.0, 0.0)};
}

ImageCamera::Scene ImageCamera::SceneAt(const core::Truth& truth,
                                        const core::ViewDirection& direction) const {
  Scene scene;
  scene.X_WC = core::CameraPoseInWorld(truth.head, truth.X_WF.theta, direction.pan, direction.tilt,
                                       intrinsics_.mount_offset);
  scene.markers = MarkersFacing(truth, scene.X_WC);
  return scene;
}

StereoFrame ImageCamera::Observe(const core::Truth& truth, const core::ViewDirection& direction,
                                 std::mt19937_64& rng) const {
  const Scene scene = SceneAt(truth, direction);
  const std::array<cv::Vec3d, 2> eyes = EyeOffsets();
  cv::Mat left = renderer_.Render(lens_, eyes[0], scene.markers, rng);
  cv::Mat right = renderer_.Render(lens_, eyes[1], scene.markers, rng);
  return MeasureScene(std::move(left), std::move(right), truth, scene);
}

StereoFrame ImageCamera::MeasureImages(cv::Mat left, cv::Mat right, const core::Truth& truth,
                                       const core::ViewDirection& direction) const {
  return MeasureScene(std::move(left), std::move(right), truth, SceneAt(truth, direction));
}

StereoFrame ImageCamera::MeasureScene(cv::Mat left, cv::Mat right, const core::Truth& truth,
                                      const Scene& scene) const {
  StereoFrame frame;
  frame.left = std::move(left);
  frame.right = std::move(right);
  frame.observations = Measure(frame.left, frame.right, frame.counts.pairing);

  std::set<std::uint32_t> in_scene, measured;
  for (const core::TrueFeature& feature : truth.features) in_scene.insert(feature.id);
  for (const core::Observation& observation : frame.observations) {
    measured.insert(observation.feature_id);
    if (in_scene.count(observation.feature_id) == 0) ++frame.counts.false_ids;
  }
  CountMisses(truth, scene.X_WC, scene.markers, measured, frame.counts);
  frame.counts.measured = static_cast<int>(frame.observations.size());
  return frame;
}

void ImageCamera::CountMisses(const core::Truth& truth, const core::CameraPose& X_WC,
                              const std::vector<Marker>& markers,
                              const std::set<std::uint32_t>& measured, ImageCounts& counts) const {
  std::optional<EyeOutlines> outlines;  // made at the first miss, for all of them
  for (const core::TrueFeature& feature : truth.features) {
    if (!core::InFieldOfView(intrinsics_, core::ToCamera(X_WC, feature.position))) continue;
    ++counts.visible;
    if (measured.count(feature.id) != 0) continue;
    ++counts.missed;
    const auto marker = std::find_if(markers.begin(), markers.end(),
                                     [&](const Marker& m) { return m.id == feature.id; });
    if (marker == markers.end()) continue;
    if (!outlines) outlines = OutlinesOf(markers);
    const MissCause cause =
        WhyMissed(static_cast<std::size_t>(marker - markers.begin()), markers, *outlines);
    if (cause == MissCause::kOccluded) ++counts.occluded;
    if (cause == MissCause::kCut) ++counts.cut;
  }
}

ImageCamera::EyeOutlines ImageCamera::OutlinesOf(const std::vector<Marker>& markers) const {
  const std::array<cv::Vec3d, 2> eyes = EyeOffsets();
  EyeOutlines outlines;
  for (std::size_t eye = 0; eye < eyes.size(); ++eye) {
    for (const Marker& marker : markers) {
      outlines[eye].push_back(renderer_.CardOutline(lens_, eyes[eye], marker));
    }
  }
  return outlines;
}

ImageCamera::MissCause ImageCamera::WhyMissed(std::size_t missed,
                                              const std::vector<Marker>& markers,
                                              const EyeOutlines& outlines) const {
  const std::array<cv::Vec3d, 2> eyes = EyeOffsets();
  const cv::Rect2f image(-0.5F, -0.5F, static_cast<float>(lens_.width),
                         static_cast<float>(lens_.height));
  bool cut = false;
  for (std::size_t eye = 0; eye < eyes.size(); ++eye) {
    const std::vector<cv::Point2f>& outline = outlines[eye][missed];
    if (outline.empty()) continue;
    for (const cv::Point2f& corner : outline) cut = cut || !image.contains(corner);
    const double distance = cv::norm(markers[missed].centre - eyes[eye]);
    for (std::size_t other = 0; other < markers.size(); ++other) {
      const std::vector<cv::Point2f>& nearer = outlines[eye][other];
      if (other == missed || nearer.empty() ||
          !(cv::norm(markers[other].centre - eyes[eye]) < distance)) {
        continue;
      }
      std::vector<cv::Point2f> overlap;
      if (cv::intersectConvexConvex(outline, nearer, overlap) > 0.0F) return MissCause::kOccluded;
    }
  }
  return cut ? MissCause::kCut : MissCause::kOther;
}

}  // namespace viewplan::imaging
