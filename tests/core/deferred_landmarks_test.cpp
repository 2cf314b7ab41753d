// Landmarks held out of the localization filter until a camera can reach them
// (deferred_landmarks.hpp) give the dense filter's estimate: over random walks through
// random maps, with cameras of limited range looking at what is near, each strategy's
// filters after every instant hold the dense ones' means and covariances (to 1e-9 of the
// covariance's largest entry: Comparison says how), and each landmark still held out is where the
// dense filter has it: at its prior, uncorrelated with everything; and the active set, what the
// planners plan over, is the dense filter's. Halfway through, the estimator is restored from its
// own filters, as a restarted estimator service is from its checkpoint.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "viewplan/core/active_set.hpp"
#include "viewplan/core/estimator.hpp"
#include "viewplan/core/world.hpp"

namespace viewplan::core {
namespace {

/// A straight walk of `steps` steps past `landmarks` landmarks within 4 m of its line, a
/// static object and a moving one, both cameras with ranges of a few metres; the object
/// model random walk or constant velocity. `loops`: the walk goes out 30 steps (9 m) and back
/// 0.6 m beside, round and round, so that what left reach comes back into it.
Scenario RandomScene(std::mt19937_64& rng, int steps, int landmarks, bool loops = false) {
  Scenario scenario = PaperDynamicScenario();
  scenario.name = "random_walk_past_landmarks";
  scenario.walk.steps = steps;
  const double half_turn = std::acos(0.0);
  if (loops)
    scenario.walk.route = {{30, half_turn}, {2, half_turn}, {30, half_turn}, {2, half_turn}};
  const int farthest = loops ? 30 : steps;
  std::uniform_real_distribution<double> along(-2.0, farthest * scenario.walk.step_length + 2.0),
      across(-4.0, 4.0), height(0.0, 2.5), wide_range(1.5, 4.0), tele_range(3.0, 8.0);
  scenario.cameras[kWideCamera].max_range = wide_range(rng);
  scenario.cameras[kTeleCamera].max_range = tele_range(rng);
  scenario.features.clear();
  std::uint32_t id = 1;
  for (int i = 0; i < landmarks; ++i) {
    scenario.features.push_back(
        {id++, FeatureKind::kLandmark, {along(rng), across(rng), height(rng)}, Vector3d::Zero()});
  }
  scenario.features.push_back(
      {id++, FeatureKind::kObject, {along(rng), across(rng), height(rng)}, Vector3d::Zero()});
  scenario.features.push_back({id++,
                               FeatureKind::kObject,
                               {1.0, across(rng), 1.0},
                               Vector3d(0.25, 0.02, 0.0)});  // walks beside the robot
  if (rng() % 2 == 0) {
    scenario.filter.object_motion.kind = ObjectMotionModel::Kind::kConstantVelocity;
  } else {
    scenario.filter.object_motion.random_walk_sigma = 0.02;
  }
  return scenario;
}

/// Toward a feature within the camera's range of the true head (a random one), or
/// anywhere when none is.
ViewDirection LookNear(const Truth& truth, double range, std::mt19937_64& rng) {
  std::vector<Vector3d> near;
  for (const TrueFeature& feature : truth.features) {
    if ((feature.position - truth.head).norm() <= range) near.push_back(feature.position);
  }
  std::uniform_real_distribution<double> jitter(-0.05, 0.05), pan(-2.5, 2.5);
  if (near.empty()) return {pan(rng), jitter(rng)};
  const Vector3d offset = near[rng() % near.size()] - truth.head;
  return {std::atan2(offset.y(), offset.x()) - truth.X_WF.theta + jitter(rng),
          std::atan2(offset.z(), offset.head<2>().norm()) + jitter(rng)};
}

std::string ToText(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

/// `lazy` holds dense's means and covariance, to `tolerance` of the covariance's largest
/// entry (and of a mean, or of 1 m);
/// the features dense has and lazy does not are the ones `held` holds, at their priors and
/// uncorrelated. Returns false at the first difference (with gtest's failure).
bool SameFilter(const FilterState& lazy, const FilterState& dense, const DeferredLandmarks& held,
                double tolerance, const std::string& what) {
  const double scale = dense.covariance.cwiseAbs().maxCoeff();
  std::vector<int> lazy_of_dense(static_cast<std::size_t>(dense.dimension()), -1);
  if (dense.has_robot) {
    for (int i = 0; i < FilterState::kRobotDimension; ++i)
      lazy_of_dense[static_cast<std::size_t>(i)] = i;
  }
  for (const FeatureSlot& slot : lazy.features) {
    const FeatureSlot* reference = dense.Find(slot.id);
    if (reference == nullptr || reference->dimension != slot.dimension) {
      ADD_FAILURE() << what << ": feature " << slot.id << " is not the dense filter's";
      return false;
    }
    for (int i = 0; i < slot.dimension; ++i) {
      lazy_of_dense[static_cast<std::size_t>(reference->offset + i)] = slot.offset + i;
    }
  }
  EXPECT_EQ(lazy.features.size() + held.size(), dense.features.size()) << what;
  for (int r = 0; r < dense.dimension(); ++r) {
    const int lr = lazy_of_dense[static_cast<std::size_t>(r)];
    for (int c = 0; c < dense.dimension(); ++c) {
      const int lc = lazy_of_dense[static_cast<std::size_t>(c)];
      const double expected = dense.covariance(r, c);
      if (lr >= 0 && lc >= 0 && std::abs(lazy.covariance(lr, lc) - expected) <= tolerance * scale) {
        continue;
      }
      if ((lr < 0 || lc < 0) && r != c && expected == 0.0) continue;  // held: uncorrelated
      if (lr < 0 && r == c) continue;  // a held landmark's variance: checked below
      ADD_FAILURE() << what << ": covariance (" << r << ", " << c << ") is " << expected
                    << " in the dense filter, "
                    << (lr >= 0 && lc >= 0 ? ToText(lazy.covariance(lr, lc)) : "held out")
                    << " (the largest entry " << scale << ")";
      return false;
    }
    if (lr >= 0 && std::abs(lazy.mean(lr) - dense.mean(r)) >
                       tolerance * std::max(1.0, std::abs(dense.mean(r)))) {
      ADD_FAILURE() << what << ": mean " << r << " is " << ToText(dense.mean(r))
                    << " in the dense filter, " << ToText(lazy.mean(lr));
      return false;
    }
  }
  for (const FilterState::NewFeature& landmark : held.held()) {
    const FeatureSlot* reference = dense.Find(landmark.id);
    if (reference == nullptr || dense.position(*reference) != landmark.p_W ||
        dense.position_covariance(*reference) != landmark.position_covariance) {
      ADD_FAILURE() << what << ": held landmark " << landmark.id << " is not at its prior in the "
                    << "dense filter";
      return false;
    }
  }
  return true;
}

/// The ids of the state's active features (ActiveFeatures), sorted.
std::vector<std::uint32_t> ActiveIds(const FilterState& state, const Scenario& scenario,
                                     double reach) {
  std::vector<std::uint32_t> ids;
  for (const int index : ActiveFeatures(state, scenario.walk, reach)) {
    ids.push_back(state.features[static_cast<std::size_t>(index)].id);
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

/// The marginal of `dense` over the features `lazy` holds, in `lazy`'s order (which is
/// the dense order: DeferredLandmarks::BringIn inserts by it).
FilterState DenseOver(const FilterState& dense, const FilterState& lazy) {
  std::vector<int> indices;
  for (const FeatureSlot& slot : lazy.features) {
    for (std::size_t i = 0; i < dense.features.size(); ++i) {
      if (dense.features[i].id == slot.id) indices.push_back(static_cast<int>(i));
    }
  }
  return MarginalOf(dense, indices);
}

/// How a comparison runs. Over a long walk the EKF amplifies rounding: the dense filter
/// against itself with one prior's sigma one ulp larger differs by 2e-5 m after 1 800
/// instants of one of these walks (seed 1002, S1; 6e-10 m and 6e-9 m for seeds 1001 and
/// 1016), and the deferring filter, whose products differ from the dense one's in their
/// blocking only, drifts alike. So over long walks each instant starts the deferring
/// filter from the dense one's state (`resync`), and the comparison is of one instant's
/// prediction and corrections, at every instant of the walk; short walks run free. Even
/// one instant can amplify rounding to 5e-11 (seed 1115, S4, instant 1949: the robot's
/// variance 0.59 m² after 1 949 instants of little to see), hence 1e-9, the bound;
/// a real difference (a landmark in late with the wrong prior, an observation dropped, a
/// cross-covariance lost) is of the size of the quantities themselves.
struct Comparison {
  int scenes = 0;
  int steps = 0;
  int landmarks = 0;
  bool resync = false;
  double tolerance = 1e-9;  ///< of the covariance's largest entry, and of a mean (or 1 m)
  /// kCompressed also parks the landmarks that left reach (passive_landmarks.hpp), with
  /// `parking`; a resync (which folds them back) then comes every `resync_every` instants
  /// only, so that parked landmarks' ghost carries them over many instants.
  LandmarkDeferral deferral = LandmarkDeferral::kOutOfReach;
  ParkingPolicy parking = {};
  int resync_every = 1;
  bool loops = false;     ///< RandomScene's
  int compare_every = 1;  ///< instants between comparisons (the last compared too)
};

/// How much a comparison exercised: the most landmarks held at their priors at once, and
/// how many were parked and recalled over all its scenes.
struct Exercised {
  std::size_t most_held = 0;
  std::size_t parked = 0;
  std::size_t recalled = 0;
};

/// Whether `lazy`'s filters hold `dense`'s (SameFilter), and its active set is the dense
/// one's (what the planners plan over). Fails the test at the first difference.
bool SameEstimators(const Estimator& lazy, const Estimator& dense, const Scenario& scenario,
                    double reach, double tolerance, const std::string& what) {
  if (!SameFilter(lazy.unparked_localization(), dense.localization(), lazy.deferred(), tolerance,
                  what)) {
    return false;
  }
  const std::optional<FilterState> tracker = lazy.tracker_estimate();
  if (tracker &&
      !SameFilter(*tracker, *dense.tracker_estimate(), {}, tolerance, what + ", tracker")) {
    return false;
  }
  if (ActiveIds(lazy.localization(), scenario, reach) !=
      ActiveIds(dense.localization(), scenario, reach)) {
    ADD_FAILURE() << what << ": the active set is not the dense filter's";
    return false;
  }
  return true;
}

/// One random scene, strategy and seed: false at the first difference.
bool DeferringEqualsDense(std::uint64_t seed, Strategy strategy, const Comparison& how,
                          Exercised& exercised) {
  std::mt19937_64 rng(seed);
  const Scenario scenario = RandomScene(rng, how.steps, how.landmarks, how.loops);
  World world(scenario, seed);
  Estimator lazy(scenario, strategy, 1, how.deferral, how.parking);
  Estimator dense(scenario, strategy, 1, LandmarkDeferral::kNone);
  const PerCamera<StereoIntrinsics> cameras = CameraIntrinsics(scenario);
  const std::size_t restart_at = world.schedule().size() / 2;
  // What its planners plan over.
  const double reach = LocalizationReach(cameras, strategy, scenario.walk);
  exercised.most_held = std::max(exercised.most_held, lazy.deferred().size());
  for (const Instant& instant : world.schedule()) {
    world.Advance();
    const std::vector<std::uint32_t> parked_before = lazy.parked().ids();
    lazy.Predict(instant);
    dense.Predict(instant);
    for (const CameraIndex camera : CameraIndices(cameras.size())) {
      const ViewDirection direction = LookNear(world.truth(), cameras[camera].max_range, rng);
      const std::vector<Observation> seen = world.Observe(cameras[camera], direction, rng);
      lazy.Correct(camera, direction, seen);
      dense.Correct(camera, direction, seen);
    }
    // Every other four scenes (each strategy alike) take the fold's share after the
    // corrections, as the estimator service does; the others leave it to the next Predict.
    if ((seed / 4) % 2 == 1) lazy.ContinueFold();
    for (const std::uint32_t id : lazy.parked().ids()) {
      exercised.parked += std::count(parked_before.begin(), parked_before.end(), id) == 0 ? 1 : 0;
    }
    for (const std::uint32_t id : parked_before) {
      exercised.recalled += lazy.parked().Parks(id) ? 0 : 1;
    }
    if (static_cast<std::size_t>(instant.index) == restart_at) {
      Estimator restarted(scenario, strategy, 1, how.deferral, how.parking);
      restarted.Restore(lazy.unparked_localization(), lazy.tracker_estimate());
      lazy = std::move(restarted);
    }
    const bool last = static_cast<std::size_t>(instant.index) + 1 == world.schedule().size();
    const std::string what = std::string(StrategyName(strategy)) + ", seed " +
                             std::to_string(seed) + ", instant " + std::to_string(instant.index);
    if (((instant.index + 1) % how.compare_every == 0 || last) &&
        !SameEstimators(lazy, dense, scenario, reach, how.tolerance, what)) {
      return false;
    }
    if (how.resync && (instant.index + 1) % how.resync_every == 0) {
      lazy.Restore(DenseOver(dense.localization(), lazy.unparked_localization()),
                   dense.tracker_estimate());
    }
  }
  return true;
}

void ExpectDeferringEqualsDense(const Comparison& how) {
  const Strategy strategies[] = {Strategy::kS1, Strategy::kS2, Strategy::kS3, Strategy::kS4};
  Exercised exercised;
  for (int scene = 0; scene < how.scenes; ++scene) {
    const Strategy strategy = strategies[scene % 4];
    if (!DeferringEqualsDense(1000 + static_cast<std::uint64_t>(scene), strategy, how, exercised)) {
      return;
    }
  }
  EXPECT_GT(exercised.most_held, 0U) << "no scene held a landmark out: the test tests nothing";
  if (how.deferral == LandmarkDeferral::kCompressed) {
    EXPECT_GT(exercised.parked, 0U) << "no scene parked a landmark";
    EXPECT_GT(exercised.recalled, 0U) << "no scene recalled a parked landmark";
  }
}

TEST(DeferredLandmarks, ShortWalksGiveTheDenseFilter) {
  ExpectDeferringEqualsDense({.scenes = 12, .steps = 50, .landmarks = 40});
}

// Landmarks parked once they leave reach, and recalled when they come back or are seen
// (kCompressed, the estimator's default): the dense filter's too. An eager policy (an epoch
// as soon as the filter outgrows the one it would start) parks and folds often; the
// default one waits for a filter 1.5 times what it would start, which these small scenes
// seldom reach (the policy decides when, never what).
TEST(DeferredLandmarks, ParkedLandmarksGiveTheDenseFilter) {
  ExpectDeferringEqualsDense({.scenes = 12,
                              .steps = 80,
                              .landmarks = 40,
                              .deferral = LandmarkDeferral::kCompressed,
                              .parking = {.growth = 1.0},
                              .loops = true});
}

// S3's localization filter takes the wide camera's landmarks only (the tele gives it
// static objects), so a landmark only the tele could reach stays at its prior there; S1's
// joint state takes both cameras' and brings it in.
TEST(DeferredLandmarks, S3HoldsWhatOnlyTheTeleCouldReach) {
  Scenario scenario = PaperDynamicScenario();
  scenario.cameras[kWideCamera].max_range = 2.0;
  scenario.cameras[kTeleCamera].max_range = 6.0;
  const Estimator unlimited(PaperDynamicScenario(), Strategy::kS1, 1);
  const Vector3d p_WH = HeadInWorld(scenario.walk, unlimited.localization().robot(),
                                    unlimited.localization().support);
  scenario.features = {
      {1, FeatureKind::kLandmark, p_WH + Vector3d(5.0, 0.0, 0.0), Vector3d::Zero()}};
  const PerCamera<StereoIntrinsics> cameras = CameraIntrinsics(scenario);
  ASSERT_GT(5.0, ReachOf(cameras[kWideCamera], scenario.walk));
  ASSERT_LT(5.0, ReachOf(cameras, scenario.walk));
  EXPECT_EQ(Estimator(scenario, Strategy::kS3, 1).deferred().size(), 1U);
  EXPECT_EQ(Estimator(scenario, Strategy::kS1, 1).deferred().size(), 0U);
  EXPECT_EQ(Estimator(scenario, Strategy::kS4, 1).deferred().size(), 0U);
}

// Issue 38's bar: 200 random scenes of 2 000 instants each (ctest label statistical), each
// instant from the dense filter's state (Comparison).
TEST(DeferredLandmarksStatistical, TwoHundredLongWalksGiveTheDenseFilterAtEveryInstant) {
  ExpectDeferringEqualsDense({.scenes = 200, .steps = 667, .landmarks = 60, .resync = true});
}

// The same with landmarks parked, leaving reach and coming back into it on a walk out and
// back, each 100 instants from the dense filter's state, compared every 10th.
TEST(DeferredLandmarksStatistical, TwoHundredLongWalksWithParkedLandmarksGiveTheDenseFilter) {
  ExpectDeferringEqualsDense({.scenes = 200,
                              .steps = 667,
                              .landmarks = 60,
                              .resync = true,
                              .deferral = LandmarkDeferral::kCompressed,
                              .parking = {.growth = 1.0},
                              .resync_every = 100,
                              .loops = true,
                              .compare_every = 10});
}

}  // namespace
}  // namespace viewplan::core
