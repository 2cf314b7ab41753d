#include "viewplan/core/ekf.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <unordered_set>
#include <utility>

namespace viewplan::core {

namespace {

Matrix3d SkewZ() {
  Matrix3d skew;
  skew << 0, -1, 0, 1, 0, 0, 0, 0, 0;
  return skew;
}

void Symmetrize(Eigen::MatrixXd& matrix) { matrix = 0.5 * (matrix + matrix.transpose()).eval(); }

}  // namespace

FilterState FilterState::WithRobot(const Pose2& X_WF, Foot support, const Matrix3d& covariance) {
  FilterState state;
  state.has_robot = true;
  state.support = support;
  state.mean = X_WF.AsVector();
  state.covariance = covariance;
  return state;
}

FilterState FilterState::WithoutRobot() {
  FilterState state;
  state.mean = Eigen::VectorXd(0);
  state.covariance = Eigen::MatrixXd(0, 0);
  return state;
}

FeatureSlot& FilterState::AddFeature(std::uint32_t id, FeatureKind kind, const Vector3d& p_W,
                                     const Matrix3d& position_covariance,
                                     const std::optional<Matrix3d>& velocity_covariance) {
  AddFeatures({{id, kind, p_W, position_covariance, velocity_covariance, false}});
  return features.back();
}

FilterState MarginalOf(const FilterState& state, const std::vector<int>& feature_indices) {
  FilterState marginal;
  marginal.has_robot = state.has_robot;
  marginal.support = state.support;
  std::vector<int> rows;  // the state's indices that the marginal keeps, in its order
  if (state.has_robot) {
    for (int i = 0; i < FilterState::kRobotDimension; ++i) rows.push_back(i);
  }
  for (const int index : feature_indices) {
    FeatureSlot slot = state.features.at(static_cast<std::size_t>(index));
    const int from = slot.offset;
    slot.offset = static_cast<int>(rows.size());
    for (int i = 0; i < slot.dimension; ++i) rows.push_back(from + i);
    marginal.features.push_back(slot);
  }
  const auto size = static_cast<Eigen::Index>(rows.size());
  marginal.mean.resize(size);
  marginal.covariance.resize(size, size);
  for (Eigen::Index r = 0; r < size; ++r)
    marginal.mean(r) = state.mean(rows[static_cast<std::size_t>(r)]);
  // Column by column, down each column (Eigen is column-major): a map's covariance is
  // gigabytes, and reading it across rows misses the cache on every entry.
  for (Eigen::Index c = 0; c < size; ++c) {
    const auto column = state.covariance.col(rows[static_cast<std::size_t>(c)]);
    for (Eigen::Index r = 0; r < size; ++r) {
      marginal.covariance(r, c) = column(rows[static_cast<std::size_t>(r)]);
    }
  }
  return marginal;
}

void FilterState::AddFeatures(const std::vector<NewFeature>& added) {
  std::vector<int> at(added.size());  // after every feature there is, in their order
  std::iota(at.begin(), at.end(), static_cast<int>(features.size()));
  InsertFeatures(added, at);
}

void FilterState::InsertFeatures(const std::vector<NewFeature>& added, const std::vector<int>& at) {
  const std::size_t count = features.size() + added.size();
  if (at.size() != added.size() || !std::is_sorted(at.begin(), at.end()) ||
      std::adjacent_find(at.begin(), at.end()) != at.end() ||
      (!at.empty() && (at.front() < 0 || static_cast<std::size_t>(at.back()) >= count))) {
    throw std::invalid_argument("InsertFeatures: the positions are not ascending within the state");
  }
  std::unordered_set<std::uint32_t> ids;
  for (const FeatureSlot& feature : features) ids.insert(feature.id);
  for (const NewFeature& feature : added) {
    if (!ids.insert(feature.id).second) {
      throw std::invalid_argument("feature " + std::to_string(feature.id) +
                                  " is already in the state");
    }
  }
  // from[i]: the old index of the new state's entry i, or -1 for an inserted feature's.
  std::vector<int> from;
  for (int i = 0; i < (has_robot ? kRobotDimension : 0); ++i) from.push_back(i);
  std::vector<FeatureSlot> merged;
  merged.reserve(count);
  std::size_t next_added = 0, next_old = 0;
  for (std::size_t index = 0; index < count; ++index) {
    FeatureSlot slot;
    if (next_added < at.size() && static_cast<std::size_t>(at[next_added]) == index) {
      const NewFeature& feature = added[next_added++];
      slot = {feature.id, feature.kind, static_cast<int>(from.size()),
              feature.velocity_covariance ? 6 : 3, feature.still};
      from.insert(from.end(), static_cast<std::size_t>(slot.dimension), -1);
    } else {
      slot = features[next_old++];
      const int old_offset = slot.offset;
      slot.offset = static_cast<int>(from.size());
      for (int i = 0; i < slot.dimension; ++i) from.push_back(old_offset + i);
    }
    merged.push_back(slot);
  }
  for (int i = owned_dimension(); i < dimension(); ++i) from.push_back(i);  // a ghost, last
  // The old entries in runs that stay together (between the inserted features): each pair
  // of runs one block copy, not an index lookup per entry.
  struct Run {
    Eigen::Index to, from, length;
  };
  std::vector<Run> runs;
  for (std::size_t i = 0; i < from.size(); ++i) {
    if (from[i] < 0) continue;
    if (!runs.empty() && runs.back().to + runs.back().length == static_cast<Eigen::Index>(i) &&
        runs.back().from + runs.back().length == from[i]) {
      ++runs.back().length;
    } else {
      runs.push_back({static_cast<Eigen::Index>(i), from[i], 1});
    }
  }
  const auto size = static_cast<Eigen::Index>(from.size());
  Eigen::VectorXd grown_mean = Eigen::VectorXd::Zero(size);
  Eigen::MatrixXd grown = Eigen::MatrixXd::Zero(size, size);
  for (const Run& columns : runs) {
    grown_mean.segment(columns.to, columns.length) = mean.segment(columns.from, columns.length);
    for (const Run& rows : runs) {
      grown.block(rows.to, columns.to, rows.length, columns.length) =
          covariance.block(rows.from, columns.from, rows.length, columns.length);
    }
  }
  for (std::size_t i = 0; i < added.size(); ++i) {
    const NewFeature& feature = added[i];
    const int offset = merged[static_cast<std::size_t>(at[i])].offset;
    grown_mean.segment<3>(offset) = feature.p_W;
    grown.block<3, 3>(offset, offset) = feature.position_covariance;
    if (feature.velocity_covariance) {
      grown.block<3, 3>(offset + 3, offset + 3) = *feature.velocity_covariance;
    }
  }
  mean = std::move(grown_mean);
  covariance = std::move(grown);
  features = std::move(merged);
}

const FeatureSlot* FilterState::Find(std::uint32_t id) const {
  for (const FeatureSlot& feature : features) {
    if (feature.id == id) return &feature;
  }
  return nullptr;
}

Pose2 FilterState::robot() const { return Pose2::FromVector(mean.head<3>()); }
Matrix3d FilterState::robot_covariance() const { return covariance.topLeftCorner<3, 3>(); }
Vector3d FilterState::position(const FeatureSlot& feature) const {
  return mean.segment<3>(feature.offset);
}
Matrix3d FilterState::position_covariance(const FeatureSlot& feature) const {
  return covariance.block<3, 3>(feature.offset, feature.offset);
}

void PredictFootChange(FilterState& state, const Pose2& control, const Matrix3d& step_noise,
                       Foot new_support) {
  if (!state.has_robot) throw std::logic_error("PredictFootChange on a state without a robot");
  const Pose2 old_foot = state.robot();
  // Eq. (5) with gamma = 1: f_s(x, u, w) = x_F (+) (u + w), linearized at w = 0.
  const Matrix3d F = ComposeJacobianFirst(old_foot, control);
  const Matrix3d G = ComposeJacobianSecond(old_foot, control);
  state.mean.head<3>() = Compose(old_foot, control).AsVector();
  const int n = state.dimension();
  auto& P = state.covariance;
  P.topLeftCorner<3, 3>() =
      F * P.topLeftCorner<3, 3>() * F.transpose() + G * step_noise * G.transpose();
  if (n > 3) {
    P.topRightCorner(3, n - 3) = F * P.topRightCorner(3, n - 3);
    P.bottomLeftCorner(n - 3, 3) = P.topRightCorner(3, n - 3).transpose();
  }
  state.support = new_support;
}

void PredictObjects(FilterState& state, const ObjectMotionModel& model) {
  for (const FeatureSlot& feature : state.features) {
    if (feature.kind != FeatureKind::kObject || feature.still) continue;
    const int o = feature.offset;
    auto& P = state.covariance;
    if (feature.dimension == 3) {
      // Random walk: p <- p + w, w ~ N(0, sigma² I).
      P.block<3, 3>(o, o) +=
          model.random_walk_sigma * model.random_walk_sigma * Matrix3d::Identity();
      continue;
    }
    // Constant velocity: p <- p + v, v <- v + a, a ~ N(0, sigma² I) (white acceleration,
    // entering p by half). F = I except F[p, v] = I, applied by rows then by columns
    // (O(n) per object, not the O(n^3) of F P F^T).
    state.mean.segment<3>(o) += state.mean.segment<3>(o + 3);
    P.middleRows<3>(o) += P.middleRows<3>(o + 3);
    P.middleCols<3>(o) += P.middleCols<3>(o + 3);
    const double q = model.acceleration_sigma * model.acceleration_sigma;
    P.block<3, 3>(o, o) += 0.25 * q * Matrix3d::Identity();
    P.block<3, 3>(o, o + 3) += 0.5 * q * Matrix3d::Identity();
    P.block<3, 3>(o + 3, o) += 0.5 * q * Matrix3d::Identity();
    P.block<3, 3>(o + 3, o + 3) += q * Matrix3d::Identity();
    // Rows then columns add the same terms in another order: make the object's rows the
    // transpose of its columns again (O(n); the random walk keeps symmetry by itself).
    P.middleRows<6>(o) = P.middleCols<6>(o).transpose().eval();
    P.block<6, 6>(o, o) = 0.5 * (P.block<6, 6>(o, o) + P.block<6, 6>(o, o).transpose()).eval();
  }
}

Linearization Linearize(const WalkConfig& walk, const View& view, const Pose2& X_WF, Foot support,
                        const Vector3d& p_W) {
  const Vector3d p_WH = HeadInWorld(walk, X_WF, support);
  const CameraPose X_WC =
      CameraPoseInWorld(p_WH, X_WF.theta, view.pan, view.tilt, view.camera->mount_offset);
  const Matrix3d R_CW = X_WC.R_WC.transpose();
  Linearization linearization;
  linearization.predicted_p_C = R_CW * (p_W - X_WC.p_WC);
  linearization.H_feature = R_CW;
  linearization.H_robot.col(0) = -R_CW.col(0);
  linearization.H_robot.col(1) = -R_CW.col(1);
  // d/dtheta of R_WC^T (p_W - p_WF - R_z(theta) o) = -R_WC^T S_z (p_W - p_WF), o the
  // camera's offset from the foot in the body frame (the head's and its mount's): R_WC
  // turns with theta as R_z(theta) does, so o drops out.
  linearization.H_robot.col(2) = -R_CW * SkewZ() * (p_W - Vector3d(X_WF.x, X_WF.y, 0.0));
  linearization.noise =
      R_CW * TriangulationCovarianceWorld(*view.camera, p_W - X_WC.p_WC) * R_CW.transpose();
  return linearization;
}

StackedMeasurement StackMeasurement(const FilterState& state, const WalkConfig& walk,
                                    const std::vector<ViewedFeatures>& parts,
                                    const std::optional<RobotPrior>& robot) {
  if (!state.has_robot && !robot) {
    throw std::logic_error("a state without the robot needs the robot as a consider parameter");
  }
  const Pose2 X_WF = state.has_robot ? state.robot() : robot->X_WF;
  const Foot support = state.has_robot ? state.support : robot->support;
  int rows = 0;
  for (const ViewedFeatures& part : parts)
    rows += 3 * static_cast<int>(part.feature_indices.size());
  StackedMeasurement stacked{Eigen::MatrixXd::Zero(rows, state.dimension()),
                             Eigen::MatrixXd::Zero(rows, rows), Eigen::VectorXd::Zero(rows)};
  Eigen::MatrixXd H_consider = Eigen::MatrixXd::Zero(rows, 3);
  int row = 0;
  for (const ViewedFeatures& part : parts) {
    for (const int index : part.feature_indices) {
      const FeatureSlot& feature = state.features[static_cast<std::size_t>(index)];
      const Linearization lin = Linearize(walk, part.view, X_WF, support, state.position(feature));
      stacked.H.block<3, 3>(row, feature.offset) = lin.H_feature;
      if (state.has_robot) {
        stacked.H.block<3, 3>(row, 0) = lin.H_robot;
      } else {
        H_consider.block<3, 3>(row, 0) = lin.H_robot;
      }
      stacked.noise.block<3, 3>(row, row) = lin.noise;
      stacked.predicted.segment<3>(row) = lin.predicted_p_C;
      row += 3;
    }
  }
  if (!state.has_robot) {
    // Consider parameter: the robot's uncertainty is noise common to all observations.
    stacked.noise += H_consider * robot->covariance * H_consider.transpose();
  }
  return stacked;
}

namespace {

/// K = P H^T (H P H^T + R)^-1.
Eigen::MatrixXd KalmanGain(const Eigen::MatrixXd& P, const Eigen::MatrixXd& H,
                           const Eigen::MatrixXd& noise) {
  const Eigen::MatrixXd S = H * P * H.transpose() + noise;
  return P * H.transpose() * S.ldlt().solve(Eigen::MatrixXd::Identity(S.rows(), S.cols()));
}

/// Joseph form (I - K H) P (I - K H)^T + K R K^T, symmetrized.
Eigen::MatrixXd JosephPosterior(const Eigen::MatrixXd& P, const Eigen::MatrixXd& H,
                                const Eigen::MatrixXd& noise, const Eigen::MatrixXd& K) {
  const Eigen::MatrixXd I_KH = Eigen::MatrixXd::Identity(P.rows(), P.cols()) - K * H;
  Eigen::MatrixXd posterior = I_KH * P * I_KH.transpose() + K * noise * K.transpose();
  Symmetrize(posterior);
  return posterior;
}

}  // namespace

Eigen::MatrixXd PosteriorCovariance(const Eigen::MatrixXd& P, const Eigen::MatrixXd& H,
                                    const Eigen::MatrixXd& noise) {
  if (H.rows() == 0) return P;
  return JosephPosterior(P, H, noise, KalmanGain(P, H, noise));
}

namespace {

/// P H^T from the non-zero blocks of H: each observation's rows read the robot's columns
/// (if in the state) and its feature's. O(n q) rather than O(n^2 q).
Eigen::MatrixXd CovarianceTimesHt(const FilterState& state, const StackedMeasurement& stacked,
                                  const std::vector<int>& feature_offsets) {
  const Eigen::MatrixXd& P = state.covariance;
  Eigen::MatrixXd PHt(P.rows(), stacked.H.rows());
  for (std::size_t i = 0; i < feature_offsets.size(); ++i) {
    const int row = 3 * static_cast<int>(i);
    const int offset = feature_offsets[i];
    PHt.middleCols<3>(row).noalias() =
        P.middleCols<3>(offset) * stacked.H.block<3, 3>(row, offset).transpose();
    if (state.has_robot) {
      PHt.middleCols<3>(row).noalias() +=
          P.middleCols<3>(0) * stacked.H.block<3, 3>(row, 0).transpose();
    }
  }
  return PHt;
}

/// S = H P H^T + R from P H^T and H's blocks: each observation's rows of H touch its
/// feature's columns and the robot's. O(q^2) rather than the O(n q^2) of the dense product.
Eigen::MatrixXd InnovationCovariance(const FilterState& state, const StackedMeasurement& stacked,
                                     const std::vector<int>& feature_offsets,
                                     const Eigen::MatrixXd& PHt) {
  Eigen::MatrixXd S = stacked.noise;
  for (std::size_t i = 0; i < feature_offsets.size(); ++i) {
    const int row = 3 * static_cast<int>(i);
    const int offset = feature_offsets[i];
    S.middleRows<3>(row).noalias() +=
        stacked.H.block<3, 3>(row, offset) * PHt.middleRows<3>(offset);
    if (state.has_robot) {
      S.middleRows<3>(row).noalias() += stacked.H.block<3, 3>(row, 0) * PHt.topRows<3>();
    }
  }
  Symmetrize(S);
  return S;
}

/// Copies the lower triangle onto the upper one, tile by tile (a plain transposed copy of
/// a large matrix spends its time in cache misses).
void MirrorLowerTriangle(Eigen::MatrixXd& P) {
  constexpr int kTile = 64;
  const int n = static_cast<int>(P.rows());
  for (int j0 = 0; j0 < n; j0 += kTile) {
    const int width = std::min(kTile, n - j0);
    for (int i0 = j0 + kTile; i0 < n; i0 += kTile) {  // below the diagonal tiles
      const int height = std::min(kTile, n - i0);
      P.block(j0, i0, width, height) = P.block(i0, j0, height, width).transpose();
    }
    for (int j = j0; j < j0 + width; ++j) {  // the diagonal tile itself
      for (int i = j + 1; i < j0 + width; ++i) P(j, i) = P(i, j);
    }
  }
}

/// The filter's correction, at O(n^2 q) for q measurement rows: with S = H P H^T + R = L L^T
/// and W = P H^T L^-T, the gain is K = W L^-1 and the posterior P - K S K^T = P - W W^T,
/// formed on one triangle and mirrored, so it stays exactly symmetric. (The Joseph form
/// the planner's reference uses costs O(n^3); the two agree to rounding, and
/// ekf_large_test.cpp checks that this one stays positive definite over 10 000 instants
/// at 1 000 landmarks.)
void Correct(FilterState& state, const StackedMeasurement& stacked,
             const std::vector<int>& feature_offsets, const Eigen::VectorXd& measured) {
  Eigen::MatrixXd& P = state.covariance;
  Eigen::MatrixXd PHt = CovarianceTimesHt(state, stacked, feature_offsets);
  const Eigen::MatrixXd S = InnovationCovariance(state, stacked, feature_offsets, PHt);
  const Eigen::LLT<Eigen::MatrixXd> cholesky(S);
  if (cholesky.info() != Eigen::Success) {
    throw std::runtime_error("EKF update: the innovation covariance is not positive definite");
  }
  // W = P H^T L^-T, solved in place from the right (W L^T = P H^T): no transposed copy.
  Eigen::MatrixXd W = std::move(PHt);
  cholesky.matrixU().solveInPlace<Eigen::OnTheRight>(W);
  state.mean.noalias() += W * cholesky.matrixL().solve(measured - stacked.predicted);
  P.selfadjointView<Eigen::Lower>().rankUpdate(W, -1.0);
  MirrorLowerTriangle(P);
}

}  // namespace

int Update(FilterState& state, const WalkConfig& walk, const View& view,
           const std::vector<Observation>& observations, const std::optional<RobotPrior>& robot) {
  std::vector<int> indices;
  std::vector<const Observation*> used;
  for (const Observation& observation : observations) {
    for (std::size_t i = 0; i < state.features.size(); ++i) {
      if (state.features[i].id == observation.feature_id) {
        indices.push_back(static_cast<int>(i));
        used.push_back(&observation);
        break;
      }
    }
  }
  if (indices.empty()) return 0;
  const StackedMeasurement stacked = StackMeasurement(state, walk, {{view, indices}}, robot);
  Eigen::VectorXd measured(stacked.predicted.size());
  for (std::size_t i = 0; i < used.size(); ++i) {
    measured.segment<3>(3 * static_cast<int>(i)) = used[i]->p_C;
  }
  std::vector<int> offsets;
  for (const int index : indices)
    offsets.push_back(state.features[static_cast<std::size_t>(index)].offset);
  Correct(state, stacked, offsets, measured);
  if (state.has_robot) state.mean(2) = WrapAngle(state.mean(2));
  return static_cast<int>(indices.size());
}

}  // namespace viewplan::core
