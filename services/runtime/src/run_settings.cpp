#include "viewplan/services/run_settings.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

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

std::chrono::nanoseconds StaleAfter(const RunSettings& settings) {
  return std::chrono::nanoseconds(static_cast<std::int64_t>(3e9 / settings.rate_hz)) +
         std::chrono::milliseconds(20);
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
  const std::string video = "video:";
  if (text.rfind(video, 0) == 0 && text.size() > video.size()) {
    return {CameraSource::Kind::kVideo, text.substr(video.size())};
  }
  if (text.rfind("device:", 0) == 0) {
    throw std::invalid_argument("camera source '" + text +
                                "': devices are not supported yet (render or video:DIR)");
  }
  throw std::invalid_argument("unknown camera source '" + text + "' (render or video:DIR)");
}

std::string CameraSourceName(const CameraSource& source) {
  return source.kind == CameraSource::Kind::kRender ? "render" : "video:" + source.path;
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
