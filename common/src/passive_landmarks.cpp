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

}  // namespace

void PassiveLandmarks::CheckGhost(const FilterState& state) const {
  if (state.dimension() - state.owned_dimension() != ghost_dimension()) {
    throw std::logic_error("PassiveLandmarks: the state's ghost block is not this one's");
  }
}

void PassiveLandmarks::Park(FilterState& state, const std::vector<std::uint32_t>& ids) {
  if (!column_.empty() || ghost_dimension() != 0 || state.dimension() != state.owned_dimension()) {
    throw std::logic_error("PassiveLandmarks::Park: landmarks are parked already (Fold first)");
  }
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
  const std::vector<int> parked_rows = RowsOf(parked);
  std::vector<int> active_rows;  // the state's rows that MarginalOf(state, kept) keeps, in order
  for (int i = 0; i < (state.has_robot ? FilterState::kRobotDimension : 0); ++i) {
    active_rows.push_back(i);
  }
  const std::vector<int> kept_rows = RowsOf(kept_slots);
  active_rows.insert(active_rows.end(), kept_rows.begin(), kept_rows.end());
  FilterState active = MarginalOf(state, kept);
  parked_covariance_ = Gather(state.covariance, parked_rows, parked_rows);
  coefficients_ = Gather(state.covariance, active_rows, parked_rows);  // c_b = P_Sb(t0)
  parked_mean_.resize(static_cast<Eigen::Index>(parked_rows.size()));
  for (std::size_t i = 0; i < parked_rows.size(); ++i) {
    parked_mean_(static_cast<Eigen::Index>(i)) = state.mean(parked_rows[i]);
  }
  for (std::size_t j = 0; j < parked.size(); ++j) {
    column_[parked[j].id] = 3 * static_cast<int>(j);
    ids_.push_back(parked[j].id);
  }
  ++epochs_;
  // [S; G] with P_SG = I, P_GG = 0, x_G = 0.
  const int n = active.dimension();
  state = std::move(active);
  state.mean.conservativeResize(2 * n);
  state.mean.tail(n).setZero();
  state.covariance.conservativeResize(2 * n, 2 * n);
  state.covariance.topRightCorner(n, n).setIdentity();
  state.covariance.bottomLeftCorner(n, n).setIdentity();
  state.covariance.bottomRightCorner(n, n).setZero();
}

std::size_t PassiveLandmarks::Recall(FilterState& state, const std::vector<std::uint32_t>& ids) {
  return Unpark(state, ids, /*drop_ghost=*/false);
}

void PassiveLandmarks::Fold(FilterState& state) {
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
  Eigen::MatrixXd P_RR = Gather(parked_covariance_, columns, columns);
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
    // c_b' gains the rows P_Rb'(t0) for the landmarks still parked (the others' are unused).
    Eigen::MatrixXd grown(g + k, coefficients_.cols());
    grown.topRows(g) = coefficients_;
    for (Eigen::Index j = 0; j < k; ++j) grown.row(g + j) = parked_covariance_.row(columns[j]);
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

std::vector<Vector3d> PassiveLandmarks::Means(const FilterState& state) const {
  std::vector<Vector3d> means;
  for (const std::uint32_t id : ids_) means.push_back(Mean(state, id));
  return means;
}

Vector3d PassiveLandmarks::Mean(const FilterState& state, std::uint32_t id) const {
  CheckGhost(state);
  const int column = column_.at(id);
  return parked_mean_.segment<3>(column) +
         coefficients_.middleCols<3>(column).transpose() * state.mean.tail(ghost_dimension());
}

std::vector<FilterState::NewFeature> PassiveLandmarks::Snapshot(const FilterState& state) const {
  std::vector<FilterState::NewFeature> parked;
  for (const std::uint32_t id : ids_) {
    const int column = column_.at(id);
    parked.push_back({id, FeatureKind::kLandmark, Mean(state, id),
                      parked_covariance_.block<3, 3>(column, column), std::nullopt, false});
  }
  return parked;
}

}  // namespace viewplan::core
