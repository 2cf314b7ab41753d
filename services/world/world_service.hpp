// The world process: owns the truth (walk, objects, landmarks) and the run's clock.
// Registered as a service of its kind (service_registry.hpp) by world_service.cpp.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <set>
#include <string>

#include "viewplan/core/roles.hpp"
#include "viewplan/core/world.hpp"
#include "viewplan/services/ros_outputs.hpp"
#include "viewplan/services/run_settings.hpp"
#include "viewplan/services/sample_checks.hpp"
#include "viewplan/services/service.hpp"
#include "viewplan/services/wire_convert.hpp"
#include "viewplan/transport/transport.hpp"

namespace viewplan::services {

/// Owns the truth. Lockstep: publishes instant k's tick and truth once both cameras'
/// commands for k are in. Real time: one instant every 1/rate s, whatever has arrived.
class WorldService final : public Service {
 public:
  WorldService(transport::Participant& participant, const RunSettings& settings);
  void Start() override;
  void Poll(std::chrono::steady_clock::time_point now) override;
  std::optional<std::chrono::steady_clock::time_point> NextDue() const override;
  bool Finished() const override;
  std::optional<std::string> WaitingFor() const override;
  int last_instant() const override { return world_.truth().instant; }

 private:
  void OnCommand(core::CameraIndex camera, const msg::ViewCommand& command);
  void AdvanceLockstep();
  void Advance();

  RunSettings settings_;
  SampleChecks checks_;  // of every sample it takes in
  core::World world_;
  /// The truth message carries the landmarks within this of the head (core::TruthReach).
  double truth_reach_;
  core::PerCamera<std::set<std::uint32_t>> commands_;  // lockstep: instants commanded, to come
  bool started_ = false;
  std::chrono::steady_clock::time_point start_time_;
  transport::Writer<msg::Tick> tick_writer_;
  transport::Writer<msg::GroundTruth> truth_writer_;
  core::PerCamera<transport::Reader<msg::ViewCommand>> command_readers_;
  // ROS 2 (simulation only): the true head pose, landmarks and objects.
  transport::Writer<ros::PoseStamped> ros_true_pose_;
  transport::Writer<ros::MarkerArray> ros_truth_markers_;
  std::optional<transport::Writer<ros::Clock>> ros_clock_;  // lockstep only: simulation time
};

}  // namespace viewplan::services
