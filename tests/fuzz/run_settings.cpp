// A service's settings (the door of every service's command line and of a container's
// VIEWPLAN_* environment, docs/deploy.md): the input is NUL-separated words; a word
// "VIEWPLAN_<NAME>=value" or "ROS_DOMAIN_ID=value" is set in the environment for the
// parse, every other word is an argument. They are parsed as a service parses them
// (services::AddSettingOptions with the environment behind the options, then
// LoadAndCheckSettings, on the paper's scenario file whatever --scenario said: a scenario
// file is its own door): a bad value is CLI11's ParseError or std::invalid_argument, never
// a crash, a hang or another exception.
#include <CLI/CLI.hpp>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "viewplan/services/setting_options.hpp"

namespace services = viewplan::services;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> words(1);
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == 0) {
      words.emplace_back();
    } else {
      words.back() += static_cast<char>(data[i]);
    }
  }
  std::vector<std::string> arguments = {"fuzz"}, set_variables;
  for (const std::string& word : words) {
    const auto equals = word.find('=');
    const std::string name = word.substr(0, equals);
    if (equals != std::string::npos &&
        (name.rfind("VIEWPLAN_", 0) == 0 || name == "ROS_DOMAIN_ID")) {
      setenv(name.c_str(), word.substr(equals + 1).c_str(), 1);
      set_variables.push_back(name);
    } else {
      arguments.push_back(word);
    }
  }
  std::vector<const char*> argv;
  for (const std::string& argument : arguments) argv.push_back(argument.c_str());
  services::RunSettings settings;
  CLI::App app{"fuzz"};
  services::AddSettingOptions(app, settings, services::AllSettings(), /*from_environment=*/true);
  try {
    services::RememberCommandLine(static_cast<int>(argv.size()), argv.data());
    app.parse(static_cast<int>(argv.size()), argv.data());
    settings.scenario_path = services::kDefaultScenarioPath;
    services::LoadAndCheckSettings(settings);
  } catch (const CLI::ParseError&) {
  } catch (const std::invalid_argument&) {
  }
  for (const std::string& name : set_variables) unsetenv(name.c_str());
  return 0;
}
