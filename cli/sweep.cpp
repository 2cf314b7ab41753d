#include "sweep.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "process.hpp"
#include "sweep_plan.hpp"
#include "viewplan/core/scenario_yaml.hpp"
#include "viewplan/services/cli_parse.hpp"
#include "viewplan/services/joined.hpp"
#include "viewplan/services/results.hpp"
#include "viewplan/services/run_settings.hpp"
#include "viewplan/services/setting_options.hpp"

namespace viewplan::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// A scenario to run as one compare: a swept point or a reference.
struct SweepJob {
  std::string label;  ///< "point 3/6 (filter.random_walk_sigma=0.003)" or the reference's
  fs::path dir;       ///< its compare folder
  std::string scenario_file;
};

/// Everything the sweep will run, made and checked before anything runs.
struct SweepPlan {
  std::vector<SweepAxis> axes;
  std::vector<SweepPoint> points;
  std::vector<std::string> reference_labels;
  std::vector<SweepJob> jobs;  ///< the points in order, then the references
};

/// Makes every point's scenario from the base file's scenario (throws naming the key or
/// the file) and the jobs.
SweepPlan MakePlan(const SweepOptions& options, const core::Scenario& base,
                   const fs::path& out_dir) {
  if (options.sets.empty()) throw std::invalid_argument("give at least one --set KEY=V1,V2,...");
  SweepPlan plan;
  for (const std::string& set : options.sets) plan.axes.push_back(ParseSweepAxis(set));
  plan.points = CrossProduct(plan.axes);
  std::vector<std::string> texts;
  for (const SweepPoint& point : plan.points) {
    texts.push_back(PointScenario(base, options.settings.scenario_path, plan.axes, point));
  }
  for (std::size_t i = 0; i < plan.points.size(); ++i) {
    char name[24];
    std::snprintf(name, sizeof name, "%02zu", i + 1);
    const fs::path dir = out_dir / "points" / name;
    plan.jobs.push_back({"point " + std::to_string(i + 1) + "/" +
                             std::to_string(plan.points.size()) + " (" +
                             Describe(plan.axes, plan.points[i]) + ")",
                         dir, (dir / "scenario.yaml").string()});
  }
  for (const std::string& reference : options.references) {
    const auto equals = reference.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == reference.size()) {
      throw std::invalid_argument("--also wants LABEL=SCENARIO_FILE, got '" + reference + "'");
    }
    const std::string label = reference.substr(0, equals);
    const std::string file = reference.substr(equals + 1);
    services::LoadScenarioFile(file);  // checked now, not after the sweep
    plan.reference_labels.push_back(label);
    plan.jobs.push_back({"reference " + label, out_dir / "references" / label, file});
  }
  // Only now, with every scenario valid, does anything get written.
  for (std::size_t i = 0; i < plan.points.size(); ++i) {
    fs::create_directories(plan.jobs[i].dir);
    services::WriteFileAtomically(plan.jobs[i].scenario_file, texts[i]);
  }
  return plan;
}

/// Runs one job's `viewplan compare`; its exit code.
int RunCompare(const SweepOptions& options, const SweepJob& job) {
  std::vector<std::string> command = {(fs::path(SelfDirectory()) / "viewplan").string(), "compare",
                                      "--scenario", job.scenario_file};
  for (std::string& argument : CompareRunArguments(options.runs)) {
    command.push_back(std::move(argument));
  }
  for (const std::string& argument :
       {std::string("--transport"), options.transport, std::string("--out"), job.dir.string(),
        std::string("--no-figures")}) {
    command.push_back(argument);
  }
  const int pid = Spawn(command, /*quiet=*/true);  // its table to its report.md, progress to stderr
  return pid < 0 ? 127 : WaitFor(pid);
}

/// A strategy's errors of one compare, as summary.json has them.
json StrategyErrors(const json& entry) {
  json errors;
  for (const char* key :
       {"robot_head_error", "robot_foot_error", "object_error", "foot_nees", "object_nees"}) {
    errors[key] = entry.at(key);
  }
  errors["runs"] = entry.at("runs");
  return errors;
}

json ReadCompare(const fs::path& dir) {
  std::ifstream file(dir / "summary.json");
  if (!file) throw std::runtime_error("no summary.json in " + dir.string());
  const json summary = json::parse(file);
  json strategies = json::object();
  for (const auto& [strategy, entry] : summary.at("strategies").items()) {
    strategies[strategy] = StrategyErrors(entry);
  }
  return strategies;
}

std::string Cell(const json& statistic) {
  char text[64];
  const json& interval = statistic.at("ci95");
  std::snprintf(text, sizeof text, "%.17g,%.17g", statistic.at("mean").get<double>(),
                interval.is_null() ? 0.0 : interval.get<double>());
  return text;
}

/// sweep.csv: a row per point (or reference) and strategy.
std::string SweepCsv(const json& summary) {
  std::ostringstream csv;
  csv << "point,reference";
  for (const json& axis : summary.at("axes")) csv << ',' << axis.at("key").get<std::string>();
  csv << ",strategy,runs,robot_head_error,robot_head_ci95,robot_foot_error,robot_foot_ci95,"
         "object_error,object_ci95,foot_nees,foot_nees_ci95,object_nees,object_nees_ci95\n";
  const auto rows = [&](const json& entry, const std::string& point, const std::string& label) {
    for (const auto& [strategy, errors] : entry.at("strategies").items()) {
      csv << point << ',' << label;
      for (const json& axis : summary.at("axes")) {
        csv << ',';
        if (entry.contains("values")) {
          csv << entry.at("values").at(axis.at("key").get<std::string>()).get<std::string>();
        }
      }
      csv << ',' << strategy << ',' << errors.at("runs").get<int>();
      for (const char* key :
           {"robot_head_error", "robot_foot_error", "object_error", "foot_nees", "object_nees"}) {
        csv << ',' << Cell(errors.at(key));
      }
      csv << '\n';
    }
  };
  for (const json& point : summary.at("points")) {
    rows(point, std::to_string(point.at("index").get<int>()), "");
  }
  for (const json& reference : summary.at("references")) {
    rows(reference, "", reference.at("label").get<std::string>());
  }
  return csv.str();
}

