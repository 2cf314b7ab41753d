#include "viewplan/core/simulation.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>

namespace viewplan::core {

std::uint64_t StreamSeed(std::uint64_t run_seed, std::uint64_t stream) {
  // splitmix64 of (seed, stream): well-separated streams for nearby seeds.
  std::uint64_t z = run_seed * 0x9E3779B97F4A7C15ull + stream * 0xBF58476D1CE4E5B9ull + 1;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// ----------------------------------------------------------------------------- World

World::World(const Scenario& scenario, std::uint64_t seed)
    : scenario_(scenario),
      schedule_(Schedule(scenario.walk)),
      walk_(scenario.walk),
      rng_(StreamSeed(seed, kWalkStream)) {
  truth_.X_WF = walk_.support_foot();
  truth_.support = walk_.support_side();
  truth_.head = walk_.head();
  for (const FeatureSpec& feature : scenario.features) {
    truth_.features.push_back({feature.id, feature.kind, feature.position});
  }
}

void World::Advance() {
  const int index = truth_.instant + 1;
  const Instant& instant = schedule_.at(static_cast<std::size_t>(index));
  walk_.Advance(instant, rng_);
  truth_.instant = index;
  truth_.X_WF = walk_.support_foot();
  truth_.support = walk_.support_side();
  truth_.head = walk_.head();
  // Instant k happens (k + 1) / m steps after the start.
  const double steps_elapsed =
      static_cast<double>(index + 1) / scenario_.walk.measurements_per_step;
  for (std::size_t i = 0; i < truth_.features.size(); ++i) {
    const FeatureSpec& spec = scenario_.features[i];
    truth_.features[i].position = spec.position + steps_elapsed * spec.velocity_per_step;
  }
}

std::vector<Observation> World::Observe(const StereoIntrinsics& camera,
                                        const ViewDirection& direction,
                                        std::mt19937_64& rng) const {
  return core::Observe(truth_, camera, direction, rng);
}

std::vector<Observation> Observe(const Truth& truth, const StereoIntrinsics& camera,
                                 const ViewDirection& direction, std::mt19937_64& rng) {
  const CameraPose X_WC =
      CameraPoseInWorld(truth.head, truth.X_WF.theta, direction.pan, direction.tilt);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<Observation> observations;
  for (const TrueFeature& feature : truth.features) {
    const Vector3d p_C = ToCamera(X_WC, feature.position);
    if (!InFieldOfView(camera, p_C)) continue;
    const Matrix3d noise = X_WC.R_WC.transpose() *
                           TriangulationCovarianceWorld(camera, feature.position - X_WC.p_WC) *
                           X_WC.R_WC;
    const Matrix3d L = noise.llt().matrixL();
    observations.push_back({feature.id, p_C + L * Vector3d(normal(rng), normal(rng), normal(rng))});
  }
  return observations;
}

// ----------------------------------------------------------------------------- prediction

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

// ----------------------------------------------------------------------------- Estimator

Estimator::Estimator(const Scenario& scenario, Strategy strategy)
    : scenario_(scenario),
      wide_(MakeIntrinsics(scenario.wide)),
      tele_(MakeIntrinsics(scenario.tele)) {
  const FilterConfig& filter = scenario.filter;
  Matrix3d robot = Matrix3d::Zero();
  robot.diagonal() << filter.robot_position_sigma * filter.robot_position_sigma,
      filter.robot_position_sigma * filter.robot_position_sigma,
      filter.robot_heading_sigma * filter.robot_heading_sigma;
  // The estimate starts at the true start (as the paper's figures do), with the priors'
  // uncertainty.
  localization_ = FilterState::WithRobot(scenario.walk.start_foot, scenario.walk.start_side, robot);
  if (strategy == Strategy::kS3) tracker_ = FilterState::WithoutRobot();
  const bool constant_velocity =
      filter.object_motion.kind == ObjectMotionModel::Kind::kConstantVelocity;
  const Matrix3d object_prior = filter.object_sigma * filter.object_sigma * Matrix3d::Identity();
  const Matrix3d landmark_prior =
      filter.landmark_sigma * filter.landmark_sigma * Matrix3d::Identity();
  std::vector<FilterState::NewFeature> to_localization, to_tracker;
  for (const FeatureSpec& feature : scenario.features) {
    if (feature.kind == FeatureKind::kLandmark) {
      to_localization.push_back(
          {feature.id, feature.kind, feature.position, landmark_prior, std::nullopt, false});
      continue;
    }
    // A static object is a landmark to localization, with the object's prior and no
    // motion model, and in S3 also the tracker's, which keeps it as a tracking target.
    if (ClassifiedStatic(feature)) {
      const FilterState::NewFeature still{feature.id,   feature.kind, feature.position,
                                          object_prior, std::nullopt, true};
      to_localization.push_back(still);
      if (tracker_) to_tracker.push_back(still);
      continue;
    }
    std::optional<Matrix3d> velocity;
    if (constant_velocity) {
      velocity = filter.object_velocity_sigma * filter.object_velocity_sigma * Matrix3d::Identity();
    }
    (tracker_ ? to_tracker : to_localization)
        .push_back({feature.id, feature.kind, feature.position, object_prior, velocity});
  }
  localization_.AddFeatures(to_localization);
  if (tracker_) tracker_->AddFeatures(to_tracker);
}

void Estimator::Predict(const Instant& instant) {
  PredictState(localization_, scenario_, instant);
  if (tracker_) PredictState(*tracker_, scenario_, instant);
}

void Estimator::Correct(CameraRole role, const ViewDirection& direction,
                        const std::vector<Observation>& observations) {
  const View view{role == CameraRole::kWide ? &wide_ : &tele_, direction.pan, direction.tilt};
  if (!tracker_) {
    Update(localization_, scenario_.walk, view, observations);
  } else if (role == CameraRole::kWide) {
    // Holds the landmarks and the static objects: what the wide camera sees of them.
    Update(localization_, scenario_.walk, view, observations);
  } else {
    // S3's tele camera serves the tracker, but a static object is a landmark to every
    // localization filter from every camera that sees it (DESIGN.md §7); a moving object
    // never reaches localization. The tracker then takes every object it sees, with the
    // robot so corrected as its consider parameter.
    Update(localization_, scenario_.walk, view, StaticObjectsOf(observations));
    Update(*tracker_, scenario_.walk, view, observations, robot());  // holds only objects
  }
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
  if (tracker.has_value() != tracker_.has_value()) {
    throw std::invalid_argument(tracker ? "a tracker to restore, but the strategy is coupled"
                                        : "no tracker to restore, but the strategy is decoupled");
  }
  localization_ = std::move(localization);
  tracker_ = std::move(tracker);
}

RobotPrior Estimator::robot() const {
  return {localization_.robot(), localization_.support, localization_.robot_covariance()};
}

// ----------------------------------------------------------------------------- planning

namespace {

double RelativeGain(const PlanResult& plan) {
  return plan.information_before > 0.0 ? plan.gain / plan.information_before : 0.0;
}

}  // namespace

ViewPlanner::ViewPlanner(const Scenario& scenario, Strategy strategy)
    : scenario_(scenario),
      strategy_(strategy),
      wide_(MakeIntrinsics(scenario.wide)),
      tele_(MakeIntrinsics(scenario.tele)),
      selector_(scenario.nearest_object_hysteresis) {}

namespace {

PlanningProblem SelfLocalizationProblem(const FilterState& predicted, const WalkConfig& walk) {
  PlanningProblem sl;
  sl.predicted = &predicted;
  sl.walk = &walk;
  sl.measured_offset = 0;
  sl.measure = [&walk, X_WF = predicted.robot(), support = predicted.support](const Matrix3d& P) {
    return SelfLocalizationMeasure(P, walk, X_WF, support);
  };
  return sl;
}

PlanningProblem ObjectTrackingProblem(const FilterState& predicted, const WalkConfig& walk,
                                      std::uint32_t target, std::optional<RobotPrior> consider) {
  PlanningProblem ot;
  ot.predicted = &predicted;
  ot.walk = &walk;
  ot.consider = std::move(consider);
  ot.measured_offset = predicted.Find(target)->offset;
  ot.measure = [](const Matrix3d& P) { return ObjectTrackingMeasure(P); };
  return ot;
}

CameraPlan CameraPlanOf(const PlanResult& result) {
  return {result.direction, result.information_before, result.gain, std::nullopt,
          result.covariance_updates};
}

}  // namespace

CameraPlan ViewPlanner::PlanSelfLocalization(const FilterState& localization, const Instant& next,
                                             const ViewDirection& current) const {
  FilterState predicted = localization;
  PredictState(predicted, scenario_, next);
  PlanningProblem sl = SelfLocalizationProblem(predicted, scenario_.walk);
  sl.camera = &wide_;
  return CameraPlanOf(PlanView(sl, scenario_.grid, current));
}

CameraPlan ViewPlanner::PlanObjectTracking(const FilterState& tracker, const RobotPrior& robot,
                                           const Instant& next, const ViewDirection& current) {
  FilterState predicted = tracker;
  PredictState(predicted, scenario_, next);
  const RobotPrior predicted_robot = PredictRobot(robot, scenario_, next);
  const std::optional<std::uint32_t> target = selector_.Select(
      predicted,
      HeadInWorld(scenario_.walk, predicted_robot.X_WF, predicted_robot.support).head<2>());
  if (!target) return {current, 0.0, 0.0, std::nullopt, 0};
  PlanningProblem ot = ObjectTrackingProblem(predicted, scenario_.walk, *target, predicted_robot);
  ot.camera = &tele_;
  CameraPlan plan = CameraPlanOf(PlanView(ot, scenario_.grid, current));
  plan.target = target;
  return plan;
}

Plan ViewPlanner::PlanCoupled(const FilterState& joint, const Instant& next, const Plan& current) {
  FilterState predicted = joint;
  PredictState(predicted, scenario_, next);
  const WalkConfig& walk = scenario_.walk;
  const PlanningProblem sl = SelfLocalizationProblem(predicted, walk);

  Plan plan;
  plan.target = selector_.Select(predicted,
                                 HeadInWorld(walk, predicted.robot(), predicted.support).head<2>());
  std::optional<PlanningProblem> ot;
  if (plan.target) ot = ObjectTrackingProblem(predicted, walk, *plan.target, std::nullopt);
  const ViewGrid& grid = scenario_.grid;
  const auto plan_with = [&](PlanningProblem problem, const StereoIntrinsics& camera,
                             const StereoIntrinsics* coupled, const ViewDirection& from) {
    problem.camera = &camera;
    problem.coupled_camera = coupled;
    const PlanResult result = PlanView(problem, grid, from);
    plan.filter_updates += result.covariance_updates;
    return result;
  };
  // One task for both cameras, by the task-decision policy.
  const auto decide = [&](double sl_relative, double ot_relative) {
    if (!ot) return Task::kSelfLocalization;
    if (scenario_.task_policy == TaskPolicy::kAlternate) {
      return decisions_ % 2 == 0 ? Task::kSelfLocalization : Task::kObjectTracking;
    }
    return ot_relative > sl_relative ? Task::kObjectTracking : Task::kSelfLocalization;
  };
  if (strategy_ == Strategy::kS1) {
    // Rigidly coupled: one direction, planned with both cameras' measurements.
    const PlanResult for_sl = plan_with(sl, wide_, &tele_, current.wide);
    std::optional<PlanResult> for_ot;
    if (ot) for_ot = plan_with(*ot, wide_, &tele_, current.wide);
    plan.sl_gain = for_sl.gain;
    plan.ot_gain = for_ot ? for_ot->gain : 0.0;
    plan.task = decide(RelativeGain(for_sl), for_ot ? RelativeGain(*for_ot) : 0.0);
    plan.wide = plan.task == Task::kObjectTracking ? for_ot->direction : for_sl.direction;
    plan.tele = plan.wide;
  } else {
    // S2: each camera plans its own direction for the task of the instant.
    const auto both_for = [&](const PlanningProblem& problem) {
      const PlanResult wide = plan_with(problem, wide_, nullptr, current.wide);
      const PlanResult tele = plan_with(problem, tele_, nullptr, current.tele);
      const double after =
          MeasureAfterViews(problem, {{&wide_, wide.direction}, {&tele_, tele.direction}},
                            grid.visibility_margin_deg);
      const double before = wide.information_before;
      return std::tuple{wide.direction, tele.direction, before - after,
                        before > 0.0 ? (before - after) / before : 0.0};
    };
    const auto [sl_wide, sl_tele, sl_gain, sl_relative] = both_for(sl);
    plan.sl_gain = sl_gain;
    ViewDirection ot_wide, ot_tele;
    double ot_relative = 0.0;
    if (ot) std::tie(ot_wide, ot_tele, plan.ot_gain, ot_relative) = both_for(*ot);
    plan.task = decide(sl_relative, ot_relative);
    const bool tracking = plan.task == Task::kObjectTracking;
    plan.wide = tracking ? ot_wide : sl_wide;
    plan.tele = tracking ? ot_tele : sl_tele;
  }
  ++decisions_;
  return plan;
}

Plan ViewPlanner::PlanFor(const Estimator& estimator, const Instant& next, const Plan& current) {
  if (strategy_ != Strategy::kS3) return PlanCoupled(estimator.localization(), next, current);
  // Each planner alone, with its own criterion (eqs. 2 and 4).
  const CameraPlan wide = PlanSelfLocalization(estimator.localization(), next, current.wide);
  const CameraPlan tele =
      PlanObjectTracking(*estimator.tracker(), estimator.robot(), next, current.tele);
  Plan plan;
  plan.wide = wide.direction;
  plan.sl_gain = wide.gain;
  plan.tele = tele.direction;
  plan.ot_gain = tele.gain;
  plan.target = tele.target;
  plan.filter_updates = wide.filter_updates + tele.filter_updates;
  return plan;
}

// ----------------------------------------------------------------------------- a run

InstantRecord RecordInstant(const WalkConfig& walk, const Instant& instant, const Truth& truth,
                            const FilterState& localization, const FilterState& objects,
                            const Plan& plan, int wide_observations, int tele_observations) {
  InstantRecord record;
  record.instant = instant.index;
  record.step = instant.step;
  record.foot_change = instant.foot_change;
  record.true_foot = truth.X_WF;
  record.true_head = truth.head;
  record.estimated_foot = localization.robot();
  record.estimated_head = HeadInWorld(walk, record.estimated_foot, localization.support);
  record.head_error = (record.estimated_head - record.true_head).norm();
  const Vector2d foot_error(record.estimated_foot.x - truth.X_WF.x,
                            record.estimated_foot.y - truth.X_WF.y);
  record.foot_error = foot_error.norm();
  record.foot_nees =
      foot_error.dot(localization.covariance.topLeftCorner<2, 2>().ldlt().solve(foot_error));
  record.v_sl = SelfLocalizationMeasure(localization.robot_covariance(), walk,
                                        record.estimated_foot, localization.support);
  int counted = 0;
  for (const TrueFeature& feature : truth.features) {
    if (feature.kind != FeatureKind::kObject) continue;
    const FeatureSlot* slot = objects.Find(feature.id);
    if (slot == nullptr) continue;
    const Vector3d error = objects.position(*slot) - feature.position;
    record.object_error += error.norm();
    record.object_nees += error.dot(objects.position_covariance(*slot).ldlt().solve(error));
    ++counted;
  }
  if (counted > 0) {
    record.object_error /= counted;
    record.object_nees /= counted;
  }
  if (plan.target) {
    if (const FeatureSlot* slot = objects.Find(*plan.target)) {
      record.v_ot = ObjectTrackingMeasure(objects.position_covariance(*slot));
    }
  }
  record.wide = plan.wide;
  record.tele = plan.tele;
  record.task = plan.task;
  record.wide_observations = wide_observations;
  record.tele_observations = tele_observations;
  record.planner_updates = plan.filter_updates;
  return record;
}

void SummarizeRun(RunResult& result) {
  result.mean_head_error = result.mean_foot_error = result.mean_object_error = 0.0;
  result.mean_foot_nees = result.mean_object_nees = 0.0;
  for (const InstantRecord& record : result.instants) {
    result.mean_head_error += record.head_error;
    result.mean_foot_error += record.foot_error;
    result.mean_object_error += record.object_error;
    result.mean_foot_nees += record.foot_nees;
    result.mean_object_nees += record.object_nees;
  }
  if (result.instants.empty()) return;
  const double count = static_cast<double>(result.instants.size());
  result.mean_head_error /= count;
  result.mean_foot_error /= count;
  result.mean_object_error /= count;
  result.mean_foot_nees /= count;
  result.mean_object_nees /= count;
}

RunResult Simulate(const Scenario& scenario, Strategy strategy, std::uint64_t seed) {
  World world(scenario, seed);
  Estimator estimator(scenario, strategy);
  ViewPlanner planner(scenario, strategy);
  const StereoIntrinsics wide = MakeIntrinsics(scenario.wide);
  const StereoIntrinsics tele = MakeIntrinsics(scenario.tele);
  std::mt19937_64 wide_rng(StreamSeed(seed, kWideCameraStream));
  std::mt19937_64 tele_rng(StreamSeed(seed, kTeleCameraStream));
  const WalkConfig& walk = scenario.walk;

  RunResult result;
  const std::vector<Instant>& schedule = world.schedule();
  Plan plan = planner.PlanFor(estimator, schedule.front(), Plan{});
  for (const Instant& instant : schedule) {
    world.Advance();
    estimator.Predict(instant);
    const std::vector<Observation> seen_wide = world.Observe(wide, plan.wide, wide_rng);
    const std::vector<Observation> seen_tele = world.Observe(tele, plan.tele, tele_rng);
    estimator.Correct(CameraRole::kWide, plan.wide, seen_wide);
    estimator.Correct(CameraRole::kTele, plan.tele, seen_tele);

    result.instants.push_back(RecordInstant(
        walk, instant, world.truth(), estimator.localization(), estimator.objects(), plan,
        static_cast<int>(seen_wide.size()), static_cast<int>(seen_tele.size())));

    if (instant.index + 1 < static_cast<int>(schedule.size())) {
      plan =
          planner.PlanFor(estimator, schedule[static_cast<std::size_t>(instant.index + 1)], plan);
    }
  }
  SummarizeRun(result);
  return result;
}

}  // namespace viewplan::core
