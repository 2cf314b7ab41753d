#include "viewplan/core/simulation.hpp"

#include <random>
#include <stdexcept>
#include <string>

namespace viewplan::core {

CameraObserver GeometricObserver(const Scenario& scenario) {
  for (const StereoCameraConfig* camera : {&scenario.wide, &scenario.tele}) {
    if (camera->model != CameraModel::kGeometric) {
      throw std::invalid_argument("cameras." + camera->name +
                                  ".model: " + CameraModelName(camera->model) +
                                  " is not the geometric model (imaging::ObserverFor has it)");
    }
  }
  const StereoIntrinsics wide = MakeIntrinsics(scenario.wide);
  const StereoIntrinsics tele = MakeIntrinsics(scenario.tele);
  return [wide, tele](CameraRole role, const Truth& truth, const ViewDirection& direction,
                      std::mt19937_64& rng) {
    return Observe(truth, role == CameraRole::kWide ? wide : tele, direction, rng);
  };
}

RunResult Simulate(const Scenario& scenario, Strategy strategy, std::uint64_t seed,
                   const CameraObserver& observe) {
  const CameraObserver cameras = observe ? observe : GeometricObserver(scenario);
  World world(scenario, seed);
  Estimator estimator(scenario, strategy);
  ViewPlanner planner(scenario, strategy);
  std::mt19937_64 wide_rng(StreamSeed(seed, kWideCameraStream));
  std::mt19937_64 tele_rng(StreamSeed(seed, kTeleCameraStream));
  const WalkConfig& walk = scenario.walk;

  RunResult result;
  const std::vector<Instant>& schedule = world.schedule();
  Plan plan = planner.PlanFor(estimator, schedule.front(), Plan{});
  for (const Instant& instant : schedule) {
    world.Advance();
    estimator.Predict(instant);
    const std::vector<Observation> seen_wide =
        cameras(CameraRole::kWide, world.truth(), plan.wide, wide_rng);
    const std::vector<Observation> seen_tele =
        cameras(CameraRole::kTele, world.truth(), plan.tele, tele_rng);
    estimator.Correct(CameraRole::kWide, plan.wide, seen_wide);
    estimator.Correct(CameraRole::kTele, plan.tele, seen_tele);

    result.instants.push_back(RecordInstant(
        walk, instant, world.truth(), estimator.localization(), estimator.object_states(), plan,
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
