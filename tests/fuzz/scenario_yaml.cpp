// A scenario file (the door of `--scenario` and VIEWPLAN_SCENARIO): any bytes parse to a
// scenario or throw ScenarioError naming the file, line and key; never a crash, a hang or
// another exception.
#include <cstddef>
#include <cstdint>
#include <string>

#include "viewplan/core/scenario_yaml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    viewplan::core::ParseScenario(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
  } catch (const viewplan::core::ScenarioError&) {
    // the refusal a bad file gets
  }
  return 0;
}
