#include "viewplan/core/active_set.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace viewplan::core {

double ReachOf(const StereoIntrinsics& camera) {
  if (!std::isfinite(camera.max_range)) return std::numeric_limits<double>::infinity();
  return camera.max_range + camera.mount_offset.norm() + kActiveSetMargin;
}

double ReachOf(const PerCamera<StereoIntrinsics>& cameras) {
  double reach = 0.0;
  for (const StereoIntrinsics& camera : cameras) reach = std::max(reach, ReachOf(camera));
  return reach;
}

double LocalizationReach(const PerCamera<StereoIntrinsics>& cameras, Strategy strategy) {
  double reach = 0.0;  // the farthest of the cameras whose landmarks it takes
  for (const CameraIndex camera : cameras.cameras()) {
    if (TakesLandmarksOf(TraitsOf(strategy).landmark_cameras, camera)) {
      reach = std::max(reach, ReachOf(cameras[camera]));
    }
  }
  return reach;
}

std::vector<int> ActiveFeatures(const FilterState& state, const WalkConfig& walk, double reach) {
  std::vector<int> active;
  active.reserve(state.features.size());
  const bool every = !state.has_robot || !std::isfinite(reach);
  const Vector3d p_WH =
      state.has_robot ? HeadInWorld(walk, state.robot(), state.support) : Vector3d::Zero();
  for (std::size_t i = 0; i < state.features.size(); ++i) {
    const FeatureSlot& feature = state.features[i];
    if (every || feature.kind == FeatureKind::kObject ||
        WithinReach(state.position(feature), p_WH, reach)) {
      active.push_back(static_cast<int>(i));
    }
  }
  return active;
}

FilterState ActiveBlockOf(const FilterState& state, const WalkConfig& walk, double reach) {
  const std::vector<int> active = ActiveFeatures(state, walk, reach);
  return ActiveIsWhole(state, active) ? state : MarginalOf(state, active);
}

}  // namespace viewplan::core
