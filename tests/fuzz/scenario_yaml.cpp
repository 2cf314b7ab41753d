// A scenario file (the door of `--scenario` and VIEWPLAN_SCENARIO): any bytes parse to a
// scenario or throw ScenarioError naming the file, line and key; never a crash, a hang or
// another exception. A scenario that parses, written out (ScenarioYaml, what a sweep's
// points run), reads back equal: anything else aborts.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "viewplan/core/scenario_yaml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace core = viewplan::core;
  core::Scenario scenario;
  try {
    scenario = core::ParseScenario(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
  } catch (const core::ScenarioError&) {
    return 0;  // the refusal a bad file gets
  }
  if (!(core::ParseScenario(core::ScenarioYaml(scenario), "written") == scenario)) std::abort();
  return 0;
}
