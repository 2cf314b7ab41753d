// Where a camera of the image model takes its images from when it does not render them
// (`--source`, run_settings.hpp's CameraSource): a recorded PNG sequence, a stereo video
// file, or a stereo camera device. The camera still measures them against the simulated
// truth of the instant (to count what they gave) and still commands its view, which
// nothing executes.
#pragma once

#include <memory>

#include "stereo_image_source.hpp"
#include "viewplan/core/camera_calibration.hpp"
#include "viewplan/core/roles.hpp"
#include "viewplan/services/run_settings.hpp"

namespace viewplan::services {

/// The source `source` names for the camera `camera`, whose images are `calibration`'s
/// size (a PNG of another size fails, naming it); nullptr for "render". In a path,
/// "{camera}" stands for the camera's name (video:/data/{camera}.mkv). Throws
/// std::invalid_argument for a video file or device in a build without them
/// (VIEWPLAN_VIDEOIO=OFF, as the container image is), std::runtime_error when it cannot be
/// opened.
std::unique_ptr<ImageSource> OpenImageSource(const CameraSource& source, const std::string& camera,
                                             const core::StereoCalibration& calibration);

}  // namespace viewplan::services
