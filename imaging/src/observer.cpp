#include "viewplan/imaging/observer.hpp"

#include <algorithm>
#include <memory>

#include "viewplan/imaging/image_camera.hpp"

namespace viewplan::imaging {

namespace {

core::CameraObserver OneCamera(const core::StereoCameraConfig& config) {
  if (config.model == core::CameraModel::kImage) {
    auto camera = std::make_shared<const ImageCamera>(config);
    return [camera](core::CameraIndex, const core::Truth& truth,
                    const core::ViewDirection& direction, std::mt19937_64& rng) {
      return camera->Observe(truth, direction, rng).observations;
    };
  }
  const core::StereoIntrinsics intrinsics = core::MakeIntrinsics(config);
  return [intrinsics](core::CameraIndex, const core::Truth& truth,
                      const core::ViewDirection& direction, std::mt19937_64& rng) {
    return core::Observe(truth, intrinsics, direction, rng);
  };
}

}  // namespace

core::CameraObserver ObserverFor(const core::Scenario& scenario) {
  const auto image_model = [](const core::StereoCameraConfig& camera) {
    return camera.model == core::CameraModel::kImage;
  };
  if (std::any_of(scenario.cameras.begin(), scenario.cameras.end(), image_model)) {
    CheckMarkerIds(scenario.features);
  }
  auto cameras = core::PerCamera<core::CameraObserver>::Made(
      scenario.cameras.size(),
      [&](core::CameraIndex camera) { return OneCamera(scenario.cameras[camera]); });
  return [cameras](core::CameraIndex camera, const core::Truth& truth,
                   const core::ViewDirection& direction,
                   std::mt19937_64& rng) { return cameras[camera](camera, truth, direction, rng); };
}

}  // namespace viewplan::imaging
