// Scenarios from YAML text, loaded strictly: an unknown key, a wrong type, an out-of-range
// or non-finite value, a duplicate feature id or an inconsistent camera is an error that
// names the source, the key and the value. A key left out takes the default of the
// struct it fills (scenario.hpp), which is the paper's value or a documented assumption.
// The format is documented in scenarios/README.md.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "viewplan/core/scenario.hpp"

namespace viewplan::core {

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses a scenario. `source` names it in error messages (usually the file path).
Scenario ParseScenario(const std::string& yaml_text, const std::string& source);

/// The scenario as YAML, every key of the format written out, which ParseScenario reads
/// back equal to `scenario` (numbers in their shortest exact form; an angle in the degrees
/// that give back its radians, which holds for every angle a file or a --set gave).
/// Comments are not kept.
std::string ScenarioYaml(const Scenario& scenario);

/// Sets the key at `dotted_key` (mapping keys joined by dots, e.g.
/// "filter.random_walk_sigma", "cameras.tele.max_range") of `scenario` to `value`, read as
/// YAML ("0.01", "constant_velocity", "[1, 2, 0.5]") the way a file's value is; the rest is
/// kept. A list ("landmarks", "walk.route") is replaced whole; a camera name the scenario
/// lacks adds a camera. Throws ScenarioError naming `source` and the key when the key is
/// not in the format, a step of its path is not a mapping, or the value does not fit.
void SetScenarioValue(Scenario& scenario, const std::string& dotted_key, const std::string& value,
                      const std::string& source);

/// One key of the format, as scenarios/README.md lists it: "walk.steps",
/// "cameras.<name>.baseline", "walk.route[].steps" (a key of each item of a list).
struct ScenarioKey {
  std::string key;
  std::string default_value;  ///< as a file would write it; "none", "required"
  std::string meaning;
  bool is_mapping = false;  ///< a mapping or a list of them, whose keys follow
};

/// Every key of the format, in the order it is read, with its default (the paper's value
/// or a documented assumption; a camera's key, an added camera's) and its meaning.
std::vector<ScenarioKey> ScenarioKeys();

/// ScenarioKeys as the Markdown table of scenarios/README.md (between its
/// `<!-- scenario-keys -->` marks; a test checks that the two agree).
std::string ScenarioKeysMarkdown();

}  // namespace viewplan::core
