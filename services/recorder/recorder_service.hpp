// The recorder process: turns the run's samples into its result files.
// Registered as a service of its kind (service_registry.hpp) by recorder_service.cpp.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mcap_recording.hpp"
#include "run_files.hpp"
#include "viewplan/core/roles.hpp"
#include "viewplan/core/run_record.hpp"
#include "viewplan/core/world.hpp"
#include "viewplan/services/ros_outputs.hpp"
#include "viewplan/services/run_settings.hpp"
#include "viewplan/services/sample_checks.hpp"
#include "viewplan/services/service.hpp"
#include "viewplan/services/wire_convert.hpp"
#include "viewplan/transport/transport.hpp"

namespace viewplan::services {

/// Collects truth, estimates, commands and measurements, turns each complete instant into
/// a core::InstantRecord and appends it to the run's files at once (run_files.hpp), so
/// that its memory does not grow with the run; the last instant finishes the files.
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
  /// Finishes run.mcap: at STOP, when every service has published all it will.
  void Stop() override;
  int last_instant() const override { return static_cast<int>(next_) - 1; }

 private:
  struct InstantInputs {
    explicit InstantInputs(std::size_t cameras) : command(cameras), measurement(cameras) {}
    std::optional<core::Truth> truth;
    std::optional<msg::Estimate> localization;  // coupled or localization filter
    std::optional<msg::Estimate> tracker;
    core::PerCamera<std::optional<msg::ViewCommand>> command;
    core::PerCamera<std::optional<msg::StereoMeasurement>> measurement;
    std::optional<std::chrono::steady_clock::time_point> estimated_at;
  };
  /// Logs a sample of one of its inputs in run.mcap (when it records one).
  template <class T>
  void Recorded(const std::string& topic, const transport::Qos& qos, const T& sample) {
    if (mcap_) mcap_->Add(topic, qos, sample);
  }
  /// Subscribes to every ROS 2 output of the services (ros::ForEachRosOutput) for run.mcap.
  void RecordRosOutputs(transport::Participant& participant);
  void OnCommand(core::CameraIndex camera, const msg::ViewCommand& command);
  void OnMeasurement(core::CameraIndex camera, const msg::StereoMeasurement& measurement);
  /// The inputs of `instant`, or nullptr if it is recorded already.
  InstantInputs* Pending(std::uint32_t instant);
  /// Whether a sample of `instant` fills `slot`, still empty (nullptr: its instant is
  /// recorded); counts it if not.
  template <class Slot>
  bool Keep(const std::string& topic, std::uint32_t instant, const std::optional<Slot>* slot);
  /// Records every instant it can; `now`: also those overdue at that time (real time).
  void RecordPending(std::optional<std::chrono::steady_clock::time_point> now = std::nullopt);
  /// Records instant `instant` from its inputs: its rows, and its stage times.
  void Record(const core::Instant& instant, const InstantInputs& in);
  /// The plan the instant's views came from; counts its gaps, and what each camera saw.
  core::Plan PlanOf(const InstantInputs& in, core::MeasuredIds& seen);
  /// The camera's command of the instant, or an empty one when it never came.
  static const msg::ViewCommand& CommandOr(const InstantInputs& in, core::CameraIndex camera);
  /// The next instant, past `next_`; the last one written finishes the files.
  void Advance();
  /// Real time: whether `instant`'s sample in `slot` is not coming: it has not come and a
  /// later instant's has (one writer per topic, in order).
  template <class Slot>
  bool Lost(std::uint32_t instant, Slot slot) const;
  /// Real time: whether the instant's truth or an estimate of it is not coming.
  bool EstimateNotComing(std::uint32_t instant) const;
  /// Real time: whether each camera's command and measurement of the instant came or is lost.
  bool ViewsHereOrLost(std::uint32_t instant, const InstantInputs& in) const;
  /// Real time: more than LockstepHistory() instants behind the newest estimate, it skips
  /// to that instant (its results count the instants skipped).
  void SkipWhenBehind();
  /// Counts `instant`, of which no estimate came, by cause (UnmeasuredInstants).
  void CountNotEstimated(std::uint32_t instant);
  void WriteFiles();
  bool Complete(const InstantInputs& inputs) const;
  bool Estimated(const InstantInputs& inputs) const;

  RunSettings settings_;
  SampleChecks checks_;  // of every sample it takes in
  std::vector<core::Instant> schedule_;
  core::PriorMeans priors_;  // where the filters started: the held landmarks' means
  std::map<std::uint32_t, InstantInputs> inputs_;  // of instants not yet recorded
  std::uint32_t next_ = 0;                         // the next instant to record or skip
  std::int64_t newest_estimate_ = -1;              // the newest instant estimated
  RunFiles files_;
  struct StageTimes {
    StageSamples planning, estimation, measurement;
  } times_;
  bool written_ = false;
  GapCounts gaps_;
  UnmeasuredInstants unmeasured_;
  std::vector<std::pair<std::string, std::uint64_t>> late_bids_;  // S4's tasks', in bid order
  InstantRanges predicted_;  // what the estimates said the estimator predicted through
  core::PerCamera<core::ViewDirection> last_applied_;
  transport::Reader<msg::GroundTruth> truth_reader_;
  std::optional<transport::Reader<msg::Estimate>> coupled_reader_;
  std::optional<transport::Reader<msg::Estimate>> localization_reader_;
  std::optional<transport::Reader<msg::Estimate>> tracker_reader_;
  core::PerCamera<transport::Reader<msg::ViewCommand>> command_readers_;
  core::PerCamera<transport::Reader<msg::StereoMeasurement>> measurement_readers_;
  std::optional<McapRecording> mcap_;
  std::vector<std::shared_ptr<void>> ros_readers_;  // transport::Reader<T>s, for mcap_
};

}  // namespace viewplan::services
