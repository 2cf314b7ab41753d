#include "viewplan/core/geometry.hpp"

#include <cmath>
#include <numbers>

namespace viewplan::core {

double WrapAngle(double angle) {
  angle = std::remainder(angle, 2.0 * std::numbers::pi);
  return angle <= -std::numbers::pi ? angle + 2.0 * std::numbers::pi : angle;
}

Matrix3d RotationZ(double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  Matrix3d rotation;
  rotation << c, -s, 0, s, c, 0, 0, 0, 1;
  return rotation;
}

Matrix3d RotationY(double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  Matrix3d rotation;
  rotation << c, 0, s, 0, 1, 0, -s, 0, c;
  return rotation;
}

Eigen::Matrix2d Rotation2(double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  Eigen::Matrix2d rotation;
  rotation << c, -s, s, c;
  return rotation;
}

Pose2 Compose(const Pose2& a, const Pose2& b) {
  const Vector2d p = Vector2d(a.x, a.y) + Rotation2(a.theta) * Vector2d(b.x, b.y);
  return {p.x(), p.y(), WrapAngle(a.theta + b.theta)};
}

Matrix3d ComposeJacobianFirst(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.theta);
  const double s = std::sin(a.theta);
  Matrix3d jacobian;
  jacobian << 1, 0, -s * b.x - c * b.y,  //
      0, 1, c * b.x - s * b.y,           //
      0, 0, 1;
  return jacobian;
}

Matrix3d ComposeJacobianSecond(const Pose2& a, const Pose2& /*b*/) {
  Matrix3d jacobian = Matrix3d::Identity();
  jacobian.topLeftCorner<2, 2>() = Rotation2(a.theta);
  return jacobian;
}

}  // namespace viewplan::core
