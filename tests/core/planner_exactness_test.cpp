// The exact planner (branch and bound) against the per-direction references on random
// scenes (issue 15): the same direction and the same gain, to 1e-9 relative, ties by the
// documented rule.
#include <gtest/gtest.h>

#include <random>

#include "random_scenes.hpp"
#include "viewplan/core/information.hpp"
#include "viewplan/core/planner.hpp"

namespace viewplan::core {
namespace {

using testing::ObjectsOnly;
using testing::RandomCoupledState;

struct Cameras {
  StereoIntrinsics wide = MakeIntrinsics(PaperWideCamera());
  StereoIntrinsics tele = MakeIntrinsics(PaperTeleCamera());
};

/// One random planning problem: sl or ot, coupled or S3's tracker, one camera or both (S1).
struct RandomProblem {
  FilterState state;
  PlanningProblem problem;
  ViewDirection current;
  ViewGrid grid;
  std::string label;
};

RandomProblem MakeProblem(std::mt19937_64& rng, const Cameras& cameras, const WalkConfig& walk,
                          int landmarks, int objects, double resolution_deg) {
  RandomProblem made;
  const FilterState coupled = RandomCoupledState(rng, landmarks, objects);
  const int kind = static_cast<int>(rng() % 4);  // 0 sl, 1 ot coupled, 2 ot tracker, 3 sl S1
  const bool tracker = kind == 2 && objects > 0;
  made.state = tracker ? ObjectsOnly(coupled) : coupled;
  PlanningProblem& problem = made.problem;
  problem.walk = &walk;
  problem.camera = rng() % 2 == 0 ? &cameras.wide : &cameras.tele;
  if (kind == 3)
    problem.coupled_camera = problem.camera == &cameras.wide ? &cameras.tele : &cameras.wide;
  if (tracker)
    problem.consider = RobotPrior{coupled.robot(), coupled.support, coupled.robot_covariance()};
  if ((kind == 1 || kind == 2) && objects > 0) {
    problem.measured_offset = made.state.features.back().offset;  // an object: the last feature
    problem.measure = [](const Matrix3d& P) { return ObjectTrackingMeasure(P); };
  } else {
    problem.measure = [&walk, X_WF = coupled.robot(),
                       support = coupled.support](const Matrix3d& P) {
      return SelfLocalizationMeasure(P, walk, X_WF, support);
    };
  }
  made.grid.resolution_deg = resolution_deg;
  if (rng() % 4 == 0) made.grid.max_slew_deg = 20.0 + static_cast<double>(rng() % 40);
  made.current = {0.02 * static_cast<double>(static_cast<int>(rng() % 100) - 50),
                  0.01 * static_cast<double>(static_cast<int>(rng() % 80) - 50)};
  made.label = std::to_string(landmarks) + " landmarks, " + std::to_string(objects) +
               " objects, kind " + std::to_string(kind);
  return made;
}

void ExpectSamePlan(const PlanResult& exact, const PlanResult& reference,
                    const std::string& label) {
  EXPECT_EQ(exact.direction.pan, reference.direction.pan) << label;
  EXPECT_EQ(exact.direction.tilt, reference.direction.tilt) << label;
  EXPECT_NEAR(exact.gain, reference.gain, 1e-9 * std::abs(reference.gain) + 1e-15) << label;
  EXPECT_EQ(exact.candidates, reference.candidates) << label;
}

/// Plans `made` exactly and with `reference`, expects the same plan, and returns the
/// reference's gain.
double CompareWith(PlannerMode reference, RandomProblem& made, int scene) {
  made.problem.predicted = &made.state;
  const PlanResult exact =
      PlanView(made.problem, made.grid, made.current, PlannerMode::kBranchAndBound);
  const PlanResult expected = PlanView(made.problem, made.grid, made.current, reference);
  ExpectSamePlan(exact, expected, "scene " + std::to_string(scene) + ": " + made.label);
  return expected.gain;
}

TEST(PlannerExactness, BranchAndBoundEqualsEveryDirectionOn200RandomScenes) {
  // 1-300 landmarks and 0-20 objects on a 6° grid (816 directions), against one block
  // update per distinct visible set, itself checked against the full update
  // (block_posterior_test) and against the full per-direction update below.
  const Cameras cameras;
  const WalkConfig walk;
  std::mt19937_64 rng(1500);
  int with_gain = 0;
  for (int scene = 0; scene < 200; ++scene) {
    const int landmarks = 1 + static_cast<int>(rng() % 300);
    const int objects = static_cast<int>(rng() % 21);
    RandomProblem made = MakeProblem(rng, cameras, walk, landmarks, objects, 6.0);
    with_gain += CompareWith(PlannerMode::kGroupByVisibleSet, made, scene) > 0.0;
  }
  EXPECT_GE(with_gain, 150);  // the scenes are not empty of things to see
}

TEST(PlannerExactness, BranchAndBoundEqualsTheFullPerDirectionUpdate) {
  // The filter's own update of the whole state for every direction: small scenes on a 4°
  // grid, and a few on the full 1° grid (27 391 directions).
  const Cameras cameras;
  const WalkConfig walk;
  std::mt19937_64 rng(1501);
  for (int scene = 0; scene < 24; ++scene) {
    const bool fine = scene < 3;
    const int landmarks = 1 + static_cast<int>(rng() % (fine ? 6 : 25));
    const int objects = static_cast<int>(rng() % 4);
    RandomProblem made = MakeProblem(rng, cameras, walk, landmarks, objects, fine ? 1.0 : 4.0);
    CompareWith(PlannerMode::kNaivePerCell, made, scene);
  }
}

/// The indices of `state`'s objects and of its landmarks no farther than `reach` from the
/// head: the features that cameras of that range could measure (the estimator's active set).
std::vector<int> InReach(const FilterState& state, const Vector3d& p_WH, double reach) {
  std::vector<int> kept;
  for (std::size_t i = 0; i < state.features.size(); ++i) {
    const FeatureSlot& feature = state.features[i];
    if (feature.kind == FeatureKind::kObject || (state.position(feature) - p_WH).norm() <= reach)
      kept.push_back(static_cast<int>(i));
  }
  return kept;
}

TEST(PlannerExactness, RangeLimitedCamerasPlanTheSameOverTheFeaturesInReach) {
  // Issue 38: cameras with a max_range, on 120 random scenes (6° grid). The exact planner
  // equals the per-visible-set reference on the whole state; and planning over the marginal
  // of the robot, the objects and the landmarks in reach (the estimator's active block)
  // gives the same direction and the same gain, to 1e-9 relative.
  const WalkConfig walk;
  std::mt19937_64 rng(1502);
  std::uniform_real_distribution<double> wide_range(1.5, 6.0), tele_range(3.0, 10.0);
  std::size_t dropped = 0;
  for (int scene = 0; scene < 120; ++scene) {
    Cameras cameras;
    cameras.wide.max_range = wide_range(rng);
    cameras.tele.max_range = tele_range(rng);
    const int landmarks = 1 + static_cast<int>(rng() % 300);
    const int objects = static_cast<int>(rng() % 11);
    RandomProblem made = MakeProblem(rng, cameras, walk, landmarks, objects, 6.0);
    CompareWith(PlannerMode::kGroupByVisibleSet, made, scene);
    const PlanResult whole =
        PlanView(made.problem, made.grid, made.current, PlannerMode::kBranchAndBound);

    const FilterState& state = made.state;
    const Pose2 X_WF = state.has_robot ? state.robot() : made.problem.consider->X_WF;
    const Foot support = state.has_robot ? state.support : made.problem.consider->support;
    double reach = made.problem.camera->max_range;
    if (made.problem.coupled_camera)
      reach = std::max(reach, made.problem.coupled_camera->max_range);
    const std::vector<int> kept = InReach(state, HeadInWorld(walk, X_WF, support), reach);
    dropped += state.features.size() - kept.size();
    const FilterState active = MarginalOf(state, kept);
    PlanningProblem problem = made.problem;
    problem.predicted = &active;
    if (made.problem.measured_offset != 0) problem.measured_offset = active.features.back().offset;
    const PlanResult over_active =
        PlanView(problem, made.grid, made.current, PlannerMode::kBranchAndBound);
    const std::string label = "scene " + std::to_string(scene) + ": " + made.label;
    EXPECT_EQ(over_active.direction.pan, whole.direction.pan) << label;
    EXPECT_EQ(over_active.direction.tilt, whole.direction.tilt) << label;
    EXPECT_NEAR(over_active.gain, whole.gain, 1e-9 * std::abs(whole.gain) + 1e-15) << label;
  }
  EXPECT_GT(dropped, 1000u);  // most scenes have landmarks out of reach
}

}  // namespace
}  // namespace viewplan::core
