#include "viewplan/core/block_posterior.hpp"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace viewplan::core {

BlockPosterior::BlockPosterior(const FilterState& state, const WalkConfig& walk,
                               const std::optional<RobotPrior>& consider, int measured_offset,
                               std::vector<SeenFeature> items)
    : state_(state), robot_in_state_(state.has_robot), measured_offset_(measured_offset) {
  if (!state.has_robot && !consider) {
    throw std::logic_error("a state without the robot needs the robot as a consider parameter");
  }
  if (measured_offset < 0 || measured_offset + 3 > state.dimension()) {
    throw std::invalid_argument("BlockPosterior: the measured block is outside the state");
  }
  const Pose2 X_WF = state.has_robot ? state.robot() : consider->X_WF;
  const Foot support = state.has_robot ? state.support : consider->support;
  robot_covariance_ = state.has_robot ? state.robot_covariance() : consider->covariance;
  const Matrix3d robot_block = robot_in_state_
                                   ? Matrix3d(state.covariance.block<3, 3>(0, measured_offset))
                                   : Matrix3d::Zero();
  items_.reserve(items.size());
  for (const SeenFeature& seen : items) {
    const FeatureSlot& feature = state.features[static_cast<std::size_t>(seen.feature_index)];
    // The camera frame does not matter (see the header): linearize looking straight ahead
    // and rotate back to the world.
    const View ahead{seen.camera, 0.0, 0.0};
    const Linearization lin = Linearize(walk, ahead, X_WF, support, state.position(feature));
    const Matrix3d R_WC = lin.H_feature.transpose();
    Item item;
    item.offset = feature.offset;
    item.A = R_WC * lin.H_robot;
    item.N = R_WC * lin.noise * lin.H_feature;
    item.cov_y_robot =
        RobotFeatureCovariance(feature.offset).transpose() + item.A * robot_covariance_;
    item.cov_y_block = FeatureCovariance(feature.offset, measured_offset) + item.A * robot_block;
    items_.push_back(item);
  }
}

const Matrix3d& BlockPosterior::PairCovariance(const Item& k, const Item& l) const {
  const std::size_t n = items_.size();
  if (pairs_.empty()) {
    pairs_.resize(n * n);
    have_pair_.assign(n * n, false);
  }
  const auto at = static_cast<std::size_t>(&k - items_.data()) * n +
                  static_cast<std::size_t>(&l - items_.data());
  if (!have_pair_[at]) {
    pairs_[at] = FeatureCovariance(k.offset, l.offset) + k.A * RobotFeatureCovariance(l.offset) +
                 k.cov_y_robot * l.A.transpose();
    have_pair_[at] = true;
  }
  return pairs_[at];
}

Matrix3d BlockPosterior::FeatureCovariance(int a, int b) const {
  return state_.covariance.block<3, 3>(a, b);
}

Matrix3d BlockPosterior::RobotFeatureCovariance(int feature_offset) const {
  if (!robot_in_state_) return Matrix3d::Zero();
  return state_.covariance.block<3, 3>(0, feature_offset);
}

Matrix3d BlockPosterior::Before() const {
  return state_.covariance.block<3, 3>(measured_offset_, measured_offset_);
}

std::vector<BlockPosterior::Observed> BlockPosterior::Merge(std::span<const int> chosen) const {
  // Two cameras seeing one feature (S1, S2) measure the same y = p + A r with independent
  // noises: together they are one measurement with the fused noise (sum N_i^-1)^-1.
  std::vector<Observed> observed;
  std::unordered_map<int, std::size_t> by_offset;
  for (const int index : chosen) {
    const Item& item = items_[static_cast<std::size_t>(index)];
    const auto [at, first] = by_offset.emplace(item.offset, observed.size());
    if (first) {
      observed.push_back({&item, item.N});
    } else {
      Matrix3d& noise = observed[at->second].noise;
      noise = (noise.inverse() + item.N.inverse()).inverse();
    }
  }
  return observed;
}

namespace {

/// S = L L^T, L in place of S's lower triangle (the only one read), then B <- L^-1 B.
/// Unblocked and left-looking: for the few dozen rows of a planned view, Eigen's blocked
/// LLT spent more in setting up its block products than in arithmetic (docs/benchmarks.md,
/// issue 38). Returns false unless S is positive definite.
bool FactorAndSolve(Eigen::MatrixXd& S, Eigen::MatrixXd& B) {
  const Eigen::Index n = S.rows();
  for (Eigen::Index j = 0; j < n; ++j) {
    const double pivot = S(j, j) - S.row(j).head(j).squaredNorm();
    if (!(pivot > 0.0)) return false;
    const double diagonal = std::sqrt(pivot);
    S(j, j) = diagonal;
    const Eigen::Index below = n - j - 1;
    if (below == 0) continue;
    S.col(j).tail(below).noalias() -= S.bottomLeftCorner(below, j) * S.row(j).head(j).transpose();
    S.col(j).tail(below) /= diagonal;
  }
  for (Eigen::Index i = 0; i < n; ++i) {  // forward substitution, three columns at once
    B.row(i).noalias() -= S.row(i).head(i) * B.topRows(i);
    B.row(i) /= S(i, i);
  }
  return true;
}

}  // namespace

Matrix3d BlockPosterior::After(std::span<const int> chosen) const {
  if (chosen.empty()) return Before();
  const std::vector<Observed> observed = Merge(chosen);
  const int q = static_cast<int>(observed.size());
  Eigen::MatrixXd S(3 * q, 3 * q);
  Eigen::MatrixXd B(3 * q, 3);
  for (int k = 0; k < q; ++k) {
    const Item& yk = *observed[static_cast<std::size_t>(k)].item;
    B.middleRows<3>(3 * k) = yk.cov_y_block;
    for (int l = 0; l <= k; ++l) {  // the lower triangle is all the Cholesky factor reads
      const Item& yl = *observed[static_cast<std::size_t>(l)].item;
      if (k == l) {
        S.block<3, 3>(3 * k, 3 * l) =
            PairCovariance(yk, yl) + observed[static_cast<std::size_t>(k)].noise;
      } else {
        S.block<3, 3>(3 * k, 3 * l) = PairCovariance(yk, yl);
      }
    }
  }
  if (!FactorAndSolve(S, B)) {
    throw std::runtime_error("BlockPosterior: the innovation covariance is not positive definite");
  }
  Matrix3d after = Before() - B.transpose() * B;  // B is L^-1 Cov(y, E) now
  return 0.5 * (after + after.transpose());
}

}  // namespace viewplan::core
