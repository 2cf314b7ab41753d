// What `viewplan sweep` runs: scenario keys and the values each takes, their cross
// product, and the scenario file of each point. Pure: no files (sweep.hpp runs it).
#pragma once

#include <string>
#include <vector>

#include "viewplan/core/scenario.hpp"

namespace viewplan::cli {

/// One swept scenario key, by its dotted path, and the values it takes (YAML text each).
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};

/// "filter.random_walk_sigma=0,0.001,0.01" -> {key, {"0", "0.001", "0.01"}}. Commas inside
/// brackets belong to the value ("walk.start_foot=[0, 0.9, 0],[0, 1.2, 0]"). Throws
/// std::invalid_argument naming the text when it has no '=', no key or an empty value.
SweepAxis ParseSweepAxis(const std::string& text);

/// One value per axis, in the axes' order.
using SweepPoint = std::vector<std::string>;

/// Every combination of the axes' values, the first axis varying slowest. Throws
/// std::invalid_argument when a key is swept twice.
std::vector<SweepPoint> CrossProduct(const std::vector<SweepAxis>& axes);

/// "filter.random_walk_sigma=0.001, walk.measurements_per_step=6": a point, for people.
std::string Describe(const std::vector<SweepAxis>& axes, const SweepPoint& point);

/// The scenario file of `point`: `base` (read from `source`) with every axis's key set to
/// its value (core::SetScenarioValue: the fields are set, strictly, so that a key the
/// format does not know or a value that does not fit it is a core::ScenarioError naming
/// `source`, the key and the value), written out whole (core::ScenarioYaml).
std::string PointScenario(core::Scenario base, const std::string& source,
                          const std::vector<SweepAxis>& axes, const SweepPoint& point);

}  // namespace viewplan::cli
