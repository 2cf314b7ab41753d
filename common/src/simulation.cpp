#include "viewplan/core/simulation.hpp"

#include <random>

namespace viewplan::core {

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
