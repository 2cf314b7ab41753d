#include "viewplan/services/setting_options.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <type_traits>

#include "viewplan/services/ros_outputs.hpp"
#include "viewplan/services/topics.hpp"
#include "viewplan/transport/faults.hpp"

namespace viewplan::services {

namespace {

// A setting's value as text, and back; each throws std::invalid_argument for bad text.
std::string ToText(const std::string& value) { return value; }
std::string ToText(core::Strategy value) { return core::StrategyName(value); }
std::string ToText(Mode value) { return ModeName(value); }
std::string ToText(Record value) { return RecordName(value); }
std::string ToText(RosImages value) { return RosImagesName(value); }
std::string ToText(const CameraSource& value) { return CameraSourceName(value); }
std::string ToText(transport::RosDistro value) { return transport::RosDistroName(value); }
std::string ToText(bool value) { return value ? "true" : "false"; }
std::string ToText(double value) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value).ptr;  // shortest exact
  return std::string(text, end);
}
std::string ToText(std::chrono::milliseconds value) {
  return ToText(static_cast<double>(value.count()) / 1e3);  // seconds, as the option says
}
template <class Integer, class = std::enable_if_t<std::is_integral_v<Integer>>>
std::string ToText(Integer value) {
  return std::to_string(value);
}

// What --help shows for a value of the type.
const char* TypeName(const std::string&) { return "TEXT"; }
const char* TypeName(core::Strategy) { return "S1|S2|S3|S4"; }
const char* TypeName(Mode) { return "lockstep|realtime"; }
const char* TypeName(Record) { return "mcap|none"; }
const char* TypeName(RosImages) { return "none|raw|compressed"; }
const char* TypeName(const CameraSource&) { return "render|video:PATH|device:PATH"; }
const char* TypeName(transport::RosDistro) { return "humble|iron|jazzy|rolling"; }
const char* TypeName(double) { return "NUMBER"; }
const char* TypeName(std::chrono::milliseconds) { return "SECONDS"; }
template <class Integer, class = std::enable_if_t<std::is_integral_v<Integer>>>
const char* TypeName(Integer) {
  return std::is_signed_v<Integer> ? "INT" : "UINT";
}

void FromText(const std::string& text, std::string& value) { value = text; }
void FromText(const std::string& text, core::Strategy& value) { value = core::ParseStrategy(text); }
void FromText(const std::string& text, Mode& value) { value = ParseMode(text); }
void FromText(const std::string& text, Record& value) { value = ParseRecord(text); }
void FromText(const std::string& text, RosImages& value) { value = ParseRosImages(text); }
void FromText(const std::string& text, CameraSource& value) { value = ParseCameraSource(text); }
void FromText(const std::string& text, transport::RosDistro& value) {
  value = transport::ParseRosDistro(text);
}
template <class Number>
void FromNumberText(const std::string& text, Number& value, const char* what) {
  // from_chars takes no sign or space in front, so "-3" is refused for an unsigned number
  // (std::stoull would wrap it into 18446744073709551613).
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || text.empty()) {
    throw std::invalid_argument(std::string("want ") + what + ", got '" + text + "'");
  }
}
void FromText(const std::string& text, double& value) { FromNumberText(text, value, "a number"); }
void FromText(const std::string& text, std::chrono::milliseconds& value) {
  double seconds = 0.0;
  FromNumberText(text, seconds, "seconds");
  if (!std::isfinite(seconds)) throw std::invalid_argument("want seconds, got '" + text + "'");
  value = std::chrono::milliseconds(std::llround(seconds * 1000.0));
}
template <class Integer, class = std::enable_if_t<std::is_integral_v<Integer>>>
void FromText(const std::string& text, Integer& value) {
  FromNumberText(text, value, std::is_signed_v<Integer> ? "a whole number" : "a number >= 0");
}

// "accept-external-commands,external-commands" -> "accept-external-commands".
std::string Primary(const char* name) {
  const std::string names = name;
  return names.substr(0, names.find(','));
}

// "--accept-external-commands,--external-commands", as CLI11 takes several names.
std::string OptionNames(const char* name) {
  std::string options = std::string("--") + name;
  for (std::size_t comma = options.find(','); comma != std::string::npos;
       comma = options.find(',', comma + 1)) {
    options.insert(comma + 1, "--");
  }
  return options;
}

// The variable a service reads a setting from when its option is not given: VIEWPLAN_<NAME>,
// or for the domain, ROS 2's ROS_DOMAIN_ID when VIEWPLAN_DOMAIN is not set (docs/ros2.md).
std::string EnvironmentNameOf(const std::string& setting) {
  const std::string own = EnvironmentName(setting);
  if (setting == "domain" && std::getenv(own.c_str()) == nullptr) {
    const char* ros = std::getenv("ROS_DOMAIN_ID");
    if (ros != nullptr && *ros != '\0') return "ROS_DOMAIN_ID";
  }
  return own;
}

// The command line RememberCommandLine saw: the process's own, one per process.
std::vector<std::string>& RememberedArguments() {
  static std::vector<std::string> arguments;
  return arguments;
}

