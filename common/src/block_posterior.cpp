#include "viewplan/core/block_posterior.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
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
      Matrix3d block = FeatureCovariance(yk.offset, yl.offset) +
                       yk.A * RobotFeatureCovariance(yl.offset) + yk.cov_y_robot * yl.A.transpose();
      if (k == l) block += observed[static_cast<std::size_t>(k)].noise;
      S.block<3, 3>(3 * k, 3 * l) = block;
    }
  }
  const Eigen::LLT<Eigen::MatrixXd, Eigen::Lower> cholesky(S);
  if (cholesky.info() != Eigen::Success) {
    throw std::runtime_error("BlockPosterior: the innovation covariance is not positive definite");
  }
  const Eigen::MatrixXd X = cholesky.matrixL().solve(B);  // L^-1 Cov(y, E)
  Matrix3d after = Before() - X.transpose() * X;
  return 0.5 * (after + after.transpose());
}

}  // namespace viewplan::core
