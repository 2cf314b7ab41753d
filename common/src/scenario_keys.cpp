// The scenario format's keys, defaults and meanings, from its field list
// (scenario_fields.hpp): the table of scenarios/README.md.
#include <cstdio>
#include <set>

#include "scenario_fields.hpp"
#include "viewplan/core/scenario_yaml.hpp"

namespace viewplan::core {

namespace {

namespace fields = scenario_fields;

/// A default as people read it: 6 significant digits.
std::string Shown(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

std::string Shown(const std::vector<double>& values) {
  std::string text = "[";
  for (const double value : values) text += (text.size() > 1 ? ", " : "") + Shown(value);
  return text + "]";
}

class KeyLister {
 public:
  KeyLister(std::vector<ScenarioKey>& keys, std::string prefix)
      : keys_(keys), prefix_(std::move(prefix)) {}

  void Text(const std::string& key, const std::string& member, const std::string& meaning) {
    Add(key, member, meaning);
  }
  void Number(const std::string& key, double member, fields::Range, const std::string& meaning) {
    Add(key, Shown(member), meaning);
  }
  void Degrees(const std::string& key, double radians, fields::Range, const std::string& meaning) {
    Add(key, Shown(radians * 180.0 / std::numbers::pi), meaning);
  }
  template <class Int>
  void Integer(const std::string& key, Int member, int, int, const std::string& meaning) {
    Add(key, required_.count(key) ? "required" : std::to_string(member), meaning);
  }
  void Flag(const std::string& key, bool member, const std::string& meaning) {
    Add(key, member ? "true" : "false", meaning);
  }
  template <class Enum>
  void Choice(const std::string& key, Enum member, const fields::Choices<Enum>& choices,
              const std::string& meaning) {
    for (const auto& choice : choices) {
      if (choice.second == member) Add(key, choice.first, meaning);
    }
  }
  void Vector(const std::string& key, const Vector3d& v, double, const std::string& meaning) {
    Add(key, required_.count(key) ? "required" : Shown({v.x(), v.y(), v.z()}), meaning);
  }
  void Vector(const std::string& key, const Pose2& v, double, const std::string& meaning) {
    Add(key, Shown({v.x, v.y, v.theta}), meaning);
  }
  void Interval(const std::string& key, double low, double high, double, double,
                const std::string& meaning) {
    Add(key, Shown({low, high}), meaning);
  }
  void Interval(const std::string& key, const std::optional<double>& low,
                const std::optional<double>& high, double, double, const std::string& meaning) {
    Add(key, low && high ? Shown({*low, *high}) : "none", meaning);
  }
  void Maybe(const std::string& key, const std::optional<double>& member, fields::Range,
             const std::string& meaning) {
    Add(key, member ? Shown(*member) : "none", meaning);
  }
  void Distortion(const std::string& key, const std::array<double, 5>& member, double,
                  const std::string& meaning) {
    Add(key, Shown({member.begin(), member.end()}), meaning);
  }
  template <class Fields>
  void Section(const std::string& key, const std::string& meaning, Fields fields) {
    if (!meaning.empty()) Add(key, "", meaning, true);
    KeyLister sub(keys_, Path(key));
    fields(sub);
  }
  template <class Item, class Fields>
  void List(const std::string& key, std::vector<Item>&, const std::string& meaning, Fields fields) {
    Add(key, "none", meaning, true);
    KeyLister sub(keys_, Path(key) + "[]");
    Item item;
    fields(sub, item);
  }
  void Required(const std::string& key) { required_.insert(key); }
  template <class Fields>
  void OnlyIf(bool, const std::string&, Fields fields) {
    fields(*this);
  }
  template <class Reset>
  void ResetTogether(std::initializer_list<const char*>, Reset) {}
  template <class Check>
  void Validate(Check) {}

  void Cameras(const std::string& key, std::vector<StereoCameraConfig>&,
               const std::string& meaning) {
    Add(key + ".<name>", "wide, tele", meaning, true);
    KeyLister sub(keys_, Path(key) + ".<name>");
    StereoCameraConfig added;  // an added camera's defaults
    fields::CameraFields(sub, added);
  }
  void Features(const std::string& key, FeatureKind kind, std::vector<FeatureSpec>&,
                const std::string& meaning) {
    std::vector<FeatureSpec> none;
    List(key, none, meaning, [kind](KeyLister& sub, FeatureSpec& feature) {
      feature.kind = kind;
      fields::FeatureFields(sub, feature);
    });
  }

 private:
  std::string Path(const std::string& key) const {
    return prefix_.empty() ? key : prefix_ + "." + key;
  }
  void Add(const std::string& key, const std::string& shown, const std::string& meaning,
           bool is_mapping = false) {
    keys_.push_back({Path(key), shown, meaning, is_mapping});
  }

  std::vector<ScenarioKey>& keys_;
  std::string prefix_;
  std::set<std::string> required_;  ///< of this mapping
};

}  // namespace

std::vector<ScenarioKey> ScenarioKeys() {
  std::vector<ScenarioKey> keys;
  Scenario defaults;
  KeyLister lister(keys, "");
  fields::ScenarioFields(lister, defaults);
  return keys;
}

std::string ScenarioKeysMarkdown() {
  std::string table = "| key | default | meaning |\n|---|---|---|\n";
  for (const ScenarioKey& key : ScenarioKeys()) {
    const std::string shown = key.default_value.empty() ? "" : "`" + key.default_value + "`";
    table += "| `" + key.key + "` | " + shown + " | " + key.meaning + " |\n";
  }
  return table;
}

}  // namespace viewplan::core