// Whether the remembered command line gives `option` ("--seed 3" or "--seed=3").
bool OnCommandLine(const std::string& option) {
  for (const std::string& argument : RememberedArguments()) {
    if (argument == option || argument.rfind(option + "=", 0) == 0) return true;
  }
  return false;
}

bool Wanted(const SettingNames& names, const char* name) {
  return std::find(names.begin(), names.end(), Primary(name)) != names.end();
}

}  // namespace

SettingNames AllSettings() {
  SettingNames names;
  RunSettings().VisitSettings(
      [&](const char* name, const auto&, const char*) { names.push_back(Primary(name)); });
  return names;
}

SettingNames RunCommandSettings() {
  SettingNames names = AllSettings();
  for (const char* own : {"domain", "timing-dir", "checkpoint"}) {
    names.erase(std::remove(names.begin(), names.end(), own), names.end());
  }
  return names;
}

SettingNames CompareCommandSettings() {
  return {"scenario", "mode", "rate", "timeout", "ros-namespace", "record"};
}

void RememberCommandLine(int argc, const char* const* argv) {
  RememberedArguments().assign(argv, argv + argc);
}

std::string SourceOf(const std::string& setting) {
  const std::string option = "--" + setting;
  const std::string variable = EnvironmentNameOf(setting);
  const char* value = std::getenv(variable.c_str());
  if (OnCommandLine(option) || value == nullptr || *value == '\0') return option;
  return variable;
}

std::string EnvironmentName(const std::string& setting) {
  std::string name = "VIEWPLAN_";
  for (const char c : setting) {
    name += c == '-' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  return name;
}

void AddSettingOptions(CLI::App& app, RunSettings& settings, const SettingNames& names,
                       bool from_environment) {
  settings.VisitSettings([&](const char* name, auto& member, const char* help) {
    if (!Wanted(names, name)) return;
    using Member = std::decay_t<decltype(member)>;
    const std::string setting = Primary(name);
    CLI::Option* added = nullptr;
    if constexpr (std::is_same_v<Member, bool>) {
      added = app.add_flag_function(
          OptionNames(name), [&member](std::int64_t count) { member = count > 0; }, help);
    } else {
      added = app.add_option_function<std::string>(
          OptionNames(name),
          [&member, setting](const std::string& text) {
            try {
              FromText(text, member);
            } catch (const std::invalid_argument& error) {
              throw CLI::ValidationError(SourceOf(setting), error.what());
            }
          },
          help);
      added->type_name(TypeName(member))->default_str(ToText(member));
    }
    if (from_environment) added->envname(EnvironmentNameOf(Primary(name)));
  });
}

std::vector<std::string> SettingArguments(const RunSettings& settings, const SettingNames& names) {
  std::vector<std::string> arguments;
  settings.VisitSettings([&](const char* name, const auto& member, const char*) {
    if (!Wanted(names, name)) return;
    using Member = std::decay_t<decltype(member)>;
    if constexpr (std::is_same_v<Member, bool>) {
      if (member) arguments.push_back("--" + Primary(name));
    } else {
      const std::string text = ToText(member);
      if (text.empty()) return;
      arguments.push_back("--" + Primary(name));
      arguments.push_back(text);
    }
  });
  return arguments;
}

std::vector<std::string> SettingEnvironment(const RunSettings& settings) {
  std::vector<std::string> variables;
  for (const auto& [name, value] : SettingValues(settings)) {
    variables.push_back(EnvironmentName(name) + "=" + value);
  }
  return variables;
}

std::map<std::string, std::string> SettingValues(const RunSettings& settings) {
  std::map<std::string, std::string> values;
  settings.VisitSettings([&](const char* name, const auto& member, const char*) {
    values[Primary(name)] = ToText(member);
  });
  return values;
}

void LoadAndCheckSettings(RunSettings& settings) {
  const auto refuse = [](const std::string& setting, const std::string& why) {
    throw std::invalid_argument(SourceOf(setting) + ": " + why);
  };
  if (settings.domain > 232) refuse("domain", "want 0-232, got " + ToText(settings.domain));
  if (!(settings.rate_hz > 0.0))
    refuse("rate", "want a number above 0, got " + ToText(settings.rate_hz));
  if (settings.timeout.count() <= 0)
    refuse("timeout", "want seconds above 0, got " + ToText(settings.timeout));
  if (settings.ros_subscribers < 0 || settings.ros_subscribers > 1000) {
    refuse("ros-subscribers", "want 0-1000, got " + ToText(settings.ros_subscribers));
  }
  ros::CheckNamespace(settings.ros_namespace);
  try {
    transport::ParseFaultSpec(settings.faults);
  } catch (const std::invalid_argument& error) {
    refuse("faults", error.what());
  }
  settings.scenario = LoadScenarioFile(settings.scenario_path);
  if (const auto refusal = core::StrategyRefusal(settings.scenario, settings.strategy)) {
    refuse("strategy", *refusal);
  }
  if (settings.calibration_dir.empty()) return;
  for (const core::StereoCameraConfig& camera : settings.scenario.cameras) {
    if (camera.model != core::CameraModel::kImage) continue;
    try {
      LoadCalibration(settings.calibration_dir, camera.name);
    } catch (const core::CalibrationError& error) {
      refuse("calibration", error.what());
    }
  }
}

}  // namespace viewplan::services
