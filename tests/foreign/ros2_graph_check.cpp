// A held-out check of a run as a ROS 2 graph, the way ROS 2's tools see it: from the DDS
// built-in topics and `ros_discovery_info`, over Cyclone DDS's C API directly, whichever
// vendor the run uses. Built once per layout of ros_discovery_info (Humble's 24-byte Gids,
// Iron's and later's 16), from types written from rmw_dds_common's upstream .msg files
// (humble/, jazzy/), never from the project's idl/.
//
//   ros2_graph_check --domain D --nodes world,camera_wide,... [--namespace /viewplan]
//                    [--timeout S]
//
// 1. Type hashes (`ros2 topic info -v`): every endpoint on a ROS 2 topic (`rt/...`) carries
//    USER_DATA `typehash=RIHS01_<64 hex>;`, and where this program's own table knows the
//    type (ros2ref_wire: from the upstream .msg files) it is that table's.
// 2. Nodes (`ros2 node list`, the node of each endpoint): each of --nodes is announced once
//    in the namespace by a participant whose USER_DATA says `enclave=/;`; its Gids are
//    its participant's GUID and those of that participant's own writers and readers (the
//    rest of a Humble Gid zero), and they are all of that participant's endpoints but the
//    one on ros_discovery_info.
// 3. QoS as tf2 and RViz expect it (what discovery announces: reliability, durability):
//    writers on rt/tf reliable and volatile, on rt/tf_static reliable and transient local,
//    of markers and camera_info reliable.
// It waits until it has seen every node and an endpoint of each type in kExpected, then
// until nothing new came for 2 s, and prints what it found. Exit 0 if all is well.
#include <dds/dds.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "ParticipantEntitiesInfo.h"  // idlc, from humble/ or jazzy/
#include "viewplan/wire/ros_types.hpp"

