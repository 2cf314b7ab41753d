#include "viewplan/core/passive_landmarks.hpp"

#include <algorithm>
#include <stdexcept>
#include <unordered_set>
#include <utility>

namespace viewplan::core {

namespace {

/// The state's row indices of `slots` (3 or 6 each), in their order.
std::vector<int> RowsOf(const std::vector<FeatureSlot>& slots) {
  std::vector<int> rows;
  for (const FeatureSlot& slot : slots) {
    for (int i = 0; i < slot.dimension; ++i) rows.push_back(slot.offset + i);
  }
  return rows;
}

/// matrix(rows, columns), gathered column by column (Eigen is column-major), the rows in
/// runs of consecutive indices (a parked landmark's 3, or a whole store's).
Eigen::MatrixXd Gather(const Eigen::MatrixXd& matrix, const std::vector<int>& rows,
                       const std::vector<int>& columns) {
  struct Run {
    Eigen::Index to, from, length;
  };
  std::vector<Run> runs;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (!runs.empty() && runs.back().from + runs.back().length == rows[r]) {
      ++runs.back().length;
    } else {
      runs.push_back({static_cast<Eigen::Index>(r), rows[r], 1});
    }
  }
  Eigen::MatrixXd block(static_cast<Eigen::Index>(rows.size()),
                        static_cast<Eigen::Index>(columns.size()));
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const auto from = matrix.col(columns[c]);
    auto to = block.col(static_cast<Eigen::Index>(c));
    for (const Run& run : runs) to.segment(run.to, run.length) = from.segment(run.from, run.length);
  }
  return block;
}

/// The symmetric matrix(rows, columns) of which `matrix` holds the lower triangle.
Eigen::MatrixXd LowerGather(const Eigen::MatrixXd& matrix, const std::vector<int>& rows,
                            const std::vector<int>& columns) {
  Eigen::MatrixXd block(static_cast<Eigen::Index>(rows.size()),
                        static_cast<Eigen::Index>(columns.size()));
  for (std::size_t c = 0; c < columns.size(); ++c) {
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const int i = rows[r], j = columns[c];
      block(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) =
          i >= j ? matrix(i, j) : matrix(j, i);
    }
  }
  return block;
}

/// Column `c` of the symmetric matrix of which `matrix` holds the lower triangle.
Eigen::VectorXd LowerColumn(const Eigen::MatrixXd& matrix, Eigen::Index c) {
  Eigen::VectorXd column(matrix.rows());
  column.head(c) = matrix.row(c).head(c).transpose();
  column.tail(matrix.rows() - c) = matrix.col(c).tail(matrix.rows() - c);
  return column;
}

}  // namespace

void PassiveLandmarks::CheckGhost(const FilterState& state) const {
  if (state.dimension() - state.owned_dimension() != ghost_dimension()) {
    throw std::logic_error("PassiveLandmarks: the state's ghost block is not this one's");
  }
}

