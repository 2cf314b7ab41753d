#include "viewplan/core/deferred_landmarks.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "viewplan/core/active_set.hpp"

namespace viewplan::core {

DeferredLandmarks::DeferredLandmarks(std::vector<FilterState::NewFeature>& features,
                                     const FilterState& state, const WalkConfig& walk, double reach)
    : reach_(reach) {
  if (!state.has_robot || !std::isfinite(reach)) return;
  for (std::size_t i = 0; i < features.size(); ++i) rank_[features[i].id] = static_cast<int>(i);
  const Vector3d p_WH = HeadInWorld(walk, state.robot(), state.support);
  std::vector<FilterState::NewFeature> kept;
  for (FilterState::NewFeature& feature : features) {
    const bool hold =
        feature.kind == FeatureKind::kLandmark && !WithinReach(feature.p_W, p_WH, reach);
    (hold ? held_ : kept).push_back(std::move(feature));
  }
  features = std::move(kept);
}

std::size_t DeferredLandmarks::BringIn(FilterState& state, const WalkConfig& walk,
                                       const std::vector<Observation>& observations) {
  if (held_.empty()) return 0;
  std::unordered_set<std::uint32_t> observed;
  for (const Observation& observation : observations) observed.insert(observation.feature_id);
  const Vector3d p_WH = HeadInWorld(walk, state.robot(), state.support);
  // The coming ones out, the rest kept in order in place (this runs a few times an instant).
  std::vector<FilterState::NewFeature> coming;
  std::size_t kept = 0;
  for (FilterState::NewFeature& feature : held_) {
    if (observed.count(feature.id) > 0 || WithinReach(feature.p_W, p_WH, reach_)) {
      coming.push_back(std::move(feature));
    } else {
      if (&held_[kept] != &feature) held_[kept] = std::move(feature);
      ++kept;
    }
  }
  held_.resize(kept);
  if (coming.empty()) return 0;
  // Merge by rank: the state's features (a restored state's unknown ones keep their place
  // after the one before) and the coming ones, both in rank order.
  std::vector<int> at;
  std::size_t next = 0;
  int rank = -1;
  for (std::size_t i = 0; i < state.features.size(); ++i) {
    rank = RankOf(state.features[i].id, rank);
    while (next < coming.size() && RankOf(coming[next].id, rank) < rank) {
      at.push_back(static_cast<int>(i + next));
      ++next;
    }
  }
  for (; next < coming.size(); ++next) at.push_back(static_cast<int>(state.features.size() + next));
  state.InsertFeatures(coming, at);  // one growth of the covariance for all
  return coming.size();
}

int DeferredLandmarks::RankOf(std::uint32_t id, int otherwise) const {
  const auto found = rank_.find(id);
  return found == rank_.end() ? otherwise : found->second;
}

void DeferredLandmarks::HoldAllBut(const std::vector<FilterState::NewFeature>& landmarks,
                                   const FilterState& state) {
  std::unordered_set<std::uint32_t> in_state;
  for (const FeatureSlot& feature : state.features) in_state.insert(feature.id);
  held_.clear();
  for (const FilterState::NewFeature& landmark : landmarks) {
    if (in_state.count(landmark.id) == 0) held_.push_back(landmark);
  }
}

}  // namespace viewplan::core
