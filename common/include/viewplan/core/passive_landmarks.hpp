// Landmarks taken out of a filter while no camera can reach them, their share of every
// correction deferred, exactly: the second half of Guivant & Nebot's compressed EKF (2001;
// issue 38, item 2; the first half, landmarks at their priors, is deferred_landmarks.hpp).
//
// While a landmark b is not measured, nothing the filter does reads its rows: a prediction
// moves the robot's rows (F) and the objects' (eq. 5), a correction subtracts W W^T with
// W = P H^T L^-T, and H is zero on b. So b's column over the state evolves by the same row
// operations as every other column. A ghost block G, appended to the state when b is taken
// out (parked) at t0, with P_SG = I over the state S, P_GG = 0 and x_G = 0, is such a column
// set: the unchanged prediction and correction then keep, for every parked b, exactly
//
//   P_Sb(t) = P_SG(t) c_b,  x_b(t) = x_b(t0) + c_b^T x_G(t),
//   P_bb'(t) = P_bb'(t0) + c_b^T P_GG(t) c_b',        c_b = P_Sb(t0),
//
// Guivant & Nebot's Φ (P_SG) and ψ (−P_GG), with x_G their mean correction. So a filter
// with k dimensions in reach pays O((k + dim G)² q) a correction, whatever the map holds.
// P_GG is negative semidefinite and P_SG = I at t0: the state with its ghost is not a
// covariance, and nothing may factor it whole (the filter never does: it factors the
// innovation's S; a planner or the wire takes the marginal over the features, MarginalOf,
// which the ghost rows are not part of).
//
// A parked landmark brought back (recalled) gets its rows from the formulas above, and the
// ghost grows by its 3 dimensions g with P_bg = I, zero elsewhere, and c_b'' gains the rows
// P_bb'(t0), so that the formulas stay true of the landmarks still parked. Folding recalls
// them all and drops the ghost: the dense filter's state, to rounding. A new epoch (Park)
// starts from a folded state.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "viewplan/core/ekf.hpp"

namespace viewplan::core {

class PassiveLandmarks {
 public:
  /// Parks the landmarks of `state` whose ids are in `ids` (unknown ids and objects are
  /// ignored): takes them out and appends the ghost block. Throws std::logic_error if
  /// anything is parked already (Fold first): an epoch starts from a dense state.
  void Park(FilterState& state, const std::vector<std::uint32_t>& ids);

  /// Brings back into `state` the parked landmarks whose ids are in `ids` (the others are
  /// ignored), after its features and before its ghost, exactly where a dense filter has
  /// them. Returns how many came back.
  std::size_t Recall(FilterState& state, const std::vector<std::uint32_t>& ids);

  /// Recalls every parked landmark (in ids()'s order) and drops the ghost: `state` is the
  /// dense filter's, its features in another order.
  void Fold(FilterState& state);

  /// The dense filter's state: `state` folded, on a copy (O(parked² · dim G); a plain copy
  /// when nothing is parked).
  FilterState Dense(const FilterState& state) const;

  /// The mean of each parked landmark now, in ids()'s order (O(parked · dim G)).
  std::vector<Vector3d> Means(const FilterState& state) const;
  /// The mean of parked landmark `id` now (O(dim G)); throws std::out_of_range if it is
  /// not parked.
  Vector3d Mean(const FilterState& state, std::uint32_t id) const;
  /// Its mean when it was parked.
  Vector3d ParkedMean(std::uint32_t id) const { return parked_mean_.segment<3>(column_.at(id)); }

  /// Each parked landmark, in ids()'s order, with its mean now and its covariance when it
  /// was parked: a bound of today's (P_bb(t) = P_bb(t0) - c_b^T ψ c_b, ψ positive
  /// semidefinite), for a viewer's ellipsoid without the O(dim G²) each of the exact one.
  std::vector<FilterState::NewFeature> Snapshot(const FilterState& state) const;
  /// Whether landmark `id` is parked.
  bool Parks(std::uint32_t id) const { return column_.count(id) > 0; }
  /// The parked landmarks' ids, in the order they were parked.
  const std::vector<std::uint32_t>& ids() const { return ids_; }
  std::size_t size() const { return column_.size(); }
  /// How many epochs began: Park calls that parked something.
  int epochs() const { return epochs_; }
  /// The ghost block's dimension: the rows of `state` after its features'.
  int ghost_dimension() const { return static_cast<int>(coefficients_.rows()); }

 private:
  /// Recall's and Fold's work: brings back the parked `ids` and grows the ghost, or, when
  /// `drop_ghost` (`ids` every parked one), drops it.
  std::size_t Unpark(FilterState& state, const std::vector<std::uint32_t>& ids, bool drop_ghost);
  /// Throws std::logic_error unless `state`'s rows after its features' are the ghost.
  void CheckGhost(const FilterState& state) const;

  // Each parked landmark's 3 columns in the stores below (a recalled one's stay, unused,
  // until the next Park).
  std::unordered_map<std::uint32_t, int> column_;
  std::vector<std::uint32_t> ids_;     // column_'s keys, in their columns' order
  Eigen::VectorXd parked_mean_;        // x_B(t0)
  Eigen::MatrixXd parked_covariance_;  // P_BB(t0)
  Eigen::MatrixXd coefficients_;       // C = [c_b ...], dim G × dim B
  int epochs_ = 0;
};

}  // namespace viewplan::core