void PassiveLandmarks::Park(FilterState& state, const std::vector<std::uint32_t>& ids) {
  if (folding()) {
    throw std::logic_error("PassiveLandmarks::Park: the last epoch's fold is unfinished");
  }
  CheckGhost(state);
  const std::unordered_set<std::uint32_t> parking(ids.begin(), ids.end());
  std::vector<int> kept;  // feature indices
  std::vector<FeatureSlot> kept_slots, parked;
  for (std::size_t i = 0; i < state.features.size(); ++i) {
    const FeatureSlot& slot = state.features[i];
    if (slot.kind == FeatureKind::kLandmark && parking.count(slot.id) > 0) {
      parked.push_back(slot);
    } else {
      kept.push_back(static_cast<int>(i));
      kept_slots.push_back(slot);
    }
  }
  if (parked.empty()) return;
  std::vector<int> z_rows = RowsOf(parked);  // Z = [N; G0]
  for (int i = 0; i < ghost_dimension(); ++i) z_rows.push_back(state.owned_dimension() + i);
  std::vector<int> kept_rows;  // the state's rows that MarginalOf(state, kept) keeps, in order
  for (int i = 0; i < (state.has_robot ? FilterState::kRobotDimension : 0); ++i) {
    kept_rows.push_back(i);
  }
  const std::vector<int> kept_feature_rows = RowsOf(kept_slots);
  kept_rows.insert(kept_rows.end(), kept_feature_rows.begin(), kept_feature_rows.end());
  const bool over_a_ghost = ghost_dimension() > 0;
  StartStores(state, parked, z_rows, kept_rows);
  ++epochs_;
  // [K; G1] with P_KG1 = I, P_G1G1 = 0, x_G1 = 0.
  const int n = static_cast<int>(kept_rows.size());
  state = MarginalOf(state, kept);
  state.mean.conservativeResize(2 * n);
  state.mean.tail(n).setZero();
  state.covariance.conservativeResize(2 * n, 2 * n);
  state.covariance.topRightCorner(n, n).setIdentity();
  state.covariance.bottomLeftCorner(n, n).setIdentity();
  state.covariance.bottomRightCorner(n, n).setZero();
  if (!over_a_ghost) FinishFold();  // nothing parked before: gathers only
}

void PassiveLandmarks::StartStores(const FilterState& state, const std::vector<FeatureSlot>& parked,
                                   const std::vector<int>& z_rows,
                                   const std::vector<int>& kept_rows) {
  const int old_ghost = ghost_dimension();
  PendingFold fold;
  fold.sigma = Gather(state.covariance, z_rows, z_rows);
  fold.phi = Gather(state.covariance, kept_rows, z_rows);
  // The new stores' columns: the landmarks parked before (B0, carried, in ids_'s order), then N.
  for (const std::uint32_t id : ids_) {
    for (int i = 0; i < 3; ++i) fold.old_rows.push_back(column_.at(id) + i);
  }
  const auto carried = static_cast<Eigen::Index>(fold.old_rows.size());
  const auto parked_dimension = carried + 3 * static_cast<Eigen::Index>(parked.size());
  Eigen::VectorXd mean(parked_dimension);  // x_B1(t1)
  if (carried > 0) {
    const Eigen::VectorXd moved = coefficients_.transpose() * state.mean.tail(old_ghost);
    for (Eigen::Index r = 0; r < carried; ++r) {
      mean(r) = parked_mean_(fold.old_rows[r]) + moved(fold.old_rows[r]);
    }
  }
  for (Eigen::Index r = carried; r < parked_dimension; ++r)
    mean(r) = state.mean(z_rows[r - carried]);
  std::vector<int> ghost_rows(static_cast<std::size_t>(old_ghost));
  for (int i = 0; i < old_ghost; ++i) ghost_rows[static_cast<std::size_t>(i)] = i;
  fold.old_coefficients = Gather(coefficients_, ghost_rows, fold.old_rows);
  fold.old_covariance = std::move(parked_covariance_);
  fold.done.assign(static_cast<std::size_t>(parked_dimension / 3), false);
  for (const FeatureSlot& slot : parked) ids_.push_back(slot.id);
  column_.clear();
  for (std::size_t j = 0; j < ids_.size(); ++j) column_[ids_[j]] = 3 * static_cast<int>(j);
  parked_mean_ = std::move(mean);
  parked_covariance_.resize(parked_dimension, parked_dimension);  // each column as it is done
  coefficients_ = Eigen::MatrixXd::Zero(fold.phi.rows(), parked_dimension);
  pending_ = std::move(fold);
}

bool PassiveLandmarks::ContinueFold(double work) {
  if (!pending_) return false;
  PendingFold& fold = *pending_;
  std::vector<int> slice;
  for (double spent = 0.0; fold.next < fold.done.size() && (slice.empty() || spent < work);
       ++fold.next) {
    if (fold.done[fold.next]) continue;
    slice.push_back(static_cast<int>(fold.next));
    spent += fold.WorkOf(static_cast<int>(fold.next));
  }
  if (!slice.empty()) Materialize(slice, 3 * slice.front());  // the ones before are done
  if (fold.next < fold.done.size()) return true;
  pending_.reset();
  return false;
}

