// A ROS 2 user's view of a run, built from types generated from the upstream ROS 2 .msg
// files (msg_to_idl.py), not from the project's idl/. It subscribes to every standard
// topic a run publishes, with ROS 2's QoS, and after the run checks what it received
// against the run's own results (runs/<run>.csv): the frame chain, the estimated pose and
// its covariance, the true pose, the joint states, the camera intrinsics, the markers.
// With --images DIR, also the image model's compressed images (a run with --ros-images
// compressed --image-dump DIR): each received image decodes to the camera's own PNG of that
// instant, pixel for pixel, and its camera_info carries the lens's distortion (--distortion).
//
//   ros2_listener --domain D --csv DIR/runs/S3-seed1.csv [--namespace /viewplan]
//                 [--rate 100] [--timeout 60] [--images DUMP_DIR [--distortion CAM=k1,..,k3]]
#include <CLI/CLI.hpp>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "viewplan/transport/transport.hpp"
#include "viewplan/wire/geometry_msgs/msg/PoseStamped.hpp"
#include "viewplan/wire/geometry_msgs/msg/PoseWithCovarianceStamped.hpp"
#include "viewplan/wire/sensor_msgs/msg/CameraInfo.hpp"
#include "viewplan/wire/sensor_msgs/msg/CompressedImage.hpp"
#include "viewplan/wire/sensor_msgs/msg/JointState.hpp"
#include "viewplan/wire/tf2_msgs/msg/TFMessage.hpp"
#include "viewplan/wire/visualization_msgs/msg/MarkerArray.hpp"

