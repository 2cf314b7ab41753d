#include "estimator_service.hpp"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <string>

#include "estimator_checkpoint.hpp"
#include "viewplan/core/active_set.hpp"
#include "viewplan/services/camera_readers.hpp"
#include "viewplan/services/service_registry.hpp"
#include "viewplan/services/topics.hpp"

namespace viewplan::services {

EstimatorService::EstimatorService(transport::Participant& participant, const RunSettings& settings)
    : settings_(settings),
      checks_(settings),
      estimator_(settings.scenario, settings.strategy, settings.seed),
      reach_(core::LocalizationReach(core::CameraIntrinsics(settings.scenario), settings.strategy,
                                     settings.scenario.walk)),
      schedule_(core::Schedule(settings.scenario.walk)),
      instants_(static_cast<int>(schedule_.size())),
      next_control_(schedule_.front().control),
      measurements_(settings.scenario.cameras.size()),
      tick_reader_(participant.CreateReader<msg::Tick>(
          topics::kTick, topics::LockstepQos(), [this](const msg::Tick& tick) { OnTick(tick); })),
      measurement_readers_(CameraReaders<msg::StereoMeasurement>(
          participant, settings.scenario, topics::CameraMeasurement, topics::LockstepQos(),
          [this](core::CameraIndex camera, const msg::StereoMeasurement& measurement) {
            OnMeasurement(camera, measurement);
          })),
      ros_pose_(participant.CreateWriter<ros::PoseWithCovarianceStamped>(
          ros::PoseTopic(settings.ros_namespace), ros::DefaultQos())),
      ros_tf_(participant.CreateWriter<ros::TFMessage>(ros::kTfTopic, ros::TfQos())),
      ros_markers_(participant.CreateWriter<ros::MarkerArray>(
          ros::EstimateMarkersTopic(settings.ros_namespace), ros::DefaultQos())) {
  WatchRosWriter(ros_pose_);
  WatchRosWriter(ros_tf_);
  WatchRosWriter(ros_markers_);
  if (!settings.checkpoint_path.empty()) {
    if (const auto checkpoint = ReadCheckpoint(settings.checkpoint_path, settings)) {
      // Started again: the filters as its last life published them, then the backlog.
      estimator_.Restore(checkpoint->localization, checkpoint->tracker);
      next_instant_ = checkpoint->instant + 1;
      next_control_ = checkpoint->next_control;
      resumed_after_ = checkpoint->instant;
      std::cerr << "estimator: resumed from " << settings.checkpoint_path << " after instant "
                << checkpoint->instant << "\n";
    }
  }
  if (estimator_.tracker_estimate()) {
    localization_writer_.emplace(participant.CreateWriter<msg::Estimate>(
        topics::kLocalizationEstimate, topics::LockstepQos({topics::kSelfLocalizationPartition})));
    tracker_writer_.emplace(participant.CreateWriter<msg::Estimate>(
        topics::kTrackerEstimate, topics::LockstepQos({topics::kObjectTrackingPartition})));
  } else {
    coupled_writer_.emplace(
        participant.CreateWriter<msg::Estimate>(topics::kCoupledEstimate, topics::LockstepQos()));
  }
}

void EstimatorService::Start() {
  started_ = std::chrono::steady_clock::now();
  if (resumed_after_) {
    // Where it resumes, unless it has estimated since (a backlog taken before the start):
    // the filter is then past that instant, and an estimate of it would be mislabelled.
    if (next_instant_ == *resumed_after_ + 1) {
      Publish(*resumed_after_, /*prior=*/next_instant_ == 0, 0.0);
    }
  } else {
    Publish(0, /*prior=*/true, 0.0);
  }
}

void EstimatorService::WriteCheckpointOf(int instant) {
  EstimatorCheckpoint checkpoint;
  checkpoint.instant = instant;
  checkpoint.localization = estimator_.unparked_localization();
  checkpoint.tracker = estimator_.tracker_estimate();
  checkpoint.next_control = next_control_;
  WriteCheckpoint(settings_.checkpoint_path, settings_, checkpoint);
}

std::optional<std::chrono::steady_clock::time_point> EstimatorService::NextDue() const {
  if (settings_.mode != Mode::kRealtime || Finished()) return std::nullopt;
  const auto k = static_cast<std::uint32_t>(next_instant_);
  // The instant's tick; if it is lost, the next one this estimator has.
  const auto tick = TickLost(k) ? ticks_.upper_bound(k) : ticks_.find(k);
  if (tick == ticks_.end()) return std::nullopt;
  // When that tick goes stale; and never within StaleAfter of its own start: a restarted
  // estimator first gets the world's and the cameras' backlogs, all of them.
  using Duration = std::chrono::steady_clock::duration;
  const auto stale_after = std::chrono::duration_cast<Duration>(StaleAfter(settings_));
  const auto age = std::chrono::duration_cast<Duration>(AgeOf(tick->second.header.stamp));
  return std::max(std::chrono::steady_clock::now() + stale_after - age, started_ + stale_after);
}

void EstimatorService::Poll(std::chrono::steady_clock::time_point now) {
  for (auto due = NextDue(); due && now >= *due; due = NextDue()) EstimatePending(true);
}

template <class Message>
bool EstimatorService::IsNew(const std::string& topic, std::uint32_t instant,
                             const std::map<std::uint32_t, Message>& pending) {
  if (static_cast<int>(instant) >= next_instant_ && pending.count(instant) == 0) return true;
  if (settings_.mode == Mode::kRealtime && static_cast<int>(instant) < next_instant_) {
    return false;  // late: its instant was estimated without it (or it is a backlog's)
  }
  Accept(topic, "a second sample of instant " + std::to_string(instant) + " (the first is kept)");
  return false;
}

void EstimatorService::OnTick(const msg::Tick& tick) {
  if (!Accept(topics::kTick, checks_.Tick(tick))) return;
  if (!IsNew(topics::kTick, tick.instant, ticks_)) return;
  ticks_[tick.instant] = tick;
  EstimatePending();
}

void EstimatorService::OnMeasurement(core::CameraIndex camera,
                                     const msg::StereoMeasurement& measurement) {
  RecordReceived(TimingEvent::kMeasurement, measurement);
  const std::string topic = topics::CameraMeasurement(core::CameraName(settings_.scenario, camera));
  auto& pending = measurements_[camera];
  if (!Accept(topic, checks_.Measurement(measurement, camera))) return;
  if (!IsNew(topic, measurement.instant, pending)) return;
  pending[measurement.instant] = measurement;
  EstimatePending();
}

int EstimatorService::NewestInput() const {
  int newest = ticks_.empty() ? -1 : static_cast<int>(ticks_.rbegin()->first);
  for (const core::CameraIndex camera : measurements_.cameras()) {
    const auto& pending = measurements_[camera];
    if (!pending.empty()) newest = std::max(newest, static_cast<int>(pending.rbegin()->first));
  }
  return newest;
}

void EstimatorService::SkipWhenBehind() {
  const int newest = NewestInput();
  if (newest - next_instant_ <= topics::LockstepHistory()) return;
  // The robot walked those steps: the filter predicts through them, without their
  // measurements, and publishes none of them (the recorder counts them as not estimated).
  const int first = next_instant_;
  for (; next_instant_ < newest; ++next_instant_) {
    const auto k = static_cast<std::uint32_t>(next_instant_);
    const auto tick = ticks_.find(k);
    PredictInstant(k, tick == ticks_.end() ? nullptr : &tick->second);
    if (tick != ticks_.end()) ticks_.erase(tick);
    for (const core::CameraIndex camera : measurements_.cameras()) measurements_[camera].erase(k);
  }
  skipped_ += newest - first;
  predicted_through_ += newest - first;  // the next estimate says so
  std::cerr << "estimator: " << newest - first << " instants behind its newest input (instant "
            << newest << "), more than its topics' history of " << topics::LockstepHistory()
            << ": predicted through instants " << first << "-" << newest - 1
            << " without their measurements and published none of them (" << skipped_
            << " skipped in this run)\n";
}

void EstimatorService::EstimatePending(bool overdue) {
  const bool realtime = settings_.mode == Mode::kRealtime;
  // Instant k: the prediction of its tick, then each camera's measurement in the cameras'
  // order (the paper's: wide, then tele), always in this order (as Simulate does).
  while (next_instant_ < instants_) {
    if (realtime) SkipWhenBehind();
    const auto k = static_cast<std::uint32_t>(next_instant_);
    const auto tick = ticks_.find(k);
    const bool lost = tick == ticks_.end();
    if (lost && !(overdue && TickLost(k))) return;
    // Real time: a camera's later measurement come means that k's is not coming (one
    // writer, in order); it was lost from the history or never made (the camera was down).
    const bool complete = measurements_.All([k, realtime](const auto& pending) {
      return pending.count(k) > 0 || (realtime && pending.upper_bound(k) != pending.end());
    });
    if (!complete && !overdue) return;
    overdue = false;  // only the instant that was due goes without
    const auto started = std::chrono::steady_clock::now();
    if (lost && lost_ticks_++ == 0) {
      std::cerr << "estimator: the world's tick of instant " << k
                << " had left its history before this estimator matched: estimated from the "
                   "walk's schedule, as is every other instant whose tick is lost\n";
    }
    PredictInstant(k, lost ? nullptr : &tick->second);
    std::uint32_t cameras_measured = 0;  // Estimate.cameras_measured
    for (const core::CameraIndex camera : measurements_.cameras()) {
      auto& pending = measurements_[camera];
      const auto measurement = pending.find(k);
      if (measurement == pending.end()) continue;  // real time: that camera is down or late
      estimator_.Correct(camera, {measurement->second.pan, measurement->second.tilt},
                         ObservationsOf(measurement->second));
      pending.erase(measurement);
      if (camera < 32) cameras_measured |= 1U << camera;
    }
    const double compute_time =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (!lost) ticks_.erase(tick);
    ++next_instant_;
    timing_.Computed(k, compute_time);
    Publish(static_cast<int>(k), /*prior=*/false, compute_time, cameras_measured);
    estimator_.ContinueFold();  // off the path the planners wait on
    if (!settings_.checkpoint_path.empty()) WriteCheckpointOf(static_cast<int>(k));
  }
}

void EstimatorService::PredictInstant(std::uint32_t k, const msg::Tick* tick) {
  // A lost tick's control is the one the tick before it announced (the walk's nominal step
  // if that one is lost too).
  core::Instant instant = tick ? FromTick(*tick) : schedule_[k];
  if (!tick) instant.control = next_control_;
  estimator_.Predict(instant);
  const std::size_t next = k + 1;
  next_control_ = tick                      ? NextControlOf(*tick)
                  : next < schedule_.size() ? schedule_[next].control
                                            : core::Pose2{};
}

bool EstimatorService::TickLost(std::uint32_t instant) const {
  return settings_.mode == Mode::kRealtime && ticks_.count(instant) == 0 &&
         ticks_.upper_bound(instant) != ticks_.end();
}

void EstimatorService::Publish(int instant, bool prior, double compute_time,
                               std::uint32_t cameras_measured) {
  const auto stamp = StampFor(settings_, instant);
  const core::FilterState& robot = estimator_.localization();
  ros::PoseWithCovarianceStamped pose = ros::HeadPose(settings_.scenario.walk, robot, stamp);
  ros_pose_.Write(pose);
  ros::TFMessage transforms =
      ros::RobotTransforms(settings_.scenario.walk, robot.robot(), robot.support, stamp);
  ros_tf_.Write(transforms);
  const std::optional<core::FilterState> tracker = estimator_.tracker_estimate();
  // The landmarks outside the filter (held at their priors, or parked) with the map's markers.
  std::vector<core::FilterState::NewFeature> outside;
  if (ros::MapMarkersAt(instant)) {
    outside = estimator_.deferred().held();
    const std::vector<core::FilterState::NewFeature> parked = estimator_.parked().Snapshot(robot);
    outside.insert(outside.end(), parked.begin(), parked.end());
  }
  ros::MarkerArray markers =
      ros::EstimateMarkers(robot, tracker ? &*tracker : nullptr, instant, stamp, outside);
  ros_markers_.Write(markers);

  const auto send = [&](transport::Writer<msg::Estimate>& writer, msg::Estimate estimate) {
    estimate.header.stamp = stamp;
    estimate.compute_time = compute_time;
    estimate.cameras_measured = cameras_measured;
    estimate.predicted_through = predicted_through_;
    estimate.next_control = {next_control_.x, next_control_.y, next_control_.theta};
    writer.Write(estimate);
  };
  if (coupled_writer_) {
    send(*coupled_writer_, ToActiveEstimate(estimator_.localization(), settings_.scenario.walk,
                                            reach_, msg::Estimate_Constants::FILTER_COUPLED,
                                            instant, prior, estimator_.parked()));
  } else {
    send(*localization_writer_,
         ToActiveEstimate(estimator_.localization(), settings_.scenario.walk, reach_,
                          msg::Estimate_Constants::FILTER_LOCALIZATION, instant, prior,
                          estimator_.parked()));
    send(*tracker_writer_, ToEstimate(*tracker, msg::Estimate_Constants::FILTER_TRACKER, instant,
                                      prior, estimator_.robot()));
  }
  predicted_through_ = 0;  // said once, by this estimate
}

bool EstimatorService::Finished() const { return next_instant_ == instants_; }

std::optional<std::string> EstimatorService::WaitingFor() const {
  if (Finished()) return std::nullopt;
  const auto k = static_cast<std::uint32_t>(next_instant_);
  std::string missing;
  const auto add = [&missing](const std::string& what) {
    if (!missing.empty()) missing += ", ";
    missing += what;
  };
  if (ticks_.count(k) == 0) add(std::string(topics::kTick) + " (from world)");
  for (const core::CameraIndex camera : measurements_.cameras()) {
    if (measurements_[camera].count(k) == 0) {
      const std::string& name = core::CameraName(settings_.scenario, camera);
      add(topics::CameraMeasurement(name) + " (from camera/" + name + ")");
    }
  }
  return missing + " of instant " + std::to_string(k);
}

namespace {

std::unique_ptr<Service> MakeEstimator(const ServiceContext& context) {
  return std::make_unique<EstimatorService>(context.participant, context.settings);
}

constexpr char kKind[] = "estimator";

// Runs when the executable that links this file starts (service_registry.hpp): one in
// every run.
const ServiceRegistration kRegistration{
    kKind, {}, MakeEstimator, RunStage::kEstimation, EveryRun<kKind>};

}  // namespace

}  // namespace viewplan::services
