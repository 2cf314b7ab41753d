#include "viewplan/core/information.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

namespace viewplan::core {

namespace {

template <class Matrix>
double SumOfSquareRootEigenvalues(const Matrix& covariance) {
  const Eigen::SelfAdjointEigenSolver<Matrix> solver(covariance, Eigen::EigenvaluesOnly);
  double sum = 0.0;
  // Rounding can leave a tiny negative eigenvalue on a (near) singular covariance.
  for (int j = 0; j < solver.eigenvalues().size(); ++j)
    sum += std::sqrt(std::max(solver.eigenvalues()(j), 0.0));
  return sum;
}

}  // namespace

double SelfLocalizationMeasure(const Matrix3d& robot_covariance, const WalkConfig& walk,
                               const Pose2& X_WF, Foot support) {
  const Eigen::Matrix<double, 2, 3> J = HeadJacobian(walk, X_WF, support).topRows<2>();
  const Eigen::Matrix2d head_xy = J * robot_covariance * J.transpose();
  return 0.5 * SumOfSquareRootEigenvalues(head_xy);
}

double ObjectTrackingMeasure(const Matrix3d& position_covariance) {
  return SumOfSquareRootEigenvalues(position_covariance);
}

std::optional<std::uint32_t> NearestObjectSelector::Select(const FilterState& state,
                                                           const Vector2d& robot_xy) {
  std::optional<std::uint32_t> nearest;
  double nearest_distance = std::numeric_limits<double>::infinity();
  double current_distance = std::numeric_limits<double>::infinity();
  for (const FeatureSlot& feature : state.features) {
    if (feature.kind != FeatureKind::kObject) continue;
    const double distance = (state.position(feature).head<2>() - robot_xy).norm();
    if (distance < nearest_distance) {
      nearest_distance = distance;
      nearest = feature.id;
    }
    if (current_ && feature.id == *current_) current_distance = distance;
  }
  const bool keep = current_ && std::isfinite(current_distance) &&
                    current_distance <= nearest_distance + hysteresis_;
  if (!keep) current_ = nearest;
  return current_;
}

}  // namespace viewplan::core
