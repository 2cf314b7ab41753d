#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <numbers>
#include <random>

#include "numeric.hpp"
#include "scenes.hpp"
#include "viewplan/core/ekf.hpp"

namespace viewplan::core {
namespace {

using testing::NumericJacobian;
using testing::PaperState;
using testing::RandomState;

bool SymmetricPositiveDefinite(const Eigen::MatrixXd& P) {
  if (!P.isApprox(P.transpose(), 1e-12)) return false;
  return Eigen::LLT<Eigen::MatrixXd>(P).info() == Eigen::Success;
}

TEST(Ekf, MeasurementJacobiansMatchFiniteDifferences) {
  const WalkConfig walk;
  const StereoIntrinsics camera = MakeIntrinsics(PaperWideCamera());
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> angle(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const FilterState state = RandomState(rng, 1);
    const View view{&camera, angle(rng), angle(rng)};
    const Pose2 X_WF = state.robot();
    const Vector3d p_W = state.position(state.features[0]);
    const Linearization lin = Linearize(walk, view, X_WF, state.support, p_W);
    const auto of_robot = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
      return Linearize(walk, view, Pose2::FromVector(v), state.support, p_W).predicted_p_C;
    };
    const auto of_feature = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
      return Linearize(walk, view, X_WF, state.support, v).predicted_p_C;
    };
    EXPECT_TRUE(lin.H_robot.isApprox(NumericJacobian(of_robot, X_WF.AsVector()), 1e-6));
    EXPECT_TRUE(lin.H_feature.isApprox(NumericJacobian(of_feature, p_W), 1e-6));
  }
}

// Issue 20: a camera mounted off the head measures from its mount; the heading turns the
// mount with the body, and the Jacobians still match the model.
TEST(Ekf, AMountedCameraMeasuresFromItsMountAndItsJacobiansMatch) {
  const WalkConfig walk;
  StereoCameraConfig config = PaperTeleCamera();
  config.mount_offset = Vector3d(0.05, -0.25, -0.15);
  const StereoIntrinsics mounted = MakeIntrinsics(config);
  const StereoIntrinsics at_head = MakeIntrinsics(PaperTeleCamera());
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const FilterState state = RandomState(rng, 1);
    const View view{&mounted, angle(rng), angle(rng)};
    const Pose2 X_WF = state.robot();
    const Vector3d p_W = state.position(state.features[0]);
    const Linearization lin = Linearize(walk, view, X_WF, state.support, p_W);
    const CameraPose X_WC = CameraPoseInWorld(HeadInWorld(walk, X_WF, state.support), X_WF.theta,
                                              view.pan, view.tilt, config.mount_offset);
    EXPECT_TRUE(lin.predicted_p_C.isApprox(ToCamera(X_WC, p_W), 1e-12));
    const View from_head{&at_head, view.pan, view.tilt};
    EXPECT_GT(
        (Linearize(walk, from_head, X_WF, state.support, p_W).predicted_p_C - lin.predicted_p_C)
            .norm(),
        0.1);
    const auto of_robot = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
      return Linearize(walk, view, Pose2::FromVector(v), state.support, p_W).predicted_p_C;
    };
    EXPECT_TRUE(lin.H_robot.isApprox(NumericJacobian(of_robot, X_WF.AsVector()), 1e-6));
  }
}

TEST(Ekf, FootChangeMovesTheFootAndGrowsItsUncertaintyOnly) {
  FilterState state = PaperState();
  const Eigen::MatrixXd before = state.covariance;
  const WalkConfig walk;
  PredictFootChange(state, NominalStep(walk, Foot::kRight), StepNoiseCovariance(walk), Foot::kLeft);
  EXPECT_NEAR(state.robot().x, 0.30, 1e-12);
  EXPECT_NEAR(state.robot().y, 1.10, 1e-12);
  EXPECT_EQ(state.support, Foot::kLeft);
  EXPECT_GT(state.covariance(0, 0), before(0, 0));
  EXPECT_GT(state.covariance(2, 2), before(2, 2));
  const int n = state.dimension();
  EXPECT_TRUE(state.covariance.bottomRightCorner(n - 3, n - 3)
                  .isApprox(before.bottomRightCorner(n - 3, n - 3)));
}

TEST(Ekf, FootChangeCovarianceMatchesNumericLinearization) {
  std::mt19937_64 rng(6);
  FilterState state = RandomState(rng, 2);
  const Pose2 control{0.3, -0.2, 0.05};
  const Matrix3d noise = Vector3d(1e-4, 2e-4, 3e-4).asDiagonal();
  const Pose2 foot = state.robot();
  const auto of_foot = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
    return Compose(Pose2::FromVector(v), control).AsVector();
  };
  const auto of_step = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
    return Compose(foot, Pose2::FromVector(v)).AsVector();
  };
  const Eigen::MatrixXd F = NumericJacobian(of_foot, foot.AsVector());
  const Eigen::MatrixXd G = NumericJacobian(of_step, control.AsVector());
  const Eigen::MatrixXd expected =
      F * state.robot_covariance() * F.transpose() + G * noise * G.transpose();
  PredictFootChange(state, control, noise, Foot::kRight);
  EXPECT_TRUE(state.robot_covariance().isApprox(expected, 1e-6));
}

