// viewplan_montecarlo: runs strategies over many seeds in this process (the science core
// alone, no DDS) and prints a markdown table of means with 95 % confidence intervals.
#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

#include "viewplan/core/evaluation.hpp"
#include "viewplan/core/scenario_yaml.hpp"
#include "viewplan/core/simulation.hpp"
#include "viewplan/imaging/observer.hpp"

namespace {

using namespace viewplan::core;

std::string ReadFile(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw ScenarioError(path + ": cannot read the file");
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

struct Outcome {
  double head = 0, foot = 0, object = 0, nees = 0, object_nees = 0, seconds = 0;
  /// "<camera> <duty>" -> the share of the run's instants that camera served that duty.
  std::map<std::string, double> duty_shares;
};

std::map<std::string, double> DutyShares(const Scenario& scenario, const RunResult& run) {
  std::map<std::string, double> shares;
  for (const InstantRecord& record : run.instants) {
    for (const CameraIndex camera : record.duties.cameras()) {
      shares[CameraName(scenario, camera) + " " + DutyName(record.duties[camera])] +=
          1.0 / static_cast<double>(run.instants.size());
    }
  }
  return shares;
}

struct Options {
  std::string scenario_path;
  int seeds = 50;
  int first_seed = 1;
  std::vector<std::string> strategies = {"S1", "S2", "S3"};
  std::string object_model;
  double random_walk_sigma = -1.0;
  double resolution_deg = 0.0;
  int jobs = 2;
};

void AddOptions(CLI::App& app, Options& options) {
  app.add_option("--scenario", options.scenario_path, "scenario YAML file")->required();
  app.add_option("--seeds", options.seeds, "runs per strategy")->check(CLI::Range(1, 100000));
  app.add_option("--first-seed", options.first_seed, "seed of the first run")
      ->check(CLI::Range(0, 1 << 30));
  app.add_option("--strategies", options.strategies, "strategies to run")
      ->delimiter(',')
      ->check(CLI::IsMember({"S1", "S2", "S3", "S4"}));
  app.add_option("--object-model", options.object_model, "override filter.object_model")
      ->check(CLI::IsMember({"random_walk", "constant_velocity"}));
  app.add_option("--random-walk-sigma", options.random_walk_sigma,
                 "override filter.random_walk_sigma [m]")
      ->check(CLI::Range(0.0, 100.0));
  app.add_option("--resolution-deg", options.resolution_deg, "override planner.resolution_deg")
      ->check(CLI::Range(0.01, 90.0));
  app.add_option("--jobs", options.jobs, "parallel runs")->check(CLI::Range(1, 64));
}

// The scenario file with the options' overrides.
Scenario LoadScenario(const Options& options) {
  Scenario scenario = ParseScenario(ReadFile(options.scenario_path), options.scenario_path);
  if (!options.object_model.empty()) {
    scenario.filter.object_motion.kind = options.object_model == "random_walk"
                                             ? ObjectMotionModel::Kind::kRandomWalk
                                             : ObjectMotionModel::Kind::kConstantVelocity;
  }
  if (options.random_walk_sigma >= 0.0) {
    scenario.filter.object_motion.random_walk_sigma = options.random_walk_sigma;
  }
  if (options.resolution_deg > 0.0) scenario.grid.resolution_deg = options.resolution_deg;
  return scenario;
}

// Every (strategy, seed), each an independent task, on `jobs` threads; strategy-major.
std::vector<Outcome> RunAll(const Scenario& scenario, const std::vector<Strategy>& strategies,
                            const Options& options) {
  const auto seeds = static_cast<std::size_t>(options.seeds);
  const std::size_t tasks = strategies.size() * seeds;
  std::vector<Outcome> outcomes(tasks);
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  const auto worker = [&] {
    for (std::size_t task = next++; task < tasks; task = next++) {
      const Strategy strategy = strategies[task / seeds];
      const auto seed = static_cast<std::uint64_t>(options.first_seed) + task % seeds;
      const auto start = std::chrono::steady_clock::now();
      // Each run its own cameras: an image camera's detector is not shared between threads.
      const RunResult run =
          Simulate(scenario, strategy, seed, viewplan::imaging::ObserverFor(scenario));
      Outcome& outcome = outcomes[task];
      outcome.head = run.means.head_error;
      outcome.foot = run.means.foot_error;
      outcome.object = run.means.object_error;
      outcome.nees = run.means.foot_nees;
      outcome.object_nees = run.means.object_nees;
      outcome.duty_shares = DutyShares(scenario, run);
      outcome.seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "\r%zu/%zu runs", ++done, tasks);
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < options.jobs; ++j) pool.emplace_back(worker);
  for (std::thread& thread : pool) thread.join();
  std::fprintf(stderr, "\n");
  return outcomes;
}

std::string Cell(const std::vector<double>& values) {
  const Statistic stat = Summarize(values);
  char text[64];
  std::snprintf(text, sizeof text, "%.4f ± %.4f", stat.mean, stat.ci95);
  return text;
}

void PrintTable(const Scenario& scenario, const std::vector<Strategy>& strategies,
                const Options& options, const std::vector<Outcome>& outcomes) {
  const auto model = scenario.filter.object_motion;
  std::printf(
      "scenario `%s`, %d seeds from %d, grid %.2f deg, object model %s", scenario.name.c_str(),
      options.seeds, options.first_seed, scenario.grid.resolution_deg,
      model.kind == ObjectMotionModel::Kind::kRandomWalk ? "random walk" : "constant velocity");
  if (model.kind == ObjectMotionModel::Kind::kRandomWalk) {
    std::printf(" (sigma %.4f m/instant)", model.random_walk_sigma);
  }
  std::printf(
      "\n\n| strategy | runs | head error [m] | foot error [m] | object error [m] | foot NEES (2 "
      "dof) | object NEES (3 dof) | s/run (median) |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  const auto seeds = static_cast<std::size_t>(options.seeds);
  for (std::size_t s = 0; s < strategies.size(); ++s) {
    std::vector<double> head, foot, object, nees, object_nees, seconds;
    for (std::size_t i = 0; i < seeds; ++i) {
      const Outcome& outcome = outcomes[s * seeds + i];
      head.push_back(outcome.head);
      foot.push_back(outcome.foot);
      object.push_back(outcome.object);
      nees.push_back(outcome.nees);
      object_nees.push_back(outcome.object_nees);
      seconds.push_back(outcome.seconds);
    }
    std::sort(seconds.begin(), seconds.end());
    std::printf("| %s | %d | %s | %s | %s | %s | %s | %.3f |\n", StrategyName(strategies[s]),
                options.seeds, Cell(head).c_str(), Cell(foot).c_str(), Cell(object).c_str(),
                Cell(nees).c_str(), Cell(object_nees).c_str(), seconds[seconds.size() / 2]);
  }
}

// Who looked at what: each camera's share of the instants per duty, mean over the runs.
void PrintDutyShares(const std::vector<Strategy>& strategies, const Options& options,
                     const std::vector<Outcome>& outcomes) {
  std::printf("\n| strategy | camera: duty (share of the instants, mean over runs) |\n|---|---|\n");
  const auto seeds = static_cast<std::size_t>(options.seeds);
  for (std::size_t s = 0; s < strategies.size(); ++s) {
    std::map<std::string, double> mean;
    for (std::size_t i = 0; i < seeds; ++i) {
      for (const auto& [duty, share] : outcomes[s * seeds + i].duty_shares) {
        mean[duty] += share / static_cast<double>(seeds);
      }
    }
    std::string cells;
    for (const auto& [duty, share] : mean) {
      char cell[96];
      std::snprintf(cell, sizeof cell, "%s%s %.2f", cells.empty() ? "" : ", ", duty.c_str(), share);
      cells += cell;
    }
    std::printf("| %s | %s |\n", StrategyName(strategies[s]), cells.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"viewplan_montecarlo: strategies over many seeds, in process (no DDS)"};
  Options options;
  AddOptions(app, options);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error) == 0 ? 0 : 2;
  }
  try {
    const Scenario scenario = LoadScenario(options);
    std::vector<Strategy> strategies;
    for (const std::string& name : options.strategies) {
      strategies.push_back(ParseStrategy(name));
      if (const auto refusal = StrategyRefusal(scenario, strategies.back())) {
        std::fprintf(stderr, "viewplan_montecarlo: --strategies: %s\n", refusal->c_str());
        return 2;
      }
    }
    const std::vector<Outcome> outcomes = RunAll(scenario, strategies, options);
    PrintTable(scenario, strategies, options, outcomes);
    PrintDutyShares(strategies, options, outcomes);
    return 0;
  } catch (const ScenarioError& error) {
    std::fprintf(stderr, "viewplan_montecarlo: %s\n", error.what());
    return 2;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "viewplan_montecarlo: %s\n", error.what());
    return 1;
  }
}
