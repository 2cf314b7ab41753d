#include "viewplan/services/run_settings.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "viewplan/core/scenario_yaml.hpp"

namespace viewplan::services {

std::string ReadScenarioText(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error("cannot read scenario file " + path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

core::Scenario LoadScenarioFile(const std::string& path) {
  return core::ParseScenario(ReadScenarioText(path), path);
}

std::string CalibrationPath(const std::string& dir, const std::string& camera, bool left) {
  return dir + "/" + core::CalibrationFileName(camera, left);
}

core::StereoCalibration LoadCalibration(const std::string& dir, const std::string& camera) {
  const std::array<std::string, 2> paths = {CalibrationPath(dir, camera, true),
                                            CalibrationPath(dir, camera, false)};
  std::array<core::EyeCalibration, 2> eyes;
  for (int eye = 0; eye < 2; ++eye) {
    std::ifstream file(paths[eye]);
    if (!file) throw core::CalibrationError("cannot read calibration file " + paths[eye]);
    std::ostringstream text;
    text << file.rdbuf();
    eyes[eye] = core::ParseEyeCalibration(text.str(), paths[eye]);
  }
  return core::MakeStereoCalibration(eyes[0], eyes[1], paths);
}

std::chrono::nanoseconds StaleAfter(const RunSettings& settings) {
  return std::chrono::nanoseconds(static_cast<std::int64_t>(3e9 / settings.rate_hz)) +
         std::chrono::milliseconds(20);
}

std::string RunIdentity(const RunSettings& settings) {
  return std::string(core::StrategyName(settings.strategy)) + " " + std::to_string(settings.seed) +
         " " + settings.scenario.name;
}

std::string CheckpointHeader(const std::string& magic, const RunSettings& settings) {
  return magic + "\n" + RunIdentity(settings) + "\n";
}

void ReadCheckpointHeader(std::istream& in, const std::string& magic, const RunSettings& settings) {
  std::string kind, run;
  std::getline(in, kind);
  std::getline(in, run);
  if (kind != magic) throw std::runtime_error("not a " + magic + " file");
  if (run != RunIdentity(settings)) {
    throw std::runtime_error("of the run '" + run + "', not '" + RunIdentity(settings) + "'");
  }
}

std::string ServiceFileStem(const std::string& service) {
  std::string stem = service;
  for (char& c : stem) {
    if (c == '/') c = '-';
  }
  return stem;
}

std::string RosNodeNameOf(const std::string& service) {
  std::string name = service;
  std::replace(name.begin(), name.end(), '/', '_');
  return name;
}

std::string TimingPath(const RunSettings& settings, const std::string& service) {
  if (settings.timing_dir.empty()) return "";
  return settings.timing_dir + "/" + ServiceFileStem(service) + ".csv";
}

Mode ParseMode(const std::string& name) {
  if (name == "lockstep") return Mode::kLockstep;
  if (name == "realtime") return Mode::kRealtime;
  throw std::invalid_argument("unknown mode '" + name + "' (lockstep or realtime)");
}

const char* ModeName(Mode mode) { return mode == Mode::kLockstep ? "lockstep" : "realtime"; }

Record ParseRecord(const std::string& name) {
  if (name == "mcap") return Record::kMcap;
  if (name == "none") return Record::kNone;
  throw std::invalid_argument("unknown recording '" + name + "' (mcap or none)");
}

const char* RecordName(Record record) { return record == Record::kMcap ? "mcap" : "none"; }

RosImages ParseRosImages(const std::string& name) {
  if (name == "none") return RosImages::kNone;
  if (name == "raw") return RosImages::kRaw;
  if (name == "compressed") return RosImages::kCompressed;
  throw std::invalid_argument("unknown ROS images '" + name + "' (none, raw or compressed)");
}

CameraSource ParseCameraSource(const std::string& text) {
  if (text == "render") return {};
  for (const auto& [prefix, kind] :
       {std::pair{std::string("video:"), CameraSource::Kind::kVideo},
        std::pair{std::string("device:"), CameraSource::Kind::kDevice}}) {
    if (text.rfind(prefix, 0) == 0 && text.size() > prefix.size()) {
      return {kind, text.substr(prefix.size())};
    }
  }
  throw std::invalid_argument("unknown camera source '" + text +
                              "' (render, video:DIR, video:FILE or device:PATH)");
}

std::string CameraSourceName(const CameraSource& source) {
  switch (source.kind) {
    case CameraSource::Kind::kVideo:
      return "video:" + source.path;
    case CameraSource::Kind::kDevice:
      return "device:" + source.path;
    case CameraSource::Kind::kRender:
      break;
  }
  return "render";
}

const char* RosImagesName(RosImages images) {
  switch (images) {
    case RosImages::kRaw:
      return "raw";
    case RosImages::kCompressed:
      return "compressed";
    case RosImages::kNone:
      break;
  }
  return "none";
}

}  // namespace viewplan::services
