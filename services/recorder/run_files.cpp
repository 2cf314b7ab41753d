#include "run_files.hpp"

#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "viewplan/services/results.hpp"
#include "viewplan/services/setting_options.hpp"
#include "viewplan/services/topics.hpp"

namespace viewplan::services {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/// The objects that get a v_ot column each: S4's moving objects (a tracker each, no one
/// tracked object); none for S1-S3, whose one v_ot is the plan's target's.
std::vector<std::uint32_t> PerObjectVot(const core::Scenario& scenario, core::Strategy strategy) {
  if (core::TraitsOf(strategy).object_filters != core::ObjectFilters::kOnePerObject) return {};
  return core::MovingObjects(scenario);
}

// With the paper's two cameras: ...,wide_pan,wide_tilt,tele_pan,tele_tilt,task,
// wide_observations,tele_observations,planner_updates,wide_task,tele_task.
std::string RunCsvHeader(const core::Scenario& scenario,
                         const std::vector<std::uint32_t>& per_object_v_ot) {
  std::string header =
      "instant,step,foot_change,true_foot_x,true_foot_y,true_foot_theta,est_foot_x,"
      "est_foot_y,est_foot_theta,true_head_x,true_head_y,true_head_z,est_head_x,est_head_y,"
      "est_head_z,head_error,foot_error,object_error,v_sl";
  if (per_object_v_ot.empty()) header += ",v_ot";
  for (const std::uint32_t object : per_object_v_ot) header += ",v_ot_" + std::to_string(object);
  header += ",foot_nees,object_nees";
  const auto per_camera = [&](const char* column) {
    for (const core::StereoCameraConfig& camera : scenario.cameras) {
      header += "," + camera.name + column;
    }
  };
  for (const core::StereoCameraConfig& camera : scenario.cameras) {
    header += "," + camera.name + "_pan," + camera.name + "_tilt";
  }
  header += ",task";
  per_camera("_observations");
  header += ",planner_updates";
  per_camera("_task");
  return header + "\n";
}
constexpr const char* kFeaturesCsvHeader =
    "instant,id,kind,true_x,true_y,true_z,est_x,est_y,est_z\n";

// Round-trip precision: the CSV of a distributed run and of an in-process run are compared
// byte for byte.
std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

const char* TaskName(const std::optional<core::Task>& task) {
  if (!task) return "";
  return *task == core::Task::kSelfLocalization ? "sl" : "ot";
}

/// v_ot's cells: the plan's target's, or each of `per_object_v_ot`'s (empty where no filter
/// holds it).
void WriteVot(std::ostream& csv, const core::InstantRecord& r,
              const std::vector<std::uint32_t>& per_object_v_ot) {
  if (per_object_v_ot.empty()) csv << ',' << Number(r.v_ot);
  for (const std::uint32_t id : per_object_v_ot) {
    csv << ',';
    for (const core::ObjectRecord& object : r.objects) {
      if (object.id == id) csv << Number(object.v_ot);
    }
  }
}

void WriteRunRow(std::ostream& csv, const core::InstantRecord& r,
                 const std::vector<std::uint32_t>& per_object_v_ot) {
  const double before_v_ot[] = {
      r.true_foot.x,      r.true_foot.y,          r.true_foot.theta,    r.estimated_foot.x,
      r.estimated_foot.y, r.estimated_foot.theta, r.true_head.x(),      r.true_head.y(),
      r.true_head.z(),    r.estimated_head.x(),   r.estimated_head.y(), r.estimated_head.z(),
      r.head_error,       r.foot_error,           r.object_error,       r.v_sl};
  csv << r.instant << ',' << r.step << ',' << (r.foot_change ? 1 : 0);
  for (const double value : before_v_ot) csv << ',' << Number(value);
  WriteVot(csv, r, per_object_v_ot);
  csv << ',' << Number(r.foot_nees) << ',' << Number(r.object_nees);
  for (const core::ViewDirection& direction : r.directions) {
    csv << ',' << Number(direction.pan) << ',' << Number(direction.tilt);
  }
  csv << ',' << TaskName(r.task);
  for (const int observations : r.observations) csv << ',' << observations;
  csv << ',' << r.planner_updates;
  for (const core::CameraDuty& duty : r.duties) csv << ',' << core::DutyName(duty);
  csv << '\n';
}

// One row per true feature that has an estimate.
using LastRows = RunFiles::LastRows;

void WriteFeatureRow(std::ostream& csv, int instant, const core::TrueFeature& feature,
                     const core::Vector3d& estimate) {
  csv << instant << ',' << feature.id << ','
      << (feature.kind == core::FeatureKind::kLandmark ? "landmark" : "object");
  for (int axis = 0; axis < 3; ++axis) csv << ',' << Number(feature.position[axis]);
  for (int axis = 0; axis < 3; ++axis) csv << ',' << Number(estimate[axis]);
  csv << '\n';
}

/// By id, the first of each (a static object in two filters: the tracker's comes first);
/// a search per feature would cost O(n^2) an instant on a large map.
std::unordered_map<std::uint32_t, const core::TrueFeature*> ById(
    const std::vector<core::TrueFeature>& features) {
  std::unordered_map<std::uint32_t, const core::TrueFeature*> by_id;
  by_id.reserve(features.size());
  for (const core::TrueFeature& feature : features) by_id.emplace(feature.id, &feature);
  return by_id;
}

/// Every truth feature's row, in the truth's order: those of `estimated` each instant,
/// those of `passive` only where a position differs from their row in `last`.
void WriteFeatureRows(std::ostream& csv, int instant, const std::vector<core::TrueFeature>& truth,
                      const std::vector<core::TrueFeature>& estimated,
                      const std::vector<core::TrueFeature>& passive, LastRows& last) {
  const auto estimated_by_id = ById(estimated);
  const auto passive_by_id = ById(passive);
  for (const core::TrueFeature& feature : truth) {
    if (const auto entry = estimated_by_id.find(feature.id); entry != estimated_by_id.end()) {
      WriteFeatureRow(csv, instant, feature, entry->second->position);
      last.erase(feature.id);  // passive again later: its first row then is written
      continue;
    }
    const auto entry = passive_by_id.find(feature.id);
    if (entry == passive_by_id.end()) continue;
    const std::pair<core::Vector3d, core::Vector3d> row{feature.position, entry->second->position};
    const auto [at, first] = last.emplace(feature.id, row);
    if (!first && at->second == row) continue;  // unchanged since its last row
    at->second = row;
    WriteFeatureRow(csv, instant, feature, row.second);
  }
}

// {"tele": n, "wide": n}: one count per camera, by the camera's name.
json PerCameraJson(const core::Scenario& scenario, const core::PerCamera<std::uint64_t>& counts) {
  json object = json::object();
  for (const core::CameraIndex camera : counts.cameras())
    object[core::CameraName(scenario, camera)] = counts[camera];
  return object;
}

json RangesJson(const InstantRanges& instants) {
  json ranges = json::array();
  for (const auto& [first, last] : instants.ranges()) ranges.push_back({first, last});
  return ranges;
}

json UnmeasuredJson(const core::Scenario& scenario, const UnmeasuredInstants& unmeasured) {
  json without = json::object();
  for (const core::CameraIndex camera : unmeasured.estimated_without.cameras()) {
    without[core::CameraName(scenario, camera)] = RangesJson(unmeasured.estimated_without[camera]);
  }
  return {{"predicted_through", RangesJson(unmeasured.predicted_through)},
          {"estimate_lost", RangesJson(unmeasured.estimate_lost)},
          {"recorder_behind", RangesJson(unmeasured.recorder_behind)},
          {"estimated_without", without}};
}

json LateBidsJson(const std::vector<std::pair<std::string, std::uint64_t>>& late_bids) {
  json object = json::object();
  for (const auto& [task, count] : late_bids) object[task] = count;
  return object;
}

/// Each object's means over the run (core::ObjectMeans), in the order they first came.
json ObjectsJson(const core::RunMeans& means) {
  json objects = json::array();
  for (const core::ObjectMeans& object : means.objects) {
    objects.push_back({{"id", object.id},
                       {"mean_error", object.error},
                       {"mean_nees", object.nees},
                       {"measured_fraction", object.measured_fraction}});
  }
  return objects;
}

json StageJson(const StageTime& time) {
  return {{"median_s", time.median},
          {"p90_s", time.p90},
          {"max_s", time.max},
          {"samples", time.samples}};
}

}  // namespace

