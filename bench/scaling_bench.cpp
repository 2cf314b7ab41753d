// The scaling benchmark (issue 15): per-instant time of each part of the science core on
// scenes of 4 to 1 000 landmarks, one case per invocation so that a case too slow to finish
// can be cut off from outside (bench/scaling.sh runs them all under `timeout`).
//
//   viewplan_scaling_bench --landmarks 256 --objects 16 --part s3_planners
//   viewplan_scaling_bench --scenario scenarios/floor_1000.yaml --part s3_planners
//
// Prints one CSV line: landmarks,objects,part,reps,median_ms,p90_ms,min_ms. The state is
// that of a run after `--warm` instants (the map is correlated with the robot by then);
// each repetition plans, or filters, the next instant from that same state.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "scenes.hpp"
#include "viewplan/core/active_set.hpp"
#include "viewplan/core/scenario_yaml.hpp"
#include "viewplan/core/simulation.hpp"

namespace {

using namespace viewplan::core;

/// The run's state after `warm` instants, the cameras swept over fixed directions (not
/// planned: the warm-up must not depend on the planner being measured).
struct WarmState {
  World world;
  Estimator decoupled;
  Estimator coupled;
  Instant next;
  /// S3's estimator without deferred landmarks (the dense reference), when asked for.
  std::optional<Estimator> dense;
};

ViewDirection SweepDirection(int instant, double phase) {
  return {0.9 * std::sin(0.7 * instant + phase), -0.25 + 0.15 * std::cos(0.5 * instant)};
}

/// One instant of the sweep: where each camera looks, and what it sees from the world.
struct SweptInstant {
  ViewDirection wide_view, tele_view;
  std::vector<Observation> seen_wide, seen_tele;
};

/// Advances `world` to instant `k` and observes it with both cameras swept (SweepDirection).
SweptInstant Sweep(World& world, int k, const StereoIntrinsics& wide, const StereoIntrinsics& tele,
                   std::mt19937_64& rng) {
  world.Advance();
  SweptInstant swept{SweepDirection(k, 0.0), SweepDirection(k, 2.0), {}, {}};
  swept.seen_wide = world.Observe(wide, swept.wide_view, rng);
  swept.seen_tele = world.Observe(tele, swept.tele_view, rng);
  return swept;
}

/// `estimator`'s prediction for `instant` and its corrections with what `swept` saw.
void Filter(Estimator& estimator, const Instant& instant, const SweptInstant& swept) {
  estimator.Predict(instant);
  estimator.Correct(kWideCamera, swept.wide_view, swept.seen_wide);
  estimator.Correct(kTeleCamera, swept.tele_view, swept.seen_tele);
}

WarmState Warm(const Scenario& scenario, int warm, bool with_dense) {
  WarmState state{World(scenario, 11),
                  Estimator(scenario, Strategy::kS3, 1),
                  Estimator(scenario, Strategy::kS1, 1),
                  {},
                  std::nullopt};
  if (with_dense) state.dense.emplace(scenario, Strategy::kS3, 1, LandmarkDeferral::kNone);
  const StereoIntrinsics wide = MakeIntrinsics(scenario.cameras[kWideCamera]);
  const StereoIntrinsics tele = MakeIntrinsics(scenario.cameras[kTeleCamera]);
  std::mt19937_64 rng(5);
  const std::vector<Instant>& schedule = state.world.schedule();
  warm = std::min(warm, static_cast<int>(schedule.size()) - 2);
  for (int k = 0; k < warm; ++k) {
    const SweptInstant swept = Sweep(state.world, k, wide, tele, rng);
    for (Estimator* estimator :
         {&state.decoupled, &state.coupled, state.dense ? &*state.dense : nullptr}) {
      if (estimator != nullptr) Filter(*estimator, schedule[static_cast<std::size_t>(k)], swept);
    }
  }
  state.next = schedule[static_cast<std::size_t>(warm)];
  return state;
}

/// Prints what the first repetition did (gains, filter updates) to stderr.
template <class... Args>
void Diagnose(const char* format, Args... args) {
  static int printed = 0;
  if (printed++ < 2) std::fprintf(stderr, format, args...);
}

/// One repetition of a part: `reset` (not timed) readies it, `run` is timed.
struct TimedPart {
  std::function<void()> reset;
  std::function<void()> run;
};

/// One repetition of each part, from the warm state (which it does not change).
TimedPart Part(const std::string& part, const Scenario& scenario, WarmState& state) {
  const Instant next = state.next;
  if (part == "s3_planners") {
    return {[] {},
            [&scenario, &state, next] {
              ViewPlanner planner(scenario, Strategy::kS3);
              const CameraPlan wide =
                  planner.PlanSelfLocalization(state.decoupled.localization(), next, {});
              const CameraPlan tele = planner.PlanObjectTracking(*state.decoupled.tracker(),
                                                                 state.decoupled.robot(), next, {});
              Diagnose("sl gain %.6g (%d updates), ot gain %.6g (%d updates)\n", wide.gain,
                       wide.filter_updates, tele.gain, tele.filter_updates);
            }};
  }
  if (part == "s1_coordinator" || part == "s2_coordinator") {
    const Strategy strategy = part == "s1_coordinator" ? Strategy::kS1 : Strategy::kS2;
    return {[] {},
            [&scenario, &state, next, strategy] {
              ViewPlanner planner(scenario, strategy);
              const Plan plan = planner.PlanFor(state.coupled, next, Plan(scenario.cameras.size()));
              Diagnose("sl gain %.6g, ot gain %.6g (%d updates)\n", plan.sl_gain, plan.ot_gain,
                       plan.filter_updates);
            }};
  }
  if (part == "s3_estimator" || part == "s3_estimator_dense") {
    // The dense reference holds every landmark from the start (LandmarkDeferral::kNone).
    const Estimator* warm = part == "s3_estimator" ? &state.decoupled : &*state.dense;
    const StereoIntrinsics wide = MakeIntrinsics(scenario.cameras[kWideCamera]);
    const StereoIntrinsics tele = MakeIntrinsics(scenario.cameras[kTeleCamera]);
    std::mt19937_64 rng(6);
    const ViewDirection wide_view{0.4, -0.3}, tele_view{-0.3, -0.1};
    World world = state.world;
    world.Advance();
    const std::vector<Observation> seen_wide = world.Observe(wide, wide_view, rng);
    const std::vector<Observation> seen_tele = world.Observe(tele, tele_view, rng);
    Diagnose("%zu wide and %zu tele observations\n", seen_wide.size(), seen_tele.size());
    // Each repetition filters a fresh copy of the warm estimator; the copy is not timed.
    auto estimator = std::make_shared<Estimator>(*warm);
    return {[warm, estimator] { *estimator = *warm; },
            [estimator, next, seen_wide, seen_tele, wide_view, tele_view] {
              estimator->Predict(next);
              estimator->Correct(kWideCamera, wide_view, seen_wide);
              estimator->Correct(kTeleCamera, tele_view, seen_tele);
            }};
  }
  throw CLI::ValidationError("--part", "unknown part '" + part + "'");
}

/// The scene of a file (issue 38's floors, say) on the grid of `resolution`.
Scenario SceneOfFile(const std::string& path, double resolution) {
  std::ifstream file(path);
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  Scenario scenario = ParseScenario(text, path);
  scenario.grid.resolution_deg = resolution;
  return scenario;
}

int CountOf(const Scenario& scenario, FeatureKind kind) {
  return static_cast<int>(
      std::count_if(scenario.features.begin(), scenario.features.end(),
                    [kind](const auto& feature) { return feature.kind == kind; }));
}

double Percentile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const std::size_t at =
      static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size()))) - 1;
  return values[std::min(at, values.size() - 1)];
}

