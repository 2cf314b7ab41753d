#include "viewplan/core/simulation.hpp"

#include <random>
#include <stdexcept>
#include <string>

namespace viewplan::core {

CameraObserver GeometricObserver(const Scenario& scenario) {
  for (const StereoCameraConfig& camera : scenario.cameras) {
    if (camera.model != CameraModel::kGeometric) {
      throw std::invalid_argument("cameras." + camera.name +
                                  ".model: " + CameraModelName(camera.model) +
                                  " is not the geometric model (imaging::ObserverFor has it)");
    }
  }
  return [cameras = CameraIntrinsics(scenario)](
             CameraIndex camera, const Truth& truth, const ViewDirection& direction,
             std::mt19937_64& rng) { return Observe(truth, cameras[camera], direction, rng); };
}

RunResult Simulate(const Scenario& scenario, Strategy strategy, std::uint64_t seed,
                   const CameraObserver& observe) {
  const CameraObserver cameras = observe ? observe : GeometricObserver(scenario);
  World world(scenario, seed);
  Estimator estimator(scenario, strategy, seed);
  ViewPlanner planner(scenario, strategy);
  const std::size_t count = scenario.cameras.size();
  auto rngs = PerCamera<std::mt19937_64>::Made(count, [&](CameraIndex camera) {
    return std::mt19937_64(StreamSeed(seed, CameraStream(camera)));
  });
  const WalkConfig& walk = scenario.walk;

  RunResult result;
  const std::vector<Instant>& schedule = world.schedule();
  Plan plan = planner.PlanFor(estimator, schedule.front(), Plan(count));
  for (const Instant& instant : schedule) {
    world.Advance();
    estimator.Predict(instant);
    // Every camera measures the same truth; then the estimator takes each measurement, in
    // the cameras' order.
    PerCamera<std::vector<Observation>> seen(count);
    MeasuredIds measured(count);
    for (const CameraIndex camera : CameraIndices(count)) {
      seen[camera] = cameras(camera, world.truth(), plan.directions[camera], rngs[camera]);
      for (const Observation& observation : seen[camera]) {
        measured[camera].push_back(observation.feature_id);
      }
    }
    for (const CameraIndex camera : CameraIndices(count)) {
      estimator.Correct(camera, plan.directions[camera], seen[camera]);
    }

    result.instants.push_back(RecordInstant(walk, instant, world.truth(), estimator.localization(),
                                            estimator.object_states(), plan, measured,
                                            TraitsOf(strategy).object_cameras));

    if (instant.index + 1 < static_cast<int>(schedule.size())) {
      plan =
          planner.PlanFor(estimator, schedule[static_cast<std::size_t>(instant.index + 1)], plan);
    }
    estimator.ContinueFold();  // where the estimator service does it: after the estimate is used
  }
  SummarizeRun(result);
  return result;
}

}  // namespace viewplan::core
