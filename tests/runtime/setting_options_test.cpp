// The run settings' one field list, read and written every way it is: command line,
// environment, child-process arguments, and the values for the run's JSON.
#include "viewplan/services/setting_options.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdlib.h>
#include <fstream>

#include <string>
#include <vector>

namespace viewplan::services {
namespace {

using ::testing::HasSubstr;

// Every setting away from its default, with values that do not survive a careless
// conversion (a rate that "%g" rounds, a timeout that truncation would shorten).
RunSettings Unusual() {
  RunSettings settings;
  settings.scenario_path = "/some where/scenario.yaml";
  settings.strategy = core::Strategy::kS1;
  settings.seed = 18446744073709551615u;
  settings.domain = 231;
  settings.mode = Mode::kRealtime;
  settings.rate_hz = 33.333333333333336;
  settings.timeout = std::chrono::milliseconds(290);
  settings.ros_namespace = "/robot_1/heads";
  settings.accept_external_commands = true;
  settings.ros_subscribers = 7;
  settings.timing_dir = "/tmp/timing dir";
  settings.checkpoint_path = "/tmp/estimator.checkpoint";
  settings.ros_images = RosImages::kCompressed;
  settings.image_dump_dir = "/tmp/image dump";
  settings.camera_source = {CameraSource::Kind::kVideo, "/tmp/a dir:with colon"};
  return settings;
}

// Parses `arguments` as a service does; throws CLI::ParseError.
RunSettings Parsed(const std::vector<std::string>& arguments, bool from_environment) {
  RunSettings settings;
  CLI::App app;
  AddSettingOptions(app, settings, AllSettings(), from_environment);
  std::vector<std::string> reversed(arguments.rbegin(), arguments.rend());
  app.parse(reversed);  // CLI11 takes a vector last argument first
  return settings;
}

TEST(SettingOptions, EverySettingIsNamedOnceAndHasAValue) {
  const SettingNames names = AllSettings();
  EXPECT_EQ(names.size(), SettingValues(RunSettings()).size());
  for (const std::string& name : names) {
    EXPECT_EQ(std::count(names.begin(), names.end(), name), 1) << name;
    EXPECT_EQ(SettingValues(RunSettings()).count(name), 1u) << name;
  }
}

TEST(SettingOptions, RoundTripThroughChildProcessArguments) {
  const RunSettings settings = Unusual();
  const RunSettings back = Parsed(SettingArguments(settings, AllSettings()), false);
  EXPECT_EQ(SettingValues(back), SettingValues(settings));
  EXPECT_EQ(back.rate_hz, settings.rate_hz);  // bit for bit
  EXPECT_EQ(back.timeout, settings.timeout);
  // The defaults round-trip too (a false flag and an empty text are left out).
  EXPECT_EQ(SettingValues(Parsed(SettingArguments(RunSettings(), AllSettings()), false)),
            SettingValues(RunSettings()));
}

TEST(SettingOptions, RoundTripThroughTheEnvironmentWhichTheCommandLineOverrides) {
  const RunSettings settings = Unusual();
  std::vector<std::string> names;
  for (const std::string& variable : SettingEnvironment(settings)) {
    const std::string name = variable.substr(0, variable.find('='));
    ASSERT_EQ(setenv(name.c_str(), variable.substr(name.size() + 1).c_str(), 1), 0);
    names.push_back(name);
  }
  EXPECT_EQ(SettingValues(Parsed({}, true)), SettingValues(settings));
  EXPECT_EQ(Parsed({"--seed", "5"}, true).seed, 5u);
  EXPECT_EQ(Parsed({}, false).seed, 1u);  // `viewplan run` reads no environment
  for (const std::string& name : names) unsetenv(name.c_str());
  EXPECT_EQ(SettingValues(Parsed({}, true)), SettingValues(RunSettings()));
}

TEST(SettingOptions, ABadValueIsAUsageErrorNamingItsOption) {
  const auto error_of = [](const std::vector<std::string>& arguments) -> std::string {
    try {
      Parsed(arguments, false);
    } catch (const CLI::ValidationError& error) {
      return error.what();
    }
    return "accepted";
  };
  EXPECT_THAT(error_of({"--seed", "-3"}), HasSubstr("--seed"));
  EXPECT_THAT(error_of({"--seed", "12x"}), HasSubstr("--seed"));
  EXPECT_THAT(error_of({"--rate", "fast"}), HasSubstr("--rate"));
  EXPECT_THAT(error_of({"--strategy", "S5"}), HasSubstr("S5"));
  EXPECT_THAT(error_of({"--mode", "sometimes"}), HasSubstr("sometimes"));
  EXPECT_THAT(error_of({"--timeout", "inf"}), HasSubstr("--timeout"));
  EXPECT_TRUE(Parsed({"--external-commands"}, false).accept_external_commands);  // older name
}

TEST(SettingOptions, ValuesNoOptionTypeCanCheckAreCheckedWithTheScenario) {
  const auto refusal = [](void (*change)(RunSettings&)) -> std::string {
    RunSettings settings;
    change(settings);
    try {
      LoadAndCheckSettings(settings);
    } catch (const std::exception& error) {
      return error.what();
    }
    return "accepted";
  };
  EXPECT_EQ(refusal([](RunSettings&) {}), "accepted");
  EXPECT_THAT(refusal([](RunSettings& s) { s.domain = 233; }), HasSubstr("--domain"));
  EXPECT_THAT(refusal([](RunSettings& s) { s.rate_hz = 0.0; }), HasSubstr("--rate"));
  EXPECT_THAT(refusal([](RunSettings& s) { s.timeout = std::chrono::milliseconds(0); }),
              HasSubstr("--timeout"));
  EXPECT_THAT(refusal([](RunSettings& s) { s.ros_subscribers = 1001; }),
              HasSubstr("--ros-subscribers"));
  EXPECT_THAT(refusal([](RunSettings& s) { s.ros_namespace = "no slash"; }), HasSubstr("no slash"));
  EXPECT_THAT(refusal([](RunSettings& s) { s.scenario_path = "/nonexistent.yaml"; }),
              HasSubstr("/nonexistent.yaml"));
  // S4 (issues 20, 40): lockstep and real time, and no slew limit (each task plans from its
  // own bids).
  EXPECT_EQ(refusal([](RunSettings& s) { s.strategy = core::Strategy::kS4; }), "accepted");
  EXPECT_EQ(refusal([](RunSettings& s) {
              s.strategy = core::Strategy::kS4;
              s.mode = Mode::kRealtime;
            }),
            "accepted");
  static const std::string slewed = ::testing::TempDir() + "/slewed.yaml";  // for a plain lambda
  std::ofstream(slewed) << "name: slewed\nplanner: {max_slew_deg: 30}\n";
  EXPECT_THAT(refusal([](RunSettings& s) {
                s.strategy = core::Strategy::kS4;
                s.scenario_path = slewed;
              }),
              HasSubstr("no slew limit"));
}

}  // namespace
}  // namespace viewplan::services