std::string RunCsv(const core::Scenario& scenario, core::Strategy strategy,
                   const core::RunResult& result) {
  const std::vector<std::uint32_t> per_object_v_ot = PerObjectVot(scenario, strategy);
  std::ostringstream csv;
  csv << RunCsvHeader(scenario, per_object_v_ot);
  for (const core::InstantRecord& record : result.instants) {
    WriteRunRow(csv, record, per_object_v_ot);
  }
  return csv.str();
}

RunFiles::RunFiles(const std::string& out_dir, const RunSettings& settings)
    : settings_(settings),
      per_object_v_ot_(PerObjectVot(settings.scenario, settings.strategy)),
      base_((fs::path(out_dir) / "runs" / RunName(settings.strategy, settings.seed)).string()) {
  fs::create_directories(fs::path(base_).parent_path());
  Open(csv_, base_ + ".csv", RunCsvHeader(settings.scenario, per_object_v_ot_));
  Open(features_, base_ + "-features.csv", kFeaturesCsvHeader);
}

RunFiles::~RunFiles() {
  if (finished_) return;
  for (Stream* stream : {&csv_, &features_}) {
    stream->file.close();
    std::remove(stream->temporary.c_str());
  }
}

void RunFiles::Open(Stream& stream, const std::string& path, const std::string& header) {
  stream.path = path;
  stream.temporary = path + ".tmp." + std::to_string(getpid());
  stream.file.open(stream.temporary, std::ios::binary | std::ios::trunc);
  stream.file << header;
  if (!stream.file) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
}

