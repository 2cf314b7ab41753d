#include "viewplan/services/ros_outputs.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "viewplan/services/topics.hpp"

namespace viewplan::services::ros {

namespace {

namespace geometry = wire::geometry_msgs::msg;
namespace visualization = wire::visualization_msgs::msg;
using core::Matrix3d;
using core::Vector3d;

geometry::Quaternion QuaternionOf(const Matrix3d& rotation) {
  const Eigen::Quaterniond q(rotation);
  return {q.x(), q.y(), q.z(), q.w()};
}

geometry::TransformStamped Transform(const std::string& parent, const std::string& child,
                                     const Vector3d& translation, const Matrix3d& rotation,
                                     const Time& stamp) {
  geometry::TransformStamped transform;
  transform.header.stamp = stamp;
  transform.header.frame_id = parent;
  transform.child_frame_id = child;
  transform.transform.translation = {translation.x(), translation.y(), translation.z()};
  transform.transform.rotation = QuaternionOf(rotation);
  return transform;
}

wire::std_msgs::msg::ColorRGBA Colour(float r, float g, float b, float a = 1.0f) {
  return {r, g, b, a};
}

visualization::Marker MarkerAt(const std::string& frame, const std::string& ns, int id,
                               std::int32_t type, const Time& stamp) {
  visualization::Marker marker;
  marker.header.stamp = stamp;
  marker.header.frame_id = frame;
  marker.ns = ns;
  marker.id = id;
  marker.type = type;
  marker.action = visualization::Marker_Constants::ADD;
  marker.pose.orientation.w = 1.0;
  return marker;
}

}  // namespace

std::string CameraLinkFrame(const std::string& camera_name) { return camera_name + "_camera_link"; }
std::string CameraOpticalFrame(const std::string& camera_name) {
  return camera_name + "_camera_optical";
}
std::string EyeOpticalFrame(const std::string& camera_name, bool left) {
  return camera_name + (left ? "_left_optical" : "_right_optical");
}

void CheckNamespace(const std::string& ros_namespace) {
  // "/" name ("/" name)*, each name a letter followed by letters, digits and '_'. (No
  // std::regex: GCC 12 warns inside it under the sanitizers.)
  bool valid = !ros_namespace.empty() && ros_namespace.back() != '/';
  for (std::size_t i = 0; valid && i < ros_namespace.size(); ++i) {
    const char c = ros_namespace[i];
    const bool starts_name = i > 0 && ros_namespace[i - 1] == '/';
    if (i == 0) {
      valid = c == '/';
    } else if (starts_name) {
      valid = std::isalpha(static_cast<unsigned char>(c)) != 0;
    } else {
      valid = c == '/' || c == '_' || std::isalnum(static_cast<unsigned char>(c)) != 0;
    }
  }
  if (!valid) {
    throw std::invalid_argument("ROS namespace '" + ros_namespace +
                                "' is not of the form /name[/name...] (letters, digits, _)");
  }
}

std::string Topic(const std::string& ros_namespace, const std::string& name) {
  return "rt" + ros_namespace + "/" + name;
}

std::string PoseTopic(const std::string& ns) { return Topic(ns, "robot/pose"); }
std::string TruePoseTopic(const std::string& ns) { return Topic(ns, "robot/true_pose"); }
std::string JointStatesTopic(const std::string& ns) { return Topic(ns, "joint_states"); }
std::string TruthMarkersTopic(const std::string& ns) { return Topic(ns, "markers/truth"); }
std::string EstimateMarkersTopic(const std::string& ns) { return Topic(ns, "markers/estimate"); }

std::string CameraMarkersTopic(const std::string& ns, const std::string& camera_name) {
  return Topic(ns, "markers/camera/" + camera_name);
}
std::string CameraInfoTopic(const std::string& ns, const std::string& camera_name, bool left) {
  return Topic(ns, "camera/" + camera_name + (left ? "/left" : "/right") + "/camera_info");
}
std::string ImageTopic(const std::string& ns, const std::string& camera_name, bool left,
                       bool compressed) {
  return Topic(ns, "camera/" + camera_name + (left ? "/left" : "/right") + "/image_raw" +
                       (compressed ? "/compressed" : ""));
}
std::string ExternalCommandTopic(const std::string& ns, const std::string& camera_name) {
  return Topic(ns, "camera/" + camera_name + "/external_command");
}

transport::Qos DefaultQos() { return transport::QosFor(transport::QosProfile::kRosDefault); }

transport::Qos SensorDataQos() { return transport::QosFor(transport::QosProfile::kSensorData); }

transport::Qos ClockQos() { return DefaultQos(); }

transport::Qos TfQos() {
  transport::Qos qos = transport::QosFor(transport::QosProfile::kRosDefault);
  qos.depth = 100;
  return qos;
}

transport::Qos TfStaticQos() { return transport::QosFor(transport::QosProfile::kLatched); }

Matrix3d CameraLinkRotation(const core::ViewDirection& direction) {
  return core::RotationZ(direction.pan) * core::RotationY(-direction.tilt);
}

std::vector<std::string> CameraNames(const core::Scenario& scenario) {
  std::vector<std::string> names;
  for (const core::StereoCameraConfig& camera : scenario.cameras) names.push_back(camera.name);
  return names;
}

Matrix3d LinkToOptical() {
  Matrix3d optical_in_link;
  // Columns: the optical frame's x (right), y (down), z (view) in the link frame.
  optical_in_link << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return optical_in_link;
}

TFMessage RobotTransforms(const core::WalkConfig& walk, const core::Pose2& X_WF, core::Foot support,
                          const Time& stamp) {
  TFMessage message;
  message.transforms.push_back(Transform(kWorldFrame, kFootFrame, {X_WF.x, X_WF.y, 0.0},
                                         core::RotationZ(X_WF.theta), stamp));
  message.transforms.push_back(Transform(kFootFrame, kHeadFrame, core::HeadInFoot(walk, support),
                                         Matrix3d::Identity(), stamp));
  return message;
}

PoseWithCovarianceStamped HeadPose(const core::WalkConfig& walk, const core::FilterState& state,
                                   const Time& stamp) {
  PoseWithCovarianceStamped pose;
  pose.header.stamp = stamp;
  pose.header.frame_id = kWorldFrame;
  const core::Pose2 X_WF = state.robot();
  const Vector3d head = core::HeadInWorld(walk, X_WF, state.support);
  pose.pose.pose.position = {head.x(), head.y(), head.z()};
  pose.pose.pose.orientation = QuaternionOf(core::RotationZ(X_WF.theta));
  // (x, y, z, roll, pitch, yaw) <- (foot x, y, theta) through this Jacobian.
  Eigen::Matrix<double, 6, 3> J = Eigen::Matrix<double, 6, 3>::Zero();
  J.topRows<3>() = core::HeadJacobian(walk, X_WF, state.support);
  J(5, 2) = 1.0;
  const Eigen::Matrix<double, 6, 6> covariance = J * state.robot_covariance() * J.transpose();
  for (int row = 0; row < 6; ++row) {
    for (int column = 0; column < 6; ++column) {
      pose.pose.covariance[static_cast<std::size_t>(6 * row + column)] = covariance(row, column);
    }
  }
  return pose;
}

PoseStamped TrueHeadPose(const core::Truth& truth, const Time& stamp) {
  PoseStamped pose;
  pose.header.stamp = stamp;
  pose.header.frame_id = kWorldFrame;
  pose.pose.position = {truth.head.x(), truth.head.y(), truth.head.z()};
  pose.pose.orientation = QuaternionOf(core::RotationZ(truth.X_WF.theta));
  return pose;
}

TFMessage CameraTransform(const std::string& camera_name, const Vector3d& mount_offset,
                          const core::ViewDirection& direction, const Time& stamp) {
  TFMessage message;
  message.transforms.push_back(Transform(kHeadFrame, CameraLinkFrame(camera_name), mount_offset,
                                         CameraLinkRotation(direction), stamp));
  return message;
}

TFMessage CameraStaticTransforms(const std::string& camera_name,
                                 const core::StereoIntrinsics& camera) {
  TFMessage message;
  const Time zero{};
  message.transforms.push_back(Transform(CameraLinkFrame(camera_name),
                                         CameraOpticalFrame(camera_name), Vector3d::Zero(),
                                         LinkToOptical(), zero));
  for (const bool left : {true, false}) {
    const double x = (left ? -0.5 : 0.5) * camera.baseline;
    message.transforms.push_back(Transform(CameraOpticalFrame(camera_name),
                                           EyeOpticalFrame(camera_name, left), {x, 0.0, 0.0},
                                           Matrix3d::Identity(), zero));
  }
  return message;
}

JointState CameraJoints(const std::string& camera_name, const core::ViewDirection& direction,
                        const Time& stamp) {
  JointState joints;
  joints.header.stamp = stamp;
  joints.name = {camera_name + "_pan", camera_name + "_tilt"};
  joints.position = {direction.pan, direction.tilt};
  return joints;
}

CameraInfo CameraInfoOf(const std::string& camera_name, const core::EyeCalibration& eye, bool left,
                        const Time& stamp) {
  CameraInfo info;
  info.header.stamp = stamp;
  info.header.frame_id = EyeOpticalFrame(camera_name, left);
  info.width = static_cast<std::uint32_t>(eye.width);
  info.height = static_cast<std::uint32_t>(eye.height);
  info.distortion_model = "plumb_bob";
  info.d.assign(eye.D.begin(), eye.D.end());
  std::copy(eye.K.begin(), eye.K.end(), info.k.begin());
  std::copy(eye.R.begin(), eye.R.end(), info.r.begin());
  std::copy(eye.P.begin(), eye.P.end(), info.p.begin());
  return info;
}

bool MapMarkersAt(int instant) { return instant % kMapMarkersEvery == 0; }

MarkerArray TruthMarkers(const core::Truth& truth, const Time& stamp) {
  MarkerArray markers;
  const bool with_landmarks = MapMarkersAt(truth.instant);
  for (const core::TrueFeature& feature : truth.features) {
    const bool landmark = feature.kind == core::FeatureKind::kLandmark;
    if (landmark && !with_landmarks) continue;
    auto marker = MarkerAt(
        kWorldFrame, landmark ? "truth/landmarks" : "truth/objects", static_cast<int>(feature.id),
        landmark ? visualization::Marker_Constants::CUBE : visualization::Marker_Constants::SPHERE,
        stamp);
    marker.pose.position = {feature.position.x(), feature.position.y(), feature.position.z()};
    marker.scale = {0.15, 0.15, 0.15};
    marker.color = landmark ? Colour(0.1f, 0.1f, 0.1f) : Colour(0.9f, 0.1f, 0.1f);
    markers.markers.push_back(marker);
  }
  return markers;
}

namespace {

/// A feature's estimate as its 2-sigma ellipsoid: axes along the covariance's eigenvectors.
visualization::Marker EllipsoidOf(std::uint32_t id, core::FeatureKind kind, const Vector3d& p,
                                  const Matrix3d& covariance, const Time& stamp) {
  const bool landmark = kind == core::FeatureKind::kLandmark;
  auto marker = MarkerAt(kWorldFrame, landmark ? "estimate/landmarks" : "estimate/objects",
                         static_cast<int>(id), visualization::Marker_Constants::SPHERE, stamp);
  marker.pose.position = {p.x(), p.y(), p.z()};
  const Eigen::SelfAdjointEigenSolver<Matrix3d> eigen(covariance);
  Matrix3d axes = eigen.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  marker.pose.orientation = QuaternionOf(axes);
  const Vector3d sigma = eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  marker.scale = {4.0 * sigma.x(), 4.0 * sigma.y(), 4.0 * sigma.z()};
  marker.color = landmark ? Colour(0.2f, 0.4f, 1.0f, 0.6f) : Colour(1.0f, 0.5f, 0.0f, 0.6f);
  return marker;
}

}  // namespace

MarkerArray EstimateMarkers(const core::FilterState& localization, const core::FilterState* tracker,
                            int instant, const Time& stamp,
                            const std::vector<core::FilterState::NewFeature>& held) {
  const bool with_held = MapMarkersAt(instant);
  MarkerArray markers;
  for (const core::FilterState* state : {&localization, tracker}) {
    if (state == nullptr) continue;
    for (const core::FeatureSlot& slot : state->features) {
      markers.markers.push_back(EllipsoidOf(slot.id, slot.kind, state->position(slot),
                                            state->position_covariance(slot), stamp));
    }
    if (state == &localization && with_held) {
      for (const core::FilterState::NewFeature& landmark : held) {
        markers.markers.push_back(EllipsoidOf(landmark.id, landmark.kind, landmark.p_W,
                                              landmark.position_covariance, stamp));
      }
    }
  }
  return markers;
}

CameraDuty DutyOf(const wire::viewplan_msgs::msg::ViewCommand* command, const std::string& why) {
  using Serves = CameraDuty::Serves;
  if (command == nullptr) return {Serves::kNothing, 0, why};
  if (command->task == wire::viewplan_msgs::msg::ViewCommand_Constants::TASK_SL) {
    return {Serves::kLocalization, 0, "localization"};
  }
  if (command->has_target) {
    return {Serves::kObject, command->target_id, "object " + std::to_string(command->target_id)};
  }
  return {Serves::kTracking, 0, "tracking"};  // object tracking with no object in view
}

namespace {

wire::std_msgs::msg::ColorRGBA DutyColour(const CameraDuty& duty) {
  switch (duty.serves) {
    case CameraDuty::Serves::kLocalization:
      return Colour(0.0f, 0.7f, 0.0f);
    case CameraDuty::Serves::kTracking:
      return Colour(0.6f, 0.0f, 0.8f);
    case CameraDuty::Serves::kNothing:
      return Colour(0.5f, 0.5f, 0.5f);
    case CameraDuty::Serves::kObject:
      break;
  }
  // An object's hue from its id (golden-ratio steps: neighbouring ids far apart), kept
  // off the localization green.
  const double hue =
      std::fmod(0.75 + 0.618033988749895 * static_cast<double>(duty.object % 1000), 1.0);
  const double shifted = hue > 0.25 && hue < 0.42 ? hue + 0.17 : hue;
  const auto channel = [shifted](double offset) {
    const double x = std::fabs(std::fmod(shifted * 6.0 + offset, 6.0) - 3.0) - 1.0;
    return static_cast<float>(std::clamp(x, 0.0, 1.0));
  };
  return Colour(channel(0.0), channel(4.0), channel(2.0));
}

}  // namespace

MarkerArray CameraMarkers(const std::string& camera_name, const core::StereoIntrinsics& camera,
                          const Time& stamp, const CameraDuty& duty, double range) {
  MarkerArray markers;
  const std::string frame = CameraOpticalFrame(camera_name);
  auto frustum = MarkerAt(frame, camera_name + "/frustum", 0,
                          visualization::Marker_Constants::LINE_LIST, stamp);
  frustum.scale.x = 0.01;
  frustum.color = DutyColour(duty);
  const double half = range * (camera.image_size / 2.0) / camera.focal_px;
  const geometry::Point apex{0.0, 0.0, 0.0};
  const geometry::Point corners[] = {
      {-half, -half, range}, {half, -half, range}, {half, half, range}, {-half, half, range}};
  for (int i = 0; i < 4; ++i) {
    frustum.points.push_back(apex);
    frustum.points.push_back(corners[i]);
    frustum.points.push_back(corners[i]);
    frustum.points.push_back(corners[(i + 1) % 4]);
  }
  markers.markers.push_back(frustum);
  auto arrow =
      MarkerAt(frame, camera_name + "/direction", 1, visualization::Marker_Constants::ARROW, stamp);
  arrow.points = {apex, {0.0, 0.0, range}};
  arrow.scale = {0.02, 0.05, 0.1};
  arrow.color = frustum.color;
  markers.markers.push_back(arrow);
  auto label = MarkerAt(frame, camera_name + "/duty", 2,
                        visualization::Marker_Constants::TEXT_VIEW_FACING, stamp);
  label.pose.position = {0.0, -0.15, range};  // just above the arrow's tip (optical y is down)
  label.scale.z = 0.15;                       // text height [m]
  label.color = frustum.color;
  label.text = camera_name + ": " + duty.text;
  markers.markers.push_back(label);
  return markers;
}

}  // namespace viewplan::services::ros
