// A held-out check of the type hashes a run's DDS endpoints announce, as a ROS 2 tool
// (`ros2 topic info -v`) reads them: from the DDS built-in publication and subscription
// topics, over Cyclone DDS's C API directly, whichever vendor the run uses.
//
//   endpoint_type_hashes --domain D [--timeout S]
//
// Every endpoint on a ROS 2 topic (`rt/...`) must carry USER_DATA `typehash=RIHS01_<64
// hex>;`. Where this program's own table knows the type (ros2ref_wire: generated from
// the upstream .msg files, never from idl/), the hash must be that table's. It waits until
// it has seen an endpoint of each type in kExpected, then until no new endpoint came for
// 2 s, and prints one line per type. Exit 0 if all is well, 1 otherwise.
#include <dds/dds.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <thread>

#include "viewplan/wire/ros_types.hpp"

namespace {

// Types a run's endpoints have, of the project's own and standard ones.
const std::set<std::string> kExpected = {
    "viewplan_msgs::msg::dds_::Tick_",     "viewplan_msgs::msg::dds_::StereoMeasurement_",
    "viewplan_msgs::msg::dds_::Estimate_", "geometry_msgs::msg::dds_::PoseWithCovarianceStamped_",
    "tf2_msgs::msg::dds_::TFMessage_",     "visualization_msgs::msg::dds_::MarkerArray_",
    "sensor_msgs::msg::dds_::JointState_", "sensor_msgs::msg::dds_::CameraInfo_",
};

struct TypeSeen {
  int endpoints = 0;
  std::set<std::string> hashes;  // as announced ("" for none)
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

// Takes what the built-in reader has; returns how many endpoints were new.
int TakeEndpoints(dds_entity_t reader, std::set<std::string>& guids,
                  std::map<std::string, TypeSeen>& types) {
  constexpr int kBatch = 64;
  void* samples[kBatch] = {};
  dds_sample_info_t infos[kBatch];
  const dds_return_t count = dds_take(reader, samples, infos, kBatch, kBatch);
  int added = 0;
  for (dds_return_t i = 0; i < count; ++i) {
    const auto* endpoint = static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
    if (!infos[i].valid_data || std::string(endpoint->topic_name).rfind("rt/", 0) != 0) continue;
    const std::string guid(reinterpret_cast<const char*>(endpoint->key.v), sizeof endpoint->key.v);
    if (!guids.insert(guid).second) continue;
    ++added;
    TypeSeen& seen = types[endpoint->type_name];
    ++seen.endpoints;
    seen.hashes.insert(TypeHashIn(UserData(endpoint->qos)));
  }
  if (count > 0) dds_return_loan(reader, samples, count);
  return added;
}

bool AllExpectedSeen(const std::map<std::string, TypeSeen>& types) {
  for (const std::string& type : kExpected) {
    if (types.count(type) == 0) return false;
  }
  return true;
}

// One line per type; false if a hash is missing, wrong, or not one.
bool Report(const std::map<std::string, TypeSeen>& types) {
  bool good = AllExpectedSeen(types);
  int checked = 0;
  for (const auto& [type, seen] : types) {
    const viewplan::wire::RosType* own = viewplan::wire::RosTypeOf(type);
    std::string verdict = "ok (announced, not in this table)";
    if (seen.hashes.size() != 1 || seen.hashes.count("") > 0) {
      verdict = "FAIL: not one typehash in USER_DATA";
    } else if (own != nullptr && *seen.hashes.begin() != own->type_hash) {
      verdict = "FAIL: this table says " + std::string(own->type_hash);
    } else if (own != nullptr) {
      verdict = "ok (equals this table)";
      ++checked;
    }
    if (verdict.rfind("FAIL", 0) == 0) good = false;
    std::cout << type << ": " << seen.endpoints << " endpoint(s), "
              << (seen.hashes.empty() ? "" : *seen.hashes.begin()) << ": " << verdict << "\n";
  }
  for (const std::string& type : kExpected) {
    if (types.count(type) == 0) std::cout << type << ": FAIL: no endpoint seen\n";
  }
  std::cout << types.size() << " types, " << checked << " checked against this table\n";
  return good && checked > 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Checks the ROS 2 type hashes in a run's DDS endpoints' USER_DATA."};
  std::uint32_t domain = 0;
  double timeout_s = 60.0;
  app.add_option("--domain", domain, "DDS domain of the run")->required();
  app.add_option("--timeout", timeout_s, "seconds to wait for the run's endpoints");
  CLI11_PARSE(app, argc, argv);

  const dds_entity_t participant = dds_create_participant(domain, nullptr, nullptr);
  if (participant < 0) {
    std::cerr << "dds_create_participant: " << dds_strretcode(participant) << "\n";
    return 2;
  }
  const dds_entity_t readers[] = {
      dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr),
      dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr)};
  std::cout << "ready" << std::endl;

  std::set<std::string> guids;
  std::map<std::string, TypeSeen> types;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  auto last_new = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() < deadline) {
    for (const dds_entity_t reader : readers) {
      if (TakeEndpoints(reader, guids, types) > 0) last_new = std::chrono::steady_clock::now();
    }
    if (AllExpectedSeen(types) &&
        std::chrono::steady_clock::now() - last_new > std::chrono::seconds(2)) {
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const bool good = Report(types);
  dds_delete(participant);
  return good ? 0 : 1;
}
