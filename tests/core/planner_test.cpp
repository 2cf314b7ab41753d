#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "scenes.hpp"
#include "viewplan/core/information.hpp"
#include "viewplan/core/planner.hpp"

namespace viewplan::core {
namespace {

using testing::PaperState;
using testing::RandomState;

double Degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

/// The sl task on a coupled state: eq. (1) on the robot block.
PlanningProblem SelfLocalization(const FilterState& state, const WalkConfig& walk,
                                 const StereoIntrinsics& camera) {
  PlanningProblem problem;
  problem.predicted = &state;
  problem.walk = &walk;
  problem.camera = &camera;
  problem.measure = [&state, &walk](const Matrix3d& P) {
    return SelfLocalizationMeasure(P, walk, state.robot(), state.support);
  };
  return problem;
}

/// The ot task: eq. (3) on one object.
PlanningProblem ObjectTracking(const FilterState& state, const WalkConfig& walk,
                               const StereoIntrinsics& camera, const FeatureSlot& object) {
  PlanningProblem problem = SelfLocalization(state, walk, camera);
  problem.measured_offset = object.offset;
  problem.measure = [](const Matrix3d& P) { return ObjectTrackingMeasure(P); };
  return problem;
}

ViewGrid CoarseGrid() {
  ViewGrid grid;
  grid.resolution_deg = 3.0;
  return grid;
}

TEST(Planner, DefaultGridHasAbout27000Directions) {
  EXPECT_EQ(GridDirections(ViewGrid{}).size(), 301u * 91u);
}

TEST(Planner, FastPlannerMatchesNaivePerCellUpdatesOnRandomScenes) {
  const WalkConfig walk;
  const StereoIntrinsics wide = MakeIntrinsics(PaperWideCamera());
  const StereoIntrinsics tele = MakeIntrinsics(PaperTeleCamera());
  std::mt19937_64 rng(8);
  for (int trial = 0; trial < 6; ++trial) {
    const FilterState state = RandomState(rng, 6);
    StereoIntrinsics camera = trial % 2 == 0 ? wide : tele;
    if (trial >= 4) camera.feature_extent = 0.35;  // the image model's whole tags
    const PlanningProblem sl = SelfLocalization(state, walk, camera);
    const PlanningProblem ot = ObjectTracking(state, walk, camera, state.features[2]);
    for (const PlanningProblem* problem : {&sl, &ot}) {
      const PlanResult fast = PlanView(*problem, CoarseGrid(), {}, PlannerMode::kGroupByVisibleSet);
      const PlanResult naive = PlanView(*problem, CoarseGrid(), {}, PlannerMode::kNaivePerCell);
      EXPECT_DOUBLE_EQ(fast.direction.pan, naive.direction.pan) << "trial " << trial;
      EXPECT_DOUBLE_EQ(fast.direction.tilt, naive.direction.tilt) << "trial " << trial;
      EXPECT_NEAR(fast.gain, naive.gain, 1e-9) << "trial " << trial;
      EXPECT_LT(fast.covariance_updates, naive.covariance_updates);
      const PlanResult bounded = PlanView(*problem, CoarseGrid(), {});  // branch and bound
      EXPECT_DOUBLE_EQ(bounded.direction.pan, naive.direction.pan) << "trial " << trial;
      EXPECT_DOUBLE_EQ(bounded.direction.tilt, naive.direction.tilt) << "trial " << trial;
      EXPECT_NEAR(bounded.gain, naive.gain, 1e-9) << "trial " << trial;
    }
  }
}

TEST(Planner, FastPlannerMatchesNaiveOnThePaperSceneAtFullResolution) {
  const WalkConfig walk;
  const StereoIntrinsics wide = MakeIntrinsics(PaperWideCamera());
  const FilterState state = PaperState();
  const PlanningProblem sl = SelfLocalization(state, walk, wide);
  const PlanResult fast = PlanView(sl, ViewGrid{}, {}, PlannerMode::kGroupByVisibleSet);
  const PlanResult naive = PlanView(sl, ViewGrid{}, {}, PlannerMode::kNaivePerCell);
  EXPECT_EQ(fast.direction.pan, naive.direction.pan);
  EXPECT_EQ(fast.direction.tilt, naive.direction.tilt);
  EXPECT_NEAR(fast.gain, naive.gain, 1e-9);
  EXPECT_GT(fast.gain, 0.0);
  EXPECT_LT(fast.covariance_updates, 100);  // against 27391 updates
}

TEST(Planner, GainIsNeverNegativeAndUnseenFeaturesChangeNothing) {
  const WalkConfig walk;
  const StereoIntrinsics tele = MakeIntrinsics(PaperTeleCamera());
  std::mt19937_64 rng(9);
  for (int trial = 0; trial < 4; ++trial) {
    const FilterState state = RandomState(rng, 5);
    const PlanningProblem sl = SelfLocalization(state, walk, tele);
    for (const ViewDirection& direction : GridDirections(CoarseGrid())) {
      ViewGrid one;  // a grid of this single direction
      one.pan_min_deg = one.pan_max_deg = Degrees(direction.pan);
      one.tilt_min_deg = one.tilt_max_deg = Degrees(direction.tilt);
      const PlanResult result = PlanView(sl, one, direction);
      ASSERT_GE(result.gain, -1e-15);
      if (result.covariance_updates == 1 && result.gain == 0.0) {
        EXPECT_EQ(result.information_after, result.information_before);
      }
    }
  }
  // Nothing usable anywhere: every direction gains 0, and the head takes the grid
  // direction nearest to where it is.
  const FilterState state = PaperState();
  PlanningProblem nothing = SelfLocalization(state, walk, tele);
  nothing.usable = [](const FeatureSlot&) { return false; };
  const ViewDirection current{0.2, -0.1};
  ViewGrid grid = CoarseGrid();
  grid.resolution_deg = 0.1;
  grid.pan_min_deg = 5;
  grid.pan_max_deg = 20;
  grid.tilt_min_deg = -10;
  grid.tilt_max_deg = 0;
  const PlanResult result = PlanView(nothing, grid, current);
  EXPECT_EQ(result.gain, 0.0);
  const double half_cell = 0.05 * std::numbers::pi / 180.0 + 1e-12;
  EXPECT_LE(std::abs(result.direction.pan - current.pan), half_cell);
  EXPECT_LE(std::abs(result.direction.tilt - current.tilt), half_cell);
}

TEST(Planner, RigidMotionOfTheWholeWorldLeavesGainAndDirectionUnchanged) {
  const WalkConfig walk;
  const StereoIntrinsics wide = MakeIntrinsics(PaperWideCamera());
  const FilterState state = PaperState();
  // Move everything by a rotation about z and a translation in the plane.
  const double angle = 0.7;
  const Vector3d shift(3.0, -2.0, 0.0);
  const Matrix3d R = RotationZ(angle);
  FilterState moved = state;
  const Pose2 foot = state.robot();
  const Vector3d foot_position = R * Vector3d(foot.x, foot.y, 0.0) + shift;
  moved.mean.head<3>() = Vector3d(foot_position.x(), foot_position.y(), foot.theta + angle);
  Eigen::MatrixXd T = Eigen::MatrixXd::Identity(state.dimension(), state.dimension());
  T.topLeftCorner<2, 2>() = R.topLeftCorner<2, 2>();
  for (const FeatureSlot& feature : state.features) {
    moved.mean.segment<3>(feature.offset) = R * state.position(feature) + shift;
    T.block<3, 3>(feature.offset, feature.offset) = R;
  }
  moved.covariance = T * state.covariance * T.transpose();

  const PlanResult original = PlanView(SelfLocalization(state, walk, wide), CoarseGrid(), {});
  const PlanResult transformed = PlanView(SelfLocalization(moved, walk, wide), CoarseGrid(), {});
  EXPECT_NEAR(transformed.gain, original.gain, 1e-9);
  EXPECT_NEAR(transformed.information_before, original.information_before, 1e-12);
  EXPECT_DOUBLE_EQ(transformed.direction.pan, original.direction.pan);
  EXPECT_DOUBLE_EQ(transformed.direction.tilt, original.direction.tilt);
}

TEST(Planner, SlewLimitKeepsTheHeadNearItsCurrentDirection) {
  const WalkConfig walk;
  const StereoIntrinsics wide = MakeIntrinsics(PaperWideCamera());
  const FilterState state = PaperState();
  ViewGrid grid = CoarseGrid();
  grid.max_slew_deg = 9.0;
  const ViewDirection current{0.0, 0.0};
  const PlanResult result = PlanView(SelfLocalization(state, walk, wide), grid, current);
  EXPECT_LE(std::abs(Degrees(result.direction.pan)), 9.0 + 1e-9);
  EXPECT_LE(std::abs(Degrees(result.direction.tilt)), 9.0 + 1e-9);
  EXPECT_EQ(result.candidates, 7 * 7);
}

// The image model plans for whole tags: a direction counts as seeing a feature only when
// its tag's half-diagonal, at the feature's range, is inside the image too. So the
// directions that see one landmark shrink, on each side, by the tag's angular half-size.
TEST(Planner, PlanningForWholeTagsSeesAFeatureFromFewerDirections) {
  const WalkConfig walk;
  StereoCameraConfig config = PaperTeleCamera();
  const StereoIntrinsics point = MakeIntrinsics(config);
  config.model = CameraModel::kImage;
  const StereoIntrinsics tag = MakeIntrinsics(config);
  ASSERT_DOUBLE_EQ(tag.feature_extent, config.image.marker_size / std::numbers::sqrt2);
  const FilterState state = PaperState();
  const auto only_landmark_3 = [](const FeatureSlot& feature) { return feature.id == 3; };
  const Vector3d p_WH = HeadInWorld(walk, state.robot(), state.support);
  const Vector3d offset = state.position(state.features[2]) - p_WH;
  ASSERT_EQ(state.features[2].id, 3u);
  const double bearing = Degrees(std::atan2(offset.y(), offset.x()));
  const double elevation = Degrees(std::atan2(offset.z(), offset.head<2>().norm()));
  const double resolution = 0.25;
  std::vector<double> point_pans, tag_pans;  // at the landmark's elevation
  for (double pan = bearing - 20.0; pan <= bearing + 20.0; pan += resolution) {
    ViewGrid one;
    one.pan_min_deg = one.pan_max_deg = pan;
    one.tilt_min_deg = one.tilt_max_deg = elevation;
    const ViewDirection direction{pan * std::numbers::pi / 180.0,
                                  elevation * std::numbers::pi / 180.0};
    for (const StereoIntrinsics* camera : {&point, &tag}) {
      PlanningProblem sl = SelfLocalization(state, walk, *camera);
      sl.usable = only_landmark_3;
      if (PlanView(sl, one, direction).gain > 0.0) {
        (camera == &point ? point_pans : tag_pans).push_back(pan);
      }
    }
  }
  ASSERT_FALSE(tag_pans.empty());
  EXPECT_LT(tag_pans.size(), point_pans.size());
  EXPECT_GE(tag_pans.front(), point_pans.front());
  EXPECT_LE(tag_pans.back(), point_pans.back());
  const double narrower =
      (point_pans.back() - point_pans.front()) - (tag_pans.back() - tag_pans.front());
  const double expected = 2.0 * Degrees(std::atan(tag.feature_extent / offset.norm()));
  EXPECT_NEAR(narrower, expected, 2.0 * resolution);
  // A geometric camera plans for points, whatever its image settings say.
  EXPECT_EQ(point.feature_extent, 0.0);
}

TEST(Information, MeasuresAreTheEquationsOfThePaper) {
  // Eq. (3): a diagonal covariance gives the sum of the standard deviations.
  EXPECT_NEAR(ObjectTrackingMeasure(Vector3d(4e-4, 9e-4, 1e-4).asDiagonal()), 0.02 + 0.03 + 0.01,
              1e-15);
  // Eq. (1): with no heading uncertainty the head's covariance is the foot's.
  const WalkConfig walk;
  Matrix3d robot = Matrix3d::Zero();
  robot.diagonal() << 4e-4, 1e-4, 0.0;
  EXPECT_NEAR(SelfLocalizationMeasure(robot, walk, {0, 0.9, 0}, Foot::kRight), 0.5 * (0.02 + 0.01),
              1e-15);
}

TEST(Information, NearestObjectIsKeptUntilAnotherIsNearerByTheHysteresis) {
  FilterState state = PaperState({0, 0, 0}, false);
  state.AddFeature(100, FeatureKind::kObject, {3.0, 0, 0.5}, 1e-4 * Matrix3d::Identity());
  state.AddFeature(101, FeatureKind::kObject, {3.2, 0, 0.5}, 1e-4 * Matrix3d::Identity());
  NearestObjectSelector selector(0.5);
  EXPECT_EQ(selector.Select(state, {0, 0}), 100u);
  state.mean.segment<3>(state.Find(101)->offset) = Vector3d(2.8, 0, 0.5);  // nearer by 0.2
  EXPECT_EQ(selector.Select(state, {0, 0}), 100u);
  state.mean.segment<3>(state.Find(101)->offset) = Vector3d(2.0, 0, 0.5);  // nearer by 1.0
  EXPECT_EQ(selector.Select(state, {0, 0}), 101u);
  EXPECT_FALSE(NearestObjectSelector().Select(PaperState({0, 0, 0}, false), {0, 0}).has_value());
}

}  // namespace
}  // namespace viewplan::core
