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
// them all and drops the ghost: the dense filter's state, to rounding.
//
// A new epoch (Park at t1) needs no fold first. It parks landmarks N of the state S and keeps
// K = S \ N; the ones parked before, B0, stay parked. With Z = [N; G0] (G0 the old ghost),
// the new epoch's stores over B1 = [B0; N] are, exactly,
//
//   P_B1B1(t1) = Base + D^T P_ZZ(t1) D,  c_b(t1) = P_KB1(t1) = P_KZ(t1) D,
//   Base = blockdiag(P_B0B0(t0), 0),     D = [0 I; C0 0]
//
// (D's columns: a landmark of B0 is C0's column over G0's rows, one of N its unit column),
//
// and x_B1(t1) = [x_B0(t0) + C0^T x_G0(t1); x_N(t1)], which Park computes at once (O(dim G0 ·
// dim B0)). The rest, the old epoch's fold (O(dim B1² · dim G0)), is materialized a slice of
// landmarks at a time (ContinueFold, at each instant), a recalled landmark's own columns
// first (O(dim B1 · dim G0) each): meanwhile the filter runs its new epoch over [K; G1], and
// a mean needs only P_KZ(t1) and C0. Issue 38's "never paid at one instant". The covariance
// store holds P_BB's lower triangle only: half the fold's work.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "viewplan/core/ekf.hpp"

namespace viewplan::core {

class PassiveLandmarks {
 public:
  /// Starts an epoch: parks the landmarks of `state` whose ids are in `ids` (unknown ids and
  /// objects are ignored) and replaces the ghost block by a new one over what `state` keeps.
  /// Those parked already stay parked; their fold is left to ContinueFold (above). Throws
  /// std::logic_error while the last epoch's fold is unfinished (folding()).
  void Park(FilterState& state, const std::vector<std::uint32_t>& ids);

  /// Materializes about `work` multiply-adds of the last epoch's fold (at least one
  /// landmark's): the next parked landmarks' rows. Returns whether any is left.
  bool ContinueFold(double work);
  /// Whether the last epoch's fold is unfinished (Park may not start another).
  bool folding() const { return pending_.has_value(); }
  /// About how many multiply-adds of it are left (0 when not folding).
  double fold_work_left() const;

  /// Brings back into `state` the parked landmarks whose ids are in `ids` (the others are
  /// ignored), after its features and before its ghost, exactly where a dense filter has
  /// them. Returns how many came back.
  std::size_t Recall(FilterState& state, const std::vector<std::uint32_t>& ids);

  /// Recalls every parked landmark (in ids()'s order) and drops the ghost: `state` is the
  /// dense filter's, its features in another order (the last epoch's fold finished first).
  void Fold(FilterState& state);

  /// The dense filter's state: `state` folded, on a copy (O(parked² · dim G); a plain copy
  /// when nothing is parked).
  FilterState Dense(const FilterState& state) const;

  /// The mean of each parked landmark now, in ids()'s order (O(parked · dim G)).
  std::vector<Vector3d> Means(const FilterState& state) const { return Means(state, ids_); }
  /// The means now of the parked landmarks `ids`, in their order (O(dim G) each, and
  /// O(dim K · dim Z) once while folding); throws std::out_of_range if one is not parked.
  std::vector<Vector3d> Means(const FilterState& state,
                              const std::vector<std::uint32_t>& ids) const;
  Vector3d Mean(const FilterState& state, std::uint32_t id) const { return Means(state, {id})[0]; }
  /// Its mean when its epoch began.
  Vector3d ParkedMean(std::uint32_t id) const { return parked_mean_.segment<3>(column_.at(id)); }

  /// Each parked landmark, in ids()'s order, with its mean now and a bound of its covariance:
  /// the one when it was parked (P_bb(t) = P_bb(t0) - c_b^T ψ c_b, ψ positive semidefinite),
  /// for a viewer's ellipsoid without the O(dim G²) each of the exact one.
  std::vector<FilterState::NewFeature> Snapshot(const FilterState& state) const;
  /// Whether landmark `id` is parked.
  bool Parks(std::uint32_t id) const { return column_.count(id) > 0; }
  /// The parked landmarks' ids, in their columns' order.
  const std::vector<std::uint32_t>& ids() const { return ids_; }
  std::size_t size() const { return column_.size(); }
  /// How many epochs began: Park calls that parked something.
  int epochs() const { return epochs_; }
  /// The ghost block's dimension: the rows of `state` after its features'.
  int ghost_dimension() const { return static_cast<int>(coefficients_.rows()); }

 private:
  /// What a Park left to materialize (above): P_ZZ(t1), P_KZ(t1) and the old epoch's stores.
  struct PendingFold {
    Eigen::MatrixXd sigma;             // P_ZZ(t1), Z = [N; G0]
    Eigen::MatrixXd phi;               // P_KZ(t1): the top dim K rows of the coefficients
    Eigen::MatrixXd old_covariance;    // P_B0B0(t0), over the old stores' columns
    Eigen::MatrixXd old_coefficients;  // C0, over the new stores' carried columns
    std::vector<int> old_rows;         // each carried column's in old_covariance
    std::vector<bool> done;            // each parked landmark's (its column / 3)
    std::size_t next = 0;              // where ContinueFold goes on
    int carried() const { return static_cast<int>(old_rows.size()); }  // B0's columns, first
    int old_ghost() const { return static_cast<int>(old_coefficients.rows()); }
    /// Landmark l's 3 columns in order: P_ZZ D's (dim Z · dim G0), P_KZ D's (dim K · dim G0)
    /// and C0^T Y's below the diagonal (dim B0 from row 3 l on, · dim G0).
    double WorkOf(int l) const {
      const int below = std::max(0, carried() - 3 * l);
      return 3.0 * old_ghost() * static_cast<double>(sigma.rows() + phi.rows() + below);
    }
  };

  /// Park's new stores over the landmarks parked before and `parked`: the means at once, the
  /// rest pending (the rows of `state` of Z = [N; G0] and of what it keeps, K).
  void StartStores(const FilterState& state, const std::vector<FeatureSlot>& parked,
                   const std::vector<int>& z_rows, const std::vector<int>& kept_rows);
  /// Materializes the columns of the parked `landmarks` (indices: column / 3, ascending) not
  /// done yet, from row `from_row` on (the rows before, symmetric, are done): the covariance
  /// store's lower triangle, a column's upper part going to its row.
  void Materialize(const std::vector<int>& landmarks, int from_row);
  /// Materializes what is left, and the fold is over.
  void FinishFold();
  /// c_b(t1)^T y for the 3 columns from `column`, y = P_KZ(t1)^T x: the top rows' share of a
  /// mean while folding.
  Vector3d PendingShare(int column, const Eigen::VectorXd& y) const;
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
  Eigen::MatrixXd parked_covariance_;  // P_BB(t0), its lower triangle: while folding, entry
                                       // (r, c), r >= c, once column c or r is done
  Eigen::MatrixXd coefficients_;       // C = [c_b ...], dim G × dim B: while folding, the top
                                       // dim K rows only in the done columns
  std::optional<PendingFold> pending_;
  int epochs_ = 0;
};

}  // namespace viewplan::core
