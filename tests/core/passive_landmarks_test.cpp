// Landmarks parked out of the filter with a ghost block (passive_landmarks.hpp) give the
// dense filter's state: on random filters (a robot, landmarks, a static object and a
// moving one under either object model), both are predicted and corrected alike over many
// instants, the compressed one parks landmarks, recalls some (observed again, or at
// random) and starts new epochs at random, after a fold or over the last epoch's ghost (its
// fold then spread over the instants after, ContinueFold), and its dense state
// (PassiveLandmarks::Dense) holds the dense filter's means and covariance at every instant
// compared.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "viewplan/core/ekf.hpp"
#include "viewplan/core/passive_landmarks.hpp"
#include "viewplan/core/scenario.hpp"

namespace viewplan::core {
namespace {

constexpr std::uint32_t kStillObject = 1000, kMovingObject = 1001;

/// A robot at the origin, `landmarks` landmarks within 6 m (ids 1..), a static object and a
/// moving one (6-dimensional under the constant-velocity model).
FilterState RandomFilter(std::mt19937_64& rng, int landmarks, bool constant_velocity) {
  std::uniform_real_distribution<double> around(-6.0, 6.0), height(0.0, 2.5), sigma(0.05, 0.5);
  FilterState state =
      FilterState::WithRobot({0.0, 0.0, 0.1}, Foot::kRight, 1e-4 * Matrix3d::Identity());
  std::vector<FilterState::NewFeature> features;
  for (int i = 0; i < landmarks; ++i) {
    const double s = sigma(rng);
    features.push_back({static_cast<std::uint32_t>(i + 1), FeatureKind::kLandmark,
                        Vector3d(around(rng), around(rng), height(rng)),
                        s * s * Matrix3d::Identity(), std::nullopt, false});
  }
  features.push_back({kStillObject, FeatureKind::kObject, Vector3d(2.0, 1.0, 1.0),
                      0.04 * Matrix3d::Identity(), std::nullopt, true});
  features.push_back(
      {kMovingObject, FeatureKind::kObject, Vector3d(3.0, -1.0, 1.2), 0.04 * Matrix3d::Identity(),
       constant_velocity ? std::optional<Matrix3d>(1e-4 * Matrix3d::Identity()) : std::nullopt,
       false});
  state.AddFeatures(features);
  return state;
}

/// Noisy observations of `ids` (those `state` holds) from `view`, about where `state`
/// predicts them.
std::vector<Observation> Observe(const FilterState& state, const WalkConfig& walk, const View& view,
                                 const std::vector<std::uint32_t>& ids, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0.0, 0.02);
  std::vector<Observation> observations;
  for (const std::uint32_t id : ids) {
    const FeatureSlot* slot = state.Find(id);
    if (slot == nullptr) continue;
    const Linearization lin =
        Linearize(walk, view, state.robot(), state.support, state.position(*slot));
    observations.push_back({id, lin.predicted_p_C + Vector3d(noise(rng), noise(rng), noise(rng))});
  }
  return observations;
}

/// Whether `compressed`'s dense state holds `dense`'s: each covariance entry to
/// `tolerance` of the covariance's largest entry, each mean to `tolerance` of max(1, |x|)
/// (as deferred_landmarks_test.cpp compares). Not of each entry's own size: a landmark the
/// tele camera measured from 2 m has a variance of 4e-9 m² left of a prior's 0.25, and the
/// dense filter's own rounding of that difference is 1e-16 × 0.25 / 4e-9, 7e-9 of it (seed
/// 2019). Fails the test at the first difference.
bool SameAsDense(const FilterState& compressed, const PassiveLandmarks& passive,
                 const FilterState& dense, double tolerance, const std::string& what) {
  const FilterState folded = passive.Dense(compressed);
  if (folded.dimension() != dense.dimension()) {
    ADD_FAILURE() << what << ": dimension " << folded.dimension() << ", dense "
                  << dense.dimension();
    return false;
  }
  std::vector<int> of_dense(static_cast<std::size_t>(dense.dimension()));
  for (int i = 0; i < FilterState::kRobotDimension; ++i) of_dense[static_cast<std::size_t>(i)] = i;
  for (const FeatureSlot& slot : dense.features) {
    const FeatureSlot* mine = folded.Find(slot.id);
    if (mine == nullptr || mine->dimension != slot.dimension) {
      ADD_FAILURE() << what << ": feature " << slot.id << " is missing or has another dimension";
      return false;
    }
    for (int i = 0; i < slot.dimension; ++i) {
      of_dense[static_cast<std::size_t>(slot.offset + i)] = mine->offset + i;
    }
  }
  const double scale = dense.covariance.cwiseAbs().maxCoeff();
  // A viewer's snapshot of the parked ones: their means now, and covariances that bound today's.
  for (const FilterState::NewFeature& parked : passive.Snapshot(compressed)) {
    const FeatureSlot* slot = dense.Find(parked.id);
    const Matrix3d shrunk = parked.position_covariance - dense.position_covariance(*slot);
    if ((parked.p_W - dense.position(*slot)).norm() >
            tolerance * std::max(1.0, parked.p_W.norm()) ||
        Eigen::SelfAdjointEigenSolver<Matrix3d>(shrunk).eigenvalues().minCoeff() <
            -tolerance * scale) {
      ADD_FAILURE() << what << ": parked landmark " << parked.id << "'s snapshot";
      return false;
    }
  }
  for (int r = 0; r < dense.dimension(); ++r) {
    const int fr = of_dense[static_cast<std::size_t>(r)];
    if (std::abs(folded.mean(fr) - dense.mean(r)) >
        tolerance * std::max(1.0, std::abs(dense.mean(r)))) {
      ADD_FAILURE() << what << ": mean " << r << " is " << folded.mean(fr) << ", dense "
                    << dense.mean(r);
      return false;
    }
    for (int c = 0; c < dense.dimension(); ++c) {
      const int fc = of_dense[static_cast<std::size_t>(c)];
      if (std::abs(folded.covariance(fr, fc) - dense.covariance(r, c)) > tolerance * scale) {
        ADD_FAILURE() << what << ": covariance (" << r << ", " << c << ") is "
                      << folded.covariance(fr, fc) << ", dense " << dense.covariance(r, c)
                      << " (the largest entry " << scale << ")";
        return false;
      }
    }
  }
  return true;
}

/// How one random run goes.
struct Walk {
  int instants = 0;
  int landmarks = 0;
  int compare_every = 1;  ///< instants between comparisons (and at the last)
  /// After each fold the compressed filter starts again from the dense one's state: the
  /// EKF amplifies rounding over long walks alike in both (deferred_landmarks_test.cpp's
  /// Comparison), so a long walk compares epochs, each from the same state.
  bool resync_at_fold = false;
};

struct Counts {
  std::size_t parked = 0, recalled = 0, folds = 0;
  std::size_t spread = 0;            // epochs started over the last one's ghost
  std::size_t recalled_folding = 0;  // recalls before that epoch's fold was done
};

/// One instant of both filters: a step every other instant, object motion, one camera's
/// observations of a few features the compressed filter holds, or of parked ones, which it
/// recalls first (as the estimator does with what a camera saw).
void Step(FilterState& dense, FilterState& compressed, PassiveLandmarks& passive, int instant,
          const Walk& walk, const Scenario& scenario, const View& view, std::mt19937_64& rng,
          Counts& counts) {
  const ObjectMotionModel& motion = scenario.filter.object_motion;
  if (instant % 2 == 1) {
    std::uniform_real_distribution<double> turn(-0.05, 0.05);
    const Pose2 step{0.3, dense.support == Foot::kRight ? 0.2 : -0.2, turn(rng)};
    const Matrix3d noise = Vector3d(1e-4, 1e-4, 1e-3).asDiagonal();
    const Foot next = dense.support == Foot::kRight ? Foot::kLeft : Foot::kRight;
    PredictFootChange(dense, step, noise, next);
    PredictFootChange(compressed, step, noise, next);
  }
  PredictObjects(dense, motion);
  PredictObjects(compressed, motion);
  std::vector<std::uint32_t> seen;
  std::uniform_int_distribution<std::uint32_t> any(1, static_cast<std::uint32_t>(walk.landmarks));
  for (int i = 0; i < 4; ++i) seen.push_back(any(rng));
  if (rng() % 3 == 0) seen.push_back(rng() % 2 == 0 ? kStillObject : kMovingObject);
  std::sort(seen.begin(), seen.end());
  seen.erase(std::unique(seen.begin(), seen.end()), seen.end());
  if (rng() % 2 == 0) {  // the parked ones among them stay unseen
    seen.erase(std::remove_if(seen.begin(), seen.end(),
                              [&](std::uint32_t id) { return passive.Parks(id); }),
               seen.end());
  }
  const bool folding = passive.folding();
  const std::size_t recalled = passive.Recall(compressed, seen);
  counts.recalled += recalled;
  if (folding) counts.recalled_folding += recalled;
  const std::vector<Observation> observations = Observe(dense, scenario.walk, view, seen, rng);
  Update(dense, scenario.walk, view, observations);
  Update(compressed, scenario.walk, view, observations);
}

/// A new epoch: a random half of the landmarks parked (those parked already stay so).
/// Either straight from the last epoch, its fold left to the instants after (ContinueFold),
/// or after a Fold (for a long walk, from the dense filter's state: Walk::resync_at_fold).
void NewEpoch(FilterState& dense, FilterState& compressed, PassiveLandmarks& passive,
              const Walk& walk, std::mt19937_64& rng, Counts& counts) {
  if (passive.folding() || rng() % 2 == 0) {
    passive.Fold(compressed);
    ++counts.folds;
    if (walk.resync_at_fold) compressed = dense;
  }
  const bool over_a_ghost = passive.ghost_dimension() > 0;
  std::vector<std::uint32_t> parking;
  for (int id = 1; id <= walk.landmarks; ++id) {
    if (rng() % 2 == 0) parking.push_back(static_cast<std::uint32_t>(id));
  }
  passive.Park(compressed, parking);
  if (over_a_ghost && passive.folding()) ++counts.spread;
  counts.parked += passive.size();
}

bool CompressedEqualsDense(std::uint64_t seed, const Walk& walk, Counts& counts) {
  std::mt19937_64 rng(seed);
  Scenario scenario = PaperDynamicScenario();
  const bool constant_velocity = seed % 2 == 0;
  if (constant_velocity) {
    scenario.filter.object_motion.kind = ObjectMotionModel::Kind::kConstantVelocity;
  } else {
    scenario.filter.object_motion.random_walk_sigma = 0.02;
  }
  const PerCamera<StereoIntrinsics> cameras = CameraIntrinsics(scenario);
  FilterState dense = RandomFilter(rng, walk.landmarks, constant_velocity);
  FilterState compressed = dense;
  PassiveLandmarks passive;
  std::uniform_real_distribution<double> pan(-1.0, 1.0), tilt(-0.3, 0.3);
  for (int instant = 0; instant < walk.instants; ++instant) {
    // The first epoch after a few instants: parking landmarks still uncorrelated tests little.
    if (instant == 10 || (instant > 10 && rng() % 40 == 0)) {
      NewEpoch(dense, compressed, passive, walk, rng, counts);
    }
    const View view{&cameras[static_cast<std::size_t>(rng() % cameras.size())], pan(rng),
                    tilt(rng)};
    Step(dense, compressed, passive, instant, walk, scenario, view, rng, counts);
    passive.ContinueFold(rng() % 8 == 0 ? 1e12 : 0.0);  // a landmark an instant, or the rest
    if (rng() % 10 == 0 && passive.size() > 0) {        // one parked landmark comes back unseen
      const std::vector<std::uint32_t> parked = passive.ids();
      counts.recalled += passive.Recall(compressed, {parked[rng() % parked.size()]});
    }
    if ((instant + 1) % walk.compare_every == 0 || instant + 1 == walk.instants) {
      const std::string what =
          "seed " + std::to_string(seed) + ", instant " + std::to_string(instant);
      if (!SameAsDense(compressed, passive, dense, 1e-9, what)) return false;
    }
  }
  return true;
}

void ExpectCompressedEqualsDense(int scenes, const Walk& walk) {
  Counts counts;
  for (int scene = 0; scene < scenes; ++scene) {
    if (!CompressedEqualsDense(2000 + static_cast<std::uint64_t>(scene), walk, counts)) return;
  }
  // Nothing tested unless landmarks were parked, recalled and folded back.
  EXPECT_GT(counts.parked, 0U);
  EXPECT_GT(counts.recalled, 0U);
  EXPECT_GT(counts.folds, static_cast<std::size_t>(scenes));
  EXPECT_GT(counts.spread, static_cast<std::size_t>(scenes));
  EXPECT_GT(counts.recalled_folding, 0U);
}

TEST(PassiveLandmarks, ShortWalksGiveTheDenseFilterAtEveryInstant) {
  ExpectCompressedEqualsDense(8, {.instants = 300, .landmarks = 30});
}

TEST(PassiveLandmarks, TheGhostIsNoFeatureAndAnEpochStartsDense) {
  std::mt19937_64 rng(7);
  FilterState state = RandomFilter(rng, 10, true);
  const int dense_dimension = state.dimension();
  PassiveLandmarks passive;
  passive.Park(state, {2, 3, 5, kStillObject});  // an object is never parked
  EXPECT_EQ(passive.size(), 3U);
  EXPECT_FALSE(passive.Parks(kStillObject));
  EXPECT_EQ(state.owned_dimension(), dense_dimension - 9);
  EXPECT_EQ(passive.ghost_dimension(), state.owned_dimension());
  EXPECT_EQ(state.dimension(), 2 * state.owned_dimension());
  std::vector<int> all(state.features.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  EXPECT_EQ(MarginalOf(state, all).dimension(), state.owned_dimension());  // no ghost rows
  EXPECT_FALSE(passive.folding());               // nothing was parked before: nothing to fold
  EXPECT_EQ(passive.Recall(state, {3, 4}), 1U);  // 4 is in the state, not parked
  EXPECT_EQ(passive.ghost_dimension(), state.dimension() - state.owned_dimension());
  // A new epoch over that ghost: 2 and 5 stay parked, their fold left to ContinueFold, and
  // no epoch starts before it is done.
  passive.Park(state, {4, 6});
  EXPECT_EQ(passive.size(), 4U);
  EXPECT_TRUE(passive.Parks(2) && passive.Parks(4) && !passive.Parks(3));
  EXPECT_EQ(passive.ghost_dimension(), state.owned_dimension());
  EXPECT_EQ(state.dimension(), 2 * state.owned_dimension());
  EXPECT_TRUE(passive.folding());
  EXPECT_THROW(passive.Park(state, {7}), std::logic_error);
  int instants = 1;
  while (passive.ContinueFold(0.0)) ++instants;  // one landmark an instant
  EXPECT_EQ(instants, 4);
  EXPECT_NO_THROW(passive.Park(state, {7}));
  passive.Fold(state);
  EXPECT_FALSE(passive.folding());
  EXPECT_EQ(state.dimension(), dense_dimension);
  EXPECT_EQ(state.owned_dimension(), dense_dimension);
  EXPECT_EQ(passive.size(), 0U);
}

// Long walks (ctest label statistical), each epoch from the dense filter's state
// (Walk::resync_at_fold). Issue 38's bar of 200 scenes of 2 000 instants is the estimator's
// (deferred_landmarks_test.cpp, with every strategy and a restart); these are the algebra's,
// with recalls at random and of observed landmarks, which a walk seldom makes.
TEST(PassiveLandmarksStatistical, FiftyLongWalksGiveTheDenseFilter) {
  ExpectCompressedEqualsDense(
      50, {.instants = 2000, .landmarks = 24, .compare_every = 10, .resync_at_fold = true});
}

}  // namespace
}  // namespace viewplan::core
