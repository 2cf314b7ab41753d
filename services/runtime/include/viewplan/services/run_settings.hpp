// What every service of a run is told: the scenario, the strategy, the seed and how the
// run advances. `viewplan run` passes the same settings to every process it starts.
#pragma once

#include <chrono>
#include <cstdint>
#include <istream>
#include <string>

#include "viewplan/core/camera_calibration.hpp"
#include "viewplan/core/scenario.hpp"
#include "viewplan/transport/ros_graph.hpp"

namespace viewplan::services {

enum class Mode {
  /// An instant starts only when every message of the previous one has arrived.
  kLockstep,
  /// The world advances on a clock; a command that is late is a deadline miss.
  kRealtime,
};

/// What the recorder writes beside the run's CSVs (recorder/mcap_recording.hpp).
enum class Record {
  kMcap,  ///< DIR/runs/<strategy>-seed<N>.mcap: every ROS 2 topic it sees (docs/ros2.md)
  kNone,  ///< the CSVs and the .json only
};

/// What the cameras of the image model publish of their images for ROS 2 (docs/ros2.md).
enum class RosImages {
  kNone,        ///< nothing: the default (a tele pair is 6.4 MB an instant)
  kRaw,         ///< sensor_msgs/Image, mono8, on rt/<ns>/camera/<name>/{left,right}/image_raw
  kCompressed,  ///< sensor_msgs/CompressedImage, PNG, on .../image_raw/compressed
};

/// Where the image model's cameras take their images from (services/camera/image_source.hpp).
/// Their view is still commanded and recorded when they do not render, but not executed
/// (the images are what they are). In a path, "{camera}" stands for the camera's name.
struct CameraSource {
  enum class Kind {
    kRender,  ///< "render": they render the simulated scene (the default)
    /// "video:PATH": a directory: they read PATH/<camera>-<instant>-{left,right}.png, the
    /// layout --image-dump writes; a file: a stereo video, side by side, frame k instant k.
    kVideo,
    /// "device:PATH": a stereo camera (V4L2, side by side), the newest frame each instant.
    kDevice,
  };
  Kind kind = Kind::kRender;
  std::string path;  ///< kVideo, kDevice: the directory, file or device
  bool operator==(const CameraSource&) const = default;
};

/// The scenario a run uses when none is named: the paper's dynamic one.
inline constexpr const char* kDefaultScenarioPath =
    VIEWPLAN_SOURCE_DIR "/scenarios/paper_dynamic.yaml";

struct RunSettings {
  std::string scenario_path = kDefaultScenarioPath;
  /// Loaded from scenario_path (LoadScenario); not a setting of its own.
  core::Scenario scenario;
  core::Strategy strategy = core::Strategy::kS3;
  std::uint64_t seed = 1;
  /// The DDS domain of the run (0-232).
  std::uint32_t domain = 0;
  Mode mode = Mode::kLockstep;
  /// Real-time mode: instants per second.
  double rate_hz = 100.0;
  /// Lockstep: how long a service waits for an expected message before it reports it.
  std::chrono::milliseconds timeout{10000};
  /// ROS 2 namespace of the standard topics (ros_outputs.hpp): rt/<namespace>/..., and of
  /// the services' ROS 2 nodes.
  std::string ros_namespace = "/viewplan";
  /// Whose layout of ros_discovery_info the services publish (transport/ros_graph.hpp):
  /// Humble's 24-byte Gids or Iron's and later's 16.
  transport::RosDistro ros_distro = transport::RosDistro::kJazzy;
  /// Cameras take their direction from rt/<ns>/camera/<name>/external_command
  /// (sensor_msgs/JointState) when one has come; the planners' commands still pace the run.
  bool accept_external_commands = false;
  /// Services wait for this many ROS 2 subscribers on each of their ROS 2 topics before
  /// they report READY (so a viewer sees the whole run); 0: do not wait.
  int ros_subscribers = 0;
  /// Every service records its receive and compute times and writes them to
  /// <timing_dir>/<service>.csv when the run stops (`viewplan bench latency`); empty: off.
  std::string timing_dir;
  /// The service's checkpoint file (real time with restarts: the estimator's,
  /// services/estimator/estimator_checkpoint.hpp, and S4's assigner's,
  /// services/assigner/assigner_checkpoint.hpp); empty: none.
  std::string checkpoint_path;
  /// DDS between the processes over UDP only, never shared memory (Fast DDS: a service
  /// restarted after a kill could otherwise be left deaf; `viewplan run --restarts` sets it).
  bool udp_only = false;
  /// Faults injected into what every service receives (transport/faults.hpp), e.g.
  /// "delay=0..20,reorder=0.1,duplicate=0.05,drop=0,seed=3"; empty: none.
  std::string faults;
  /// What the recorder writes beside the CSVs.
  Record record = Record::kMcap;
  /// The image model's cameras' images for ROS 2 viewers.
  RosImages ros_images = RosImages::kNone;
  /// Debug: the image model's cameras write every image they render to
  /// DIR/<camera>-<instant>-{left,right}.png; empty: off.
  std::string image_dump_dir;
  /// The image model's cameras' images: rendered, or read from a recorded sequence.
  CameraSource camera_source;
  /// The image model's cameras measure with the stereo calibration in
  /// DIR/<camera>-{left,right}.yaml (ROS camera_info YAML, LoadCalibration) instead of the
  /// scenario's lens; empty: the scenario's.
  std::string calibration_dir;

