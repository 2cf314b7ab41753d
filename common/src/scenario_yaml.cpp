#include "viewplan/core/scenario_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <set>
#include <sstream>
#include <vector>

#include "scenario_fields.hpp"
#include "yaml_map_reader.hpp"

namespace viewplan::core {

namespace {

namespace fields = scenario_fields;

// Scenario files report their errors as ScenarioError.
using MapReader = YamlMapReader<ScenarioError>;

/// Whether `text` is UTF-8 without control characters: a name goes into results, file
/// names and JSON, and a YAML writer would not give other bytes back as they were.
bool PrintableUtf8(const std::string& text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto lead = static_cast<unsigned char>(text[i]);
    const std::size_t length = lead < 0x80           ? 1
                               : (lead >> 5) == 0x06 ? 2
                               : (lead >> 4) == 0x0e ? 3
                               : (lead >> 3) == 0x1e ? 4
                                                     : 0;
    if (length == 0 || i + length > text.size()) return false;
    char32_t code = length == 1 ? lead : lead & (0x7f >> length);
    for (std::size_t k = 1; k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      if ((next >> 6) != 0x2) return false;
      code = (code << 6) | (next & 0x3f);
    }
    constexpr char32_t kShortest[] = {0, 0, 0x80, 0x800, 0x10000};  // no overlong forms
    if (code < kShortest[length] || code < 0x20 || (code >= 0x7f && code < 0xa0) ||
        (code >= 0xd800 && code < 0xe000) || code > 0x10ffff) {
      return false;
    }
    i += length;
  }
  return true;
}

/// Reads the keys of one YAML mapping onto the struct the field list names, each key left
/// out leaving its member as it is: a whole file onto the defaults (ParseScenario), or one
/// `--set` onto a scenario (SetScenarioValue).
class FieldReader {
 public:
  FieldReader(const YAML::Node& node, std::string path, const std::string& source)
      : map_(node, std::move(path), source), source_(source) {}

  void Text(const std::string& key, std::string& member, const std::string&) {
    if (Absent(key)) return;
    const YAML::Node node = map_.Child(key);
    if (!node.IsScalar() || node.Scalar().empty()) {
      map_.Fail(map_.Path(key), node, "must be a non-empty text");
    }
    if (!PrintableUtf8(node.Scalar())) {
      map_.Fail(map_.Path(key), YAML::Node(), "must be UTF-8 text without control characters");
    }
    member = node.Scalar();
  }
  void Number(const std::string& key, double& member, fields::Range r, const std::string&) {
    if (Absent(key)) return;
    member = map_.Number(key, member, r.min, r.max, r.min_inclusive);
  }
  void Degrees(const std::string& key, double& radians, fields::Range r, const std::string&) {
    if (Absent(key)) return;
    radians = fields::Radians(map_.Number(key, 0.0, r.min, r.max, r.min_inclusive));
  }
  template <class Int>
  void Integer(const std::string& key, Int& member, int min, int max, const std::string&) {
    if (Absent(key)) return;
    member = static_cast<Int>(map_.Integer(key, 0, min, max));
  }
  void Flag(const std::string& key, bool& member, const std::string&) {
    if (Absent(key)) return;
    member = map_.Choice(key, "", {"true", "false"}) == "true";
  }
  template <class Enum>
  void Choice(const std::string& key, Enum& member, const fields::Choices<Enum>& choices,
              const std::string&) {
    if (Absent(key)) return;
    std::vector<std::string> names;
    for (const auto& choice : choices) names.push_back(choice.first);
    const std::string chosen = map_.Choice(key, "", names);
    for (const auto& choice : choices) {
      if (choice.first == chosen) member = choice.second;
    }
  }
  void Vector(const std::string& key, Vector3d& member, double bound, const std::string&) {
    if (Absent(key)) return;
    member = map_.Vector(key, member, bound);
  }
  void Vector(const std::string& key, Pose2& member, double bound, const std::string&) {
    if (Absent(key)) return;
    member = Pose2::FromVector(map_.Vector(key, member.AsVector(), bound));
  }
  template <class Bound>
  void Interval(const std::string& key, Bound& low, Bound& high, double min, double max,
                const std::string&) {
    if (Absent(key)) return;
    std::tie(low, high) = map_.Interval(key, {0.0, 0.0}, min, max);
  }
  void Maybe(const std::string& key, std::optional<double>& member, fields::Range r,
             const std::string&) {
    if (Absent(key)) return;
    member = map_.Number(key, 0.0, r.min, r.max, r.min_inclusive);
  }
  void Distortion(const std::string& key, std::array<double, 5>& member, double bound,
                  const std::string&) {
    if (Absent(key)) return;
    const std::vector<double> values = map_.Numbers(key, 5, "[k1, k2, p1, p2, k3]", bound);
    std::copy(values.begin(), values.end(), member.begin());
  }
  template <class Fields>
  void Section(const std::string& key, const std::string&, Fields fields) {
    if (Absent(key)) return;
    FieldReader sub(map_.Child(key), map_.Path(key), source_);
    fields(sub);
    sub.map_.RejectUnknownKeys();
  }
  template <class Item, class Fields>
  void List(const std::string& key, std::vector<Item>& member, const std::string&, Fields fields) {
    if (Absent(key)) return;
    const YAML::Node list = map_.Child(key);
    if (!list.IsSequence()) map_.Fail(map_.Path(key), list, "must be a list");
    member.clear();
    for (std::size_t i = 0; i < list.size(); ++i) {
      FieldReader sub(list[i], map_.Path(key) + "[" + std::to_string(i) + "]", source_);
      Item item;
      fields(sub, item);
      sub.map_.RejectUnknownKeys();
      member.push_back(item);
    }
  }
  void Required(const std::string& key) {
    if (!map_.Has(key)) map_.Fail(map_.Path(key), map_.node(), "is required");
  }
  template <class Fields>
  void OnlyIf(bool holds, const std::string& why, Fields fields) {
    const std::string outer = forbidden_;
    if (!holds) forbidden_ = why;
    fields(*this);
    forbidden_ = outer;
  }
  template <class Reset>
  void ResetTogether(std::initializer_list<const char*> keys, Reset reset) {
    if (std::any_of(keys.begin(), keys.end(), [this](const char* key) { return map_.Has(key); }))
      reset();
  }
  template <class Check>
  void Validate(Check check) {
    map_.RejectUnknownKeys();
    try {
      check();
    } catch (const std::invalid_argument& error) {
      // "cameras.wide: camera 'wide': focal_length and pixel_pitch go together"
      throw ScenarioError(source_ + ": " + map_.path() + ": " + error.what());
    }
  }
  void Cameras(const std::string& key, std::vector<StereoCameraConfig>& cameras,
               const std::string&);
  void Features(const std::string& key, FeatureKind kind, std::vector<FeatureSpec>& features,
                const std::string&);
  void RejectUnknownKeys() const { map_.RejectUnknownKeys(); }