/// `--part s3_estimator_walk`: S3's estimator with `deferral` filtering each of the walk's
/// first `instants` instants in turn (the cameras swept as in Warm), each instant's estimate
/// timed (its prediction and corrections: what the planners wait on); the times of the
/// instants after the first 12. The fold's share of each instant, which the estimator
/// service does once the estimate is sent, is timed apart. A dense filter grows along the
/// walk with what it has seen; one that parks stays bounded. With a `trace` path, each
/// instant's times, filter dimension, parked landmarks and whether an epoch's fold was going
/// on at its start, as CSV (where the time goes).
std::vector<double> WalkTimes(const Scenario& scenario, int instants, LandmarkDeferral deferral,
                              const std::string& trace) {
  World world(scenario, 11);
  Estimator estimator(scenario, Strategy::kS3, 1, deferral);
  const StereoIntrinsics wide = MakeIntrinsics(scenario.cameras[kWideCamera]);
  const StereoIntrinsics tele = MakeIntrinsics(scenario.cameras[kTeleCamera]);
  std::mt19937_64 rng(5);
  const std::vector<Instant>& schedule = world.schedule();
  instants = std::min(instants, static_cast<int>(schedule.size()));
  std::vector<double> times_ms;
  std::ofstream trace_file;
  if (!trace.empty()) {
    trace_file.open(trace);
    trace_file << "instant,ms,fold_ms,dimension,parked,folding\n";
  }
  std::vector<double> with_fold_ms;
  using Milliseconds = std::chrono::duration<double, std::milli>;
  for (int k = 0; k < instants; ++k) {
    const SweptInstant swept = Sweep(world, k, wide, tele, rng);
    const bool folding = estimator.parked().folding();
    const auto begin = std::chrono::steady_clock::now();
    Filter(estimator, schedule[static_cast<std::size_t>(k)], swept);
    const auto estimated = std::chrono::steady_clock::now();
    estimator.ContinueFold();  // as the estimator service does, once the estimate is sent
    const auto end = std::chrono::steady_clock::now();
    const double ms = Milliseconds(estimated - begin).count();
    const double fold_ms = Milliseconds(end - estimated).count();
    if (k >= 12) {
      times_ms.push_back(ms);
      with_fold_ms.push_back(ms + fold_ms);
    }
    if (trace_file.is_open()) {
      trace_file << k << ',' << ms << ',' << fold_ms << ',' << estimator.localization().dimension()
                 << ',' << estimator.parked().size() << ',' << folding << '\n';
    }
  }
  std::fprintf(stderr, "with the fold's shares: median %.6g ms, p99 %.6g ms, max %.6g ms\n",
               Percentile(with_fold_ms, 0.5), Percentile(with_fold_ms, 0.99),
               *std::max_element(with_fold_ms.begin(), with_fold_ms.end()));
  std::fprintf(stderr,
               "after %d instants: %zu features in, %zu parked, %zu held out, dimension %d, "
               "%d epochs\n",
               instants, estimator.localization().features.size(), estimator.parked().size(),
               estimator.deferred().size(), estimator.localization().dimension(),
               estimator.parked().epochs());
  return times_ms;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Per-instant time of one part of the science core on a scaled scene (issue 15)"};
  int landmarks = 4, objects = 1, warm = 12, reps = 9;
  double resolution = 1.0, max_seconds = 30.0;
  std::string part = "s3_planners", scenario_file, trace;
  app.add_option("--landmarks", landmarks, "landmarks in the scene")->check(CLI::Range(1, 100000));
  app.add_option("--objects", objects, "objects in the scene")->check(CLI::Range(0, 10000));
  app.add_option("--part", part,
                 "s3_planners, s3_estimator, s3_estimator_dense (every landmark in the filter "
                 "from the start: the reference), s3_estimator_walk (each instant of a walk, "
                 "--instants, --deferral), s1_coordinator or s2_coordinator")
      ->check(CLI::IsMember({"s3_planners", "s3_estimator", "s3_estimator_dense",
                             "s3_estimator_walk", "s1_coordinator", "s2_coordinator"}));
  app.add_option("--resolution", resolution, "grid step [deg]")->check(CLI::PositiveNumber);
  app.add_option("--warm", warm, "instants run before the measured one")
      ->check(CLI::Range(0, 1000));
  app.add_option("--reps", reps, "repetitions (fewer if --max-seconds runs out)")
      ->check(CLI::Range(1, 100000));
  app.add_option("--max-seconds", max_seconds, "stop repeating after this long")
      ->check(CLI::PositiveNumber);
  int instants = 2000;
  std::string deferral = "compressed";
  app.add_option("--instants", instants, "s3_estimator_walk: instants walked")
      ->check(CLI::Range(13, 1000000));
  app.add_option("--deferral", deferral,
                 "s3_estimator_walk: compressed (landmarks parked once out of reach: the "
                 "estimator's), out_of_reach (held until in reach, then kept) or none (dense)")
      ->check(CLI::IsMember({"compressed", "out_of_reach", "none"}));
  app.add_option("--trace", trace,
                 "s3_estimator_walk: a CSV of each instant's estimate time, its fold share's time, "
                 "filter dimension, parked landmarks and whether an epoch's fold goes on");
  app.add_option("--scenario", scenario_file,
                 "a scenario file instead of the scaled scene (its counts then label the line)")
      ->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);

  const Scenario scenario = scenario_file.empty()
                                ? viewplan::bench::ScaledScene(landmarks, objects, resolution)
                                : SceneOfFile(scenario_file, resolution);
  if (!scenario_file.empty()) {
    landmarks = CountOf(scenario, FeatureKind::kLandmark);
    objects = CountOf(scenario, FeatureKind::kObject);
  }
  if (part == "s3_estimator_walk") {
    const LandmarkDeferral kind = deferral == "compressed"     ? LandmarkDeferral::kCompressed
                                  : deferral == "out_of_reach" ? LandmarkDeferral::kOutOfReach
                                                               : LandmarkDeferral::kNone;
    const std::vector<double> times_ms = WalkTimes(scenario, instants, kind, trace);
    std::fprintf(stderr, "p99 %.6g ms, max %.6g ms\n", Percentile(times_ms, 0.99),
                 *std::max_element(times_ms.begin(), times_ms.end()));
    std::printf("%d,%d,%s_%s,%zu,%.6g,%.6g,%.6g\n", landmarks, objects, part.c_str(),
                deferral.c_str(), times_ms.size(), Percentile(times_ms, 0.5),
                Percentile(times_ms, 0.9), *std::min_element(times_ms.begin(), times_ms.end()));
    return 0;
  }
  WarmState state = Warm(scenario, warm, part == "s3_estimator_dense");
  // What the planners plan over at this instant (bench/locality.sh reads it).
  std::fprintf(stderr, "active features: %zu\n",
               ActiveFeatures(state.coupled.localization(), scenario.walk,
                              ReachOf(CameraIntrinsics(scenario), scenario.walk))
                   .size());
  std::fprintf(stderr, "S3 localization filter: %zu features in, %zu held out\n",
               state.decoupled.localization().features.size(), state.decoupled.deferred().size());
  const TimedPart timed = Part(part, scenario, state);
  std::vector<double> times_ms;
  const auto start = std::chrono::steady_clock::now();
  for (int rep = 0; rep < reps; ++rep) {
    timed.reset();
    const auto begin = std::chrono::steady_clock::now();
    timed.run();
    const auto end = std::chrono::steady_clock::now();
    times_ms.push_back(std::chrono::duration<double, std::milli>(end - begin).count());
    if (std::chrono::duration<double>(end - start).count() > max_seconds) break;
  }
  std::printf("%d,%d,%s,%zu,%.6g,%.6g,%.6g\n", landmarks, objects, part.c_str(), times_ms.size(),
              Percentile(times_ms, 0.5), Percentile(times_ms, 0.9),
              *std::min_element(times_ms.begin(), times_ms.end()));
  return 0;
}
