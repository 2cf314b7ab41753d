#include "recorder_service.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "viewplan/services/camera_readers.hpp"
#include "viewplan/services/results.hpp"
#include "viewplan/services/service_registry.hpp"
#include "viewplan/services/topics.hpp"

namespace viewplan::services {

namespace {

// Whether the run's estimator publishes a localization filter and a tracker (S3, S4).
bool Decoupled(core::Strategy strategy) { return core::TraitsOf(strategy).decoupled(); }

// S4's tasks in the order of ViewCommand.late_tasks' bits, each counting from 0; none else.
std::vector<std::pair<std::string, std::uint64_t>> LateBidCounters(const RunSettings& settings) {
  if (core::TraitsOf(settings.strategy).planning != core::Planning::kAssigned) return {};
  std::vector<std::pair<std::string, std::uint64_t>> counters{{"sl", 0}};
  for (const std::uint32_t object : core::MovingObjects(settings.scenario)) {
    counters.emplace_back(ObjectPlannerName(object), 0);
  }
  return counters;
}

}  // namespace

RecorderService::RecorderService(transport::Participant& participant, const RunSettings& settings,
                                 std::string out_dir)
    : settings_(settings),
      checks_(settings),
      schedule_(core::Schedule(settings.scenario.walk)),
      priors_(core::PriorMeansOf(settings.scenario, settings.seed)),
      files_(out_dir, settings),
      gaps_{core::PerCamera<std::uint64_t>(settings.scenario.cameras.size()),
            core::PerCamera<std::uint64_t>(settings.scenario.cameras.size())},
      unmeasured_(settings.scenario.cameras.size()),
      late_bids_(LateBidCounters(settings)),
      last_applied_(settings.scenario.cameras.size()),
      truth_reader_(participant.CreateReader<msg::GroundTruth>(
          topics::kTruth, topics::LockstepQos(),
          [this](const msg::GroundTruth& truth) {
            Recorded(topics::kTruth, topics::LockstepQos(), truth);
            if (!Accept(topics::kTruth, checks_.Truth(truth))) return;
            InstantInputs* inputs = Pending(truth.instant);
            if (Keep(topics::kTruth, truth.instant, inputs ? &inputs->truth : nullptr)) {
              // The world leaves out the landmarks beyond every camera's reach.
              inputs->truth = core::CompletedTruth(FromGroundTruth(truth), settings_.scenario);
              RecordPending();
            }
          })),
      command_readers_(CameraReaders<msg::ViewCommand>(
          participant, settings.scenario, topics::CameraCommand, topics::LockstepQos(),
          [this](core::CameraIndex camera, const msg::ViewCommand& command) {
            OnCommand(camera, command);
          })),
      measurement_readers_(CameraReaders<msg::StereoMeasurement>(
          participant, settings.scenario, topics::CameraMeasurement, topics::LockstepQos(),
          [this](core::CameraIndex camera, const msg::StereoMeasurement& measurement) {
            OnMeasurement(camera, measurement);
          })) {
  if (settings.record == Record::kMcap) {
    mcap_.emplace((std::filesystem::path(out_dir) / "runs" /
                   (RunName(settings.strategy, settings.seed) + ".mcap"))
                      .string());
    RecordRosOutputs(participant);
  }
  const auto on_estimate = [this](const std::string& topic, std::uint8_t filter,
                                  const transport::Qos& qos) {
    return [this, topic, filter, qos](const msg::Estimate& estimate) {
      Recorded(topic, qos, estimate);
      if (!Accept(topic, checks_.Estimate(estimate, filter))) return;
      if (estimate.prior) return;  // the records are of the estimates after each instant
      InstantInputs* inputs = Pending(estimate.instant);
      const bool tracker = filter == msg::Estimate_Constants::FILTER_TRACKER;
      auto* slot = inputs ? (tracker ? &inputs->tracker : &inputs->localization) : nullptr;
      if (Keep(topic, estimate.instant, slot)) {
        if (!tracker) newest_estimate_ = std::max<std::int64_t>(newest_estimate_, estimate.instant);
        // Both of S3's filters say it; whichever comes first tells the instants before.
        if (estimate.predicted_through > 0 && !predicted_.Contains(estimate.instant - 1)) {
          predicted_.Add(estimate.instant - estimate.predicted_through, estimate.instant - 1);
        }
        *slot = estimate;
        if (!inputs->estimated_at) inputs->estimated_at = std::chrono::steady_clock::now();
        RecordPending();
      }
    };
  };
  if (Decoupled(settings.strategy)) {
    localization_reader_.emplace(participant.CreateReader<msg::Estimate>(
        topics::kLocalizationEstimate, topics::LockstepQos({topics::kSelfLocalizationPartition}),
        on_estimate(topics::kLocalizationEstimate, msg::Estimate_Constants::FILTER_LOCALIZATION,
                    topics::LockstepQos({topics::kSelfLocalizationPartition}))));
    tracker_reader_.emplace(participant.CreateReader<msg::Estimate>(
        topics::kTrackerEstimate, topics::LockstepQos({topics::kObjectTrackingPartition}),
        on_estimate(topics::kTrackerEstimate, msg::Estimate_Constants::FILTER_TRACKER,
                    topics::LockstepQos({topics::kObjectTrackingPartition}))));
  } else {
    coupled_reader_.emplace(participant.CreateReader<msg::Estimate>(
        topics::kCoupledEstimate, topics::LockstepQos(),
        on_estimate(topics::kCoupledEstimate, msg::Estimate_Constants::FILTER_COUPLED,
                    topics::LockstepQos())));
  }
}

void RecorderService::RecordRosOutputs(transport::Participant& participant) {
  ros::ForEachRosOutput(
      settings_.ros_namespace, ros::CameraNames(settings_.scenario), settings_.ros_images,
      [&](const std::string& topic, const transport::Qos& qos, auto type) {
        using T = typename decltype(type)::Type;
        // Deeper than the writers' (as tf2's listener is, 100): /tf_static's depth is 1, and
        // both cameras' samples must be kept until they are taken.
        transport::Qos reader_qos = qos;
        reader_qos.depth = std::max(qos.depth, 100);
        ros_readers_.push_back(std::make_shared<transport::Reader<T>>(
            participant.CreateReader<T>(topic, reader_qos, [this, topic, qos](const T& sample) {
              Recorded(topic, qos, sample);  // the QoS offered, as rosbag2 records it
            })));
      });
}

void RecorderService::Stop() {
  if (mcap_) mcap_->Finish();
}

RecorderService::InstantInputs* RecorderService::Pending(std::uint32_t instant) {
  // No entry for an instant already recorded (real time: a late sample, a restarted
  // service's backlog): nothing would ever erase it.
  if (instant < next_) return nullptr;
  return &inputs_.try_emplace(instant, settings_.scenario.cameras.size()).first->second;
}

template <class Slot>
bool RecorderService::Keep(const std::string& topic, std::uint32_t instant,
                           const std::optional<Slot>* slot) {
  if (slot != nullptr && !*slot) return true;
  // Real time: a restarted service's backlog, or what came after its instant was recorded.
  if (settings_.mode == Mode::kRealtime) return false;
  Accept(topic, "a second sample of instant " + std::to_string(instant) + " (the first is kept)");
  return false;
}

void RecorderService::OnCommand(core::CameraIndex camera, const msg::ViewCommand& command) {
  const std::string topic = topics::CameraCommand(core::CameraName(settings_.scenario, camera));
  Recorded(topic, topics::LockstepQos(), command);
  if (!Accept(topic, checks_.Command(command, camera))) return;
  InstantInputs* inputs = Pending(command.instant);
  auto* slot = inputs ? &inputs->command[camera] : nullptr;
  if (!Keep(topic, command.instant, slot)) return;
  *slot = command;
  RecordPending();
}

void RecorderService::OnMeasurement(core::CameraIndex camera,
                                    const msg::StereoMeasurement& measurement) {
  const std::string topic = topics::CameraMeasurement(core::CameraName(settings_.scenario, camera));
  Recorded(topic, topics::LockstepQos(), measurement);
  if (!Accept(topic, checks_.Measurement(measurement, camera))) return;
  InstantInputs* inputs = Pending(measurement.instant);
  auto* slot = inputs ? &inputs->measurement[camera] : nullptr;
  if (!Keep(topic, measurement.instant, slot)) return;
  *slot = measurement;
  RecordPending();
}

bool RecorderService::Estimated(const InstantInputs& inputs) const {
  const bool decoupled = Decoupled(settings_.strategy);
  return inputs.truth && inputs.localization && (!decoupled || inputs.tracker);
}

bool RecorderService::Complete(const InstantInputs& inputs) const {
  const auto here = [](const auto& slot) { return slot.has_value(); };
  return Estimated(inputs) && inputs.command.All(here) && inputs.measurement.All(here);
}

void RecorderService::Poll(std::chrono::steady_clock::time_point now) {
  if (settings_.mode == Mode::kRealtime) RecordPending(now);
}

void RecorderService::RecordPending(std::optional<std::chrono::steady_clock::time_point> now) {
  const bool realtime = settings_.mode == Mode::kRealtime;
  while (!written_) {
    if (realtime) SkipWhenBehind();
    const std::uint32_t k = next_;
    const auto found = inputs_.find(k);
    if (realtime && EstimateNotComing(k)) {
      // Nothing to record an instant by: the estimator skipped it, or a sample was lost.
      if (found != inputs_.end()) inputs_.erase(found);
      CountNotEstimated(k);
      Advance();
      continue;
    }
    if (found == inputs_.end()) return;
    const InstantInputs& in = found->second;
    if (!Complete(in)) {
      // Real time: what has not come within StaleAfter of the estimate is not coming, nor
      // what a later instant's sample on its topic has overtaken.
      const bool overdue = now && Estimated(in) && *in.estimated_at + StaleAfter(settings_) <= *now;
      if (!overdue && !(realtime && Estimated(in) && ViewsHereOrLost(k, in))) return;
    }
    Record(schedule_[k], in);
    inputs_.erase(found);
    Advance();
  }
}

void RecorderService::Advance() {
  ++next_;
  if (next_ == schedule_.size()) WriteFiles();
}

template <class Slot>
bool RecorderService::Lost(std::uint32_t instant, Slot slot) const {
  const auto here = inputs_.find(instant);
  if (here != inputs_.end() && slot(here->second).has_value()) return false;
  // One writer per topic, in order: a later instant's sample means this one is not coming.
  for (auto later = inputs_.upper_bound(instant); later != inputs_.end(); ++later) {
    if (slot(later->second).has_value()) return true;
  }
  return false;
}

bool RecorderService::EstimateNotComing(std::uint32_t instant) const {
  const auto truth = [](const InstantInputs& in) -> const auto& { return in.truth; };
  const auto localization = [](const InstantInputs& in) -> const auto& { return in.localization; };
  const auto tracker = [](const InstantInputs& in) -> const auto& { return in.tracker; };
  return Lost(instant, truth) || Lost(instant, localization) ||
         (Decoupled(settings_.strategy) && Lost(instant, tracker));
}

bool RecorderService::ViewsHereOrLost(std::uint32_t instant, const InstantInputs& in) const {
  for (const core::CameraIndex c : in.command.cameras()) {
    const auto command = [c](const InstantInputs& i) -> const auto& { return i.command[c]; };
    const auto measurement = [c](const InstantInputs& i) -> const auto& {
      return i.measurement[c];
    };
    if (!in.command[c] && !Lost(instant, command)) return false;
    if (!in.measurement[c] && !Lost(instant, measurement)) return false;
  }
  return true;
}

void RecorderService::SkipWhenBehind() {
  const std::int64_t behind = newest_estimate_ - static_cast<std::int64_t>(next_);
  if (behind <= topics::LockstepHistory()) return;
  // More estimates waiting than their topic's history holds: it skips to the newest, so
  // that it never waits for a sample that has left the history.
  const auto newest = static_cast<std::uint32_t>(newest_estimate_);
  // Those the estimator had skipped itself (no estimate of them came) count as such.
  std::uint64_t estimated = 0;
  for (std::uint32_t k = next_; k < newest; ++k) {
    const auto in = inputs_.find(k);
    if (in != inputs_.end() && in->second.localization) {
      ++estimated;
      unmeasured_.recorder_behind.Add(k);
    } else {
      CountNotEstimated(k);
    }
  }
  inputs_.erase(inputs_.begin(), inputs_.lower_bound(newest));
  std::cerr << "recorder: " << behind << " instants behind the newest estimate, more than its "
            << "topics' history of " << topics::LockstepHistory() << ": skipped instants " << next_
            << "-" << newest - 1 << ", " << estimated << " of them estimated ("
            << unmeasured_.not_recorded() << " skipped so far; the run's .json counts them)\n";
  next_ = newest;
}

void RecorderService::CountNotEstimated(std::uint32_t instant) {
  (predicted_.Contains(instant) ? unmeasured_.predicted_through : unmeasured_.estimate_lost)
      .Add(instant);
}

core::Plan RecorderService::PlanOf(const InstantInputs& in, core::MeasuredIds& seen) {
  // The plan the views of the instant came from, as the commands tell it; a missing one
  // (real time, its planner down) as the camera kept it.
  for (const core::CameraIndex c : in.command.cameras()) {
    if (in.measurement[c]) {
      last_applied_[c] = {in.measurement[c]->pan, in.measurement[c]->tilt};  // applied
      for (const msg::FeatureObservation& observation : in.measurement[c]->observations) {
        seen[c].push_back(observation.feature_id);
      }
    } else {
      ++gaps_.without_measurement[c];
      if (in.command[c]) last_applied_[c] = DirectionOf(*in.command[c]);
    }
    if (!in.command[c]) ++gaps_.without_command[c];
  }
  const msg::ViewCommand& wide = CommandOr(in, core::kWideCamera);
  const msg::ViewCommand& tele = CommandOr(in, core::kTeleCamera);
  core::Plan plan;
  plan.directions = last_applied_;
  const core::Planning planning = core::TraitsOf(settings_.strategy).planning;
  if (planning == core::Planning::kAssigned) {
    // The assignment's: each command its camera's task; each carries the whole cost.
    plan.duties = core::PerCamera<core::CameraDuty>::Made(
        in.command.size(), [&](core::CameraIndex c) { return DutyOf(CommandOr(in, c)); });
    plan.filter_updates = static_cast<int>(wide.filter_updates);
    return plan;
  }
  const bool per_camera = planning == core::Planning::kPerCamera;  // S3's sl and ot planners
  if (!per_camera) {
    plan.task = TaskOfCode(wide.task);
  }
  const msg::ViewCommand& tracking = per_camera ? tele : wide;
  if (tracking.has_target) plan.target = tracking.target_id;
  plan.filter_updates = static_cast<int>(per_camera ? wide.filter_updates + tele.filter_updates
                                                    : wide.filter_updates);
  return plan;
}

const msg::ViewCommand& RecorderService::CommandOr(const InstantInputs& in,
                                                   core::CameraIndex camera) {
  static const msg::ViewCommand kNone;
  return in.command[camera] ? *in.command[camera] : kNone;
}

void RecorderService::Record(const core::Instant& instant, const InstantInputs& in) {
  const core::FilterState localization = FromEstimate(*in.localization);
  const core::FilterState tracker = in.tracker ? FromEstimate(*in.tracker) : core::FilterState{};
  // As core::Estimator::object_states: S4's trackers (joined), then its localization
  // filter, which holds the static objects.
  std::vector<const core::FilterState*> objects{in.tracker ? &tracker : &localization};
  if (core::TraitsOf(settings_.strategy).object_filters == core::ObjectFilters::kOnePerObject) {
    objects.push_back(&localization);
  }
  core::MeasuredIds seen(in.command.size());
  const core::Plan plan = PlanOf(in, seen);
  const core::InstantRecord record =
      core::RecordInstant(settings_.scenario.walk, instant, *in.truth, localization, objects, plan,
                          seen, core::TraitsOf(settings_.strategy).object_cameras);

  std::vector<core::TrueFeature> estimated;
  // The tracker first: a static object is in both of S3's filters, and its estimate as a
  // tracking target is the tracker's (the features CSV takes the first).
  for (const core::FilterState* state : {&tracker, &localization}) {
    for (const core::FeatureSlot& slot : state->features) {
      estimated.push_back({slot.id, slot.kind, state->position(slot)});
    }
  }
  // The landmarks beyond reach, whose covariance the estimate leaves out, and those held out
  // of the filter at their priors: a row each only when it changes (RunFiles::Add).
  files_.Add(record, in.truth->features, estimated,
             PassiveFeaturesOf(*in.localization, settings_.scenario, priors_));
  const msg::ViewCommand& wide = CommandOr(in, core::kWideCamera);
  const msg::ViewCommand& tele = CommandOr(in, core::kTeleCamera);
  // S3's two planners each their own; S1/S2's and S4's commands each carry the whole.
  const bool decoupled = core::TraitsOf(settings_.strategy).planning == core::Planning::kPerCamera;
  times_.planning.Add(decoupled ? wide.planning_time + tele.planning_time : wide.planning_time);
  times_.estimation.Add(in.localization->compute_time);
  for (const auto& command : in.command) {  // every command of an instant says the same
    if (!command) continue;
    for (std::size_t t = 0; t < late_bids_.size() && t < 32; ++t) {
      late_bids_[t].second += command->late_tasks >> t & 1U;
    }
    break;
  }
  for (const core::CameraIndex c : unmeasured_.estimated_without.cameras()) {
    if (c >= 32 || (in.localization->cameras_measured >> c & 1U) == 0) {
      unmeasured_.estimated_without[c].Add(static_cast<std::uint32_t>(instant.index));
    }
  }
  for (const auto& measurement : in.measurement) {
    if (!measurement) continue;
    times_.measurement.Add(measurement->compute_time);
    if (measurement->command_instant != measurement->instant) ++deadline_misses_;
  }
}

void RecorderService::WriteFiles() {
  RunStatistics statistics;
  statistics.deadline_misses = deadline_misses_;
  statistics.gaps = gaps_;
  statistics.unmeasured = unmeasured_;
  statistics.late_bids = late_bids_;
  statistics.planning = times_.planning.Describe();
  statistics.estimation = times_.estimation.Describe();
  statistics.measurement = times_.measurement.Describe();
  files_.Finish(statistics);
  written_ = true;
}

std::optional<std::string> RecorderService::WaitingFor() const {
  if (written_) return std::nullopt;
  const std::uint32_t k = next_;
  const auto found = inputs_.find(k);
  const InstantInputs empty(settings_.scenario.cameras.size());
  const InstantInputs& in = found == inputs_.end() ? empty : found->second;
  std::string missing;
  const auto add = [&missing](bool have, const std::string& what) {
    if (have) return;
    if (!missing.empty()) missing += ", ";
    missing += what;
  };
  add(in.truth.has_value(), std::string(topics::kTruth) + " (from world)");
  const bool decoupled = Decoupled(settings_.strategy);
  add(in.localization.has_value(),
      std::string(decoupled ? topics::kLocalizationEstimate : topics::kCoupledEstimate) +
          " (from estimator)");
  if (decoupled)
    add(in.tracker.has_value(), std::string(topics::kTrackerEstimate) + " (from estimator)");
  for (const core::CameraIndex camera : in.command.cameras()) {
    const std::string& name = core::CameraName(settings_.scenario, camera);
    add(in.command[camera].has_value(), topics::CameraCommand(name) + " (from its planner)");
  }
  for (const core::CameraIndex camera : in.measurement.cameras()) {
    const std::string& name = core::CameraName(settings_.scenario, camera);
    add(in.measurement[camera].has_value(),
        topics::CameraMeasurement(name) + " (from camera/" + name + ")");
  }
  return missing + " of instant " + std::to_string(k);
}

namespace {

std::unique_ptr<Service> MakeRecorder(const ServiceContext& context) {
  return std::make_unique<RecorderService>(context.participant, context.settings, context.out_dir);
}

constexpr char kKind[] = "recorder";

// Runs when the executable that links this file starts (service_registry.hpp): one in
// every run.
const ServiceRegistration kRegistration{
    kKind, {}, MakeRecorder, RunStage::kRecording, EveryRun<kKind>};

}  // namespace

}  // namespace viewplan::services