 private:
  /// Whether `key` is left out (and so its member left as it is). Under OnlyIf, a key that
  /// is not allowed is an error saying why.
  bool Absent(const std::string& key) {
    if (!map_.Has(key)) return true;
    if (!forbidden_.empty()) map_.Fail(map_.Path(key), map_.Child(key), forbidden_);
    return false;
  }

  StereoCameraConfig& CameraEntry(const std::string& name, const YAML::Node& entry,
                                  std::vector<StereoCameraConfig>& cameras);

  MapReader map_;
  const std::string& source_;
  std::string forbidden_;  ///< why the keys visited now are not allowed; empty: they are
};

// The paper's wide and tele cameras come first, changed by their entries; every other
// name adds a camera after them, in the file's order (which must give its sizing), or
// changes the one of that name a scenario already has (a `--set`).
void FieldReader::Cameras(const std::string& key, std::vector<StereoCameraConfig>& cameras,
                          const std::string&) {
  if (Absent(key)) return;
  FieldReader entries(map_.Child(key), map_.Path(key), source_);
  for (const std::string& name : entries.map_.Keys()) {
    const YAML::Node entry = entries.map_.Child(name);
    StereoCameraConfig& camera = entries.CameraEntry(name, entry, cameras);
    FieldReader sub(entry, entries.map_.Path(name), source_);
    fields::CameraFields(sub, camera);
    sub.map_.RejectUnknownKeys();
  }
}

StereoCameraConfig& FieldReader::CameraEntry(const std::string& name, const YAML::Node& entry,
                                             std::vector<StereoCameraConfig>& cameras) {
  const auto named = std::find_if(cameras.begin(), cameras.end(),
                                  [&name](const StereoCameraConfig& c) { return c.name == name; });
  if (named != cameras.end()) return *named;
  if (!ValidCameraName(name)) {
    map_.Fail(map_.Path(name), entry,
              "a camera's name is a lower-case letter, then lower-case letters, digits or '_' "
              "(it names topics, processes and ROS frames)");
  }
  if (cameras.size() == kMaxCameras) {
    map_.Fail(map_.Path(name), entry, "at most " + std::to_string(kMaxCameras) + " cameras");
  }
  cameras.push_back(StereoCameraConfig{});  // no sizing: the entry must give it
  cameras.back().name = name;
  return cameras.back();
}

// A list replaces the features of its kind; the landmarks stay before the objects, as a
// file lists them, and an id is unique among both.
void FieldReader::Features(const std::string& key, FeatureKind kind,
                           std::vector<FeatureSpec>& features, const std::string&) {
  if (Absent(key)) return;
  const YAML::Node list = map_.Child(key);
  if (!list.IsSequence()) map_.Fail(map_.Path(key), list, "must be a list");
  std::erase_if(features, [kind](const FeatureSpec& f) { return f.kind == kind; });
  std::set<std::uint32_t> ids;
  for (const FeatureSpec& feature : features) ids.insert(feature.id);
  std::vector<FeatureSpec> read;
  for (std::size_t i = 0; i < list.size(); ++i) {
    FieldReader sub(list[i], map_.Path(key) + "[" + std::to_string(i) + "]", source_);
    FeatureSpec feature;
    feature.kind = kind;
    fields::FeatureFields(sub, feature);
    if (!ids.insert(feature.id).second) {
      sub.map_.Fail(sub.map_.Path("id"), list[i]["id"], "duplicates another feature's id");
    }
    sub.map_.RejectUnknownKeys();
    read.push_back(feature);
  }
  const auto at = kind == FeatureKind::kLandmark ? features.begin() : features.end();
  features.insert(at, read.begin(), read.end());
}

YAML::Node Load(const std::string& yaml_text, const std::string& source) {
  try {
    return YAML::Load(yaml_text);
  } catch (const YAML::Exception& error) {
    // The parser quotes the offending byte: of a binary file, keep the message printable.
    std::string why = error.msg;
    for (char& c : why) {
      if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
    }
    throw ScenarioError(source + ":" + std::to_string(error.mark.line + 1) +
                        ": not valid YAML: " + why);
  }
}

/// Reads `root`'s keys onto `scenario`, then checks what no single key can.
void Apply(const YAML::Node& root, Scenario& scenario, const std::string& source) {
  FieldReader top(root, "", source);
  fields::ScenarioFields(top, scenario);
  top.RejectUnknownKeys();
  // A feature at the start head would be "seen" from zero distance.
  const Vector3d head =
      HeadInWorld(scenario.walk, scenario.walk.start_foot, scenario.walk.start_side);
  for (const FeatureSpec& feature : scenario.features) {
    if ((feature.position - head).norm() < 1e-6) {
      throw ScenarioError(source + ": feature " + std::to_string(feature.id) +
                          ": position is at the camera head");
    }
  }
}

}  // namespace

