// Landmarks held out of the localization filter until a camera whose landmarks it takes
// could reach them (issue 38, item 2: the first half of Guivant & Nebot's compressed EKF;
// LocalizationReach: in S3 the wide camera's, since the tele gives it static objects only). Every
// landmark enters the filter with its prior, uncorrelated with the rest. Until a camera measures
// it, the dense filter leaves it exactly so: its rows of P H^T are zero, so its gain is zero, so
// neither its mean, its covariance nor its cross-covariances ever change (ekf.cpp's
// Correct adds W W^T with those rows of W zero; a prediction moves only the robot and the
// objects). Holding it outside and bringing it in at its prior when it first comes within
// reach is therefore exact, and a correction costs O(k² q) for the k dimensions ever in
// reach instead of O(n² q) for the map's n (tests/core/deferred_landmarks_test.cpp checks
// the two against each other).
//
// A landmark once brought in stays in: one that leaves reach is correlated with the rest,
// and deferring its share of each correction is the compressed EKF's second half (not
// built; docs/benchmarks.md). So a long run's cost grows with the map it has explored, not
// with the map.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include "viewplan/core/ekf.hpp"
#include "viewplan/core/walking.hpp"
#include "viewplan/core/world.hpp"

namespace viewplan::core {

class DeferredLandmarks {
 public:
  /// Holds nothing (every landmark is in the filter: a camera without max_range).
  DeferredLandmarks() = default;
  /// Holds each landmark of `features` farther than `reach` (LocalizationReach) from the head of
  /// `state`'s robot, and leaves the others (and every object) in `features`, in order.
  DeferredLandmarks(std::vector<FilterState::NewFeature>& features, const FilterState& state,
                    const WalkConfig& walk, double reach);

  /// Brings into `state`, at their priors, each held landmark that `observations` names and
  /// each within reach of its robot's head (ActiveFeatures' test), where a filter that had
  /// them from the start holds them (the order of `features` at construction), so that the
  /// two compute alike. Returns how many came in.
  std::size_t BringIn(FilterState& state, const WalkConfig& walk,
                      const std::vector<Observation>& observations = {});

  /// Holds, of `landmarks` (every landmark's prior, in order), exactly those `state` lacks:
  /// what an estimator resumed from `state` (its checkpoint) defers.
  void HoldAllBut(const std::vector<FilterState::NewFeature>& landmarks, const FilterState& state);

  /// The landmarks held, in order, with their priors.
  const std::vector<FilterState::NewFeature>& held() const { return held_; }
  std::size_t size() const { return held_.size(); }

 private:
  /// Where each feature of the filter's state goes in its order (its index at construction).
  int RankOf(std::uint32_t id, int otherwise) const;

  double reach_ = std::numeric_limits<double>::infinity();
  std::vector<FilterState::NewFeature> held_;  // in their ranks' order
  std::unordered_map<std::uint32_t, int> rank_;
};

}  // namespace viewplan::core
