#include "viewplan/core/strategy.hpp"

#include <stdexcept>

namespace viewplan::core {

const StrategyTraits& TraitsOf(Strategy strategy) {
  for (const StrategyTraits& traits : kStrategies) {
    if (traits.strategy == strategy) return traits;
  }
  throw std::invalid_argument("not a strategy: " + std::to_string(static_cast<int>(strategy)));
}

const char* StrategyName(Strategy strategy) { return TraitsOf(strategy).name; }

bool TakesLandmarksOf(LandmarkCameras cameras, CameraIndex camera) {
  return cameras == LandmarkCameras::kEvery || camera == kWideCamera;
}

bool TakesObjectsOf(ObjectCameras cameras, CameraIndex camera) {
  return cameras == ObjectCameras::kEvery || camera == kTeleCamera;
}

Strategy ParseStrategy(const std::string& name) {
  for (const StrategyTraits& traits : kStrategies) {
    if (name == traits.name) return traits.strategy;
  }
  throw std::invalid_argument("unknown strategy '" + name + "' (S1, S2, S3 or S4)");
}

}  // namespace viewplan::core
