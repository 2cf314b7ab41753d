// Planar and spatial geometry shared by the walking model, the cameras and the filter.
// World frame W: x forward, y left, z up, metres, radians (REP 103).
#pragma once

#include <Eigen/Core>

namespace viewplan::core {

using Eigen::Matrix3d;
using Eigen::Vector2d;
using Eigen::Vector3d;

/// A pose in the ground plane: position (x, y) [m] and heading theta [rad] about +z.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  Vector3d AsVector() const { return {x, y, theta}; }
  static Pose2 FromVector(const Vector3d& v) { return {v.x(), v.y(), v.z()}; }

  bool operator==(const Pose2&) const = default;
};

/// The angle in (-pi, pi].
double WrapAngle(double angle);

/// Rotation about +z by `angle` [rad].
Matrix3d RotationZ(double angle);
/// Rotation about +y by `angle` [rad].
Matrix3d RotationY(double angle);
/// The 2x2 rotation by `angle`.
Eigen::Matrix2d Rotation2(double angle);

/// X_WB = X_WA * X_AB: `b` is given in the frame of `a` (a step in the old foot's frame).
Pose2 Compose(const Pose2& a, const Pose2& b);
/// d Compose(a, b) / d a, as a 3x3 matrix over (x, y, theta).
Matrix3d ComposeJacobianFirst(const Pose2& a, const Pose2& b);
/// d Compose(a, b) / d b.
Matrix3d ComposeJacobianSecond(const Pose2& a, const Pose2& b);

}  // namespace viewplan::core
