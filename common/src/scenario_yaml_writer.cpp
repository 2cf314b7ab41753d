// The scenario as YAML, through the format's field list (scenario_fields.hpp): what
// `viewplan sweep` writes for each point, read back equal by ParseScenario.
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>

#include "scenario_fields.hpp"
#include "viewplan/core/scenario_yaml.hpp"

namespace viewplan::core {

namespace {

namespace fields = scenario_fields;

/// The shortest text that reads back as exactly `value`.
std::string Exact(double value) {
  char text[64];
  const auto end = std::to_chars(text, text + sizeof text, value).ptr;
  return std::string(text, end);
}

/// The degrees whose fields::Radians is exactly `radians` (the nearest to radians·180/π):
/// the file must give back the very number the scenario holds.
double DegreesOf(double radians) {
  const double nearest = radians * 180.0 / std::numbers::pi;
  double below = nearest;
  double above = nearest;
  for (int step = 0; step < 64; ++step) {
    if (fields::Radians(below) == radians) return below;
    if (fields::Radians(above) == radians) return above;
    below = std::nextafter(below, -INFINITY);
    above = std::nextafter(above, INFINITY);
  }
  return nearest;  // not reached for a radian value a file's degrees gave
}

class FieldWriter {
 public:
  explicit FieldWriter(YAML::Emitter& out) : out_(out) {}

  void Text(const std::string& key, const std::string& member, const std::string&) {
    out_ << YAML::Key << key << YAML::Value << member;
  }
  void Number(const std::string& key, double member, fields::Range, const std::string&) {
    out_ << YAML::Key << key << YAML::Value << Exact(member);
  }
  void Degrees(const std::string& key, double radians, fields::Range, const std::string&) {
    out_ << YAML::Key << key << YAML::Value << Exact(DegreesOf(radians));
  }
  template <class Int>
  void Integer(const std::string& key, Int member, int, int, const std::string&) {
    out_ << YAML::Key << key << YAML::Value << std::to_string(member);
  }
  void Flag(const std::string& key, bool member, const std::string&) {
    out_ << YAML::Key << key << YAML::Value << (member ? "true" : "false");
  }
  template <class Enum>
  void Choice(const std::string& key, Enum member, const fields::Choices<Enum>& choices,
              const std::string&) {
    for (const auto& choice : choices) {
      if (choice.second == member) out_ << YAML::Key << key << YAML::Value << choice.first;
    }
  }
  void Vector(const std::string& key, const Vector3d& member, double, const std::string&) {
    Numbers(key, {member.x(), member.y(), member.z()});
  }
  void Vector(const std::string& key, const Pose2& member, double, const std::string&) {
    Numbers(key, {member.x, member.y, member.theta});
  }
  void Interval(const std::string& key, double low, double high, double, double,
                const std::string&) {
    Numbers(key, {low, high});
  }
  void Interval(const std::string& key, const std::optional<double>& low,
                const std::optional<double>& high, double, double, const std::string&) {
    if (low && high) Numbers(key, {*low, *high});
  }
  void Maybe(const std::string& key, const std::optional<double>& member, fields::Range,
             const std::string&) {
    if (member) out_ << YAML::Key << key << YAML::Value << Exact(*member);
  }
  void Distortion(const std::string& key, const std::array<double, 5>& member, double,
                  const std::string&) {
    Numbers(key, {member.begin(), member.end()});
  }
  template <class Fields>
  void Section(const std::string& key, const std::string&, Fields fields) {
    out_ << YAML::Key << key << YAML::Value << YAML::BeginMap;
    fields(*this);
    out_ << YAML::EndMap;
  }
  template <class Item, class Fields>
  void List(const std::string& key, std::vector<Item>& member, const std::string&, Fields fields) {
    if (member.empty()) return;
    out_ << YAML::Key << key << YAML::Value << YAML::BeginSeq;
    for (Item& item : member) {
      out_ << YAML::Flow << YAML::BeginMap;
      fields(*this, item);
      out_ << YAML::EndMap;
    }
    out_ << YAML::EndSeq;
  }
  void Required(const std::string&) {}
  template <class Fields>
  void OnlyIf(bool holds, const std::string&, Fields fields) {
    if (holds) fields(*this);
  }
  template <class Reset>
  void ResetTogether(std::initializer_list<const char*>, Reset) {}
  template <class Check>
  void Validate(Check) {}

  void Cameras(const std::string& key, std::vector<StereoCameraConfig>& cameras,
               const std::string&) {
    out_ << YAML::Key << key << YAML::Value << YAML::BeginMap;
    for (StereoCameraConfig& camera : cameras) {
      out_ << YAML::Key << camera.name << YAML::Value << YAML::BeginMap;
      fields::CameraFields(*this, camera);
      out_ << YAML::EndMap;
    }
    out_ << YAML::EndMap;
  }
  void Features(const std::string& key, FeatureKind kind, std::vector<FeatureSpec>& features,
                const std::string&) {
    std::vector<FeatureSpec> of_kind;
    for (const FeatureSpec& feature : features) {
      if (feature.kind == kind) of_kind.push_back(feature);
    }
    List(key, of_kind, "", [](FieldWriter& sub, FeatureSpec& f) { fields::FeatureFields(sub, f); });
  }

 private:
  void Numbers(const std::string& key, const std::vector<double>& values) {
    out_ << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const double value : values) out_ << Exact(value);
    out_ << YAML::EndSeq;
  }

  YAML::Emitter& out_;
};

}  // namespace

std::string ScenarioYaml(const Scenario& scenario) {
  Scenario copy = scenario;  // the field list's members are non-const; nothing is changed
  YAML::Emitter out;
  out << YAML::BeginMap;
  FieldWriter writer(out);
  scenario_fields::ScenarioFields(writer, copy);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace viewplan::core