namespace {

using Info = rmw_dds_common_msg_dds__ParticipantEntitiesInfo_;
constexpr std::size_t kGidBytes = sizeof(rmw_dds_common_msg_dds__Gid_::data);

// Types a run's endpoints have, of the project's own and standard ones.
const std::set<std::string> kExpected = {
    "viewplan_msgs::msg::dds_::Tick_",     "viewplan_msgs::msg::dds_::StereoMeasurement_",
    "viewplan_msgs::msg::dds_::Estimate_", "geometry_msgs::msg::dds_::PoseWithCovarianceStamped_",
    "tf2_msgs::msg::dds_::TFMessage_",     "visualization_msgs::msg::dds_::MarkerArray_",
    "sensor_msgs::msg::dds_::JointState_", "sensor_msgs::msg::dds_::CameraInfo_",
};

using Guid = std::string;  // the 16 bytes

Guid GuidOf(const dds_guid_t& guid) {
  return Guid(reinterpret_cast<const char*>(guid.v), sizeof guid.v);
}
Guid PrefixOf(const Guid& guid) { return guid.substr(0, 12); }

std::string Hex(const Guid& guid) {
  std::string text;
  char byte[3];
  for (const char c : guid) {
    std::snprintf(byte, sizeof byte, "%02x", static_cast<unsigned char>(c));
    text += byte;
  }
  return text;
}

struct Endpoint {
  bool writer = false;
  std::string topic;
  std::string type;
  std::string type_hash;  // as announced, "" for none
  bool reliable = false;
  bool transient_local = false;
};

struct Node {
  Guid participant;
  std::string name_space, name;
  std::vector<Guid> readers, writers;
  bool padding_zero = true;  // Humble: bytes 16..23 of every Gid
};

struct Graph {
  std::map<Guid, std::string> participants;  // GUID -> USER_DATA
  std::map<Guid, Endpoint> endpoints;
  std::map<Guid, std::vector<Node>> nodes;  // by participant: its latest announcement
};

// "RIHS01_<64 lowercase hex>" from USER_DATA "...typehash=<it>;...", or "" if none.
std::string TypeHashIn(const std::string& user_data) {
  const std::string key = "typehash=";
  const std::size_t start = user_data.find(key);
  if (start == std::string::npos) return "";
  const std::size_t end = user_data.find(';', start);
  if (end == std::string::npos) return "";
  const std::string hash = user_data.substr(start + key.size(), end - start - key.size());
  const std::string prefix = "RIHS01_";
  if (hash.size() != prefix.size() + 64 || hash.compare(0, prefix.size(), prefix) != 0) return "";
  for (std::size_t i = prefix.size(); i < hash.size(); ++i) {
    const char c = hash[i];
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return "";
  }
  return hash;
}

std::string UserData(const dds_qos_t* qos) {
  void* value = nullptr;
  std::size_t size = 0;
  if (qos == nullptr || !dds_qget_userdata(qos, &value, &size) || value == nullptr) return "";
  std::string text(static_cast<const char*>(value), size);
  dds_free(value);
  return text;
}

// Takes every available sample of `reader`, calling `use` on each valid one; how many.
template <class Sample, class Use>
int TakeAll(dds_entity_t reader, Use&& use) {
  constexpr int kBatch = 64;
  int taken = 0;
  while (true) {
    void* samples[kBatch] = {};
    dds_sample_info_t infos[kBatch];
    const dds_return_t count = dds_take(reader, samples, infos, kBatch, kBatch);
    if (count <= 0) return taken;
    for (dds_return_t i = 0; i < count; ++i) {
      if (infos[i].valid_data) use(*static_cast<const Sample*>(samples[i]));
    }
    taken += count;
    dds_return_loan(reader, samples, count);
  }
}

Guid GuidIn(const rmw_dds_common_msg_dds__Gid_& gid, bool& padding_zero) {
  for (std::size_t i = 16; i < kGidBytes; ++i) padding_zero = padding_zero && gid.data[i] == 0;
  return Guid(reinterpret_cast<const char*>(gid.data), 16);
}

void Remember(const Info& info, Graph& graph) {
  bool padding_zero = true;
  const Guid participant = GuidIn(info.gid, padding_zero);
  std::vector<Node>& nodes = graph.nodes[participant];
  nodes.clear();  // an announcement replaces the participant's last one
  for (std::uint32_t n = 0; n < info.node_entities_info_seq._length; ++n) {
    const auto& entry = info.node_entities_info_seq._buffer[n];
    Node node{participant, entry.node_namespace, entry.node_name, {}, {}, padding_zero};
    for (std::uint32_t i = 0; i < entry.reader_gid_seq._length; ++i) {
      node.readers.push_back(GuidIn(entry.reader_gid_seq._buffer[i], node.padding_zero));
    }
    for (std::uint32_t i = 0; i < entry.writer_gid_seq._length; ++i) {
      node.writers.push_back(GuidIn(entry.writer_gid_seq._buffer[i], node.padding_zero));
    }
    nodes.push_back(node);
  }
}

Endpoint EndpointOf(const dds_builtintopic_endpoint_t& endpoint, bool writer) {
  Endpoint result{writer, endpoint.topic_name, endpoint.type_name,
                  TypeHashIn(UserData(endpoint.qos))};
  dds_reliability_kind_t reliability = DDS_RELIABILITY_BEST_EFFORT;
  dds_duration_t blocking = 0;
  dds_durability_kind_t durability = DDS_DURABILITY_VOLATILE;
  if (endpoint.qos != nullptr) {
    dds_qget_reliability(endpoint.qos, &reliability, &blocking);
    dds_qget_durability(endpoint.qos, &durability);
  }
  result.reliable = reliability == DDS_RELIABILITY_RELIABLE;
  result.transient_local = durability == DDS_DURABILITY_TRANSIENT_LOCAL;
  return result;
}

struct Readers {
  dds_entity_t participants, publications, subscriptions, discovery;
};

int TakeEverything(const Readers& readers, Graph& graph) {
  int taken = TakeAll<dds_builtintopic_participant_t>(
      readers.participants, [&](const dds_builtintopic_participant_t& participant) {
        graph.participants[GuidOf(participant.key)] = UserData(participant.qos);
      });
  for (const bool writer : {true, false}) {
    taken += TakeAll<dds_builtintopic_endpoint_t>(
        writer ? readers.publications : readers.subscriptions,
        [&](const dds_builtintopic_endpoint_t& endpoint) {
          graph.endpoints[GuidOf(endpoint.key)] = EndpointOf(endpoint, writer);
        });
  }
  taken += TakeAll<Info>(readers.discovery, [&](const Info& info) { Remember(info, graph); });
  return taken;
}

std::vector<const Node*> NodesNamed(const Graph& graph, const std::string& name_space,
                                    const std::string& name) {
  std::vector<const Node*> found;
  for (const auto& [participant, nodes] : graph.nodes) {
    for (const Node& node : nodes) {
      if (node.name_space == name_space && node.name == name) found.push_back(&node);
    }
  }
  return found;
}

bool AllSeen(const Graph& graph, const std::string& name_space,
             const std::vector<std::string>& names) {
  std::set<std::string> types;
  for (const auto& [guid, endpoint] : graph.endpoints) types.insert(endpoint.type);
  for (const std::string& type : kExpected) {
    if (types.count(type) == 0) return false;
  }
  for (const std::string& name : names) {
    if (NodesNamed(graph, name_space, name).empty()) return false;
  }
  return true;
}

// Part 1: one line per type of an rt/ endpoint; false if a hash is missing or wrong.
bool ReportTypeHashes(const Graph& graph) {
  std::map<std::string, std::pair<int, std::set<std::string>>> types;  // endpoints, hashes
  for (const auto& [guid, endpoint] : graph.endpoints) {
    if (endpoint.topic.rfind("rt/", 0) != 0) continue;
    auto& [count, hashes] = types[endpoint.type];
    ++count;
    hashes.insert(endpoint.type_hash);
  }
  bool good = true;
  int checked = 0;
  for (const auto& [type, seen] : types) {
    const auto& [count, hashes] = seen;
    const viewplan::wire::RosType* own = viewplan::wire::RosTypeOf(type);
    std::string verdict = "ok (announced, not in this table)";
    if (hashes.size() != 1 || hashes.count("") > 0) {
      verdict = "FAIL: not one typehash in USER_DATA";
    } else if (own != nullptr && *hashes.begin() != own->type_hash) {
      verdict = "FAIL: this table says " + std::string(own->type_hash);
    } else if (own != nullptr) {
      verdict = "ok (equals this table)";
      ++checked;
    }
    if (verdict.rfind("FAIL", 0) == 0) good = false;
    std::cout << type << ": " << count << " endpoint(s), " << *hashes.begin() << ": " << verdict
              << "\n";
  }
  for (const std::string& type : kExpected) {
    if (types.count(type) == 0) {
      std::cout << type << ": FAIL: no endpoint seen\n";
      good = false;
    }
  }
  std::cout << types.size() << " types, " << checked << " checked against this table\n";
  return good && checked > 0;
}

// The problems of one announced node, checked against the built-in topics.
std::vector<std::string> NodeProblems(const Graph& graph, const Node& node) {
  std::vector<std::string> problems;
  const auto participant = graph.participants.find(node.participant);
  if (participant == graph.participants.end()) {
    problems.push_back("its Gid " + Hex(node.participant) + " is no participant's GUID");
  } else if (participant->second.find("enclave=/;") == std::string::npos) {
    problems.push_back("its participant's USER_DATA is '" + participant->second +
                       "', without enclave=/;");
  }
  if (!node.padding_zero) problems.push_back("a Gid's bytes after the GUID are not zero");
  std::set<Guid> listed;
  for (const bool writer : {true, false}) {
    for (const Guid& guid : writer ? node.writers : node.readers) {
      listed.insert(guid);
      const auto endpoint = graph.endpoints.find(guid);
      if (endpoint == graph.endpoints.end() || endpoint->second.writer != writer ||
          PrefixOf(guid) != PrefixOf(node.participant)) {
        problems.push_back(std::string(writer ? "writer " : "reader ") + Hex(guid) +
                           " is not one of its participant's " + (writer ? "writers" : "readers"));
      }
    }
  }
  for (const auto& [guid, endpoint] : graph.endpoints) {
    if (PrefixOf(guid) == PrefixOf(node.participant) && endpoint.topic != "ros_discovery_info" &&
        listed.count(guid) == 0) {
      problems.push_back("its participant's endpoint on " + endpoint.topic + " is not listed");
    }
  }
  return problems;
}

// Part 2: one line per expected node; false if one is missing, doubled or wrong.
bool ReportNodes(const Graph& graph, const std::string& name_space,
                 const std::vector<std::string>& names) {
  bool good = true;
  for (const std::string& name : names) {
    const std::vector<const Node*> found = NodesNamed(graph, name_space, name);
    std::vector<std::string> problems;
    if (found.size() != 1) {
      problems.push_back("announced " + std::to_string(found.size()) + " times, not once");
    } else {
      problems = NodeProblems(graph, *found.front());
    }
    std::cout << "node " << name_space << "/" << name << ": ";
    if (problems.empty()) {
      std::cout << "ok (" << found.front()->writers.size() << " writers, "
                << found.front()->readers.size() << " readers, " << kGidBytes << "-byte Gids)\n";
    } else {
      good = false;
      std::cout << "FAIL";
      for (const std::string& problem : problems) std::cout << ": " << problem;
      std::cout << "\n";
    }
  }
  return good;
}

bool EndsWith(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

// What tf2_ros and RViz offer and ask for on the topics they use.
struct ExpectedQos {
  const char* what;
  bool (*applies)(const std::string& topic);
  enum class Durability { kVolatile, kTransientLocal, kEither } durability;
};

const ExpectedQos kExpectedQos[] = {
    {"rt/tf: reliable, volatile", [](const std::string& t) { return t == "rt/tf"; },
     ExpectedQos::Durability::kVolatile},
    {"rt/tf_static: reliable, transient local",
     [](const std::string& t) { return t == "rt/tf_static"; },
     ExpectedQos::Durability::kTransientLocal},
    {"markers: reliable",
     [](const std::string& t) { return t.find("/markers/") != std::string::npos; },
     ExpectedQos::Durability::kEither},
    {"camera_info: reliable", [](const std::string& t) { return EndsWith(t, "/camera_info"); },
     ExpectedQos::Durability::kEither},
};

bool QosAsExpected(const Endpoint& endpoint, const ExpectedQos& expected) {
  switch (expected.durability) {
    case ExpectedQos::Durability::kVolatile:
      return endpoint.reliable && !endpoint.transient_local;
    case ExpectedQos::Durability::kTransientLocal:
      return endpoint.reliable && endpoint.transient_local;
    case ExpectedQos::Durability::kEither:
      return endpoint.reliable;
  }
  return false;
}

// Part 3: one line per kind of topic; false if a writer's QoS is not what tf2 or RViz expect.
bool ReportQos(const Graph& graph) {
  bool good = true;
  for (const ExpectedQos& expected : kExpectedQos) {
    int writers = 0, wrong = 0;
    for (const auto& [guid, endpoint] : graph.endpoints) {
      if (!endpoint.writer || !expected.applies(endpoint.topic)) continue;
      ++writers;
      if (!QosAsExpected(endpoint, expected)) ++wrong;
    }
    const bool ok = writers > 0 && wrong == 0;
    good = good && ok;
    std::cout << "qos " << expected.what << ": " << writers << " writer(s), " << wrong
              << " otherwise: " << (ok ? "ok" : "FAIL") << "\n";
  }
  return good;
}

std::vector<std::string> Split(const std::string& list) {
  std::vector<std::string> names;
  std::stringstream stream(list);
  for (std::string name; std::getline(stream, name, ',');) {
    if (!name.empty()) names.push_back(name);
  }
  return names;
}

Readers CreateReaders(dds_entity_t participant) {
  dds_qos_t* qos = dds_create_qos();  // ros_discovery_info's, keeping every sample
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  const dds_entity_t topic =
      dds_create_topic(participant, &rmw_dds_common_msg_dds__ParticipantEntitiesInfo__desc,
                       "ros_discovery_info", nullptr, nullptr);
  const Readers readers{
      dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr),
      dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr),
      dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr),
      dds_create_reader(participant, topic, qos, nullptr)};
  dds_delete_qos(qos);
  return readers;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Checks a run's ROS 2 graph: type hashes and nodes, from DDS discovery."};
  std::uint32_t domain = 0;
  double timeout_s = 60.0;
  std::string name_space = "/viewplan";
  std::string node_list;
  app.add_option("--domain", domain, "DDS domain of the run")->required();
  app.add_option("--nodes", node_list, "the nodes expected, comma-separated")->required();
  app.add_option("--namespace", name_space, "their namespace");
  app.add_option("--timeout", timeout_s, "seconds to wait for the run's nodes and endpoints");
  CLI11_PARSE(app, argc, argv);
  const std::vector<std::string> names = Split(node_list);

  const dds_entity_t participant = dds_create_participant(domain, nullptr, nullptr);
  if (participant < 0) {
    std::cerr << "dds_create_participant: " << dds_strretcode(participant) << "\n";
    return 2;
  }
  const Readers readers = CreateReaders(participant);
  std::cout << "ready (" << kGidBytes << "-byte Gids)" << std::endl;

  Graph graph;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  auto last_new = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() < deadline) {
    if (TakeEverything(readers, graph) > 0) last_new = std::chrono::steady_clock::now();
    if (AllSeen(graph, name_space, names) &&
        std::chrono::steady_clock::now() - last_new > std::chrono::seconds(2)) {
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const bool hashes_good = ReportTypeHashes(graph);
  const bool nodes_good = ReportNodes(graph, name_space, names);
  const bool qos_good = ReportQos(graph);
  dds_delete(participant);
  return hashes_good && nodes_good && qos_good ? 0 : 1;
}