namespace {

namespace transport = viewplan::transport;
namespace wire = viewplan::wire;
using PoseCov = wire::geometry_msgs::msg::PoseWithCovarianceStamped;
using Pose = wire::geometry_msgs::msg::PoseStamped;
using Tf = wire::tf2_msgs::msg::TFMessage;
using Joints = wire::sensor_msgs::msg::JointState;
using Info = wire::sensor_msgs::msg::CameraInfo;
using Compressed = wire::sensor_msgs::msg::CompressedImage;
using Markers = wire::visualization_msgs::msg::MarkerArray;
using Marker = wire::visualization_msgs::msg::Marker;

int failures = 0;
void Check(bool ok, const std::string& what) {
  std::printf("%s %s\n", ok ? "ok  " : "FAIL", what.c_str());
  if (!ok) ++failures;
}

using Row = std::map<std::string, double>;
std::vector<Row> ReadCsv(const std::string& path) {
  std::ifstream file(path);
  std::string line;
  std::getline(file, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  std::vector<Row> rows;
  while (std::getline(file, line)) {
    std::stringstream cells(line);
    Row row;
    std::size_t i = 0;
    for (std::string cell; std::getline(cells, cell, ',') && i < names.size(); ++i) {
      try {
        row[names[i]] = std::stod(cell);
      } catch (const std::exception&) {
        row[names[i]] = 0.0;  // the task column ("sl", "ot" or empty)
      }
    }
    rows.push_back(row);
  }
  return rows;
}

int InstantOf(const wire::builtin_interfaces::msg::Time& stamp, double rate) {
  return static_cast<int>(std::lround((stamp.sec + stamp.nanosec * 1e-9) * rate));
}

// What the readers received, by topic.
struct Received {
  std::map<int, PoseCov> poses;
  std::map<int, Pose> true_poses;
  std::set<std::pair<std::string, std::string>> edges, static_edges;
  std::map<std::string, std::map<int, double>> joints;  // joint -> instant -> position
  std::map<std::string, Info> infos;
  // What a viewer shows of each marker topic: the newest marker of each namespace and id
  // (the map's markers do not come every instant: ros_outputs.hpp's kMapMarkersEvery).
  std::map<std::string, std::map<std::pair<std::string, int>, Marker>> markers;
  std::map<std::string, std::map<int, Compressed>> images;  // "wide/left" -> instant -> image
  // The instants of the pose samples in the order they came.
  std::vector<int> pose_order, true_pose_order;
};

// Samples of one topic came in the order of their instants; with `every`, each instant
// of the CSV came (a replay of a recording that holds them all).
void CheckOrder(const std::vector<int>& order, const std::string& topic, int instants, bool every) {
  Check(std::is_sorted(order.begin(), order.end()),
        topic + ": " + std::to_string(order.size()) + " samples in the order of their instants");
  if (!every) return;
  const std::set<int> seen(order.begin(), order.end());
  std::string missing;  // which instants did not come, for a reader of a failure
  for (int k = 0; k < instants; ++k) {
    if (seen.count(k) == 0) missing += (missing.empty() ? "; missing " : ", ") + std::to_string(k);
  }
  Check(static_cast<int>(seen.size()) == instants && !seen.empty() && *seen.begin() == 0 &&
            *seen.rbegin() == instants - 1,
        topic + ": every instant of the CSV (" + std::to_string(seen.size()) + " of " +
            std::to_string(instants) + missing + ")");
}

// The estimated and the true head pose, and the pose covariance, against the run's CSV.
void CheckPoses(const Received& got, const std::vector<Row>& rows) {
  const auto& poses = got.poses;
  const auto& true_poses = got.true_poses;
  const int instants = static_cast<int>(rows.size());
  // Every sample may not arrive (volatile QoS, as ROS 2's default): nearly all must.
  Check(poses.size() * 10 >= static_cast<std::size_t>(instants) * 9,
        "robot/pose: " + std::to_string(poses.size()) + " of " + std::to_string(instants + 1) +
            " estimates (prior included)");
  Check(
      true_poses.size() * 10 >= static_cast<std::size_t>(instants) * 9,
      "robot/true_pose: " + std::to_string(true_poses.size()) + " of " + std::to_string(instants));

  int pose_mismatch = 0, covariance_mismatch = 0, asymmetric = 0, truth_mismatch = 0, checked = 0;
  for (const auto& [k, pose] : poses) {
    if (k < 0 || k >= instants || pose.header.frame_id != "world") continue;
    // The prior and instant 0 share a stamp; the later one (after instant 0) is kept.
    const Row& row = rows[static_cast<std::size_t>(k)];
    ++checked;
    const auto& p = pose.pose.pose.position;
    if (std::abs(p.x - row.at("est_head_x")) > 1e-12 ||
        std::abs(p.y - row.at("est_head_y")) > 1e-12) {
      ++pose_mismatch;
    }
    Eigen::Matrix<double, 6, 6> c;
    for (int i = 0; i < 36; ++i)
      c(i / 6, i % 6) = pose.pose.covariance[static_cast<std::size_t>(i)];
    if (!c.isApprox(c.transpose(), 1e-12)) ++asymmetric;
    // eq. (1) from the message's own x/y block equals the run's v_sl.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(c.topLeftCorner<2, 2>());
    const double v_sl = 0.5 * (std::sqrt(std::max(0.0, eigen.eigenvalues()[0])) +
                               std::sqrt(std::max(0.0, eigen.eigenvalues()[1])));
    if (std::abs(v_sl - row.at("v_sl")) > 1e-9 * std::max(1.0, row.at("v_sl")))
      ++covariance_mismatch;
  }
  for (const auto& [k, pose] : true_poses) {
    if (k < 0 || k >= instants) continue;
    const Row& row = rows[static_cast<std::size_t>(k)];
    if (std::abs(pose.pose.position.x - row.at("true_head_x")) > 1e-12 ||
        std::abs(pose.pose.position.y - row.at("true_head_y")) > 1e-12) {
      ++truth_mismatch;
    }
  }
  Check(checked > 0 && pose_mismatch == 0,
        "estimated head position equals the run's, " + std::to_string(checked) + " instants");
  Check(asymmetric == 0, "pose covariance symmetric");
  Check(covariance_mismatch == 0, "v_sl (eq. 1) of the pose covariance equals the run's");
  Check(truth_mismatch == 0, "true head position equals the run's");
}

// One camera's joint states and camera_info.
void CheckCamera(const Received& got, const std::vector<Row>& rows, const std::string& camera) {
  const auto& joints = got.joints;
  const auto& infos = got.infos;
  const int instants = static_cast<int>(rows.size());
  for (const std::string angle : {"pan", "tilt"}) {
    static const std::map<int, double> kNone;
    const auto found = joints.find(camera + "_" + angle);
    const auto& received = found == joints.end() ? kNone : found->second;
    int mismatch = 0;
    for (const auto& [k, value] : received) {
      if (k >= 0 && k < instants &&
          std::abs(value - rows[static_cast<std::size_t>(k)].at(camera + "_" + angle)) > 1e-12) {
        ++mismatch;
      }
    }
    Check(received.size() * 10 >= static_cast<std::size_t>(instants) * 9 && mismatch == 0,
          "joint_states " + camera + "_" + angle + ": " + std::to_string(received.size()) +
              " samples, equal to the run's view directions");
  }
  const auto left = infos.find(camera + "/left");
  const auto right = infos.find(camera + "/right");
  Check(left != infos.end() && right != infos.end(), "camera_info " + camera + " left and right");
  if (left != infos.end() && right != infos.end()) {
    const Info& l = left->second;
    const Info& r = right->second;
    const bool pinhole = l.k[0] > 0 && l.k[0] == l.k[4] &&
                         std::abs(l.k[2] - l.width / 2.0) <= 0.5 && l.k[8] == 1.0 &&
                         l.distortion_model == "plumb_bob" && l.p[3] == 0.0 && r.p[3] < 0.0 &&
                         r.p[0] == l.k[0] && l.header.frame_id == camera + "_left_optical" &&
                         r.header.frame_id == camera + "_right_optical";
    Check(pinhole, "camera_info " + camera + ": f " + std::to_string(l.k[0]) + " px, " +
                       std::to_string(l.width) + " px wide, right Tx " + std::to_string(r.p[3]));
  }
}

// The tf tree, and each camera's static frames, joint states, camera_info, frustum and duty.
void CheckFramesAndCameras(const Received& got, const std::vector<Row>& rows) {
  const auto& edges = got.edges;
  const auto& static_edges = got.static_edges;
  const auto& markers = got.markers;
  const std::pair<std::string, std::string> chain[] = {{"world", "base_footprint"},
                                                       {"base_footprint", "head"},
                                                       {"head", "wide_camera_link"},
                                                       {"head", "tele_camera_link"}};
  for (const auto& edge : chain) {
    Check(edges.count(edge) == 1, "tf " + edge.first + " -> " + edge.second);
  }
  for (const std::string camera : {"wide", "tele"}) {
    for (const auto& edge : std::vector<std::pair<std::string, std::string>>{
             {camera + "_camera_link", camera + "_camera_optical"},
             {camera + "_camera_optical", camera + "_left_optical"},
             {camera + "_camera_optical", camera + "_right_optical"}}) {
      Check(static_edges.count(edge) == 1, "tf_static " + edge.first + " -> " + edge.second);
    }
    CheckCamera(got, rows, camera);
    const auto shown = markers.find("camera/" + camera);
    const bool has = shown != markers.end() && shown->second.count({camera + "/frustum", 0}) == 1;
    Check(has && shown->second.at({camera + "/frustum", 0}).points.size() == 16,
          "markers/camera/" + camera + ": frustum of 8 lines");
    // Its duty, from its last command: "wide: localization", "tele: object 100", ...
    const bool labelled = shown != markers.end() && shown->second.count({camera + "/duty", 2}) == 1;
    const std::string text = labelled ? shown->second.at({camera + "/duty", 2}).text : "";
    Check(text.rfind(camera + ": ", 0) == 0 && text != camera + ": no command" &&
              text.size() > camera.size() + 2,
          "markers/camera/" + camera + ": duty label (got '" + text + "')");
  }
}

// The truth's markers and the estimate's covariance ellipsoids.
void CheckMarkers(const Received& got) {
  const auto& markers = got.markers;
  const auto truth = markers.find("truth");
  const auto estimate = markers.find("estimate");
  std::map<std::string, int> truth_kinds;  // namespace -> markers
  if (truth != markers.end()) {
    for (const auto& [key, marker] : truth->second) ++truth_kinds[key.first];
  }
  Check(truth_kinds["truth/landmarks"] >= 4 && truth_kinds["truth/objects"] >= 1,
        "markers/truth: landmarks and objects");
  bool ellipsoids = estimate != markers.end() && estimate->second.size() >= 5;
  if (ellipsoids) {
    for (const auto& [key, marker] : estimate->second) {
      ellipsoids = ellipsoids && marker.scale.x > 0 && marker.scale.y > 0 && marker.scale.z > 0;
    }
  }
  Check(ellipsoids, "markers/estimate: a covariance ellipsoid per feature");
}
std::string Text(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

// FNV-1a over an image's pixels, row by row (a decoded PNG and a dumped one compare by it).
std::uint64_t PixelChecksum(const cv::Mat& image) {
  std::uint64_t hash = 14695981039346656037ull;
  for (int row = 0; row < image.rows; ++row) {
    const std::uint8_t* pixels = image.ptr<std::uint8_t>(row);
    for (std::size_t i = 0; i < image.cols * image.elemSize(); ++i) {
      hash = (hash ^ pixels[i]) * 1099511628211ull;
    }
  }
  return hash;
}

// One eye's compressed images against the camera's dump of the same instants, and its
// camera_info's distortion against `distortion` (empty: zero).
void CheckImages(const Received& got, const std::string& dump_dir, const std::string& key,
                 const std::vector<double>& distortion) {
  static const std::map<int, Compressed> kNone;
  const auto found = got.images.find(key);
  const auto& images = found == got.images.end() ? kNone : found->second;
  const std::string camera = key.substr(0, key.find('/'));
  const std::string eye = key.substr(key.find('/') + 1);
  const auto info = got.infos.find(key);
  int equal = 0;
  std::string problem;
  for (const auto& [k, message] : images) {
    const cv::Mat sent = cv::imdecode(message.data, cv::IMREAD_UNCHANGED);
    const std::string dumped_path =
        dump_dir + "/" + camera + "-" + std::to_string(k) + "-" + eye + ".png";
    const cv::Mat dumped = cv::imread(dumped_path, cv::IMREAD_UNCHANGED);
    if (message.format != "mono8; png compressed" ||
        message.header.frame_id != camera + "_" + eye + "_optical") {
      problem = "format '" + message.format + "', frame " + message.header.frame_id;
    } else if (sent.empty() || sent.type() != CV_8UC1) {
      problem = "instant " + std::to_string(k) + " does not decode to mono8";
    } else if (dumped.empty()) {
      problem = "no dump " + dumped_path;
    } else if (info != got.infos.end() && (sent.cols != static_cast<int>(info->second.width) ||
                                           sent.rows != static_cast<int>(info->second.height))) {
      problem = "instant " + std::to_string(k) + " is not camera_info's size";
    } else if (sent.size() != dumped.size() || PixelChecksum(sent) != PixelChecksum(dumped)) {
      problem = "instant " + std::to_string(k) + " differs from " + dumped_path;
    } else {
      ++equal;
    }
  }
  // Best effort, as sensor data is: not every image need come, but every one that came
  // must be the camera's.
  Check(!images.empty() && problem.empty(),
        "camera/" + key + "/image_raw/compressed: " + std::to_string(equal) + " of " +
            std::to_string(images.size()) + " images equal to the camera's PNG dump" +
            (problem.empty() ? "" : " (" + problem + ")"));
  std::vector<double> expected = distortion;
  expected.resize(5, 0.0);
  std::string received = "none";
  if (info != got.infos.end()) {
    received.clear();
    for (const double k : info->second.d) received += (received.empty() ? "" : ", ") + Text(k);
  }
  Check(info != got.infos.end() && info->second.d == expected,
        "camera_info " + key + ": the lens's distortion [" + received + "]");
}

// Takes samples until the run's CSV exists (and a little after); false if it never came.
bool DispatchUntilResults(transport::Participant& participant, const std::string& csv,
                          double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!std::filesystem::exists(csv) && std::chrono::steady_clock::now() < deadline) {
    participant.Dispatch(std::chrono::milliseconds(50));
  }
  for (int i = 0; i < 10; ++i) participant.Dispatch(std::chrono::milliseconds(20));  // the tail
  if (std::filesystem::exists(csv)) return true;
  std::printf("FAIL no results file %s within %.0f s\n", csv.c_str(), timeout_s);
  return false;
}

// The listener's readers, each filling `got`; they listen while they live.
struct Subscriptions {
  std::optional<transport::Reader<PoseCov>> r1;
  std::optional<transport::Reader<Pose>> r2;
  std::optional<transport::Reader<Tf>> r3, r4;
  std::optional<transport::Reader<Joints>> r5;
  std::vector<transport::Reader<Info>> infos;
  std::vector<transport::Reader<Markers>> markers;
  std::vector<transport::Reader<Compressed>> images;
};

void Subscribe(transport::Participant& participant, const std::string& ns, double rate,
               Received& got, Subscriptions& subscriptions) {
  // ROS 2's default QoS, but a reader history that holds a whole run: this listener checks
  // every instant, and under load its thread can fall more than 10 samples behind (the
  // likely cause of one CI failure, 62 of 71 true poses, beside a 4-minute test). A
  // reader's depth is not part of QoS matching.
  transport::Qos ros = transport::QosFor(transport::QosProfile::kRosDefault);
  ros.depth = 256;  // a run has 71 instants (143 at 6 a step); Fast DDS 2.9 takes at most 400
  transport::Qos tf_static = transport::QosFor(transport::QosProfile::kLatched);
  tf_static.depth = 100;
  const auto topic = [&ns](const std::string& name) { return "rt" + ns + "/" + name; };

  // The handlers outlive this function: they capture `got` and `rate`, nothing local.
  subscriptions.r1.emplace(
      participant.CreateReader<PoseCov>(topic("robot/pose"), ros, [&got, rate](const PoseCov& m) {
        got.poses[InstantOf(m.header.stamp, rate)] = m;
        got.pose_order.push_back(InstantOf(m.header.stamp, rate));
      }));
  subscriptions.r2.emplace(
      participant.CreateReader<Pose>(topic("robot/true_pose"), ros, [&got, rate](const Pose& m) {
        got.true_poses[InstantOf(m.header.stamp, rate)] = m;
        got.true_pose_order.push_back(InstantOf(m.header.stamp, rate));
      }));
  subscriptions.r3.emplace(participant.CreateReader<Tf>("rt/tf", ros, [&got, rate](const Tf& m) {
    for (const auto& t : m.transforms) got.edges.insert({t.header.frame_id, t.child_frame_id});
  }));
  subscriptions.r4.emplace(
      participant.CreateReader<Tf>("rt/tf_static", tf_static, [&got, rate](const Tf& m) {
        for (const auto& t : m.transforms)
          got.static_edges.insert({t.header.frame_id, t.child_frame_id});
      }));
  subscriptions.r5.emplace(
      participant.CreateReader<Joints>(topic("joint_states"), ros, [&got, rate](const Joints& m) {
        for (std::size_t i = 0; i < m.name.size() && i < m.position.size(); ++i) {
          got.joints[m.name[i]][InstantOf(m.header.stamp, rate)] = m.position[i];
        }
      }));
  for (const std::string camera : {"wide", "tele"}) {
    for (const std::string eye : {"left", "right"}) {
      const std::string key = camera + "/" + eye;
      subscriptions.infos.push_back(
          participant.CreateReader<Info>(topic("camera/" + key + "/camera_info"), ros,
                                         [&got, key](const Info& m) { got.infos[key] = m; }));
    }
  }
  for (const std::string name : {"truth", "estimate", "camera/wide", "camera/tele"}) {
    subscriptions.markers.push_back(participant.CreateReader<Markers>(
        topic("markers/" + name), ros, [&got, name](const Markers& m) {
          for (const Marker& marker : m.markers) got.markers[name][{marker.ns, marker.id}] = marker;
        }));
  }
}

void SubscribeImages(transport::Participant& participant, const std::string& ns, double rate,
                     Received& got, Subscriptions& subscriptions) {
  // ROS 2's sensor-data QoS (best effort), with a reader history for a whole short run.
  transport::Qos sensor = transport::QosFor(transport::QosProfile::kSensorData);
  sensor.depth = 256;
  for (const std::string camera : {"wide", "tele"}) {
    for (const std::string eye : {"left", "right"}) {
      const std::string key = camera + "/" + eye;
      subscriptions.images.push_back(participant.CreateReader<Compressed>(
          "rt" + ns + "/camera/" + key + "/image_raw/compressed", sensor,
          [&got, key, rate](const Compressed& m) {
            got.images[key][InstantOf(m.header.stamp, rate)] = m;
          }));
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ros2_listener: checks a run's ROS 2 topics with upstream-generated types"};
  std::uint32_t domain = 0;
  std::string ns = "/viewplan";
  std::string csv;
  double rate = 100.0;
  double timeout_s = 60.0;
  app.add_option("--domain", domain, "DDS domain of the run")->required();
  app.add_option("--csv", csv, "the run's runs/<run>.csv (waited for)")->required();
  app.add_option("--namespace", ns, "ROS namespace of the run");
  app.add_option("--rate", rate, "the run's instant rate (lockstep stamps are k / rate)");
  app.add_option("--timeout", timeout_s, "seconds to wait for the run");
  bool every = false;
  app.add_flag("--every-instant", every,
               "every instant's poses must come (a replay), not nearly all (a live run)");
  std::string image_dump;
  app.add_option("--images", image_dump,
                 "also check the compressed images against the camera's PNG dump in DIR");
  std::vector<std::string> distortion_texts;
  app.add_option("--distortion", distortion_texts,
                 "CAMERA=k1,k2,p1,p2,k3: the lens's distortion (default zero)");
  CLI11_PARSE(app, argc, argv);
  std::map<std::string, std::vector<double>> distortion;
  for (const std::string& text : distortion_texts) {
    std::stringstream values(text.substr(text.find('=') + 1));
    for (std::string value; std::getline(values, value, ',');) {
      distortion[text.substr(0, text.find('='))].push_back(std::stod(value));
    }
  }

  auto participant = transport::CreateDdsParticipant({domain, "ros2_listener"});
  Received got;
  Subscriptions subscriptions;
  Subscribe(*participant, ns, rate, got, subscriptions);
  if (!image_dump.empty()) SubscribeImages(*participant, ns, rate, got, subscriptions);
  std::printf("ros2_listener: ready on domain %u\n", domain);
  std::fflush(stdout);

  if (!DispatchUntilResults(*participant, csv, timeout_s)) return 1;
  const std::vector<Row> rows = ReadCsv(csv);

  CheckPoses(got, rows);
  CheckOrder(got.pose_order, "robot/pose", static_cast<int>(rows.size()), every);
  CheckOrder(got.true_pose_order, "robot/true_pose", static_cast<int>(rows.size()), every);
  CheckFramesAndCameras(got, rows);
  CheckMarkers(got);
  if (!image_dump.empty()) {
    for (const std::string key : {"wide/left", "wide/right", "tele/left", "tele/right"}) {
      CheckImages(got, image_dump, key, distortion[key.substr(0, key.find('/'))]);
    }
  }
  std::printf("%s: %d checks failed\n", failures == 0 ? "ros2_listener ok" : "ros2_listener FAILED",
              failures);
  return failures == 0 ? 0 : 1;
}
