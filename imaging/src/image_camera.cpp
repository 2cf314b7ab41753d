#include "viewplan/imaging/image_camera.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <set>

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

ImageCamera::ImageCamera(const core::StereoCameraConfig& config)
    : intrinsics_(core::MakeIntrinsics(config)),
      settings_(config.image),
      lens_(LensOf(intrinsics_, config.distortion)),
      renderer_(config.image),
      detector_(config.image) {}

std::vector<core::Observation> ImageCamera::Measure(const cv::Mat& left, const cv::Mat& right,
                                                    PairingCounts& counts) const {
  return PairAndTriangulate(detector_.Detect(left), detector_.Detect(right), lens_, intrinsics_,
                            settings_.max_row_difference, counts);
}

StereoFrame ImageCamera::Observe(const core::Truth& truth, const core::ViewDirection& direction,
                                 std::mt19937_64& rng) const {
  const core::CameraPose X_WC =
      core::CameraPoseInWorld(truth.head, truth.X_WF.theta, direction.pan, direction.tilt);
  const std::vector<Marker> markers = MarkersFacing(truth, X_WC);
  const double half_baseline = intrinsics_.baseline / 2.0;
  StereoFrame frame;
  frame.left = renderer_.Render(lens_, {-half_baseline, 0.0, 0.0}, markers, rng);
  frame.right = renderer_.Render(lens_, {half_baseline, 0.0, 0.0}, markers, rng);
  frame.observations = Measure(frame.left, frame.right, frame.counts.pairing);

  std::set<std::uint32_t> in_scene, measured;
  for (const core::TrueFeature& feature : truth.features) in_scene.insert(feature.id);
  for (const core::Observation& observation : frame.observations) {
    measured.insert(observation.feature_id);
    if (in_scene.count(observation.feature_id) == 0) ++frame.counts.false_ids;
  }
  for (const core::TrueFeature& feature : truth.features) {
    if (!core::InFieldOfView(intrinsics_, core::ToCamera(X_WC, feature.position))) continue;
    ++frame.counts.visible;
    if (measured.count(feature.id) != 0) continue;
    ++frame.counts.missed;
    const auto marker = std::find_if(markers.begin(), markers.end(),
                                     [&](const Marker& m) { return m.id == feature.id; });
    if (marker == markers.end()) continue;
    const MissCause cause = WhyMissed(*marker, markers);
    if (cause == MissCause::kOccluded) ++frame.counts.occluded;
    if (cause == MissCause::kCut) ++frame.counts.cut;
  }
  frame.counts.measured = static_cast<int>(frame.observations.size());
  return frame;
}

ImageCamera::MissCause ImageCamera::WhyMissed(const Marker& missed,
                                              const std::vector<Marker>& markers) const {
  const double half_baseline = intrinsics_.baseline / 2.0;
  const cv::Rect2f image(-0.5F, -0.5F, static_cast<float>(lens_.width),
                         static_cast<float>(lens_.height));
  bool cut = false;
  for (const cv::Vec3d& offset :
       {cv::Vec3d(-half_baseline, 0, 0), cv::Vec3d(half_baseline, 0, 0)}) {
    const std::vector<cv::Point2f> outline = renderer_.CardOutline(lens_, offset, missed);
    if (outline.empty()) continue;
    for (const cv::Point2f& corner : outline) cut = cut || !image.contains(corner);
    const double distance = cv::norm(missed.centre - offset);
    for (const Marker& other : markers) {
      if (other.id == missed.id || !(cv::norm(other.centre - offset) < distance)) continue;
      const std::vector<cv::Point2f> nearer = renderer_.CardOutline(lens_, offset, other);
      std::vector<cv::Point2f> overlap;
      if (!nearer.empty() && cv::intersectConvexConvex(outline, nearer, overlap) > 0.0F) {
        return MissCause::kOccluded;
      }
    }
  }
  return cut ? MissCause::kCut : MissCause::kOther;
}

}  // namespace viewplan::imaging