double PassiveLandmarks::fold_work_left() const {
  if (!pending_) return 0.0;
  double left = 0.0;
  for (std::size_t l = 0; l < pending_->done.size(); ++l) {
    if (!pending_->done[l]) left += pending_->WorkOf(static_cast<int>(l));
  }
  return left;
}

void PassiveLandmarks::FinishFold() {
  if (!pending_) return;
  std::vector<int> all(pending_->done.size());
  for (std::size_t l = 0; l < all.size(); ++l) all[l] = static_cast<int>(l);
  Materialize(all, /*from_row=*/0);
  pending_.reset();
}

void PassiveLandmarks::Materialize(const std::vector<int>& landmarks, int from_row) {
  PendingFold& fold = *pending_;
  std::vector<int> columns, z_columns;  // the carried ones first, then N's (their Z columns)
  std::vector<int> carried_columns;
  for (const int l : landmarks) {
    if (fold.done[static_cast<std::size_t>(l)]) continue;
    fold.done[static_cast<std::size_t>(l)] = true;
    for (int c = 3 * l; c < 3 * l + 3; ++c) {
      if (c < fold.carried()) {
        carried_columns.push_back(c);
      } else {
        z_columns.push_back(c - fold.carried());
      }
    }
  }
  columns = carried_columns;
  for (const int z : z_columns) columns.push_back(z + fold.carried());
  const auto s = static_cast<Eigen::Index>(columns.size());
  if (s == 0) return;
  const auto sb = static_cast<Eigen::Index>(carried_columns.size());
  const Eigen::Index g0 = fold.old_ghost(), n = fold.sigma.rows() - g0, b0 = fold.carried();
  // D's columns: C0's over G0 for a carried landmark, a unit column over N for one of N.
  Eigen::MatrixXd c_S(g0, sb);
  for (Eigen::Index j = 0; j < sb; ++j) c_S.col(j) = fold.old_coefficients.col(carried_columns[j]);
  Eigen::MatrixXd Y(n + g0, s), top(fold.phi.rows(), s);  // P_ZZ D, P_KZ D
  if (sb > 0) {
    Y.leftCols(sb).noalias() = fold.sigma.rightCols(g0) * c_S;
    top.leftCols(sb).noalias() = fold.phi.rightCols(g0) * c_S;
  }
  for (Eigen::Index j = sb; j < s; ++j) {
    Y.col(j) = fold.sigma.col(z_columns[j - sb]);
    top.col(j) = fold.phi.col(z_columns[j - sb]);
  }
  // P_B1B1's columns = Base + D^T Y from `from_row` on: C0^T Y_G0 and P_B0B0(t0) on B0's
  // rows, Y_N on N's.
  const Eigen::Index r0 = from_row, total = parked_covariance_.rows();
  Eigen::MatrixXd P(total - r0, s);
  if (r0 < b0) {
    P.topRows(b0 - r0).noalias() =
        fold.old_coefficients.middleCols(r0, b0 - r0).transpose() * Y.bottomRows(g0);
    std::vector<int> old_columns;
    for (const int c : carried_columns) old_columns.push_back(fold.old_rows[c]);
    const std::vector<int> old_rows(fold.old_rows.begin() + r0, fold.old_rows.end());
    P.topLeftCorner(b0 - r0, sb) += LowerGather(fold.old_covariance, old_rows, old_columns);
  }
  const Eigen::Index n0 = std::max(r0, b0) - b0;  // N's first row in P
  P.bottomRows(n - n0) = Y.middleRows(n0, n - n0);
  for (Eigen::Index j = 0; j < s; ++j) {
    const Eigen::Index c = columns[j];  // its rows from c on in its column, the rest in row c
    parked_covariance_.col(c).tail(total - c) = P.col(j).tail(total - c);
    parked_covariance_.row(c).segment(r0, c - r0) = P.col(j).head(c - r0).transpose();
    coefficients_.col(c).head(fold.phi.rows()) = top.col(j);
  }
}

