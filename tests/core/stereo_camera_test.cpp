#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "numeric.hpp"
#include "viewplan/core/stereo_camera.hpp"

namespace viewplan::core {
namespace {

using testing::NumericJacobian;

double Radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

TEST(StereoCamera, PaperCamerasFromFocalLengthAndPitch) {
  const StereoIntrinsics wide = MakeIntrinsics(PaperWideCamera());
  const StereoIntrinsics tele = MakeIntrinsics(PaperTeleCamera());
  EXPECT_NEAR(wide.focal_px, 0.002 / 6e-6, 1e-9);
  EXPECT_NEAR(tele.focal_px, 0.020 / 6e-6, 1e-9);
  EXPECT_NEAR(wide.image_size, 2 * wide.focal_px * std::tan(Radians(30)), 1e-9);
  EXPECT_NEAR(tele.image_size, 2 * tele.focal_px * std::tan(Radians(15)), 1e-9);
}

TEST(StereoCamera, ApertureAndResolutionGiveTheSameIntrinsics) {
  const StereoIntrinsics by_lens = MakeIntrinsics(PaperWideCamera());
  StereoCameraConfig by_resolution = PaperWideCamera();
  by_resolution.focal_length.reset();
  by_resolution.pixel_pitch.reset();
  by_resolution.resolution_px = by_lens.image_size;
  EXPECT_NEAR(MakeIntrinsics(by_resolution).focal_px, by_lens.focal_px, 1e-9);

  StereoCameraConfig both = PaperWideCamera();
  both.resolution_px = by_lens.image_size * 1.005;  // within 1 %
  EXPECT_NO_THROW(MakeIntrinsics(both));
}

TEST(StereoCamera, InconsistentOrIncompleteConfigurationsNameTheCamera) {
  StereoCameraConfig inconsistent = PaperTeleCamera();
  inconsistent.resolution_px = 640;
  try {
    MakeIntrinsics(inconsistent);
    FAIL() << "accepted an inconsistent camera";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("camera 'tele'"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("inconsistent"), std::string::npos) << error.what();
  }
  StereoCameraConfig zero_aperture = PaperWideCamera();
  zero_aperture.aperture_deg = 0.0;
  EXPECT_THROW(MakeIntrinsics(zero_aperture), std::invalid_argument);
  StereoCameraConfig no_size = PaperWideCamera();
  no_size.focal_length.reset();
  no_size.pixel_pitch.reset();
  EXPECT_THROW(MakeIntrinsics(no_size), std::invalid_argument);
  StereoCameraConfig half_lens = PaperWideCamera();
  half_lens.pixel_pitch.reset();
  EXPECT_THROW(MakeIntrinsics(half_lens), std::invalid_argument);
}

TEST(StereoCamera, ProjectionJacobianMatchesFiniteDifferences) {
  const StereoIntrinsics camera = MakeIntrinsics(PaperWideCamera());
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> lateral(-1.0, 1.0);
  std::uniform_real_distribution<double> depth(0.5, 8.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Vector3d p_C(lateral(rng), lateral(rng), depth(rng));
    const auto project = [&](const Eigen::VectorXd& p) -> Eigen::VectorXd {
      return ProjectStereo(camera, p);
    };
    EXPECT_TRUE(ProjectStereoJacobian(camera, p_C).isApprox(NumericJacobian(project, p_C), 1e-6));
  }
}

TEST(StereoCamera, FieldOfViewFollowsTheAperture) {
  const StereoIntrinsics wide = MakeIntrinsics(PaperWideCamera());
  const auto at_angle = [](double degrees, double range) {
    return Vector3d(range * std::sin(Radians(degrees)), 0.0, range * std::cos(Radians(degrees)));
  };
  EXPECT_TRUE(InFieldOfView(wide, at_angle(0, 5)));
  EXPECT_TRUE(InFieldOfView(wide, at_angle(28, 20)));  // both images, far enough for parallax
  EXPECT_FALSE(InFieldOfView(wide, at_angle(31, 20)));
  EXPECT_FALSE(InFieldOfView(wide, Vector3d(0, 0, -5)));
  EXPECT_FALSE(InFieldOfView(wide, Vector3d(0, 0, 0.1)));  // nearer than min_depth
  const StereoIntrinsics tele = MakeIntrinsics(PaperTeleCamera());
  EXPECT_FALSE(InFieldOfView(tele, at_angle(20, 20)));
}

TEST(StereoCamera, NothingBeyondTheRangeIsInViewInAnyDirection) {
  StereoCameraConfig config = PaperWideCamera();
  config.max_range = 4.0;
  const StereoIntrinsics wide = MakeIntrinsics(config);
  EXPECT_EQ(wide.max_range, 4.0);
  EXPECT_TRUE(InFieldOfView(wide, Vector3d(0.0, 0.0, 3.99)));
  EXPECT_TRUE(InFieldOfView(wide, Vector3d(1.0, 0.5, 3.8)));  // range 3.96
  EXPECT_FALSE(InFieldOfView(wide, Vector3d(0.0, 0.0, 4.01)));
  EXPECT_FALSE(InFieldOfView(wide, Vector3d(1.5, 0.5, 3.8)));  // depth 3.8, range 4.12
  // The paper's camera has none: every distance.
  EXPECT_TRUE(std::isinf(MakeIntrinsics(PaperWideCamera()).max_range));
  EXPECT_TRUE(InFieldOfView(MakeIntrinsics(PaperWideCamera()), Vector3d(0.0, 0.0, 1e4)));
  for (const double bad : {0.0, -1.0, 0.2, std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()}) {
    config.max_range = bad;  // 0.2 is nearer than min_depth (0.3)
    EXPECT_THROW(MakeIntrinsics(config), std::invalid_argument) << bad;
  }
}

TEST(StereoCamera, PanAndTiltTurnTheOpticalAxis) {
  const Vector3d head(1, 2, 1.5);
  const auto axis = [&](double heading, double pan, double tilt) {
    return CameraPoseInWorld(head, heading, pan, tilt).R_WC.col(2).eval();
  };
  EXPECT_TRUE(axis(0, 0, 0).isApprox(Vector3d(1, 0, 0)));
  EXPECT_TRUE(axis(0, Radians(90), 0).isApprox(Vector3d(0, 1, 0)));
  EXPECT_TRUE(axis(Radians(90), Radians(90), 0).isApprox(Vector3d(-1, 0, 0)));
  EXPECT_GT(axis(0, 0, Radians(30)).z(), 0.4);
  // Image y points down, x to the right.
  const Matrix3d R = CameraPoseInWorld(head, 0, 0, 0).R_WC;
  EXPECT_TRUE(R.col(0).isApprox(Vector3d(0, -1, 0)));
  EXPECT_TRUE(R.col(1).isApprox(Vector3d(0, 0, -1)));
}

TEST(StereoCamera, LineOfSightCovarianceIsTheTriangulationCovarianceOnTheAxis) {
  // On the optical axis, the first-order covariance of the triangulated point is
  // sigma² (J^T J)^-1 with J the stereo projection Jacobian.
  for (const StereoCameraConfig& config : {PaperWideCamera(), PaperTeleCamera()}) {
    const StereoIntrinsics camera = MakeIntrinsics(config);
    for (double range : {1.0, 4.0, 9.0}) {
      const Vector3d p_C(0, 0, range);
      const Eigen::Matrix<double, 4, 3> J = ProjectStereoJacobian(camera, p_C);
      const Matrix3d expected =
          camera.pixel_sigma * camera.pixel_sigma * (J.transpose() * J).inverse();
      // Optical frame = world frame for this check: ray along z.
      EXPECT_TRUE(TriangulationCovarianceWorld(camera, p_C).isApprox(expected, 1e-9))
          << config.name << " at " << range << " m";
    }
  }
}

}  // namespace
}  // namespace viewplan::core
