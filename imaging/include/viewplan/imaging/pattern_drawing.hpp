// Drawing a flat pattern of grey cells into an image through a lens: a tag on its card
// (marker_renderer.hpp), a calibration checkerboard (checkerboard.hpp). Exact area
// sampling: the cells are filled at kSupersampling times the resolution, each cell's
// corners projected through the lens (distortion included), then averaged down.
#pragma once

#include <opencv2/core.hpp>
#include <random>

#include "viewplan/core/stereo_camera.hpp"

#include "viewplan/imaging/lens.hpp"

namespace viewplan::imaging {

/// A rectangle of cells in the stereo centre's optical frame: its centre, the unit axes of
/// its image (right and down, as seen from the front), its size [m] along them, and its
/// cells (8-bit grey, row by row: row 0 along `right` at the top).
struct PlanarPattern {
  cv::Vec3d centre;
  cv::Vec3d right;
  cv::Vec3d down;
  double width = 0.0;
  double height = 0.0;
  cv::Mat cells;
};

/// Draws `pattern` into `image`, of the camera whose centre sits at `offset` in the
/// pattern's frame. Nothing is drawn when a corner of a cell is behind the lens, when the
/// centre lies outside the field where the lens's polynomial can be trusted, or when the
/// pattern projects to far more than the image.
void DrawPattern(cv::Mat& image, const Lens& lens, const cv::Vec3d& offset,
                 const PlanarPattern& pattern);

/// The optics and the sensor after the drawing: Gaussian blur of `settings.blur_sigma`,
/// then additive noise of `settings.noise_sigma` from `rng`, rounded and saturated.
void BlurAndNoise(cv::Mat& image, const core::ImageModelConfig& settings, std::mt19937_64& rng);

}  // namespace viewplan::imaging
