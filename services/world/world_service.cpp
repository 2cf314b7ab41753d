#include "world_service.hpp"

#include <chrono>
#include <string>

#include "viewplan/services/camera_readers.hpp"
#include "viewplan/services/service_registry.hpp"
#include "viewplan/services/topics.hpp"

namespace viewplan::services {

WorldService::WorldService(transport::Participant& participant, const RunSettings& settings)
    : settings_(settings),
      checks_(settings),
      world_(settings.scenario, settings.seed),
      truth_reach_(core::TruthReach(settings.scenario)),
      commands_(settings.scenario.cameras.size()),
      tick_writer_(participant.CreateWriter<msg::Tick>(topics::kTick, topics::LockstepQos())),
      truth_writer_(
          participant.CreateWriter<msg::GroundTruth>(topics::kTruth, topics::LockstepQos())),
      command_readers_(CameraReaders<msg::ViewCommand>(
          participant, settings.scenario, topics::CameraCommand, topics::LockstepQos(),
          [this](core::CameraIndex camera, const msg::ViewCommand& command) {
            OnCommand(camera, command);
          })),
      ros_true_pose_(participant.CreateWriter<ros::PoseStamped>(
          ros::TruePoseTopic(settings.ros_namespace), ros::DefaultQos())),
      ros_truth_markers_(participant.CreateWriter<ros::MarkerArray>(
          ros::TruthMarkersTopic(settings.ros_namespace), ros::DefaultQos())) {
  WatchRosWriter(ros_true_pose_);
  WatchRosWriter(ros_truth_markers_);
  if (settings.mode == Mode::kLockstep) {
    // Not watched for --ros-subscribers: a viewer does not subscribe to /clock, only a
    // use_sim_time node does (the recorder, which subscribes to all, matches with the rest).
    ros_clock_.emplace(participant.CreateWriter<ros::Clock>(ros::kClockTopic, ros::ClockQos()));
  }
}

void WorldService::Start() {
  started_ = true;
  start_time_ = std::chrono::steady_clock::now();
  AdvanceLockstep();
}

void WorldService::OnCommand(core::CameraIndex camera, const msg::ViewCommand& command) {
  const std::string topic = topics::CameraCommand(core::CameraName(settings_.scenario, camera));
  if (!Accept(topic, checks_.Command(command, camera))) return;
  // Real time keeps its pace whatever the planners send; an instant already begun needs
  // no command.
  if (settings_.mode != Mode::kLockstep) return;
  if (static_cast<int>(command.instant) <= world_.truth().instant) return;
  commands_[camera].insert(command.instant);
  AdvanceLockstep();
}

void WorldService::AdvanceLockstep() {
  if (!started_ || settings_.mode != Mode::kLockstep) return;
  // Instant k starts when every camera knows where to look at k.
  while (!Finished()) {
    const auto next = static_cast<std::uint32_t>(world_.truth().instant + 1);
    if (!commands_.All([next](const auto& commanded) { return commanded.count(next) > 0; })) {
      return;
    }
    Advance();
    for (auto& commanded : commands_) commanded.erase(next);  // memory flat over a long run
  }
}

void WorldService::Poll(std::chrono::steady_clock::time_point now) {
  // Every instant that is due by now (NextDue: nothing in lockstep or once finished).
  for (auto due = NextDue(); due && now >= *due; due = NextDue()) Advance();
}

std::optional<std::chrono::steady_clock::time_point> WorldService::NextDue() const {
  if (!started_ || settings_.mode != Mode::kRealtime || Finished()) return std::nullopt;
  // Instant k is due (k + 1) / rate seconds after the start: each instant, the first one
  // included, leaves one period to plan its commands (instant 0's from the prior, which the
  // estimator publishes at START).
  const double due = static_cast<double>(world_.truth().instant + 2) / settings_.rate_hz;
  return start_time_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                           std::chrono::duration<double>(due));
}

void WorldService::Advance() {
  world_.Advance();
  const core::Truth& truth = world_.truth();
  const auto index = static_cast<std::size_t>(truth.instant);
  // Only what a camera could measure: the landmarks beyond every camera's reach are the
  // scenario's, which the recorder takes (core::CompletedTruth).
  msg::GroundTruth truth_message = ToGroundTruth(core::TruthWithinReach(truth, truth_reach_));
  truth_message.header.stamp = StampFor(settings_, truth.instant);
  // Lockstep: the simulation's clock moves first, so that a use_sim_time node has reached
  // instant k when the data of k comes.
  if (ros_clock_) {
    ros::Clock clock{truth_message.header.stamp};
    ros_clock_->Write(clock);
  }
  truth_writer_.Write(truth_message);
  msg::Tick tick = ToTick(world_.schedule(), index);
  tick.header.stamp = truth_message.header.stamp;
  tick_writer_.Write(tick);
  ros::PoseStamped true_pose = ros::TrueHeadPose(truth, tick.header.stamp);
  ros_true_pose_.Write(true_pose);
  ros::MarkerArray markers = ros::TruthMarkers(truth, tick.header.stamp);
  ros_truth_markers_.Write(markers);
}

bool WorldService::Finished() const {
  return world_.truth().instant + 1 == static_cast<int>(world_.schedule().size());
}

std::optional<std::string> WorldService::WaitingFor() const {
  if (Finished() || settings_.mode != Mode::kLockstep) return std::nullopt;
  const auto next = static_cast<std::uint32_t>(world_.truth().instant + 1);
  std::string missing;
  for (const core::CameraIndex camera : commands_.cameras()) {
    if (commands_[camera].count(next) == 0) {
      if (!missing.empty()) missing += " and ";
      missing += topics::CameraCommand(core::CameraName(settings_.scenario, camera));
    }
  }
  return missing + " for instant " + std::to_string(next) + " (from the planners)";
}

namespace {

std::unique_ptr<Service> MakeWorld(const ServiceContext& context) {
  return std::make_unique<WorldService>(context.participant, context.settings);
}

constexpr char kKind[] = "world";

// Runs when the executable that links this file starts (service_registry.hpp): one in
// every run.
const ServiceRegistration kRegistration{kKind, {}, MakeWorld, RunStage::kTruth, EveryRun<kKind>};

}  // namespace

}  // namespace viewplan::services
