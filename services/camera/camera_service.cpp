#include "camera_service.hpp"

#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>

#include "viewplan/services/joined.hpp"
#include "viewplan/services/ros_outputs.hpp"
#include "viewplan/services/service_registry.hpp"
#include "viewplan/services/topics.hpp"

namespace viewplan::services {

namespace {

// Real time, before any command has come: the camera looks straight ahead.
constexpr std::uint32_t kNoCommand = std::numeric_limits<std::uint32_t>::max();

}  // namespace

CameraService::CameraService(transport::Participant& participant, const RunSettings& settings,
                             core::CameraIndex camera)
    : settings_(settings),
      checks_(settings),
      camera_(camera),
      name_(core::CameraName(settings.scenario, camera)),
      intrinsics_(core::MakeIntrinsics(core::CameraConfigOf(settings.scenario, camera))),
      rng_(core::StreamSeed(settings.seed, core::CameraStream(camera))),
      instants_(static_cast<int>(core::Schedule(settings.scenario.walk).size())),
      // The command reader comes first, so that a dispatch round handles the commands that
      // have arrived before the truth they are for.
      command_reader_(participant.CreateReader<msg::ViewCommand>(
          topics::CameraCommand(name_), topics::LockstepQos(),
          [this](const msg::ViewCommand& command) { OnCommand(command); })),
      measurement_writer_(participant.CreateWriter<msg::StereoMeasurement>(
          topics::CameraMeasurement(name_), topics::LockstepQos())),
      truth_reader_(participant.CreateReader<msg::GroundTruth>(
          topics::kTruth, topics::LockstepQos(),
          [this](const msg::GroundTruth& truth) { OnTruth(truth); })),
      ros_tf_(participant.CreateWriter<ros::TFMessage>(ros::kTfTopic, ros::TfQos())),
      ros_tf_static_(
          participant.CreateWriter<ros::TFMessage>(ros::kTfStaticTopic, ros::TfStaticQos())),
      ros_joints_(participant.CreateWriter<ros::JointState>(
          ros::JointStatesTopic(settings.ros_namespace), ros::DefaultQos())),
      ros_left_info_(participant.CreateWriter<ros::CameraInfo>(
          ros::CameraInfoTopic(settings.ros_namespace, name_, true), ros::DefaultQos())),
      ros_right_info_(participant.CreateWriter<ros::CameraInfo>(
          ros::CameraInfoTopic(settings.ros_namespace, name_, false), ros::DefaultQos())),
      ros_markers_(participant.CreateWriter<ros::MarkerArray>(
          ros::CameraMarkersTopic(settings.ros_namespace, name_), ros::DefaultQos())) {
  const core::StereoCameraConfig& config = core::CameraConfigOf(settings.scenario, camera);
  if (config.model == core::CameraModel::kImage) {
    imaging::CheckMarkerIds(settings.scenario.features);
    std::optional<core::StereoCalibration> calibration;
    if (!settings.calibration_dir.empty()) {
      calibration = LoadCalibration(settings.calibration_dir, name_);
    }
    image_camera_ = std::make_unique<const imaging::ImageCamera>(config, calibration);
    calibration_ = image_camera_->calibration();
    image_source_ = OpenImageSource(settings.camera_source, name_, calibration_);
    images_.emplace(participant, settings, name_);
    for (const bool left : {true, false}) {
      if (const auto* writer = images_->raw(left)) WatchRosWriter(*writer);
      if (const auto* writer = images_->compressed(left)) WatchRosWriter(*writer);
    }
  } else {
    // The paper's ideal pinhole.
    calibration_ = core::StereoCalibrationOf(intrinsics_, {}, {name_ + "_left", name_ + "_right"});
    if (settings.ros_images != RosImages::kNone || !settings.image_dump_dir.empty() ||
        settings.camera_source.kind != CameraSource::Kind::kRender ||
        !settings.calibration_dir.empty()) {
      std::cerr << "camera/" << name_
                << ": the geometric model has no images; it publishes, dumps, reads and "
                   "calibrates none\n";
    }
  }
  WatchRosWriter(ros_tf_);
  WatchRosWriter(ros_tf_static_);
  WatchRosWriter(ros_joints_);
  WatchRosWriter(ros_left_info_);
  WatchRosWriter(ros_right_info_);
  WatchRosWriter(ros_markers_);
  ros::TFMessage frames = ros::CameraStaticTransforms(name_, intrinsics_);
  ros_tf_static_.Write(frames);
  if (settings.accept_external_commands) {
    external_commands_.emplace(participant.CreateReader<ros::JointState>(
        ros::ExternalCommandTopic(settings.ros_namespace, name_), ros::DefaultQos(),
        [this](const ros::JointState& command) { OnExternalCommand(command); }));
  }
}

void CameraService::OnExternalCommand(const ros::JointState& command) {
  // {name: [<cam>_pan, <cam>_tilt], position: [pan, tilt]} in radians, inside the planner's
  // grid; anything else is rejected and counted (ServiceStatus.rejected_samples).
  const std::string& camera = name_;
  std::optional<double> pan, tilt;
  for (std::size_t i = 0; i < command.name.size() && i < command.position.size(); ++i) {
    if (command.name[i] == camera + "_pan") pan = command.position[i];
    if (command.name[i] == camera + "_tilt") tilt = command.position[i];
  }
  const core::ViewGrid grid = core::CameraGrid(settings_.scenario, camera_);
  constexpr double kDegree = 3.14159265358979323846 / 180.0;
  const auto inside = [](const std::optional<double>& value, double low, double high) {
    return value && std::isfinite(*value) && *value >= low * kDegree && *value <= high * kDegree;
  };
  if (!inside(pan, grid.pan_min_deg, grid.pan_max_deg) ||
      !inside(tilt, grid.tilt_min_deg, grid.tilt_max_deg)) {
    Accept(ros::ExternalCommandTopic(settings_.ros_namespace, name_),
           "no " + camera + "_pan and " + camera +
               "_tilt inside the head's limits (finite, in radians)");
    return;
  }
  external_ = core::ViewDirection{*pan, *tilt};
}

void CameraService::OnCommand(const msg::ViewCommand& command) {
  RecordReceived(TimingEvent::kCommand, command);
  const std::string topic = topics::CameraCommand(name_);
  if (!Accept(topic, checks_.Command(command, camera_))) return;
  if (commands_.count(command.instant) > 0) {
    // Real time: a restarted planner may plan an instant its first life had planned.
    if (settings_.mode == Mode::kRealtime) return;
    Accept(topic, "a second command for instant " + std::to_string(command.instant) +
                      " (the first is kept)");
    return;
  }
  if (!latest_command_ || command.instant >= latest_command_->instant) latest_command_ = command;
  commands_[command.instant] = command;
  MeasurePending();
}

void CameraService::OnTruth(const msg::GroundTruth& truth) {
  RecordReceived(TimingEvent::kTruth, truth);
  if (!Accept(topics::kTruth, checks_.Truth(truth))) return;
  if (settings_.mode == Mode::kRealtime && AgeOf(truth.header.stamp) > StaleAfter(settings_)) {
    return;  // a restarted camera gets the world's backlog: it looks at the present only
  }
  if (static_cast<int>(truth.instant) <= last_instant_ || pending_truth_.count(truth.instant) > 0) {
    Accept(topics::kTruth,
           "a second truth of instant " + std::to_string(truth.instant) + " (the first is kept)");
    return;
  }
  pending_truth_[truth.instant] = FromGroundTruth(truth);
  MeasurePending();
}

void CameraService::MeasurePending() {
  // Instants in order: the noise stream is drawn in the same order in every run.
  while (!pending_truth_.empty()) {
    const auto [instant, truth] = *pending_truth_.begin();
    // Lockstep: every instant in turn. Real time: the next that came (a restarted camera
    // joins at the present one).
    if (settings_.mode == Mode::kLockstep && static_cast<int>(instant) != last_instant_ + 1) {
      return;
    }
    core::ViewDirection direction;
    std::uint32_t command_instant = kNoCommand;
    const msg::ViewCommand* applied = nullptr;  // the command it looks by
    if (settings_.mode == Mode::kLockstep) {
      const auto command = commands_.find(instant);
      if (command == commands_.end()) return;  // wait for it
      applied = &command->second;
    } else if (latest_command_) {
      // Real time: the newest direction that has come; an older one is a deadline miss.
      applied = &*latest_command_;
    }
    if (applied) {
      direction = DirectionOf(*applied);
      command_instant = applied->instant;
    }
    if (command_instant != instant) {
      ++deadline_misses_;
      timing_.DeadlineMissed(instant);
    }
    if (external_) direction = *external_;
    const auto started = std::chrono::steady_clock::now();
    const std::vector<core::Observation> seen =
        Observe(static_cast<int>(instant), truth, direction);
    msg::StereoMeasurement measurement = ToMeasurement(
        name_, intrinsics_, static_cast<int>(instant), direction, command_instant, truth, seen);
    measurement.header.stamp = StampFor(settings_, static_cast<int>(instant));
    measurement.external_command = external_.has_value();
    measurement.compute_time =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    measurement_writer_.Write(measurement);
    timing_.Computed(instant, measurement.compute_time);
    PublishForRos(
        direction, static_cast<int>(instant), measurement.header.stamp,
        ros::DutyOf(external_ ? nullptr : applied, external_ ? "external" : "no command"));
    last_instant_ = static_cast<int>(instant);
    pending_truth_.erase(pending_truth_.begin());
    commands_.erase(commands_.begin(), commands_.upper_bound(instant));
  }
}

std::vector<core::Observation> CameraService::Observe(int instant, const core::Truth& truth,
                                                      const core::ViewDirection& direction) {
  if (!image_camera_) return core::Observe(truth, intrinsics_, direction, rng_);
  imaging::StereoFrame frame;
  if (image_source_) {
    StereoImages images = image_source_->Take(instant);
    frame = image_camera_->MeasureImages(std::move(images.left), std::move(images.right), truth,
                                         direction);
  } else {
    frame = image_camera_->Observe(truth, direction, rng_);
  }
  image_counts_ += frame.counts;
  left_image_ = frame.left;
  right_image_ = frame.right;
  return std::move(frame.observations);
}

void CameraService::Stop() {
  if (!image_camera_) return;
  const imaging::ImageCounts& counts = image_counts_;
  std::cerr << name() << ": image model over " << last_instant_ + 1
            << " instants: " << counts.visible << " features in view, " << counts.measured
            << " measured, " << counts.missed << " missed, " << counts.false_ids << " false ids, "
            << counts.pairing.unpaired << " seen in one image only, " << counts.pairing.rejected
            << " pairs refused, " << counts.pairing.duplicate_ids
            << " duplicate ids; of the missed, " << counts.occluded << " behind a nearer tag, "
            << counts.cut << " cut by the border\n";
}

void CameraService::PublishForRos(const core::ViewDirection& direction, int instant,
                                  const ros::Time& stamp, const ros::CameraDuty& duty) {
  ros::TFMessage transform =
      ros::CameraTransform(name_, intrinsics_.mount_offset, direction, stamp);
  ros_tf_.Write(transform);
  ros::JointState joints = ros::CameraJoints(name_, direction, stamp);
  ros_joints_.Write(joints);
  ros::CameraInfo left = ros::CameraInfoOf(name_, calibration_.left, true, stamp);
  ros_left_info_.Write(left);
  ros::CameraInfo right = ros::CameraInfoOf(name_, calibration_.right, false, stamp);
  ros_right_info_.Write(right);
  if (images_) images_->Show(left_image_, right_image_, instant, stamp);
  ros::MarkerArray markers = ros::CameraMarkers(name_, intrinsics_, stamp, duty);
  ros_markers_.Write(markers);
}

bool CameraService::Finished() const { return last_instant_ + 1 == instants_; }

std::optional<std::string> CameraService::WaitingFor() const {
  if (Finished()) return std::nullopt;
  const auto next = static_cast<std::uint32_t>(last_instant_ + 1);
  if (pending_truth_.count(next) == 0) {
    return std::string(topics::kTruth) + " of instant " + std::to_string(next) + " (from world)";
  }
  return topics::CameraCommand(name_) + " for instant " + std::to_string(next) +
         " (from its planner)";
}

namespace {

std::unique_ptr<Service> MakeCamera(const ServiceContext& context) {
  const core::Scenario& scenario = context.settings.scenario;
  const std::optional<core::CameraIndex> camera = core::CameraNamed(scenario, context.instance);
  if (!camera) {
    throw std::invalid_argument("the scenario has no camera '" + context.instance +
                                "' (it has: " + Joined(ros::CameraNames(scenario)) + ")");
  }
  return std::make_unique<CameraService>(context.participant, context.settings, *camera);
}

// One camera process per camera of the scenario, whatever the strategy.
std::vector<ServiceSpec> CameraRoster(core::Strategy, const core::Scenario& scenario) {
  std::vector<ServiceSpec> cameras;
  for (const core::StereoCameraConfig& camera : scenario.cameras) {
    cameras.push_back({"camera/" + camera.name, "viewplan_camera", {"--name", camera.name}});
  }
  return cameras;
}

// Runs when the executable that links this file starts (service_registry.hpp).
const ServiceRegistration kRegistration{
    "camera", {"<name>"}, MakeCamera, RunStage::kSensing, CameraRoster};

}  // namespace

}  // namespace viewplan::services
