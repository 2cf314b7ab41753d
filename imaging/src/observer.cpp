#include "viewplan/imaging/observer.hpp"

#include <memory>

#include "viewplan/imaging/image_camera.hpp"

namespace viewplan::imaging {

namespace {

core::CameraObserver OneCamera(const core::StereoCameraConfig& config) {
  if (config.model == core::CameraModel::kImage) {
    auto camera = std::make_shared<const ImageCamera>(config);
    return [camera](core::CameraRole, const core::Truth& truth,
                    const core::ViewDirection& direction, std::mt19937_64& rng) {
      return camera->Observe(truth, direction, rng).observations;
    };
  }
  const core::StereoIntrinsics intrinsics = core::MakeIntrinsics(config);
  return [intrinsics](core::CameraRole, const core::Truth& truth,
                      const core::ViewDirection& direction, std::mt19937_64& rng) {
    return core::Observe(truth, intrinsics, direction, rng);
  };
}

}  // namespace

core::CameraObserver ObserverFor(const core::Scenario& scenario) {
  if (scenario.wide.model == core::CameraModel::kImage ||
      scenario.tele.model == core::CameraModel::kImage) {
    CheckMarkerIds(scenario.features);
  }
  core::CameraObserver wide = OneCamera(scenario.wide);
  core::CameraObserver tele = OneCamera(scenario.tele);
  return [wide, tele](core::CameraRole role, const core::Truth& truth,
                      const core::ViewDirection& direction, std::mt19937_64& rng) {
    return role == core::CameraRole::kWide ? wide(role, truth, direction, rng)
                                           : tele(role, truth, direction, rng);
  };
}

}  // namespace viewplan::imaging
