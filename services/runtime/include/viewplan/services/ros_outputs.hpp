// What the services publish for ROS 2 users: standard message types on `rt/` topics under
// a namespace (default /viewplan), ROS 2 default QoS, no partitions (docs/ros2.md lists
// them). Nothing here links ROS 2: compatibility is on the wire.
//
// Frames (REP 103/105 style; docs/ros2.md):
//   world -> base_footprint (support foot, estimated) -> head
//         -> <cam>_camera_link (pan/tilt; x along the view) -> <cam>_camera_optical
//            (z along the view, x right, y down; stereo centre)
//         -> <cam>_left_optical, <cam>_right_optical (static, -/+ baseline/2 along x)
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "viewplan/core/camera_calibration.hpp"
#include "viewplan/core/roles.hpp"
#include "viewplan/core/world.hpp"
#include "viewplan/services/run_settings.hpp"
#include "viewplan/transport/transport.hpp"
#include "viewplan/wire/geometry_msgs/msg/PoseStamped.hpp"
#include "viewplan/wire/geometry_msgs/msg/PoseWithCovarianceStamped.hpp"
#include "viewplan/wire/rosgraph_msgs/msg/Clock.hpp"
#include "viewplan/wire/sensor_msgs/msg/CameraInfo.hpp"
#include "viewplan/wire/sensor_msgs/msg/CompressedImage.hpp"
#include "viewplan/wire/sensor_msgs/msg/Image.hpp"
#include "viewplan/wire/sensor_msgs/msg/JointState.hpp"
#include "viewplan/wire/tf2_msgs/msg/TFMessage.hpp"
#include "viewplan/wire/viewplan_msgs/msg/ViewCommand.hpp"
#include "viewplan/wire/visualization_msgs/msg/MarkerArray.hpp"

