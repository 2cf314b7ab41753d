// Compute benchmarks of the science core (issue 7): one planner decision over the grid,
// the fast planner against the naive per-cell update on the same scene in the same
// invocation; the per-instant work of the S3 planners and of the estimator; and how they
// grow with landmarks, objects and grid resolution. docs/benchmarks.md has the numbers.
//
//   ./build/cyclonedds/bench/viewplan_compute_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <random>

#include "scenes.hpp"
#include "viewplan/core/information.hpp"
#include "viewplan/core/planner.hpp"
#include "viewplan/core/scenario.hpp"
#include "viewplan/core/simulation.hpp"

namespace {

using namespace viewplan::core;

Scenario Scene(int landmarks, int objects, double resolution_deg) {
  return viewplan::bench::ScaledScene(landmarks, objects, resolution_deg);
}

/// One sl decision of the wide camera over the full default (1 deg) grid, fast planner
/// (one covariance update per distinct visible set) or naive (one per direction).
void PlannerDecision(benchmark::State& state, PlannerMode mode) {
  const Scenario scenario = Scene(4, 1, 1.0);
  const Estimator estimator(scenario, Strategy::kS3, 1);
  const StereoIntrinsics wide = MakeIntrinsics(scenario.cameras[kWideCamera]);
  const FilterState& robot = estimator.localization();
  PlanningProblem problem;
  problem.predicted = &robot;
  problem.walk = &scenario.walk;
  problem.camera = &wide;
  problem.measure = [&](const Matrix3d& P) {
    return SelfLocalizationMeasure(P, scenario.walk, robot.robot(), robot.support);
  };
  int updates = 0;
  for (auto _ : state) {
    const PlanResult result = PlanView(problem, scenario.grid, {}, mode);
    updates = result.covariance_updates;
    benchmark::DoNotOptimize(result.gain);
  }
  state.counters["covariance_updates"] = updates;
  state.counters["directions"] = static_cast<double>(GridDirections(scenario.grid).size());
}
void BM_PlannerDecisionFast(benchmark::State& state) {
  PlannerDecision(state, PlannerMode::kBranchAndBound);
}
void BM_PlannerDecisionEverySet(benchmark::State& state) {
  PlannerDecision(state, PlannerMode::kGroupByVisibleSet);
}
void BM_PlannerDecisionNaive(benchmark::State& state) {
  PlannerDecision(state, PlannerMode::kNaivePerCell);
}
BENCHMARK(BM_PlannerDecisionFast)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlannerDecisionEverySet)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlannerDecisionNaive)->Unit(benchmark::kMillisecond)->Iterations(3);

/// Both S3 planners for one instant (what planner/sl and planner/ot compute), by
/// landmarks, objects and grid resolution (tenths of a degree).
void BM_S3PlannersPerInstant(benchmark::State& state) {
  const Scenario scenario =
      Scene(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
            static_cast<double>(state.range(2)) / 10.0);
  const Estimator estimator(scenario, Strategy::kS3, 1);
  ViewPlanner planner(scenario, Strategy::kS3);
  const std::vector<Instant> schedule = Schedule(scenario.walk);
  for (auto _ : state) {
    const CameraPlan wide = planner.PlanSelfLocalization(estimator.localization(), schedule[1], {});
    const CameraPlan tele =
        planner.PlanObjectTracking(*estimator.tracker(), estimator.robot(), schedule[1], {});
    benchmark::DoNotOptimize(wide.gain + tele.gain);
  }
}
BENCHMARK(BM_S3PlannersPerInstant)
    ->ArgNames({"landmarks", "objects", "res_decideg"})
    ->Args({4, 1, 10})
    ->Args({32, 1, 10})
    ->Args({256, 1, 10})
    ->Args({4, 4, 10})
    ->Args({4, 16, 10})
    ->Args({256, 16, 10})
    ->Args({4, 1, 20})
    ->Args({4, 1, 5})
    ->Unit(benchmark::kMillisecond);

/// The estimator's work for one instant: prediction, then both cameras' corrections.
void BM_EstimatorInstant(benchmark::State& state) {
  const Scenario scenario =
      Scene(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), 1.0);
  World world(scenario, 3);
  world.Advance();
  std::mt19937_64 rng(5);
  const StereoIntrinsics wide = MakeIntrinsics(scenario.cameras[kWideCamera]);
  const StereoIntrinsics tele = MakeIntrinsics(scenario.cameras[kTeleCamera]);
  const ViewDirection wide_view{0.6, -0.3}, tele_view{0.5, -0.1};
  const std::vector<Observation> seen_wide = world.Observe(wide, wide_view, rng);
  const std::vector<Observation> seen_tele = world.Observe(tele, tele_view, rng);
  const Instant instant = world.schedule().front();
  const Strategy strategy = state.range(2) == 3 ? Strategy::kS3 : Strategy::kS1;
  for (auto _ : state) {
    state.PauseTiming();
    Estimator estimator(scenario, strategy, 1);
    state.ResumeTiming();
    estimator.Predict(instant);
    estimator.Correct(kWideCamera, wide_view, seen_wide);
    estimator.Correct(kTeleCamera, tele_view, seen_tele);
    benchmark::DoNotOptimize(estimator.localization().mean.data());
  }
  state.counters["observations"] = static_cast<double>(seen_wide.size() + seen_tele.size());
}
BENCHMARK(BM_EstimatorInstant)
    ->ArgNames({"landmarks", "objects", "strategy"})
    ->Args({4, 1, 3})
    ->Args({4, 1, 1})
    ->Args({256, 16, 3})
    ->Args({256, 16, 1})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
