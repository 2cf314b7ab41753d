// A stereo camera that measures from images (issue 17's `camera.model: image`): render the
// pair at the commanded direction, find the tags in both images, triangulate. It gives the
// same core::Observation as core::Observe, so everything downstream is unchanged; the
// filters keep the geometric model's covariance with pixel_sigma (docs/model.md says how
// far that is from this pipeline's real error).
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <random>
#include <set>
#include <vector>

#include "viewplan/core/camera_calibration.hpp"
#include "viewplan/core/planner.hpp"
#include "viewplan/core/world.hpp"
#include "viewplan/imaging/lens.hpp"
#include "viewplan/imaging/marker_renderer.hpp"
#include "viewplan/imaging/stereo_triangulation.hpp"
#include "viewplan/imaging/tag_detector.hpp"

namespace viewplan::imaging {

/// Outcomes of one frame, summed over a run by the camera.
struct ImageCounts {
  int visible = 0;    ///< features the geometric model would have measured
  int measured = 0;   ///< observations published
  int missed = 0;     ///< visible but not measured
  int false_ids = 0;  ///< measured ids that are no feature of the scene
  /// Of the missed: a nearer tag's card overlaps this one's in either image.
  int occluded = 0;
  /// Of the other missed: the card reaches past the border of either image.
  int cut = 0;
  PairingCounts pairing;
  ImageCounts& operator+=(const ImageCounts& other);
};

struct StereoFrame {
  cv::Mat left;
  cv::Mat right;
  std::vector<core::Observation> observations;
  ImageCounts counts;
};

class ImageCamera {
 public:
  /// The camera of `config` (its intrinsics, distortion and image settings), measuring with
  /// `calibration` (a real camera's, `--calibration DIR`) or, without one, with the lens it
  /// renders through. Throws std::invalid_argument as core::MakeIntrinsics does.
  explicit ImageCamera(const core::StereoCameraConfig& config,
                       std::optional<core::StereoCalibration> calibration = std::nullopt);

  /// Renders what the camera sees of `truth` from `direction` and measures it.
  StereoFrame Observe(const core::Truth& truth, const core::ViewDirection& direction,
                      std::mt19937_64& rng) const;

  /// Measures a pair of images taken from `direction` at `truth`, rendered (Observe) or
  /// recorded (a camera's --source video:), and counts what they gave of `truth`'s
  /// features as Observe does.
  StereoFrame MeasureImages(cv::Mat left, cv::Mat right, const core::Truth& truth,
                            const core::ViewDirection& direction) const;

  /// The measurement of a pair of images, from wherever they came, through calibration().
  /// Throws std::runtime_error when an image is not of the calibration's size.
  std::vector<core::Observation> Measure(const cv::Mat& left, const cv::Mat& right,
                                         PairingCounts& counts) const;

  const core::StereoIntrinsics& intrinsics() const { return intrinsics_; }
  /// The lens it renders through (the scenario's).
  const Lens& lens() const { return lens_; }
  /// What it measures with: the scenario's lens unless it was given a calibration.
  const core::StereoCalibration& calibration() const { return calibration_; }
  const MarkerRenderer& renderer() const { return renderer_; }

 private:
  /// The camera's pose at `truth` looking along `direction`, and the markers it faces.
  struct Scene {
    core::CameraPose X_WC;
    std::vector<Marker> markers;
  };
  Scene SceneAt(const core::Truth& truth, const core::ViewDirection& direction) const;
  /// Measures the images of `scene` and counts what they gave of `truth`'s features.
  StereoFrame MeasureScene(cv::Mat left, cv::Mat right, const core::Truth& truth,
                           const Scene& scene) const;

  /// The left and right cameras' centres in the stereo centre's optical frame.
  std::array<cv::Vec3d, 2> EyeOffsets() const;

  /// Counts the features in view and, of those not `measured`, why they were missed.
  void CountMisses(const core::Truth& truth, const core::CameraPose& X_WC,
                   const std::vector<Marker>& markers, const std::set<std::uint32_t>& measured,
                   ImageCounts& counts) const;

  /// Every marker's card outline in the left [0] and right [1] image, in `markers`' order.
  using EyeOutlines = std::array<std::vector<std::vector<cv::Point2f>>, 2>;
  EyeOutlines OutlinesOf(const std::vector<Marker>& markers) const;

  enum class MissCause { kOccluded, kCut, kOther };
  /// Why markers[missed], in view, was not measured, as far as the scene tells: a nearer
  /// card overlaps it (occlusion, which the geometric model does not have), or its card
  /// crosses the border, or neither (too small, too blurred to decode).
  MissCause WhyMissed(std::size_t missed, const std::vector<Marker>& markers,
                      const EyeOutlines& outlines) const;

  core::StereoIntrinsics intrinsics_;
  core::ImageModelConfig settings_;
  Lens lens_;
  core::StereoCalibration calibration_;
  MarkerRenderer renderer_;
  TagDetector detector_;
};

}  // namespace viewplan::imaging
