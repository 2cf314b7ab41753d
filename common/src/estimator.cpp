#include "viewplan/core/estimator.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <stdexcept>
#include <string>

#include "viewplan/core/active_set.hpp"

namespace viewplan::core {

void PredictState(FilterState& state, const Scenario& scenario, const Instant& instant) {
  if (state.has_robot && instant.foot_change) {
    PredictFootChange(state, instant.control, StepNoiseCovariance(scenario.walk), instant.support);
  }
  const bool has_objects =
      std::any_of(state.features.begin(), state.features.end(),
                  [](const FeatureSlot& feature) { return feature.kind == FeatureKind::kObject; });
  if (has_objects) PredictObjects(state, scenario.filter.object_motion);
}

RobotPrior PredictRobot(const RobotPrior& robot, const Scenario& scenario, const Instant& instant) {
  // The robot block of a foot change depends on the robot block alone (eq. 5), so a
  // robot-only state predicts it exactly as the full localization filter does.
  FilterState alone = FilterState::WithRobot(robot.X_WF, robot.support, robot.covariance);
  PredictState(alone, scenario, instant);
  return {alone.robot(), alone.support, alone.robot_covariance()};
}

FilterState JoinTrackers(const std::vector<FilterState>& trackers) {
  FilterState joined = FilterState::WithoutRobot();
  Eigen::Index size = 0;
  for (const FilterState& tracker : trackers) size += tracker.mean.size();
  joined.mean = Eigen::VectorXd::Zero(size);
  joined.covariance = Eigen::MatrixXd::Zero(size, size);
  Eigen::Index at = 0;
  for (const FilterState& tracker : trackers) {
    const Eigen::Index n = tracker.mean.size();
    joined.mean.segment(at, n) = tracker.mean;
    joined.covariance.block(at, at, n, n) = tracker.covariance;
    for (FeatureSlot slot : tracker.features) {
      slot.offset += static_cast<int>(at);
      joined.features.push_back(slot);
    }
    at += n;
  }
  return joined;
}

FilterState TrackerOf(const FilterState& joined, std::uint32_t object) {
  const FeatureSlot* slot = joined.Find(object);
  if (slot == nullptr || joined.has_robot) {
    throw std::invalid_argument("no tracker of object " + std::to_string(object) +
                                " in the joined trackers");
  }
  FilterState tracker = FilterState::WithoutRobot();
  tracker.support = joined.support;
  tracker.mean = joined.mean.segment(slot->offset, slot->dimension);
  tracker.covariance =
      joined.covariance.block(slot->offset, slot->offset, slot->dimension, slot->dimension);
  FeatureSlot alone = *slot;
  alone.offset = 0;
  tracker.features.push_back(alone);
  return tracker;
}

// ----------------------------------------------------------------------------- Estimator

namespace {

/// A landmark as the localization filter takes it in, with its prior about `mean`.
FilterState::NewFeature LandmarkPrior(const FeatureSpec& landmark, const Vector3d& mean,
                                      const FilterConfig& filter) {
  return {landmark.id,  landmark.kind,
          mean,         filter.landmark_sigma * filter.landmark_sigma * Matrix3d::Identity(),
          std::nullopt, false};
}

/// Every landmark of `scenario` so, in its order.
std::vector<FilterState::NewFeature> LandmarkPriors(const Scenario& scenario,
                                                    const PriorMeans& priors) {
  std::vector<FilterState::NewFeature> landmarks;
  for (std::size_t i = 0; i < scenario.features.size(); ++i) {
    const FeatureSpec& feature = scenario.features[i];
    if (feature.kind == FeatureKind::kLandmark)
      landmarks.push_back(LandmarkPrior(feature, priors.features[i], scenario.filter));
  }
  return landmarks;
}

}  // namespace

Estimator::Estimator(const Scenario& scenario, Strategy strategy, std::uint64_t seed,
                     LandmarkDeferral deferral, const ParkingPolicy& parking)
    : scenario_(scenario),
      strategy_(strategy),
      cameras_(CameraIntrinsics(scenario)),
      priors_(PriorMeansOf(scenario, seed)),
      deferral_(deferral),
      parking_(parking),
      reach_(LocalizationReach(cameras_, strategy, scenario.walk)) {
  const FilterConfig& filter = scenario.filter;
  Matrix3d robot = Matrix3d::Zero();
  robot.diagonal() << filter.robot_position_sigma * filter.robot_position_sigma,
      filter.robot_position_sigma * filter.robot_position_sigma,
      filter.robot_heading_sigma * filter.robot_heading_sigma;
  // The estimate starts at the true start (as the paper's figures do) or at a draw of
  // the priors about it (filter.initial_error), with the priors' uncertainty.
  localization_ = FilterState::WithRobot(priors_.start_foot, scenario.walk.start_side, robot);
  const ObjectFilters object_filters = TraitsOf(strategy).object_filters;
  if (object_filters == ObjectFilters::kOneTracker) tracker_ = FilterState::WithoutRobot();
  const bool constant_velocity =
      filter.object_motion.kind == ObjectMotionModel::Kind::kConstantVelocity;
  const Matrix3d object_prior = filter.object_sigma * filter.object_sigma * Matrix3d::Identity();
  std::vector<FilterState::NewFeature> to_localization, to_tracker;
  for (std::size_t i = 0; i < scenario.features.size(); ++i) {
    const FeatureSpec& feature = scenario.features[i];
    const Vector3d& mean = priors_.features[i];
    if (feature.kind == FeatureKind::kLandmark) {
      to_localization.push_back(LandmarkPrior(feature, mean, filter));
      continue;
    }
    // A static object is a landmark to localization, with the object's prior and no
    // motion model, and in S3 also the tracker's, which keeps it as a tracking target.
    if (ClassifiedStatic(feature)) {
      const FilterState::NewFeature still{feature.id,   feature.kind, mean,
                                          object_prior, std::nullopt, true};
      to_localization.push_back(still);
      if (tracker_) to_tracker.push_back(still);
      continue;
    }
    std::optional<Matrix3d> velocity;
    if (constant_velocity) {
      velocity = filter.object_velocity_sigma * filter.object_velocity_sigma * Matrix3d::Identity();
    }
    const FilterState::NewFeature moving{feature.id, feature.kind, mean, object_prior, velocity};
    if (object_filters == ObjectFilters::kOnePerObject) {
      object_trackers_.push_back(FilterState::WithoutRobot());
      object_trackers_.back().AddFeatures({moving});
      continue;
    }
    (tracker_ ? to_tracker : to_localization).push_back(moving);
  }
  if (deferral != LandmarkDeferral::kNone) {
    // Beyond the reach of the cameras whose landmarks it takes, a landmark stays at its prior.
    deferred_ = DeferredLandmarks(to_localization, localization_, scenario.walk, reach_);
  }
  localization_.AddFeatures(to_localization);
  if (tracker_) tracker_->AddFeatures(to_tracker);
}

void Estimator::Predict(const Instant& instant) {
  PredictState(localization_, scenario_, instant);
  FollowReach(/*may_park=*/true);  // the head has moved
  if (tracker_) PredictState(*tracker_, scenario_, instant);
  for (FilterState& tracker : object_trackers_) PredictState(tracker, scenario_, instant);
}

void Estimator::Correct(CameraIndex camera, const ViewDirection& direction,
                        const std::vector<Observation>& observations) {
  const View view{&cameras_[camera], direction.pan, direction.tilt};
  const StrategyTraits& traits = TraitsOf(strategy_);
  if (TrackerPerObject()) {
    CorrectEveryTracker(view, observations);
  } else if (!tracker_) {
    UpdateLocalization(view, observations);
  } else {
    // S3: the localization filter holds the landmarks and the static objects, and takes
    // a camera's landmarks only if landmark_cameras says so (the wide camera's); a static
    // object is a landmark to it from every camera that sees it (DESIGN.md §7), and a
    // moving one never reaches it (Update skips what the state lacks). The tracker then
    // takes every object that a camera of object_cameras (the tele) sees, with the robot
    // so corrected as its consider parameter.
    const bool landmarks = TakesLandmarksOf(traits.landmark_cameras, camera);
    UpdateLocalization(view, landmarks ? observations : StaticObjectsOf(observations));
    if (TakesObjectsOf(traits.object_cameras, camera)) {
      Update(*tracker_, scenario_.walk, view, observations, robot());  // holds only objects
    }
  }
  FollowReach(/*may_park=*/false);  // the head's estimate has moved
}

void Estimator::UpdateLocalization(const View& view, const std::vector<Observation>& observations) {
  deferred_.BringIn(localization_, scenario_.walk, observations);
  std::vector<std::uint32_t> observed;
  for (const Observation& observation : observations) observed.push_back(observation.feature_id);
  parked_.Recall(localization_, observed);
  Update(localization_, scenario_.walk, view, observations);
}

void Estimator::FollowReach(bool may_park) {
  deferred_.BringIn(localization_, scenario_.walk);
  if (deferral_ != LandmarkDeferral::kCompressed) return;
  const Vector3d p_WH = HeadInWorld(scenario_.walk, localization_.robot(), localization_.support);
  parking_.RecallWithinReach(parked_, localization_, p_WH, reach_);
  if (!may_park) return;
  if (!fold_continued_) parking_.ContinueFold(parked_);  // the last instant's, if not yet
  fold_continued_ = false;
  parking_.StartEpochIfDue(parked_, localization_, p_WH, reach_);
}

void Estimator::ContinueFold() {
  if (!fold_continued_) parking_.ContinueFold(parked_);
  fold_continued_ = true;
}

FilterState Estimator::unparked_localization() const { return parked_.Dense(localization_); }

void Estimator::CorrectEveryTracker(const View& view,
                                    const std::vector<Observation>& observations) {
  // The localization filter holds only landmarks and static objects: Update skips the
  // moving objects. The trackers then take the robot so corrected as their consider
  // parameter; a tracker never changes the robot.
  UpdateLocalization(view, observations);
  const RobotPrior corrected = robot();
  for (FilterState& tracker : object_trackers_) {
    const std::uint32_t object = tracker.features.front().id;
    std::vector<Observation> of_it;
    for (const Observation& observation : observations) {
      if (observation.feature_id == object) of_it.push_back(observation);
    }
    if (!of_it.empty()) Update(tracker, scenario_.walk, view, of_it, corrected);
  }
}

std::vector<const FilterState*> Estimator::object_states() const {
  if (!TrackerPerObject()) return {&objects()};
  std::vector<const FilterState*> states;
  for (const FilterState& tracker : object_trackers_) states.push_back(&tracker);
  states.push_back(&localization_);
  return states;
}

std::vector<Observation> Estimator::StaticObjectsOf(
    const std::vector<Observation>& observations) const {
  std::vector<Observation> still;
  for (const Observation& observation : observations) {
    const FeatureSlot* slot = localization_.Find(observation.feature_id);
    if (slot != nullptr && slot->still) still.push_back(observation);
  }
  return still;
}

void Estimator::Restore(FilterState localization, std::optional<FilterState> tracker) {
  const bool decoupled = TraitsOf(strategy_).decoupled();
  if (tracker.has_value() != decoupled) {
    throw std::invalid_argument(tracker ? "a tracker to restore, but the strategy is coupled"
                                        : "no tracker to restore, but the strategy is decoupled");
  }
  if (localization.dimension() != localization.owned_dimension()) {
    throw std::invalid_argument("a localization filter to restore with a ghost block");
  }
  localization_ = std::move(localization);
  parked_ = PassiveLandmarks();
  parking_ = LandmarkParking(parking_.policy());
  fold_continued_ = false;
  deferred_.HoldAllBut(LandmarkPriors(scenario_, priors_), localization_);
  if (!TrackerPerObject()) {
    tracker_ = std::move(tracker);
    return;
  }
  for (FilterState& object_tracker : object_trackers_) {
    object_tracker = TrackerOf(*tracker, object_tracker.features.front().id);
  }
}

std::optional<FilterState> Estimator::tracker_estimate() const {
  if (TrackerPerObject()) return JoinTrackers(object_trackers_);
  return tracker_;
}

RobotPrior Estimator::robot() const {
  return {localization_.robot(), localization_.support, localization_.robot_covariance()};
}

}  // namespace viewplan::core