std::size_t PassiveLandmarks::Recall(FilterState& state, const std::vector<std::uint32_t>& ids) {
  return Unpark(state, ids, /*drop_ghost=*/false);
}

void PassiveLandmarks::Fold(FilterState& state) {
  FinishFold();
  const std::vector<std::uint32_t> all = ids_;  // Unpark takes them out of ids_
  Unpark(state, all, /*drop_ghost=*/true);
  column_.clear();
  parked_mean_.resize(0);
  parked_covariance_.resize(0, 0);
  coefficients_.resize(0, 0);
}

std::size_t PassiveLandmarks::Unpark(FilterState& state, const std::vector<std::uint32_t>& ids,
                                     bool drop_ghost) {
  CheckGhost(state);
  if (pending_) {  // their columns of the last epoch's fold first
    std::vector<int> landmarks;
    for (const std::uint32_t id : ids) {
      const auto found = column_.find(id);
      if (found != column_.end()) landmarks.push_back(found->second / 3);
    }
    Materialize(landmarks, /*from_row=*/0);
  }
  std::vector<int> columns;  // of the stores, 3 per recalled landmark
  std::vector<FeatureSlot> recalled;
  const int owned = state.owned_dimension();
  for (const std::uint32_t id : ids) {
    const auto found = column_.find(id);
    if (found == column_.end()) continue;
    for (int i = 0; i < 3; ++i) columns.push_back(found->second + i);
    recalled.push_back({id, FeatureKind::kLandmark, owned + 3 * static_cast<int>(recalled.size())});
    column_.erase(found);
  }
  if (recalled.empty() && !drop_ghost) return 0;
  ids_.erase(std::remove_if(ids_.begin(), ids_.end(),
                            [this](std::uint32_t id) { return column_.count(id) == 0; }),
             ids_.end());
  const auto k = static_cast<Eigen::Index>(columns.size());
  const Eigen::Index g = ghost_dimension(), o = owned, n = state.dimension();
  Eigen::MatrixXd c_R(g, k);  // the recalled landmarks' coefficients
  for (Eigen::Index j = 0; j < k; ++j) c_R.col(j) = coefficients_.col(columns[j]);
  const Eigen::MatrixXd P_SR = state.covariance.rightCols(g) * c_R;  // P_SG c_b, over [owned; G]
  // P_RR = P_RR(t0) + c_R^T P_GG c_R, on its lower triangle (half the product's work; Eigen's
  // triangular product reads an entry of an empty operand, hence the test).
  Eigen::MatrixXd P_RR = LowerGather(parked_covariance_, columns, columns);
  if (k > 0 && g > 0) P_RR.triangularView<Eigen::Lower>() += c_R.transpose() * P_SR.bottomRows(g);
  Eigen::VectorXd x_R(k);
  for (Eigen::Index j = 0; j < k; ++j) x_R(j) = parked_mean_(columns[j]);
  x_R.noalias() += c_R.transpose() * state.mean.tail(g);
  // The new layout [owned | recalled | G | g_R], g_R the ghost's growth with P_{R g_R} = I;
  // or [owned | recalled] when the ghost is dropped (nothing stays parked).
  const Eigen::Index size = drop_ghost ? o + k : n + 2 * k;
  Eigen::VectorXd mean(size);
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(size, size);
  const Eigen::MatrixXd& Q = state.covariance;
  mean.head(o) = state.mean.head(o);
  mean.segment(o, k) = x_R;
  P.topLeftCorner(o, o) = Q.topLeftCorner(o, o);
  P.block(0, o, o, k) = P_SR.topRows(o);
  P.block(o, 0, k, o) = P_SR.topRows(o).transpose();
  P.block(o, o, k, k) = P_RR.selfadjointView<Eigen::Lower>();
  if (!drop_ghost) {
    mean.segment(o + k, g) = state.mean.tail(g);
    mean.tail(k).setZero();
    P.block(0, o + k, o, g) = Q.topRightCorner(o, g);
    P.block(o + k, 0, g, o) = Q.bottomLeftCorner(g, o);
    P.block(o + k, o + k, g, g) = Q.bottomRightCorner(g, g);
    P.block(o + k, o, g, k) = P_SR.bottomRows(g);
    P.block(o, o + k, k, g) = P_SR.bottomRows(g).transpose();
    P.block(o, n + k, k, k).setIdentity();
    P.block(n + k, o, k, k).setIdentity();
    // c_b' gains the rows P_Rb'(t0) for the landmarks still parked (the others' are unused):
    // P_BB(t0)'s columns R, which are done when folding.
    Eigen::MatrixXd grown(g + k, coefficients_.cols());
    grown.topRows(g) = coefficients_;
    for (Eigen::Index j = 0; j < k; ++j) {
      grown.row(g + j) = LowerColumn(parked_covariance_, columns[j]).transpose();
    }
    coefficients_ = std::move(grown);
  }
  state.mean = std::move(mean);
  state.covariance = std::move(P);
  state.features.insert(state.features.end(), recalled.begin(), recalled.end());
  return recalled.size();
}

