// The run's services, each a class around the science core (common/). Each creates its
// own readers and writers on the participant it is given, so the same classes run as
// separate processes over DDS (services/<name>/main.cpp) or as threads over the
// in-memory transport (`viewplan run --transport inproc`).
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "viewplan/core/estimator.hpp"
#include "viewplan/core/run_record.hpp"
#include "viewplan/core/view_planner.hpp"
#include "viewplan/core/world.hpp"
#include "viewplan/services/results.hpp"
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
  void OnCommand(core::CameraRole role, const msg::ViewCommand& command);
  void AdvanceLockstep();
  void Advance();

  RunSettings settings_;
  SampleChecks checks_;  // of every sample it takes in
  core::World world_;
  std::map<std::uint32_t, int> commands_[2];  // per camera: instants commanded
  bool started_ = false;
  std::chrono::steady_clock::time_point start_time_;
  transport::Writer<msg::Tick> tick_writer_;
  transport::Writer<msg::GroundTruth> truth_writer_;
  transport::Reader<msg::ViewCommand> wide_commands_;
  transport::Reader<msg::ViewCommand> tele_commands_;
  // ROS 2 (simulation only): the true head pose, landmarks and objects.
  transport::Writer<ros::PoseStamped> ros_true_pose_;
  transport::Writer<ros::MarkerArray> ros_truth_markers_;
};

/// One stereo camera: at each truth, observes from its commanded direction with its own
/// noise stream, and publishes what it saw.
class CameraService final : public Service {
 public:
  CameraService(transport::Participant& participant, const RunSettings& settings,
                core::CameraRole role);
  bool Finished() const override;
  std::optional<std::string> WaitingFor() const override;
  int last_instant() const override { return last_instant_; }

 private:
  void OnCommand(const msg::ViewCommand& command);
  void OnTruth(const msg::GroundTruth& truth);
  void MeasurePending();
  void PublishForRos(const core::ViewDirection& direction, const ros::Time& stamp);
  void OnExternalCommand(const ros::JointState& command);

  RunSettings settings_;
  SampleChecks checks_;  // of every sample it takes in
  core::CameraRole role_;
  core::StereoIntrinsics intrinsics_;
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
  std::optional<transport::Reader<ros::JointState>> external_commands_;
};

/// The estimator of the strategy: one coupled filter (S1/S2) or the decoupled pair (S3).
/// Publishes the prior at the start and the estimate after each instant's measurements.
class EstimatorService final : public Service {
 public:
  EstimatorService(transport::Participant& participant, const RunSettings& settings);
  void Start() override;
  /// Real time: an instant whose measurements have not all come within StaleAfter of its
  /// tick is estimated without them (prediction only, for a camera that is down).
  void Poll(std::chrono::steady_clock::time_point now) override;
  std::optional<std::chrono::steady_clock::time_point> NextDue() const override;
  bool Finished() const override;
  std::optional<std::string> WaitingFor() const override;
  int last_instant() const override { return next_instant_ - 1; }

 private:
  void OnTick(const msg::Tick& tick);
  void OnMeasurement(core::CameraRole role, const msg::StereoMeasurement& measurement);
  /// Whether a sample of `instant` is not one it has (or has used) already; counts it if not.
  template <class Message>
  bool IsNew(const std::string& topic, std::uint32_t instant,
             const std::map<std::uint32_t, Message>& pending);
  void WriteCheckpointOf(int instant);
  /// Estimates every instant it can; `overdue`: also the next one, with whatever came.
  void EstimatePending(bool overdue = false);
  void Publish(int instant, bool prior, double compute_time);

  RunSettings settings_;
  SampleChecks checks_;  // of every sample it takes in
  core::Estimator estimator_;
  int instants_ = 0;
  int next_instant_ = 0;
  std::map<std::uint32_t, msg::Tick> ticks_;
  std::chrono::steady_clock::time_point started_;
  bool resumed_ = false;  // from its checkpoint: a restart
  std::map<std::uint32_t, msg::StereoMeasurement> measurements_[2];
  std::optional<transport::Writer<msg::Estimate>> coupled_writer_;
  std::optional<transport::Writer<msg::Estimate>> localization_writer_;
  std::optional<transport::Writer<msg::Estimate>> tracker_writer_;
  transport::Reader<msg::Tick> tick_reader_;
  transport::Reader<msg::StereoMeasurement> wide_reader_;
  transport::Reader<msg::StereoMeasurement> tele_reader_;
  // ROS 2: the estimated robot (pose with covariance, tf) and features (ellipsoids).
  transport::Writer<ros::PoseWithCovarianceStamped> ros_pose_;
  transport::Writer<ros::TFMessage> ros_tf_;
  transport::Writer<ros::MarkerArray> ros_markers_;
};

/// What a planner process does: S3's sl planner (wide camera), S3's ot planner (tele
/// camera), or the S1/S2 task-decision coordinator (both cameras).
enum class PlannerTask { kSelfLocalization, kObjectTracking, kDecide };
PlannerTask ParsePlannerTask(const std::string& name);  // "sl", "ot", "decide"
const char* PlannerTaskName(PlannerTask task);

