#include "sweep_plan.hpp"

#include <set>
#include <stdexcept>

#include "viewplan/core/scenario_yaml.hpp"

namespace viewplan::cli {

namespace {

/// Splits at the commas that are not inside [...] or {...}.
std::vector<std::string> SplitTopLevel(const std::string& text) {
  std::vector<std::string> parts(1);
  int depth = 0;
  for (const char c : text) {
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') --depth;
    if (c == ',' && depth == 0) {
      parts.emplace_back();
    } else {
      parts.back() += c;
    }
  }
  return parts;
}

std::string Trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

}  // namespace

SweepAxis ParseSweepAxis(const std::string& text) {
  const auto equals = text.find('=');
  if (equals == std::string::npos) {
    throw std::invalid_argument("--set wants KEY=V1,V2,..., got '" + text + "'");
  }
  SweepAxis axis{Trimmed(text.substr(0, equals)), {}};
  if (axis.key.empty()) throw std::invalid_argument("--set '" + text + "' has no key");
  for (const std::string& value : SplitTopLevel(text.substr(equals + 1))) {
    axis.values.push_back(Trimmed(value));
    if (axis.values.back().empty()) {
      throw std::invalid_argument("--set '" + text + "' has an empty value");
    }
  }
  return axis;
}

std::vector<SweepPoint> CrossProduct(const std::vector<SweepAxis>& axes) {
  std::set<std::string> keys;
  for (const SweepAxis& axis : axes) {
    if (!keys.insert(axis.key).second) {
      throw std::invalid_argument("--set " + axis.key + " is given twice");
    }
  }
  std::vector<SweepPoint> points = {{}};
  for (const SweepAxis& axis : axes) {
    std::vector<SweepPoint> longer;
    for (const SweepPoint& point : points) {
      for (const std::string& value : axis.values) {
        longer.push_back(point);
        longer.back().push_back(value);
      }
    }
    points = std::move(longer);
  }
  return points;
}

std::string Describe(const std::vector<SweepAxis>& axes, const SweepPoint& point) {
  std::string text;
  for (std::size_t i = 0; i < axes.size(); ++i) {
    text += (i ? ", " : "") + axes[i].key + "=" + point[i];
  }
  return text;
}

std::string PointScenario(core::Scenario scenario, const std::string& source,
                          const std::vector<SweepAxis>& axes, const SweepPoint& point) {
  const std::string described = source + " with " + Describe(axes, point);
  for (std::size_t i = 0; i < axes.size(); ++i) {
    core::SetScenarioValue(scenario, axes[i].key, point[i], described);
  }
  std::string text = core::ScenarioYaml(scenario);
  // The runs read the point's file: it must hold the very scenario that was set.
  if (!(core::ParseScenario(text, described) == scenario)) {
    throw std::logic_error("the scenario of " + described + " did not read back equal");
  }
  return text;
}

}  // namespace viewplan::cli
