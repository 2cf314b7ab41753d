// The estimator process: the strategy's hybrid EKF(s).
// Registered as a service of its kind (service_registry.hpp) by estimator_service.cpp.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "viewplan/core/estimator.hpp"
#include "viewplan/core/roles.hpp"
#include "viewplan/services/ros_outputs.hpp"
#include "viewplan/services/run_settings.hpp"
#include "viewplan/services/sample_checks.hpp"
#include "viewplan/services/service.hpp"
#include "viewplan/services/wire_convert.hpp"
#include "viewplan/transport/transport.hpp"

namespace viewplan::services {

/// The estimator of the strategy: one coupled filter (S1/S2), the decoupled pair (S3), or
/// the localization filter and one tracker per moving object (S4; published joined, as one
/// tracker estimate: core::JoinTrackers).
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
  void OnMeasurement(core::CameraIndex camera, const msg::StereoMeasurement& measurement);
  /// Whether a sample of `instant` is not one it has (or has used) already; counts it if not.
  template <class Message>
  bool IsNew(const std::string& topic, std::uint32_t instant,
             const std::map<std::uint32_t, Message>& pending);
  void WriteCheckpointOf(int instant);
  /// Estimates every instant it can; `overdue`: also the next one, with whatever came.
  void EstimatePending(bool overdue = false);
  /// Real time: whether the world's tick of `instant` is not coming, a later one having
  /// come (one writer, in order): it left the world's history before this estimator's
  /// reader matched, after a restart slower than that history (256 instants) lasts.
  bool TickLost(std::uint32_t instant) const;
  /// Instant k's prediction, from its tick (nullptr: lost); sets next_control_ from it.
  void PredictInstant(std::uint32_t k, const msg::Tick* tick);
  /// The newest instant of any tick or measurement it holds (-1: none).
  int NewestInput() const;
  /// Real time: more than LockstepHistory() instants behind its newest input, it predicts
  /// through to that instant without measurements and publishes none of them.
  void SkipWhenBehind();
  /// `cameras_measured`: Estimate.cameras_measured (bit c: camera c's measurement is in it).
  void Publish(int instant, bool prior, double compute_time, std::uint32_t cameras_measured = 0);

  RunSettings settings_;
  SampleChecks checks_;  // of every sample it takes in
  core::Estimator estimator_;
  /// What the localization (or coupled) estimate carries the covariance of: the active block
  /// of what its planner plans (core::LocalizationReach).
  double reach_;
  std::vector<core::Instant> schedule_;  // what the world's ticks tell, instant by instant
  int instants_ = 0;
  int next_instant_ = 0;
  core::Pose2 next_control_;             // of instant next_instant_: Estimate.next_control
  int lost_ticks_ = 0;                   // instants estimated without their tick (TickLost)
  int skipped_ = 0;                      // instants predicted through, unpublished (SkipWhenBehind)
  std::uint32_t predicted_through_ = 0;  // of them, those no estimate has said yet
  std::map<std::uint32_t, msg::Tick> ticks_;
  std::chrono::steady_clock::time_point started_;
  std::optional<int> resumed_after_;  // a restart: the instant of the checkpoint resumed from
  core::PerCamera<std::map<std::uint32_t, msg::StereoMeasurement>> measurements_;
  std::optional<transport::Writer<msg::Estimate>> coupled_writer_;
  std::optional<transport::Writer<msg::Estimate>> localization_writer_;
  std::optional<transport::Writer<msg::Estimate>> tracker_writer_;
  transport::Reader<msg::Tick> tick_reader_;
  core::PerCamera<transport::Reader<msg::StereoMeasurement>> measurement_readers_;
  // ROS 2: the estimated robot (pose with covariance, tf) and features (ellipsoids).
  transport::Writer<ros::PoseWithCovarianceStamped> ros_pose_;
  transport::Writer<ros::TFMessage> ros_tf_;
  transport::Writer<ros::MarkerArray> ros_markers_;
};

}  // namespace viewplan::services
