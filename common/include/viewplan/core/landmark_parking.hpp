// When the localization filter parks landmarks and brings them back (the policy; the
// algebra, exact whatever the policy, is passive_landmarks.hpp). A landmark is parked once
// it is farther from the head than the filter's reach (LocalizationReach) plus a margin, and
// recalled when its mean comes within the reach again or a camera measures it: so the
// filter always holds every landmark within reach, as the dense filter's active set does,
// and the planners' active block is the same.
//
// A new epoch parks at once, and leaves the old epoch's fold, O(parked² · dim G), to the
// fold_instants after it, an even share each; no epoch starts before that fold is done.
// The ghost doubles the filter an epoch starts, so one starts only when (1) the filter with
// its ghost has grown well beyond the one a new epoch would start. A second rule, (2), off by
// default, also waits until what the instants since the last epoch paid for that growth, the
// sum of dim² − (2 · staying)², has reached the fold's cost (rent or buy: the folds then never
// cost more than the growth they end). It spends less in all, but lets the filter grow to
// three times its size before an epoch, and each correction costs dim² · q: on the floors'
// walk it made the estimator's p99 3-4 times longer (docs/benchmarks.md, "At c9333bd"),
// and a real-time run is held to its slowest instants.
#pragma once

#include "viewplan/core/ekf.hpp"
#include "viewplan/core/passive_landmarks.hpp"

namespace viewplan::core {

struct ParkingPolicy {
  /// [m] How far beyond the reach a landmark must be to be parked (hysteresis: one parked
  /// at the reach's edge would come back at the next step towards it; half a metre is
  /// about a step of the head, HeadMotionBound: 0.50 m on the floors).
  double margin = 0.5;
  /// (1): a new epoch once the filter with its ghost is more than this many times the one
  /// a new epoch would start, twice the dimensions within reach and margin (the ghost is
  /// as large as the state it is made over).
  double growth = 1.5;
  /// (2): a fold's cost, in units of the growth's: (3 · parked)² · dim G times this against
  /// the sum of dim² − (2 · staying)². An instant's correction costs dim² · q / 2 for its q
  /// measurement rows (about 30 on the floor scenes), a fold (3 · parked)² · dim G: 2 / q.
  /// 0 (the default): an epoch whenever (1) holds.
  double fold_weight = 0.0;
  /// [m] How far a parked landmark's mean may move while parked for the recall test to see it
  /// (which tests only those parked within reach + slack: the rest cost nothing to skip).
  /// Means move by their corrections' share, centimetres, never metres.
  double slack = 2.0;
  /// The last epoch's fold is done within about this many instants, at an even pace ...
  int fold_instants = 50;
  /// ... of at least this many multiply-adds an instant (and a landmark's).
  double fold_work = 3e6;
};

class LandmarkParking {
 public:
  explicit LandmarkParking(const ParkingPolicy& policy = {}) : policy_(policy) {}
  const ParkingPolicy& policy() const { return policy_; }

  /// Brings back into `state` every landmark `passive` parks whose mean is within `reach` of
  /// the head at `p_WH`. Returns how many came back.
  std::size_t RecallWithinReach(PassiveLandmarks& passive, FilterState& state, const Vector3d& p_WH,
                                double reach) const;

  /// Once an instant: the instant's share of the last epoch's fold, if one is going on.
  /// Returns whether any is left.
  bool ContinueFold(PassiveLandmarks& passive) const;
  /// Called once an instant: when an epoch is due (the rules above, and no fold going on),
  /// parks the landmarks farther than `reach` + margin from the head at `p_WH`. Returns
  /// whether it started one.
  bool StartEpochIfDue(PassiveLandmarks& passive, FilterState& state, const Vector3d& p_WH,
                       double reach);

 private:
  ParkingPolicy policy_;
  double growth_paid_ = 0.0;  // (2)'s sum since the last epoch
  double fold_pace_ = 0.0;    // multiply-adds of the fold an instant
};

}  // namespace viewplan::core
