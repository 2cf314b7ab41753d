// The planner's prediction of one 3x3 block of the covariance after a view (eqs. 2 and
// 4 read only that block: the robot's for v_sl, one object's for v_ot), without
// updating the whole state.
//
// Each stereo observation of feature k is z_k = R_CW (p_k - p_WC(robot)) + n_k, whose
// Jacobians are H_feature = R_CW and H_robot = R_CW A_k (ekf.hpp's Linearize). R_CW is
// invertible, so z_k carries the same information as y_k = R_WC z_k = p_k + A_k r + m_k
// with the world-frame noise m_k ~ N(0, N_k), N_k the line-of-sight covariance: none of
// it depends on where the camera looks. With r the robot (in the state, or the consider
// parameter, uncorrelated with the features) and E the measured block,
//
//   Cov(y_k, y_l) = P[k,l] + A_k P[r,l] + (P[k,r] + A_k P[r,r]) A_l^T + [k = l] N_k
//   Cov(y_k, E)   = P[k,E] + A_k P[r,E]
//   P+[E,E]       = P[E,E] - Cov(y, E)^T Cov(y)^-1 Cov(y, E),
//
// the Kalman update of the block, exact (the same value as the full update's block, up
// to rounding), at O(q^3) for q observed features instead of O(n^3) for the whole state.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <span>
#include <vector>

#include "viewplan/core/ekf.hpp"

namespace viewplan::core {

/// A feature a camera could observe: one item of a planned measurement.
struct SeenFeature {
  int feature_index = 0;  ///< into FilterState::features
  const StereoIntrinsics* camera = nullptr;
};

class BlockPosterior {
 public:
  /// `items`: everything a view could observe; `measured_offset`: the block's first index
  /// in the state. Without the robot in `state`, `consider` gives it. Keeps references to
  /// `state`; the items are copied.
  BlockPosterior(const FilterState& state, const WalkConfig& walk,
                 const std::optional<RobotPrior>& consider, int measured_offset,
                 std::vector<SeenFeature> items);

  /// The block's covariance before any observation.
  Matrix3d Before() const;
  /// The block's covariance after observing `chosen` (indices into the items).
  Matrix3d After(std::span<const int> chosen) const;

  int items() const { return static_cast<int>(items_.size()); }

 private:
  struct Item {
    int offset = 0;        ///< the feature's position in the state
    Matrix3d A;            ///< d y / d robot, world frame
    Matrix3d N;            ///< world-frame noise
    Matrix3d cov_y_robot;  ///< P[k,r] + A P[r,r]
    Matrix3d cov_y_block;  ///< P[k,E] + A P[r,E]
  };
  /// The chosen items, one per feature: a feature seen by two cameras once, with the
  /// fused noise.
  struct Observed {
    const Item* item;
    Matrix3d noise;
  };
  std::vector<Observed> Merge(std::span<const int> chosen) const;
  /// Cov(y_k, y_l) without the noise, for items k and l (in that order: the expression's
  /// order, so that a set's S is the same to the bit however often a block is used),
  /// computed once a plan: a search factors hundreds of sets that share most of their pairs.
  const Matrix3d& PairCovariance(const Item& k, const Item& l) const;
  /// P[a, b] for two feature offsets, zero where the robot is a consider parameter.
  Matrix3d FeatureCovariance(int a, int b) const;
  Matrix3d RobotFeatureCovariance(int feature_offset) const;

  const FilterState& state_;
  bool robot_in_state_ = false;
  Matrix3d robot_covariance_;
  int measured_offset_ = 0;
  std::vector<Item> items_;
  mutable std::vector<Matrix3d> pairs_;  ///< PairCovariance's, items() x items()
  mutable std::vector<bool> have_pair_;
};

}  // namespace viewplan::core