Scenario ParseScenario(const std::string& yaml_text, const std::string& source) {
  const YAML::Node root = Load(yaml_text, source);
  if (!root || root.IsNull()) throw ScenarioError(source + ": empty scenario");
  Scenario scenario;
  scenario.features.clear();
  Apply(root, scenario, source);
  return scenario;
}

namespace {

/// `node` without the marks of where it was parsed: the value of a `--set` has no line
/// of the scenario file to name.
YAML::Node Unmarked(const YAML::Node& node) {
  if (node.IsScalar()) return YAML::Node(node.Scalar());
  YAML::Node copy(node.Type());
  if (node.IsSequence()) {
    for (const YAML::Node& item : node) copy.push_back(Unmarked(item));
  } else if (node.IsMap()) {
    for (const auto& entry : node) copy[Unmarked(entry.first)] = Unmarked(entry.second);
  }
  return copy;
}

std::string Dotted(const std::vector<std::string>& path) {
  std::string key;
  for (const std::string& part : path) key += (key.empty() ? "" : ".") + part;
  return key;
}

/// "cameras.front.baseline" -> "cameras.<name>.baseline", as ScenarioKeys names it.
std::string FormatKey(std::vector<std::string> path) {
  if (path.size() > 1 && path[0] == "cameras") path[1] = "<name>";
  return Dotted(path);
}

}  // namespace

void SetScenarioValue(Scenario& scenario, const std::string& dotted_key, const std::string& value,
                      const std::string& source) {
  std::vector<std::string> path;
  std::stringstream keys(dotted_key);
  for (std::string key; std::getline(keys, key, '.');) path.push_back(key);
  if (dotted_key.empty() || dotted_key.back() == '.' ||
      std::any_of(path.begin(), path.end(), [](const std::string& k) { return k.empty(); })) {
    throw ScenarioError(source + ": '" + dotted_key + "' is not a dotted key (like filter.x)");
  }
  std::set<std::string> leaves;
  for (const ScenarioKey& key : ScenarioKeys()) {
    if (!key.is_mapping) leaves.insert(key.key);
  }
  for (std::size_t n = 1; n < path.size(); ++n) {
    const std::vector<std::string> prefix(path.begin(), path.begin() + static_cast<long>(n));
    if (leaves.count(FormatKey(prefix))) {
      throw ScenarioError(source + ": " + Dotted(prefix) + " is not a mapping");
    }
  }
  YAML::Node parsed;
  try {
    parsed = YAML::Load(value);
  } catch (const YAML::Exception& error) {
    throw ScenarioError(source + ": " + dotted_key + " = '" + value +
                        "': not valid YAML: " + error.msg);
  }
  YAML::Node root(YAML::NodeType::Map);
  YAML::Node node = root;  // yaml-cpp nodes are handles: `node` walks the tree `root` owns
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    node[path[i]] = YAML::Node(YAML::NodeType::Map);
    node.reset(node[path[i]]);
  }
  node[path.back()] = Unmarked(parsed);
  Apply(root, scenario, source);
}

}  // namespace viewplan::core
