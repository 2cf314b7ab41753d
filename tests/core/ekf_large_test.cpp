// The estimator's update at scale (issue 15): 1 000 landmarks, 10 000 instants, and the
// covariance stays symmetric positive definite; and S3's estimator on the 4 000-landmark
// floor, parking what leaves reach (issue 38), the same of its filter and of the covariance
// its parked landmarks stand for. Minutes, so labelled statistical.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

#include "viewplan/core/ekf.hpp"
#include "viewplan/core/estimator.hpp"
#include "viewplan/core/scenario_yaml.hpp"
#include "viewplan/core/world.hpp"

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

/// Whether `covariance` is symmetric (to the last bit of its largest entry: a prediction
/// leaves the robot's block so until the next correction mirrors it) and positive definite
/// (Cholesky).
::testing::AssertionResult SymmetricPositiveDefinite(const Eigen::MatrixXd& covariance) {
  const double asymmetry = (covariance - covariance.transpose()).cwiseAbs().maxCoeff();
  if (asymmetry > 1e-15 * covariance.cwiseAbs().maxCoeff()) {
    return ::testing::AssertionFailure() << "asymmetric by " << asymmetry;
  }
  if (Eigen::LLT<Eigen::MatrixXd>(covariance).info() != Eigen::Success) {
    return ::testing::AssertionFailure() << "not positive definite";
  }
  return ::testing::AssertionSuccess();
}

TEST(EkfLarge, ParkingEstimatorStaysSymmetricPositiveDefiniteOn4000Landmarks) {
  const std::string path = std::string(VIEWPLAN_SCENARIO_DIR) + "/floor_4000.yaml";
  std::ifstream file(path);
  ASSERT_TRUE(file) << path;
  Scenario scenario = ParseScenario(
      std::string((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>()), path);
  scenario.walk.steps = 700;  // 2 000 instants round the loop (the true walk drifts off it)
  World world(scenario, 11);
  Estimator estimator(scenario, Strategy::kS3, 1);
  const PerCamera<StereoIntrinsics> cameras = CameraIntrinsics(scenario);
  std::mt19937_64 rng(5);
  for (int k = 0; k < 2000; ++k) {
    world.Advance();
    estimator.Predict(world.schedule()[static_cast<std::size_t>(k)]);
    for (const CameraIndex camera : CameraIndices(cameras.size())) {  // swept to and fro
      const double phase = 2.0 * static_cast<double>(camera);
      const ViewDirection direction{0.9 * std::sin(0.7 * k + phase),
                                    -0.25 + 0.15 * std::cos(0.5 * k)};
      estimator.Correct(camera, direction, world.Observe(cameras[camera], direction, rng));
    }
    if (k % 500 == 499) {  // the filter's own block, as the planners and the wire take it
      const FilterState& filter = estimator.localization();
      std::vector<int> features(filter.features.size());
      for (std::size_t i = 0; i < features.size(); ++i) features[i] = static_cast<int>(i);
      ASSERT_TRUE(SymmetricPositiveDefinite(MarginalOf(filter, features).covariance))
          << "instant " << k;
      ASSERT_TRUE(filter.mean.allFinite()) << "instant " << k;
    }
  }
  EXPECT_GT(estimator.parked().epochs(), 1);
  EXPECT_GT(estimator.parked().size(), 500U);
  EXPECT_TRUE(SymmetricPositiveDefinite(estimator.unparked_localization().covariance));
}

}  // namespace
}  // namespace viewplan::core