class PlannerService final : public Service {
 public:
  PlannerService(transport::Participant& participant, const RunSettings& settings,
                 PlannerTask task);
  /// Real time: plans from the newest estimate that came since the last round (a backlog,
  /// after a restart of its own or of the estimator's, is skipped).
  void Poll(std::chrono::steady_clock::time_point now) override;
  bool Finished() const override;
  std::optional<std::string> WaitingFor() const override;
  int last_instant() const override { return next_estimate_ - 1; }

 private:
  void OnEstimate(const msg::Estimate& estimate);
  /// Plans from the estimate that comes next in the run (the prior, then instant 0, ...).
  void PlanFrom(const msg::Estimate& estimate);

  RunSettings settings_;
  SampleChecks checks_;  // of every sample it takes in
  PlannerTask task_;
  core::ViewPlanner planner_;
  std::vector<core::Instant> schedule_;
  core::Plan current_;
  int next_estimate_ = -1;  // -1: the prior
  /// Estimates that came before the one they follow (a reader that matched late gets the
  /// writer's history, and the vendor may hand over newer samples first).
  std::map<int, msg::Estimate> early_estimates_;
  std::optional<msg::Estimate> newest_;  // real time: the one to plan from next
  std::optional<transport::Writer<msg::ViewCommand>> wide_writer_;
  std::optional<transport::Writer<msg::ViewCommand>> tele_writer_;
  std::string estimate_topic_;
  transport::Reader<msg::Estimate> estimate_reader_;
};

/// Collects truth, estimates, commands and measurements, turns each complete instant into
/// a core::InstantRecord, and when the run is over writes its files (results.hpp).
class RecorderService final : public Service {
 public:
  RecorderService(transport::Participant& participant, const RunSettings& settings,
                  std::string out_dir);
  bool Finished() const override { return written_; }
  /// Real time: an instant is recorded StaleAfter after its estimate even if a camera's
  /// measurement or a planner's command never came (a service that was down); the run's
  /// files count such instants.
  void Poll(std::chrono::steady_clock::time_point now) override;
  std::optional<std::string> WaitingFor() const override;
  int last_instant() const override { return static_cast<int>(result_.instants.size()) - 1; }
  const core::RunResult& result() const { return result_; }

 private:
  struct InstantInputs {
    std::optional<core::Truth> truth;
    std::optional<msg::Estimate> localization;  // coupled or localization filter
    std::optional<msg::Estimate> tracker;
    std::optional<msg::ViewCommand> command[2];
    std::optional<msg::StereoMeasurement> measurement[2];
    std::optional<std::chrono::steady_clock::time_point> estimated_at;
  };
  void OnCommand(core::CameraRole role, const msg::ViewCommand& command);
  void OnMeasurement(core::CameraRole role, const msg::StereoMeasurement& measurement);
  /// Whether a sample of `instant` fills a slot that is still empty; counts it if not.
  template <class Slot>
  bool Keep(const std::string& topic, std::uint32_t instant, const std::optional<Slot>& slot);
  /// Records every instant it can; `now`: also those overdue at that time (real time).
  void RecordPending(std::optional<std::chrono::steady_clock::time_point> now = std::nullopt);
  bool Complete(const InstantInputs& inputs) const;
  bool Estimated(const InstantInputs& inputs) const;

  RunSettings settings_;
  SampleChecks checks_;  // of every sample it takes in
  std::string out_dir_;
  std::vector<core::Instant> schedule_;
  std::map<std::uint32_t, InstantInputs> inputs_;
  core::RunResult result_;
  std::vector<std::vector<core::TrueFeature>> true_features_;
  std::vector<std::vector<core::TrueFeature>> estimated_features_;
  struct StageTimes {
    std::vector<double> planning, estimation, measurement;
  } times_;
  bool written_ = false;
  GapCounts gaps_;
  core::ViewDirection last_applied_[2];
  transport::Reader<msg::GroundTruth> truth_reader_;
  std::optional<transport::Reader<msg::Estimate>> coupled_reader_;
  std::optional<transport::Reader<msg::Estimate>> localization_reader_;
  std::optional<transport::Reader<msg::Estimate>> tracker_reader_;
  transport::Reader<msg::ViewCommand> wide_commands_;
  transport::Reader<msg::ViewCommand> tele_commands_;
  transport::Reader<msg::StereoMeasurement> wide_measurements_;
  transport::Reader<msg::StereoMeasurement> tele_measurements_;
};

/// The service called `name` ("world", "camera/wide", "camera/tele", "estimator",
/// "planner/sl", "planner/ot", "planner/decide", "recorder"), on `participant`.
/// Throws std::invalid_argument for another name.
std::unique_ptr<Service> MakeService(const std::string& name, transport::Participant& participant,
                                     const RunSettings& settings, const std::string& out_dir);

}  // namespace viewplan::services