FilterState PassiveLandmarks::Dense(const FilterState& state) const {
  if (ids_.empty() && ghost_dimension() == 0) return state;
  FilterState dense = state;
  PassiveLandmarks copy = *this;
  copy.Fold(dense);
  return dense;
}

Vector3d PassiveLandmarks::PendingShare(int column, const Eigen::VectorXd& y) const {
  const PendingFold& fold = *pending_;
  if (column < fold.carried()) {
    return fold.old_coefficients.middleCols<3>(column).transpose() * y.tail(fold.old_ghost());
  }
  return y.segment<3>(column - fold.carried());
}

std::vector<Vector3d> PassiveLandmarks::Means(const FilterState& state,
                                              const std::vector<std::uint32_t>& ids) const {
  CheckGhost(state);
  const Eigen::Index g = ghost_dimension(), top = pending_ ? pending_->phi.rows() : 0;
  const auto x_G = state.mean.tail(g);
  Eigen::VectorXd y;  // while folding, the top rows' share goes through P_KZ(t1)
  if (pending_) y = pending_->phi.transpose() * x_G.head(top);
  std::vector<Vector3d> means;
  for (const std::uint32_t id : ids) {
    const int column = column_.at(id);
    Vector3d mean = parked_mean_.segment<3>(column);
    mean.noalias() += coefficients_.block(top, column, g - top, 3).transpose() * x_G.tail(g - top);
    if (pending_) mean += PendingShare(column, y);
    means.push_back(mean);
  }
  return means;
}

std::vector<FilterState::NewFeature> PassiveLandmarks::Snapshot(const FilterState& state) const {
  const std::vector<Vector3d> means = Means(state);
  std::vector<FilterState::NewFeature> parked;
  for (std::size_t i = 0; i < ids_.size(); ++i) {
    const int c = column_.at(ids_[i]);
    Matrix3d bound;  // while folding, P_bb(t0) for B0, P_bb(t1) for N (in P_ZZ(t1))
    if (!pending_) {
      bound = parked_covariance_.block<3, 3>(c, c).selfadjointView<Eigen::Lower>();
    } else if (c < pending_->carried()) {
      const int old = pending_->old_rows[static_cast<std::size_t>(c)];
      bound = pending_->old_covariance.block<3, 3>(old, old).selfadjointView<Eigen::Lower>();
    } else {
      const int z = c - pending_->carried();
      bound = pending_->sigma.block<3, 3>(z, z);
    }
    parked.push_back({ids_[i], FeatureKind::kLandmark, means[i], bound, std::nullopt, false});
  }
  return parked;
}

}  // namespace viewplan::core
