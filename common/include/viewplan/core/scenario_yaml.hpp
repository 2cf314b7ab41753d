// Scenarios from YAML text, loaded strictly: an unknown key, a wrong type, an out-of-range
// or non-finite value, a duplicate feature id or an inconsistent camera is an error that
// names the source, the key and the value. A key left out takes the default of the
// struct it fills (scenario.hpp), which is the paper's value or a documented assumption.
// The format is documented in scenarios/README.md.
#pragma once

#include <stdexcept>
#include <string>

#include "viewplan/core/scenario.hpp"

namespace viewplan::core {

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses a scenario. `source` names it in error messages (usually the file path).
Scenario ParseScenario(const std::string& yaml_text, const std::string& source);

/// `yaml_text` with the value at `dotted_key` (mapping keys joined by dots, e.g.
/// "filter.random_walk_sigma") set to `value`, read as YAML ("0.01", "constant_velocity",
/// "[1, 2, 0.5]"); maps on the way are created if missing. Throws ScenarioError naming the
/// key when a step of the path is not a mapping or the value is not YAML. Whether the key
/// exists in the format, and the value fits it, is for ParseScenario to say afterwards.
/// Comments are not kept.
std::string WithValue(const std::string& yaml_text, const std::string& dotted_key,
                      const std::string& value, const std::string& source);

}  // namespace viewplan::core