json Summary(const SweepOptions& options, const SweepPlan& plan) {
  json summary = {{"scenario_file", options.settings.scenario_path},
                  {"seeds", options.runs.seeds},
                  {"first_seed", options.runs.first_seed},
                  {"transport", options.transport},
                  {"strategies", options.runs.strategies},
                  {"axes", json::array()},
                  {"points", json::array()},
                  {"references", json::array()}};
  for (const SweepAxis& axis : plan.axes) {
    summary["axes"].push_back({{"key", axis.key}, {"values", axis.values}});
  }
  for (std::size_t i = 0; i < plan.points.size(); ++i) {
    json values = json::object();
    for (std::size_t a = 0; a < plan.axes.size(); ++a) {
      values[plan.axes[a].key] = plan.points[i][a];
    }
    summary["points"].push_back({{"index", i + 1},
                                 {"values", values},
                                 {"dir", plan.jobs[i].dir.string()},
                                 {"strategies", ReadCompare(plan.jobs[i].dir)}});
  }
  for (std::size_t r = 0; r < plan.reference_labels.size(); ++r) {
    const SweepJob& job = plan.jobs[plan.points.size() + r];
    summary["references"].push_back({{"label", plan.reference_labels[r]},
                                     {"scenario_file", job.scenario_file},
                                     {"dir", job.dir.string()},
                                     {"strategies", ReadCompare(job.dir)}});
  }
  return summary;
}

}  // namespace

CLI::App* AddSweepCommand(CLI::App& app, SweepOptions& options) {
  CLI::App* sweep = app.add_subcommand(
      "sweep",
      "S1, S2 and S3 over the cross product of scenario values, each point a compare over DDS; "
      "sweep.csv, summary.json and an error-against-value figure (docs/results.md)");
  // --scenario, the base scenario, from the one settings list.
  services::AddSettingOptions(*sweep, options.settings, {"scenario"}, /*from_environment=*/false);
  sweep
      ->add_option("--set", options.sets,
                   "KEY=V1,V2,...: a scenario key by its dotted path (filter.random_walk_sigma, "
                   "walk.measurements_per_step, cameras.wide.pixel_sigma, ...) and the values it "
                   "takes; give --set again for a cross product")
      ->required();
  sweep->add_option("--also", options.references,
                    "LABEL=FILE: another scenario run beside the sweep and drawn as a reference "
                    "line (e.g. constant=scenarios/dynamic_constant_velocity.yaml)");
  AddCompareRunOptions(*sweep, options.runs, "strategy and point");
  sweep
      ->add_option("--transport", options.transport,
                   "dds: every service its own process; inproc: threads in one process")
      ->check(CLI::IsMember({"dds", "inproc"}))
      ->capture_default_str();
  sweep->add_option("--out", options.out_dir, "results folder (default results/<scenario>-sweep)");
  sweep->add_flag("--no-figures", options.no_figures, "skip the PNG figures");
  return sweep;
}

int Sweep(const SweepOptions& options, const std::atomic<bool>& interrupted) {
  fs::path out_dir;
  SweepPlan plan;
  try {
    const core::Scenario base = services::LoadScenarioFile(options.settings.scenario_path);
    out_dir = options.out_dir.empty() ? "results/" + base.name + "-sweep" : options.out_dir;
    std::error_code ignored;  // an earlier sweep's points are not mixed with this one's
    fs::remove_all(out_dir / "points", ignored);
    fs::remove_all(out_dir / "references", ignored);
    plan = MakePlan(options, base, out_dir);
  } catch (const std::exception& error) {
    std::cerr << "viewplan sweep: " << error.what() << "\n";
    return 2;
  }
  for (const SweepJob& job : plan.jobs) {
    if (interrupted) break;
    std::cerr << "viewplan sweep: " << job.label << "\n";
    const int code = RunCompare(options, job);
    if (code != 0 && !interrupted) {
      std::cerr << "viewplan sweep: " << job.label << " failed (exit " << code << "; see "
                << job.dir.string() << "/logs/); no summary written\n";
      return 1;
    }
  }
  if (interrupted) {
    std::cerr << "viewplan sweep: interrupted; no summary written\n";
    return 130;
  }
  try {
    const json summary = Summary(options, plan);
    services::WriteFileAtomically((out_dir / "summary.json").string(), summary.dump(2) + "\n");
    services::WriteFileAtomically((out_dir / "sweep.csv").string(), SweepCsv(summary));
  } catch (const std::exception& error) {
    std::cerr << "viewplan sweep: " << error.what() << "\n";
    return 1;
  }
  if (!options.no_figures && RunFiguresScript("viewplan_sweep_figures.py", out_dir.string()) != 0) {
    return 1;
  }
  std::cout << "results: " << fs::absolute(out_dir).string() << "\n";
  return 0;
}

}  // namespace viewplan::cli
