// The estimator's update at scale (issue 15): 1 000 landmarks, 10 000 instants, and the
// covariance stays symmetric positive definite. Minutes, so labelled statistical.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <random>

#include "viewplan/core/ekf.hpp"

namespace viewplan::core {
namespace {

constexpr int kInstants = 10000;

TEST(EkfLarge, CovarianceStaysSymmetricPositiveDefiniteOver10000InstantsAt1000Landmarks) {
  const WalkConfig walk;
  const StereoIntrinsics wide = MakeIntrinsics(PaperWideCamera());
  std::mt19937_64 rng(1000);
  std::uniform_real_distribution<double> along(-5.0, 45.0), side(2.0, 6.0), height(0.0, 2.5);
  Matrix3d robot = Matrix3d::Zero();
  robot.diagonal() << 4e-4, 4e-4, 1e-6;
  FilterState state = FilterState::WithRobot(walk.start_foot, walk.start_side, robot);
  std::vector<FilterState::NewFeature> landmarks;
  for (std::uint32_t id = 1; id <= 1000; ++id) {
    const Vector3d p(along(rng), (id % 2 == 0 ? 1.0 : -1.0) * side(rng), height(rng));
    landmarks.push_back(
        {id, FeatureKind::kLandmark, p, 4e-4 * Matrix3d::Identity(), std::nullopt, false});
  }
  state.AddFeatures(landmarks);
  // The robot walks its nominal steps along 40 m and back to the start (the truth jumps
  // back, the estimate with it); every instant the wide camera sees two landmarks, with
  // the camera model's noise; every third instant the foot changes.
  Pose2 X_WF = walk.start_foot;
  Foot support = walk.start_side;
  std::normal_distribution<double> normal(0.0, 1.0);
  int used = 0;
  for (int instant = 0; instant < kInstants; ++instant) {
    if (instant % 3 == 2) {
      const Pose2 step = NominalStep(walk, support);
      X_WF = Compose(X_WF, step);
      support = OtherFoot(support);
      PredictFootChange(state, step, StepNoiseCovariance(walk), support);
      if (X_WF.x > 40.0) {
        X_WF.x -= 40.0;
        state.mean(0) -= 40.0;
      }
    }
    const std::size_t first = rng() % landmarks.size();
    const Vector3d& aim = landmarks[first].p_W;
    const double pan = std::atan2(aim.y() - X_WF.y, aim.x() - X_WF.x) - X_WF.theta;
    const View view{&wide, pan, 0.0};
    std::vector<Observation> seen;
    for (const std::size_t index : {first, rng() % landmarks.size()}) {
      const Linearization lin = Linearize(walk, view, X_WF, support, landmarks[index].p_W);
      const Eigen::LLT<Matrix3d> noise(lin.noise);
      seen.push_back(
          {landmarks[index].id,
           lin.predicted_p_C + noise.matrixL() * Vector3d(normal(rng), normal(rng), normal(rng))});
    }
    used += Update(state, walk, view, seen);
    if (instant % 2500 == 2499) {
      ASSERT_TRUE(state.covariance == state.covariance.transpose()) << "instant " << instant;
      ASSERT_EQ(Eigen::LLT<Eigen::MatrixXd>(state.covariance).info(), Eigen::Success)
          << "instant " << instant;
      ASSERT_TRUE(state.mean.allFinite()) << "instant " << instant;
    }
  }
  EXPECT_EQ(used, 2 * kInstants);
  EXPECT_LT(state.robot_covariance()(0, 0), 4e-4);  // the landmarks did their work
}

}  // namespace
}  // namespace viewplan::core
