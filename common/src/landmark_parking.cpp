#include "viewplan/core/landmark_parking.hpp"

#include <algorithm>
#include <cmath>

#include "viewplan/core/active_set.hpp"

namespace viewplan::core {

std::size_t LandmarkParking::RecallWithinReach(PassiveLandmarks& passive, FilterState& state,
                                               const Vector3d& p_WH, double reach) const {
  if (passive.size() == 0) return 0;
  std::vector<std::uint32_t> near, coming;
  for (const std::uint32_t id : passive.ids()) {
    if (WithinReach(passive.ParkedMean(id), p_WH, reach + policy_.slack)) near.push_back(id);
  }
  const std::vector<Vector3d> means = passive.Means(state, near);
  for (std::size_t i = 0; i < near.size(); ++i) {
    if (WithinReach(means[i], p_WH, reach)) coming.push_back(near[i]);
  }
  return passive.Recall(state, coming);
}

bool LandmarkParking::ContinueFold(PassiveLandmarks& passive) const {
  return passive.ContinueFold(fold_pace_);
}

bool LandmarkParking::StartEpochIfDue(PassiveLandmarks& passive, FilterState& state,
                                      const Vector3d& p_WH, double reach) {
  if (!state.has_robot || !std::isfinite(reach)) return false;
  const double park_beyond = reach + policy_.margin;
  const auto parks = [&](const FeatureSlot& slot) {
    return slot.kind == FeatureKind::kLandmark &&
           !WithinReach(state.position(slot), p_WH, park_beyond);
  };
  double staying = FilterState::kRobotDimension;  // what a new epoch keeps, without its ghost
  bool any_to_park = false;
  for (const FeatureSlot& slot : state.features) {
    if (parks(slot)) {
      any_to_park = true;
    } else {
      staying += slot.dimension;
    }
  }
  const double dimension = state.dimension();
  growth_paid_ += std::max(0.0, dimension * dimension - 4.0 * staying * staying);
  const double parked = 3.0 * static_cast<double>(passive.size());
  const double fold_cost = policy_.fold_weight * parked * parked * passive.ghost_dimension();
  if (passive.folding() || !any_to_park || dimension <= policy_.growth * 2.0 * staying ||
      growth_paid_ < fold_cost) {
    return false;
  }
  std::vector<std::uint32_t> parking;
  for (const FeatureSlot& slot : state.features) {
    if (parks(slot)) parking.push_back(slot.id);
  }
  passive.Park(state, parking);
  growth_paid_ = 0.0;
  fold_pace_ =
      std::max(policy_.fold_work, passive.fold_work_left() / std::max(1, policy_.fold_instants));
  return true;
}

}  // namespace viewplan::core