TEST(Ekf, CovarianceStaysSymmetricPositiveDefiniteThroughALongRun) {
  const WalkConfig walk;
  const StereoIntrinsics wide = MakeIntrinsics(PaperWideCamera());
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  FilterState state = PaperState();
  const ObjectMotionModel motion;
  for (int round = 0; round < 3; ++round) {
    for (const Instant& instant : Schedule(walk)) {
      if (instant.foot_change) {
        PredictFootChange(state, instant.control, StepNoiseCovariance(walk), instant.support);
      }
      PredictObjects(state, motion);
      // Look at every feature in turn, with a measurement drawn from the model.
      const FeatureSlot& feature =
          state.features[static_cast<std::size_t>(instant.index) % state.features.size()];
      const View view{&wide, 0.0, 0.0};
      const Linearization lin =
          Linearize(walk, view, state.robot(), state.support, state.position(feature));
      const Eigen::LLT<Matrix3d> noise(lin.noise);
      const Vector3d z =
          lin.predicted_p_C + noise.matrixL() * Vector3d(normal(rng), normal(rng), normal(rng));
      Update(state, walk, view, {{feature.id, z}});
      ASSERT_TRUE(SymmetricPositiveDefinite(state.covariance)) << "instant " << instant.index;
    }
  }
}

TEST(Ekf, AnObservationOfAnUnknownFeatureChangesNothing) {
  const WalkConfig walk;
  const StereoIntrinsics wide = MakeIntrinsics(PaperWideCamera());
  FilterState state = PaperState();
  const FilterState before = state;
  EXPECT_EQ(Update(state, walk, {&wide, 0, 0}, {{999, Vector3d(1, 0, 5)}}), 0);
  EXPECT_EQ(state.mean, before.mean);
  EXPECT_EQ(state.covariance, before.covariance);
}

TEST(Ekf, ConsiderParameterInflatesTheNoiseAndLeavesTheRobotAlone) {
  const WalkConfig walk;
  const StereoIntrinsics tele = MakeIntrinsics(PaperTeleCamera());
  const double variance = 0.02 * 0.02;
  const auto tracker_after = [&](double robot_variance) {
    FilterState tracker = FilterState::WithoutRobot();
    tracker.AddFeature(100, FeatureKind::kObject, {5.5, 4.0, 0.5}, variance * Matrix3d::Identity());
    RobotPrior robot{{0.0, 0.9, 0.0}, Foot::kRight, robot_variance * Matrix3d::Identity()};
    // Aim the tele camera at the object.
    const Vector3d head = HeadInWorld(walk, robot.X_WF, robot.support);
    const Vector3d to_object = Vector3d(5.5, 4.0, 0.5) - head;
    const View view{&tele, std::atan2(to_object.y(), to_object.x()),
                    std::atan2(to_object.z(), to_object.head<2>().norm())};
    const Linearization lin = Linearize(walk, view, robot.X_WF, robot.support, {5.5, 4.0, 0.5});
    EXPECT_TRUE(InFieldOfView(tele, lin.predicted_p_C));
    EXPECT_EQ(Update(tracker, walk, view, {{100, lin.predicted_p_C}}, robot), 1);
    return tracker.covariance.trace();
  };
  const double certain_robot = tracker_after(0.0);
  const double uncertain_robot = tracker_after(0.05 * 0.05);
  EXPECT_LT(certain_robot, 3 * variance);
  EXPECT_GT(uncertain_robot, certain_robot);  // the robot's uncertainty is noise here
}

TEST(Ekf, RandomWalkAndConstantVelocityPredictions) {
  FilterState state = FilterState::WithoutRobot();
  state.AddFeature(1, FeatureKind::kObject, {1, 2, 0.5}, 1e-4 * Matrix3d::Identity());
  state.AddFeature(2, FeatureKind::kObject, {3, 4, 0.5}, 1e-4 * Matrix3d::Identity(),
                   Matrix3d(1e-4 * Matrix3d::Identity()));
  state.mean.segment<3>(state.features[1].offset + 3) = Vector3d(-0.01, 0, 0);
  ObjectMotionModel motion;
  motion.random_walk_sigma = 0.01;
  PredictObjects(state, motion);
  EXPECT_NEAR(state.covariance(0, 0), 1e-4 + 1e-4, 1e-15);          // random walk
  EXPECT_NEAR(state.position(state.features[1]).x(), 2.99, 1e-12);  // constant velocity
  EXPECT_GT(state.covariance(3, 3), 1e-4);
}

}  // namespace
}  // namespace viewplan::core