namespace viewplan::services::ros {

using Time = wire::builtin_interfaces::msg::Time;
using TFMessage = wire::tf2_msgs::msg::TFMessage;
using PoseStamped = wire::geometry_msgs::msg::PoseStamped;
using PoseWithCovarianceStamped = wire::geometry_msgs::msg::PoseWithCovarianceStamped;
using JointState = wire::sensor_msgs::msg::JointState;
using CameraInfo = wire::sensor_msgs::msg::CameraInfo;
using Image = wire::sensor_msgs::msg::Image;
using CompressedImage = wire::sensor_msgs::msg::CompressedImage;
using MarkerArray = wire::visualization_msgs::msg::MarkerArray;
using Clock = wire::rosgraph_msgs::msg::Clock;

inline constexpr const char* kWorldFrame = "world";
inline constexpr const char* kFootFrame = "base_footprint";
inline constexpr const char* kHeadFrame = "head";
std::string CameraLinkFrame(const std::string& camera_name);             // "wide_camera_link"
std::string CameraOpticalFrame(const std::string& camera_name);          // "wide_camera_optical"
std::string EyeOpticalFrame(const std::string& camera_name, bool left);  // "wide_left_optical"

/// "rt/tf", "rt/tf_static" (no namespace, as ROS 2 has them), and "rt" + ns + "/" + name.
inline constexpr const char* kTfTopic = "rt/tf";
inline constexpr const char* kTfStaticTopic = "rt/tf_static";
/// Simulation time, global as in ROS 2: the world's in lockstep runs, a replay's.
inline constexpr const char* kClockTopic = "rt/clock";
std::string Topic(const std::string& ros_namespace, const std::string& name);
/// Throws std::invalid_argument unless `ros_namespace` is "/" + ROS name tokens.
void CheckNamespace(const std::string& ros_namespace);

// The topics of the table in docs/ros2.md, in namespace `ns`.
std::string PoseTopic(const std::string& ns);             // robot/pose
std::string TruePoseTopic(const std::string& ns);         // robot/true_pose
std::string JointStatesTopic(const std::string& ns);      // joint_states
std::string TruthMarkersTopic(const std::string& ns);     // markers/truth
std::string EstimateMarkersTopic(const std::string& ns);  // markers/estimate
std::string CameraMarkersTopic(const std::string& ns, const std::string& camera_name);
std::string CameraInfoTopic(const std::string& ns, const std::string& camera_name, bool left);
/// camera/<name>/{left,right}/image_raw (sensor_msgs/Image), and image_transport's
/// .../image_raw/compressed (sensor_msgs/CompressedImage) with `compressed`.
std::string ImageTopic(const std::string& ns, const std::string& camera_name, bool left,
                       bool compressed);
std::string ExternalCommandTopic(const std::string& ns, const std::string& camera_name);

/// ROS 2's default QoS (reliable, volatile, keep-last 10).
transport::Qos DefaultQos();
/// ROS 2's sensor-data QoS (best effort, volatile, keep-last 5): the images'.
transport::Qos SensorDataQos();
/// /tf's as tf2_ros's TransformBroadcaster offers it: reliable, volatile, keep-last 100.
transport::Qos TfQos();
/// /tf_static's as tf2_ros's StaticTransformBroadcaster offers it: reliable,
/// transient-local, keep-last 1, so each publisher's one sample must hold all its frames.
transport::Qos TfStaticQos();
/// /clock's: ROS 2's default (rclcpp's clock subscription, best effort and keep-last 1,
/// matches it). Not keep-last 1: a writer that deep drops samples a reader has not yet
/// acknowledged (Fast DDS did, 3 of 71 in a lockstep run), and a recording wants them all.
transport::Qos ClockQos();

template <class T>
struct TypeTag {
  using Type = T;
};
/// Every topic the services publish for ROS 2, once each, with its type and QoS:
/// visit(topic, qos, TypeTag<Type>{}) (the recorder subscribes to all of them). The
/// cameras' images are among them as `images` (--ros-images) has them; `cameras` are their
/// names.
template <class Visitor>
void ForEachRosOutput(const std::string& ns, const std::vector<std::string>& cameras,
                      RosImages images, Visitor&& visit) {
  visit(PoseTopic(ns), DefaultQos(), TypeTag<PoseWithCovarianceStamped>{});
  visit(TruePoseTopic(ns), DefaultQos(), TypeTag<PoseStamped>{});
  visit(std::string(kTfTopic), TfQos(), TypeTag<TFMessage>{});
  visit(std::string(kTfStaticTopic), TfStaticQos(), TypeTag<TFMessage>{});
  visit(std::string(kClockTopic), ClockQos(), TypeTag<Clock>{});
  visit(JointStatesTopic(ns), DefaultQos(), TypeTag<JointState>{});
  visit(TruthMarkersTopic(ns), DefaultQos(), TypeTag<MarkerArray>{});
  visit(EstimateMarkersTopic(ns), DefaultQos(), TypeTag<MarkerArray>{});
  for (const std::string& camera_name : cameras) {
    visit(CameraMarkersTopic(ns, camera_name), DefaultQos(), TypeTag<MarkerArray>{});
    for (bool left : {true, false}) {
      visit(CameraInfoTopic(ns, camera_name, left), DefaultQos(), TypeTag<CameraInfo>{});
      if (images == RosImages::kRaw) {
        visit(ImageTopic(ns, camera_name, left, false), SensorDataQos(), TypeTag<Image>{});
      } else if (images == RosImages::kCompressed) {
        visit(ImageTopic(ns, camera_name, left, true), SensorDataQos(), TypeTag<CompressedImage>{});
      }
    }
  }
}

/// The names of `scenario`'s cameras, in its order.
std::vector<std::string> CameraNames(const core::Scenario& scenario);

/// head -> <cam>_camera_link: pan about z, then tilt (up is a negative pitch).
core::Matrix3d CameraLinkRotation(const core::ViewDirection& direction);
/// <cam>_camera_link -> <cam>_camera_optical.
core::Matrix3d LinkToOptical();

/// world -> base_footprint -> head of the estimated robot.
TFMessage RobotTransforms(const core::WalkConfig& walk, const core::Pose2& X_WF, core::Foot support,
                          const Time& stamp);
/// The estimated head pose with its covariance (position from the foot's covariance
/// through the head's Jacobian; yaw is the foot's; z, roll and pitch are known).
PoseWithCovarianceStamped HeadPose(const core::WalkConfig& walk, const core::FilterState& state,
                                   const Time& stamp);
/// The true head pose (simulation only).
PoseStamped TrueHeadPose(const core::Truth& truth, const Time& stamp);

/// head -> <cam>_camera_link for the direction applied.
TFMessage CameraTransform(const std::string& camera_name, const core::Vector3d& mount_offset,
                          const core::ViewDirection& direction, const Time& stamp);
/// <cam>_camera_link -> optical -> left/right optical (static).
TFMessage CameraStaticTransforms(const std::string& camera_name,
                                 const core::StereoIntrinsics& camera);
/// <cam>_pan and <cam>_tilt [rad].
JointState CameraJoints(const std::string& camera_name, const core::ViewDirection& direction,
                        const Time& stamp);
/// The left or right camera of a stereo head: its calibration (core::StereoCalibrationOf
/// of the scenario's lens, or a camera's --calibration) as plumb_bob camera_info; the right
/// camera's projection has Tx = -f' * baseline, as ROS stereo expects.
CameraInfo CameraInfoOf(const std::string& camera_name, const core::EyeCalibration& eye, bool left,
                        const Time& stamp);

/// Instants between two repetitions of the markers that do not change: the true landmarks
/// and the landmarks the localization filter holds at their priors. A viewer keeps a marker
/// until one of the same namespace and id replaces it, so a live viewer needs them once; the
/// repetition is for one that joins late (these topics keep no history). Sent every instant,
/// they were most of run.mcap on a 1 000-landmark map (about 600 kB an instant).
inline constexpr int kMapMarkersEvery = 100;
/// Whether the markers of `instant` repeat those that do not change (kMapMarkersEvery).
bool MapMarkersAt(int instant);

/// Objects (spheres) where they truly are, and at MapMarkersAt(truth.instant) the
/// landmarks (cubes) too.
MarkerArray TruthMarkers(const core::Truth& truth, const Time& stamp);
/// Estimated landmarks and objects of `instant`, each a 2-sigma covariance ellipsoid, and at
/// MapMarkersAt(instant) the landmarks outside the localization filter (`held`: those it
/// holds out at their priors, and those it parks), after its own.
MarkerArray EstimateMarkers(const core::FilterState& localization, const core::FilterState* tracker,
                            int instant, const Time& stamp,
                            const std::vector<core::FilterState::NewFeature>& held = {});
/// What a camera's direction serves (issue 40): the command's task and target, or why
/// there is none ("external": a ROS 2 command; "no command": none has come yet).
struct CameraDuty {
  /// Localization; an object (`object`); object tracking with no object in view; nothing.
  enum class Serves { kLocalization, kObject, kTracking, kNothing } serves = Serves::kNothing;
  std::uint32_t object = 0;  ///< kObject's id
  std::string text;          ///< the label: "localization", "object 100", "tracking", or the `why`
};
/// The duty `command` (its task and target) gives; without one, `why` ("no command", "external").
CameraDuty DutyOf(const wire::viewplan_msgs::msg::ViewCommand* command, const std::string& why);

/// The camera's field-of-view frustum (to `range` metres) and its view direction, coloured
/// by its duty (localization green, an object by its id's hue, none grey), and a label at
/// the arrow's tip, "<camera>: <duty>".
MarkerArray CameraMarkers(const std::string& camera_name, const core::StereoIntrinsics& camera,
                          const Time& stamp, const CameraDuty& duty, double range = 3.0);

}  // namespace viewplan::services::ros