void RunFiles::Add(const core::InstantRecord& record, const std::vector<core::TrueFeature>& truth,
                   const std::vector<core::TrueFeature>& estimated,
                   const std::vector<core::TrueFeature>& passive) {
  WriteRunRow(csv_.file, record, per_object_v_ot_);
  WriteFeatureRows(features_.file, record.instant, truth, estimated, passive, passive_rows_);
  totals_.Add(record);
  for (const Stream* stream : {&csv_, &features_}) {
    if (!stream->file) throw std::runtime_error("cannot write " + stream->path);
  }
}

void RunFiles::Close(Stream& stream) {
  stream.file.flush();
  stream.file.close();
  if (!stream.file) throw std::runtime_error("cannot write " + stream.path);
  if (std::rename(stream.temporary.c_str(), stream.path.c_str()) != 0) {
    throw std::runtime_error("cannot rename " + stream.temporary + " to " + stream.path + ": " +
                             std::strerror(errno));
  }
}

void RunFiles::Finish(const RunStatistics& statistics) {
  const core::RunMeans means = totals_.Means();
  const json run = {
      {"scenario", settings_.scenario.name},
      {"scenario_file", settings_.scenario_path},
      {"strategy", core::StrategyName(settings_.strategy)},
      {"seed", settings_.seed},
      {"mode", ModeName(settings_.mode)},
      {"settings", SettingValues(settings_)},  // all of them, as their options take them
      {"instants", totals_.instants()},
      {"mean_head_error", means.head_error},
      {"mean_foot_error", means.foot_error},
      {"mean_object_error", means.object_error},
      {"mean_foot_nees", means.foot_nees},
      {"mean_object_nees", means.object_nees},
      {"objects", ObjectsJson(means)},
      {"deadline_misses", statistics.deadline_misses},
      {"instants_without_measurement",
       PerCameraJson(settings_.scenario, statistics.gaps.without_measurement)},
      {"instants_without_command",
       PerCameraJson(settings_.scenario, statistics.gaps.without_command)},
      {"instants_not_recorded",
       {{"without_estimate", statistics.unmeasured.not_estimated()},
        {"recorder_behind", statistics.unmeasured.recorder_behind.count()}}},
      // by cause, as [first, last] ranges of instants (UnmeasuredInstants)
      {"instants_not_fully_measured", UnmeasuredJson(settings_.scenario, statistics.unmeasured)},
      {"late_bids", LateBidsJson(statistics.late_bids)},
      {"compute",
       {{"planning", StageJson(statistics.planning)},
        {"estimation", StageJson(statistics.estimation)},
        {"measurement", StageJson(statistics.measurement)}}},
  };
  Close(csv_);
  Close(features_);
  finished_ = true;  // the CSVs are in place: nothing for the destructor to remove
  WriteFileAtomically(base_ + ".json", run.dump(2) + "\n");
}

}  // namespace viewplan::services
