#include "viewplan/services/results.hpp"

#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "viewplan/core/evaluation.hpp"
#include "viewplan/services/stage_times.hpp"

namespace viewplan::services {

namespace fs = std::filesystem;
using nlohmann::json;

void WriteFileAtomically(const std::string& path, const std::string& content) {
  const fs::path target(path);
  if (target.has_parent_path()) fs::create_directories(target.parent_path());
  const std::string temporary = path + ".tmp." + std::to_string(getpid());
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    file << content;
    file.flush();
    if (!file) {
      std::remove(temporary.c_str());
      throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot rename " + temporary + " to " + path + ": " + reason);
  }
}

std::string RunName(core::Strategy strategy, std::uint64_t seed) {
  return std::string(core::StrategyName(strategy)) + "-seed" + std::to_string(seed);
}

namespace {

struct PaperRow {
  double robot, object;
};

// The paper's Table values (§4.2), mean absolute errors [m].
const std::map<std::string, std::map<std::string, PaperRow>>& PaperNumbers() {
  static const std::map<std::string, std::map<std::string, PaperRow>> kNumbers = {
      {"paper_dynamic",
       {{"S1", {0.3119, 0.1295}}, {"S2", {0.6841, 0.2300}}, {"S3", {0.0623, 0.0976}}}},
      {"paper_static",
       {{"S1", {0.0384, 0.0229}}, {"S2", {0.030, 0.0250}}, {"S3", {0.0285, 0.0214}}}},
  };
  return kNumbers;
}

json StatisticJson(const std::vector<double>& values) {
  const core::Statistic statistic = core::Summarize(values);
  // One run has no spread: its interval is unknown (null), not zero.
  return {{"mean", statistic.mean},
          {"ci95", values.size() > 1 ? json(statistic.ci95) : json(nullptr)}};
}

std::string Format(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

// A StatisticJson as a table cell: "mean ± ci95", or "mean (1 run)" without an interval.
std::string StatisticCell(const json& statistic, const char* format) {
  const json& interval = statistic.at("ci95");
  return Format(format, statistic.at("mean")) +
         (interval.is_null() ? std::string(" (1 run)")
                             : " ± " + Format(format, interval.get<double>()));
}

// Every runs/*.json of `runs`, all of one scenario.
std::vector<json> ReadRuns(const fs::path& runs) {
  std::vector<json> all;
  if (fs::is_directory(runs)) {
    for (const auto& entry : fs::directory_iterator(runs)) {
      if (entry.path().extension() != ".json") continue;
      std::ifstream file(entry.path());
      all.push_back(json::parse(file));
    }
  }
  if (all.empty()) throw std::runtime_error("no finished run in " + runs.string());
  const std::string scenario = all.front().at("scenario");
  for (const json& run : all) {
    if (run.at("scenario") != scenario) {
      throw std::runtime_error("runs of two scenarios in " + runs.string() + ": " + scenario +
                               " and " + run.at("scenario").get<std::string>());
    }
  }
  return all;
}

// Each object's entry of a strategy's summary, from its runs' "objects" (older runs' files
// have none): its error and NEES over the runs in which a camera measured it at least once,
// with how many those were, and its measured fraction over every run. An object no camera
// ever measured in any run is reported as such ("error": null): its error is its prior's
// drift, not an estimate (issue 39).
json ObjectSummaries(const std::vector<json>& runs) {
  struct Values {
    std::vector<double> error, nees, measured_fraction;
  };
  std::map<std::uint32_t, Values> by_id;
  for (const json& run : runs) {
    const auto objects = run.find("objects");
    if (objects == run.end()) continue;
    for (const json& object : *objects) {
      Values& values = by_id[object.at("id").get<std::uint32_t>()];
      const double fraction = object.at("measured_fraction");
      values.measured_fraction.push_back(fraction);
      if (fraction == 0.0) continue;  // never measured in this run: left out of its error
      values.error.push_back(object.at("mean_error"));
      values.nees.push_back(object.at("mean_nees"));
    }
  }
  json summaries = json::object();
  for (const auto& [id, values] : by_id) {
    const bool measured = !values.error.empty();
    summaries[std::to_string(id)] = {
        {"runs_measured", values.error.size()},
        {"error", measured ? StatisticJson(values.error) : json(nullptr)},
        {"nees", measured ? StatisticJson(values.nees) : json(nullptr)},
        {"measured_fraction", StatisticJson(values.measured_fraction)},
    };
  }
  return summaries;
}

// The instants of `ranges` ([first, last] pairs, a run's instants_not_fully_measured).
std::uint64_t CountOf(const json& ranges) {
  std::uint64_t count = 0;
  for (const json& range : ranges) {
    count += range.at(1).get<std::uint64_t>() - range.at(0).get<std::uint64_t>() + 1;
  }
  return count;
}

// The runs' instants not fully measured, counted by cause (services/recorder/run_files.hpp's
// UnmeasuredInstants); runs' files older than it have none.
json UnmeasuredCounts(const std::vector<json>& list) {
  json counts = {{"predicted_through", 0},
                 {"estimate_lost", 0},
                 {"recorder_behind", 0},
                 {"estimated_without", json::object()}};
  for (const json& run : list) {
    const auto unmeasured = run.find("instants_not_fully_measured");
    if (unmeasured == run.end()) continue;
    for (const char* cause : {"predicted_through", "estimate_lost", "recorder_behind"}) {
      counts[cause] = counts[cause].get<std::uint64_t>() + CountOf(unmeasured->at(cause));
    }
    for (const auto& [camera, ranges] : unmeasured->at("estimated_without").items()) {
      json& without = counts["estimated_without"][camera];
      without = (without.is_null() ? 0 : without.get<std::uint64_t>()) + CountOf(ranges);
    }
  }
  return counts;
}

// S4's late bids (a run's late_bids), summed per task over the runs.
json LateBidCounts(const std::vector<json>& list) {
  json counts = json::object();
  for (const json& run : list) {
    const auto late = run.find("late_bids");
    if (late == run.end()) continue;
    for (const auto& [task, count] : late->items()) {
      json& sum = counts[task];
      sum = (sum.is_null() ? 0 : sum.get<std::uint64_t>()) + count.get<std::uint64_t>();
    }
  }
  return counts;
}

// One strategy's entry of summary.json, from its runs.
json StrategySummary(std::vector<json> list) {
  std::sort(list.begin(), list.end(),
            [](const json& a, const json& b) { return a.at("seed") < b.at("seed"); });
  std::vector<double> head, foot, object, foot_nees, object_nees, planning, estimation;
  std::vector<std::uint64_t> seeds;
  std::uint64_t misses = 0, not_recorded = 0;
  for (const json& run : list) {
    // Real time: instants skipped (services/recorder/run_files.hpp's UnmeasuredInstants); absent in
    // older runs' files.
    if (const auto skipped = run.find("instants_not_recorded"); skipped != run.end()) {
      for (const json& count : *skipped) not_recorded += count.get<std::uint64_t>();
    }
    head.push_back(run.at("mean_head_error"));
    foot.push_back(run.at("mean_foot_error"));
    object.push_back(run.at("mean_object_error"));
    foot_nees.push_back(run.at("mean_foot_nees"));
    object_nees.push_back(run.at("mean_object_nees"));
    planning.push_back(run.at("compute").at("planning").at("median_s"));
    estimation.push_back(run.at("compute").at("estimation").at("median_s"));
    seeds.push_back(run.at("seed"));
    misses += run.at("deadline_misses").get<std::uint64_t>();
  }
  return {
      {"runs", list.size()},
      {"seeds", seeds},
      {"robot_head_error", StatisticJson(head)},
      {"robot_foot_error", StatisticJson(foot)},
      {"object_error", StatisticJson(object)},
      {"foot_nees", StatisticJson(foot_nees)},
      {"object_nees", StatisticJson(object_nees)},
      {"deadline_misses", misses},
      {"instants_not_recorded", not_recorded},
      {"instants_not_fully_measured", UnmeasuredCounts(list)},
      {"late_bids", LateBidCounts(list)},
      {"compute_median_s",
       {{"planning", Describe(planning).median}, {"estimation", Describe(estimation).median}}},
      {"objects", ObjectSummaries(list)},
  };
}

// report.md's second table: a row per strategy and object.
std::string ObjectTable(const json& summary) {
  std::ostringstream table;
  table << "| strategy | object | runs measuring it | error [m] | NEES (3 dof) | instants "
           "measured |\n|---|---|---|---|---|---|\n";
  for (const auto& [strategy, entry] : summary.at("strategies").items()) {
    for (const auto& [id, object] : entry.at("objects").items()) {
      const auto cell = [&object](const char* key, const char* format) {
        const json& value = object.at(key);
        return value.is_null() ? std::string("never measured") : StatisticCell(value, format);
      };
      table << "| " << strategy << " | " << id << " | " << object.at("runs_measured").get<int>()
            << " of " << entry.at("runs").get<int>() << " | " << cell("error", "%.4f") << " | "
            << cell("nees", "%.2f") << " | "
            << Format("%.1f %%", 100.0 * object.at("measured_fraction").at("mean").get<double>())
            << " |\n";
    }
  }
  return table.str();
}

// report.md's table: a row per strategy, with the paper's numbers for its scenarios.
std::string SummaryTable(const json& summary) {
  const auto paper = PaperNumbers().find(summary.at("scenario").get<std::string>());
  const bool has_paper = paper != PaperNumbers().end();
  std::ostringstream table;
  table << "| strategy | runs | robot head error [m] | object error [m] | foot NEES (2 dof) | "
           "deadline misses |"
        << (has_paper ? " paper: robot / object [m] |" : "") << "\n"
        << "|---|---|---|---|---|---|" << (has_paper ? "---|" : "") << "\n";
  for (const auto& [strategy, entry] : summary.at("strategies").items()) {
    const auto cell = [&entry](const char* key) { return StatisticCell(entry.at(key), "%.4f"); };
    table << "| " << strategy << " | " << entry.at("runs").get<int>() << " | "
          << cell("robot_head_error") << " | " << cell("object_error") << " | "
          << Format("%.2f", entry.at("foot_nees").at("mean")) << " | "
          << entry.at("deadline_misses").get<std::uint64_t>() << " |";
    if (has_paper) {
      const auto row = paper->second.find(strategy);
      if (row != paper->second.end()) {
        table << ' ' << Format("%.4f", row->second.robot) << " / "
              << Format("%.4f", row->second.object) << " |";
      } else {
        table << " |";
      }
    }
    table << "\n";
  }
  return table.str();
}

// Whether any strategy of `summary` has an object (runs' files older than per-object
// errors, and scenarios without objects, have none).
bool HasObjects(const json& summary) {
  for (const auto& [strategy, entry] : summary.at("strategies").items()) {
    if (!entry.at("objects").empty()) return true;
  }
  return false;
}

std::string ReportText(const json& summary, const std::string& table) {
  const std::string scenario = summary.at("scenario");
  std::ostringstream report;
  report << "# viewplan results: " << scenario << "\n\n"
         << "Scenario file `" << summary.at("scenario_file").get<std::string>() << "`, mode "
         << summary.at("mode").get<std::string>()
         << ". Errors are each run's mean over its instants, then the mean over runs ± the 95 % "
            "confidence interval of that mean (Student t).\n\n"
         << table << "\n";
  if (HasObjects(summary)) {
    report << "Per object: its error and NEES are the mean over the runs in which a camera "
              "measured it at least once (of each run's instants that a filter held it), ± "
              "the 95 % interval; an object no camera measured in any run is left out as "
              "never measured. Instants measured: the share of each run's instants at which "
              "a camera measured it, mean over all runs.\n\n"
           << ObjectTable(summary) << "\n";
  }
  if (PaperNumbers().count(scenario) > 0) {
    report << "The paper's walking error comes from a real robot, ours from Gaussian step noise, "
              "so only the ordering and the size of the gaps can be compared; docs/results.md "
              "explains what the model reproduces and what it does not (in particular how the "
              "dynamic gap depends on the filters' object model).\n\n";
  }
  report << "Figures: `figures/` (top view, errors and covariances over instants, view "
            "directions, compute). Per-run data: `runs/`.\n";
  return report.str();
}

}  // namespace

std::string WriteSummary(const std::string& out_dir) {
  const std::vector<json> all = ReadRuns(fs::path(out_dir) / "runs");
  std::map<std::string, std::vector<json>> by_strategy;
  for (const json& run : all) by_strategy[run.at("strategy")].push_back(run);
  json summary = {{"scenario", all.front().at("scenario")},
                  {"scenario_file", all.front().at("scenario_file")},
                  {"mode", all.front().at("mode")},
                  {"strategies", json::object()}};
  for (const auto& [strategy, list] : by_strategy) {
    summary["strategies"][strategy] = StrategySummary(list);
  }
  WriteFileAtomically((fs::path(out_dir) / "summary.json").string(), summary.dump(2) + "\n");
  std::string table = SummaryTable(summary);
  for (const auto& [strategy, entry] : summary.at("strategies").items()) {
    if (const auto skipped = entry.at("instants_not_recorded").get<std::uint64_t>()) {
      table += strategy + ": " + std::to_string(skipped) +
               " instant(s) not recorded, a service having fallen behind (its means are of the "
               "others; runs/*.json's instants_not_recorded)\n";
    }
  }
  WriteFileAtomically((fs::path(out_dir) / "report.md").string(), ReportText(summary, table));
  return table;
}

}  // namespace viewplan::services
