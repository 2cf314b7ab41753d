// Images of a scene whose every landmark and object is an AprilTag carrying its feature id
// (family tagStandard41h12: 2 115 ids, enough for the corridor's ids up to 1 005; tag36h11
// has 587). Each tag is printed on a white card one cell wider on every side, centred on
// the feature, and turned to face the stereo pair's centre (assumption: the geometric
// model sees a feature from any side, so the image model does too; a marker seen at a
// slant is a later setting). Rendering is exact area sampling through the lens, distortion
// included (pattern_drawing.hpp), then blur and noise.
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <random>
#include <vector>

#include "viewplan/core/scenario.hpp"
#include "viewplan/core/world.hpp"
#include "viewplan/imaging/lens.hpp"

namespace viewplan::imaging {

/// A square tag in the optical frame of the stereo centre: its centre and the unit axes of
/// its image (right and down, as seen from the front).
struct Marker {
  std::uint32_t id = 0;
  cv::Vec3d centre;
  cv::Vec3d right;
  cv::Vec3d down;
};

/// The features of `truth` as markers facing the stereo centre at `X_WC`, upright (their
/// `down` along the world's -z), ahead of the camera only.
std::vector<Marker> MarkersFacing(const core::Truth& truth, const core::CameraPose& X_WC);

/// Largest id a marker can carry (exclusive).
std::uint32_t MarkerIdLimit();

/// Throws std::invalid_argument naming the first feature whose id no marker carries.
void CheckMarkerIds(const std::vector<core::FeatureSpec>& features);

class MarkerRenderer {
 public:
  /// `settings`: marker_size (the tag's edge, its white card not counted), blur, noise and
  /// background.
  explicit MarkerRenderer(const core::ImageModelConfig& settings);
  ~MarkerRenderer();
  MarkerRenderer(const MarkerRenderer&) = delete;
  MarkerRenderer& operator=(const MarkerRenderer&) = delete;

  /// The 8-bit grey image of one camera of the pair, whose centre sits at `offset` in the
  /// stereo centre's optical frame (-baseline/2 for the left one). Noise from `rng`.
  cv::Mat Render(const Lens& lens, const cv::Vec3d& offset, const std::vector<Marker>& markers,
                 std::mt19937_64& rng) const;

  /// The cells of marker `id`, white card included: 255 white, 0 black.
  const cv::Mat& Pattern(std::uint32_t id) const;

  /// The four corners of `marker`'s card in the image of the camera at `offset` (as
  /// Render), through the lens; empty when a corner is behind it.
  std::vector<cv::Point2f> CardOutline(const Lens& lens, const cv::Vec3d& offset,
                                       const Marker& marker) const;

 private:
  /// The edge of marker `id`'s card [m], its white border included.
  double CardEdge(std::uint32_t id) const;
  void Draw(cv::Mat& image, const Lens& lens, const cv::Vec3d& offset, const Marker& marker) const;

  core::ImageModelConfig settings_;
  struct Family;
  std::unique_ptr<Family> family_;
};

}  // namespace viewplan::imaging