  /// The one list of the run's settings: each is named once here, with its help text, and
  /// every reader and writer visits this list: the command lines of `viewplan run` and of
  /// every service (AddSettingOptions), the environment of a service in a container
  /// (VIEWPLAN_<NAME>, read by the same options), the arguments the supervisor gives the
  /// processes it starts (SettingArguments), and the run's JSON (SettingValues). After
  /// Drake's Serialize(Archive*) with DRAKE_NVP. A new setting: a member, a line in
  /// VisitSettingsOf below, and its use. `visit(name, member, help)`; the name is the
  /// option without its "--", then any older names it is still known by, after commas.
  template <class Visitor>
  void VisitSettings(Visitor&& visit) {
    VisitSettingsOf(*this, visit);
  }
  template <class Visitor>
  void VisitSettings(Visitor&& visit) const {
    VisitSettingsOf(*this, visit);
  }

 private:
  // The list itself, for a RunSettings or a const one.
  template <class Self, class Visitor>
  static void VisitSettingsOf(Self& self, Visitor& visit) {
    visit("scenario", self.scenario_path, "scenario YAML file");
    visit("strategy", self.strategy, "S1, S2, S3 or S4");
    visit("seed", self.seed, "run seed (walk and camera noise)");
    visit("domain", self.domain, "DDS domain id of the run (0-232)");
    visit("mode", self.mode, "lockstep (deterministic) or realtime");
    visit("rate", self.rate_hz, "real-time mode: instants per second");
    visit("timeout", self.timeout, "lockstep: seconds a service waits for an expected message");
    visit("ros-namespace", self.ros_namespace,
          "namespace of the ROS 2 topics (rt/<namespace>/...) and nodes, see docs/ros2.md");
    visit("ros-distro", self.ros_distro,
          "ROS 2 release whose ros_discovery_info layout the services' nodes are announced in "
          "(Humble's Gids are 24 bytes, later ones' 16), see docs/ros2.md");
    visit("accept-external-commands,external-commands", self.accept_external_commands,
          "cameras take pan/tilt from ROS 2 (rt/<ns>/camera/<name>/external_command, "
          "sensor_msgs/JointState) once one has come; see docs/ros2.md");
    visit("ros-subscribers", self.ros_subscribers,
          "start only when every ROS 2 topic has this many subscribers (a viewer, a "
          "recorder), so they see the whole run (0-1000)");
    visit("timing-dir", self.timing_dir,
          "write each service's receive and compute times to DIR/<service>.csv when the run "
          "stops (viewplan bench latency)");
    visit("checkpoint", self.checkpoint_path,
          "estimator, assigner: keep its state in FILE after every instant and resume from it "
          "when started again (real time; `viewplan run --restarts` gives them one)");
    visit("udp-only", self.udp_only,
          "DDS between processes over UDP only, never shared memory (Fast DDS; set by "
          "`viewplan run --restarts`, see docs/reliability.md)");
    visit("faults", self.faults,
          "inject faults into what every service receives, for tests: delay=MIN..MAX (ms), "
          "reorder=P, duplicate=P, drop=P, seed=N, topics=TEXT, comma-separated "
          "(docs/reliability.md)");
    visit("record", self.record,
          "mcap: the recorder also writes runs/<strategy>-seed<N>.mcap, every ROS 2 topic it "
          "sees, which ros2 bag and Foxglove open (docs/ros2.md); none: only the CSVs");
    visit("ros-images", self.ros_images,
          "cameras of the image model publish their left and right images for ROS 2 viewers: "
          "raw (sensor_msgs/Image on rt/<ns>/camera/<name>/{left,right}/image_raw), compressed "
          "(sensor_msgs/CompressedImage, PNG, on .../image_raw/compressed) or none; "
          "docs/ros2.md");
    visit("image-dump", self.image_dump_dir,
          "debug: cameras of the image model write every image they render to "
          "DIR/<camera>-<instant>-{left,right}.png");
    visit("source", self.camera_source,
          "where cameras of the image model take their images: render (the simulated scene), "
          "video:DIR (DIR/<camera>-<instant>-{left,right}.png, as --image-dump writes them), "
          "video:FILE (a side-by-side stereo video, frame k at instant k) or device:PATH (a "
          "side-by-side stereo camera); {camera} in a path is the camera's name; the view is "
          "commanded but not executed; docs/model.md");
    visit("calibration", self.calibration_dir,
          "cameras of the image model measure with the stereo calibration in "
          "DIR/<camera>-{left,right}.yaml (ROS camera_info YAML, as camera_calibration writes "
          "it) instead of the scenario's lens, which still renders; docs/model.md");
  }
};

/// Real time: how long after the data of an instant may still be used; older data (a
/// restarted service's backlog, a sample that was held up) is skipped: three instants,
/// and 20 ms for the scheduling of a loaded host.
std::chrono::nanoseconds StaleAfter(const RunSettings& settings);

/// The run a checkpoint is of, as its second line says: strategy, seed and scenario name
/// ("S3 1 paper_dynamic"); a checkpoint of another run is refused.
std::string RunIdentity(const RunSettings& settings);

/// A checkpoint file's first two lines: its kind (`magic`) and RunIdentity.
std::string CheckpointHeader(const std::string& magic, const RunSettings& settings);
/// Reads them from `in`; throws std::runtime_error if they are not `magic`'s of this run.
void ReadCheckpointHeader(std::istream& in, const std::string& magic, const RunSettings& settings);

/// A service's name as a file name: "camera/wide" -> "camera-wide" (its log, its timing
/// file, its DDS Security identity).
std::string ServiceFileStem(const std::string& service);

/// A service's ROS 2 node name: "camera/wide" -> "camera_wide" (docs/ros2.md).
std::string RosNodeNameOf(const std::string& service);

/// <timing_dir>/<service>.csv, "camera/wide" -> "camera-wide.csv"; empty without a dir.
std::string TimingPath(const RunSettings& settings, const std::string& service);

/// The text of a scenario file; throws std::runtime_error if it cannot be read.
std::string ReadScenarioText(const std::string& path);

/// Reads and validates a scenario file (core::ParseScenario); throws core::ScenarioError
/// naming the file, or std::runtime_error if it cannot be read.
core::Scenario LoadScenarioFile(const std::string& path);

/// DIR/<camera>-left.yaml or -right.yaml: one eye's calibration file.
std::string CalibrationPath(const std::string& dir, const std::string& camera, bool left);

/// The stereo calibration of `camera` in `dir` (CalibrationPath; core::ParseEyeCalibration,
/// core::MakeStereoCalibration); throws core::CalibrationError naming the file (also one that
/// cannot be read) and the key.
core::StereoCalibration LoadCalibration(const std::string& dir, const std::string& camera);

using core::ParseStrategy;  // "S1" .. "S4" (scenario.hpp)
/// "lockstep", "realtime" -> the mode; throws std::invalid_argument otherwise.
Mode ParseMode(const std::string& name);
const char* ModeName(Mode mode);
/// "mcap", "none" -> the recording; throws std::invalid_argument otherwise.
Record ParseRecord(const std::string& name);
const char* RecordName(Record record);
/// "none", "raw", "compressed" -> the images; throws std::invalid_argument otherwise.
RosImages ParseRosImages(const std::string& name);
const char* RosImagesName(RosImages images);
/// "render", "video:PATH", "device:PATH" -> the source; throws std::invalid_argument
/// otherwise.
CameraSource ParseCameraSource(const std::string& text);
std::string CameraSourceName(const CameraSource& source);

}  // namespace viewplan::services
