// A camera process: one stereo camera on its pan/tilt head.
// Registered as a service of its kind (service_registry.hpp) by camera_service.cpp.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>

#include "camera_images.hpp"
#include "image_source.hpp"
#include "viewplan/core/world.hpp"
#include "viewplan/imaging/image_camera.hpp"
#include "viewplan/services/ros_outputs.hpp"
#include "viewplan/services/run_settings.hpp"
#include "viewplan/services/sample_checks.hpp"
#include "viewplan/services/service.hpp"
#include "viewplan/services/wire_convert.hpp"
#include "viewplan/transport/transport.hpp"

namespace viewplan::services {

/// One stereo camera: at each truth, observes from its commanded direction with its own
/// noise stream, and publishes what it saw.
class CameraService final : public Service {
 public:
  CameraService(transport::Participant& participant, const RunSettings& settings,
                core::CameraIndex camera);
  bool Finished() const override;
  std::optional<std::string> WaitingFor() const override;
  int last_instant() const override { return last_instant_; }
  /// With the image model, logs what its images gave over the run.
  void Stop() override;

 private:
  void OnCommand(const msg::ViewCommand& command);
  void OnTruth(const msg::GroundTruth& truth);
  void MeasurePending();
  /// What it sees of `truth` at `instant` from `direction`, by its camera model (and, with
  /// --source video: or device:, in that source's images of the instant).
  std::vector<core::Observation> Observe(int instant, const core::Truth& truth,
                                         const core::ViewDirection& direction);
  /// Its frame, intrinsics and field of view, and the images of `instant` if it has them.
  /// The camera's tf, joint states, camera_info and markers (its frustum shows `duty`).
  void PublishForRos(const core::ViewDirection& direction, int instant, const ros::Time& stamp,
                     const ros::CameraDuty& duty);
  void OnExternalCommand(const ros::JointState& command);

  RunSettings settings_;
  SampleChecks checks_;  // of every sample it takes in
  core::CameraIndex camera_;
  std::string name_;  // the camera's: its topics, frames and files
  core::StereoIntrinsics intrinsics_;
  std::unique_ptr<const imaging::ImageCamera> image_camera_;  // the image model only
  core::StereoCalibration calibration_;        // what it measures with; published as camera_info
  std::unique_ptr<ImageSource> image_source_;  // the image model's, when it does not render
  imaging::ImageCounts image_counts_;          // summed over the run
  cv::Mat left_image_, right_image_;           // the image model's, of the newest instant
  std::mt19937_64 rng_;
  int instants_ = 0;
  int last_instant_ = -1;
  std::map<std::uint32_t, msg::ViewCommand> commands_;
  std::optional<msg::ViewCommand> latest_command_;  // real time: the direction it keeps
  std::optional<core::ViewDirection> external_;     // from ROS 2, when accepted
  std::map<std::uint32_t, core::Truth> pending_truth_;
  transport::Reader<msg::ViewCommand> command_reader_;
  transport::Writer<msg::StereoMeasurement> measurement_writer_;
  transport::Reader<msg::GroundTruth> truth_reader_;
  // ROS 2: its joint angles, pan/tilt frame, intrinsics and field of view.
  transport::Writer<ros::TFMessage> ros_tf_;
  transport::Writer<ros::TFMessage> ros_tf_static_;
  transport::Writer<ros::JointState> ros_joints_;
  transport::Writer<ros::CameraInfo> ros_left_info_;
  transport::Writer<ros::CameraInfo> ros_right_info_;
  transport::Writer<ros::MarkerArray> ros_markers_;
  std::optional<CameraImages> images_;  // the image model only
  std::optional<transport::Reader<ros::JointState>> external_commands_;
};

}  // namespace viewplan::services
