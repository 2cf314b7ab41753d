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

}  // namespace viewplan::core
