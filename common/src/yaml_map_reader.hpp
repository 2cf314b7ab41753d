// A strict reader of one YAML mapping, for the project's YAML files (scenarios, camera
// calibrations): every key is read through it, so the keys left over are reported as
// unknown, and every error names the file, the line and the dotted key. `Error` is the
// exception the file's parser throws (ScenarioError, CalibrationError). Private to core:
// yaml-cpp is not part of its interface.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "viewplan/core/geometry.hpp"

namespace viewplan::core {

/// Reads one YAML mapping, remembering which keys were read so that the rest can be
/// reported as unknown.
template <class Error>
class YamlMapReader {
 public:
  YamlMapReader(const YAML::Node& node, std::string path, const std::string& source)
      : node_(node), path_(std::move(path)), source_(source) {
    if (!node_.IsMap()) Fail(path_.empty() ? "the document" : path_, node_, "must be a mapping");
    // YAML allows a list or a mapping as a key ("? - a"); a key here is a name (found by
    // scripts/fuzz.sh: Keys() and RejectUnknownKeys() threw yaml-cpp's bad conversion).
    for (const auto& entry : node_) {
      if (!entry.first.IsScalar()) {
        Fail(path_.empty() ? "the document" : path_, entry.first,
             "has a key that is a list or a mapping, not a name");
      }
    }
  }

  bool Has(const std::string& key) {
    allowed_.insert(key);
    return static_cast<bool>(node_[key]);
  }

  YAML::Node Child(const std::string& key) {
    allowed_.insert(key);
    return node_[key];
  }

  /// The value at `key`; throws if there is none.
  YAML::Node Require(const std::string& key) {
    if (!Has(key)) Fail(Path(key), node_, "is missing (required)");
    return Child(key);
  }

  std::string Path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }

  double Number(const std::string& key, double fallback, double min, double max,
                bool min_inclusive = true) {
    if (!Has(key)) return fallback;
    return NumberAt(Child(key), Path(key), min, max, min_inclusive);
  }

  int Integer(const std::string& key, int fallback, int min, int max) {
    if (!Has(key)) return fallback;
    const YAML::Node value = Child(key);
    const double number = NumberAt(value, Path(key), min, max, true);
    if (number != std::floor(number)) Fail(Path(key), value, "must be a whole number");
    return static_cast<int>(number);
  }

  std::string Choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& choices) {
    if (!Has(key)) return fallback;
    const YAML::Node value = Child(key);
    if (!value.IsScalar()) Fail(Path(key), value, "must be one of " + Join(choices));
    const std::string text = value.Scalar();
    for (const std::string& choice : choices) {
      if (text == choice) return text;
    }
    Fail(Path(key), value, "must be one of " + Join(choices));
  }

  /// A [x, y, z] list.
  Vector3d Vector(const std::string& key, const Vector3d& fallback, double bound = 1e6) {
    if (!Has(key)) return fallback;
    const std::vector<double> values = Numbers(key, 3, "[x, y, z]", bound);
    return {values[0], values[1], values[2]};
  }

  /// A list of `count` numbers in [-bound, bound], written like `shape` in messages.
  std::vector<double> Numbers(const std::string& key, std::size_t count, const std::string& shape,
                              double bound) {
    const YAML::Node value = Child(key);
    if (!value.IsSequence() || value.size() != count)
      Fail(Path(key), value, "must be a list " + shape);
    std::vector<double> result;
    for (std::size_t i = 0; i < count; ++i) {
      result.push_back(
          NumberAt(value[i], Path(key) + "[" + std::to_string(i) + "]", -bound, bound, true));
    }
    return result;
  }

  /// A [min, max] list.
  std::pair<double, double> Interval(const std::string& key, std::pair<double, double> fallback,
                                     double min, double max) {
    if (!Has(key)) return fallback;
    const YAML::Node value = Child(key);
    if (!value.IsSequence() || value.size() != 2)
      Fail(Path(key), value, "must be a list [min, max]");
    const double low = NumberAt(value[0], Path(key) + "[0]", min, max, true);
    const double high = NumberAt(value[1], Path(key) + "[1]", min, max, true);
    if (high < low) Fail(Path(key), value, "must have min <= max");
    return {low, high};
  }

  /// The map's keys, in the file's order (none read by this).
  std::vector<std::string> Keys() const {
    std::vector<std::string> keys;
    for (const auto& entry : node_) keys.push_back(entry.first.as<std::string>());
    return keys;
  }

  /// Throws for every key that was not read.
  void RejectUnknownKeys() const {
    for (const auto& entry : node_) {
      const std::string key = entry.first.as<std::string>();
      if (!allowed_.count(key)) {
        Fail(Path(key), entry.first,
             "unknown key (known here: " + Join({allowed_.begin(), allowed_.end()}) + ")");
      }
    }
  }

  [[noreturn]] void Fail(const std::string& key, const YAML::Node& at,
                         const std::string& why) const {
    std::ostringstream message;
    message << source_;
    if (at.Mark().line >= 0) message << ":" << at.Mark().line + 1;
    message << ": " << key << ": " << why;
    if (at.IsScalar()) message << " (got '" << at.Scalar() << "')";
    throw Error(message.str());
  }

 private:
  double NumberAt(const YAML::Node& value, const std::string& key, double min, double max,
                  bool min_inclusive) const {
    if (!value.IsScalar()) Fail(key, value, "must be a number");
    double number = 0.0;
    if (!YAML::convert<double>::decode(value, number)) Fail(key, value, "must be a number");
    if (!std::isfinite(number)) Fail(key, value, "must be finite");
    const bool above = min_inclusive ? number >= min : number > min;
    if (!above || number > max) {
      std::ostringstream range;
      range << "must be in " << (min_inclusive ? "[" : "(") << min << ", " << max << "]";
      Fail(key, value, range.str());
    }
    return number;
  }

  static std::string Join(const std::vector<std::string>& words) {
    std::string text;
    for (const std::string& word : words) text += (text.empty() ? "" : ", ") + word;
    return text;
  }

  YAML::Node node_;
  std::string path_;
  const std::string& source_;
  std::set<std::string> allowed_;
};

}  // namespace viewplan::core
