#include "viewplan/services/sample_checks.hpp"

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <set>
#include <sstream>

#include "viewplan/services/topics.hpp"

namespace viewplan::services {

namespace {

using Time = wire::builtin_interfaces::msg::Time;

// Larger than any step or head offset of a walking robot, smaller than anything absurd.
constexpr double kLargestDistance = 1e6;   // [m]
constexpr double kLargestControl = 100.0;  // per instant [m] and [rad]

bool Finite(double value) { return std::isfinite(value); }

template <std::size_t N>
bool AllFinite(const std::array<double, N>& values) {
  for (const double value : values) {
    if (!std::isfinite(value)) return false;
  }
  return true;
}

bool FinitePoint(const wire::geometry_msgs::msg::Point& p) {
  return Finite(p.x) && Finite(p.y) && Finite(p.z) && std::abs(p.x) < kLargestDistance &&
         std::abs(p.y) < kLargestDistance && std::abs(p.z) < kLargestDistance;
}

bool IsFoot(std::uint8_t code) {
  return code == msg::Tick_Constants::LEFT_FOOT || code == msg::Tick_Constants::RIGHT_FOOT;
}

double Seconds(const Time& stamp) {
  return static_cast<double>(stamp.sec) + 1e-9 * static_cast<double>(stamp.nanosec);
}

std::string Describe(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

}  // namespace

SampleChecks::SampleChecks(const RunSettings& settings)
    : settings_(settings),
      instants_(static_cast<std::uint32_t>(core::Schedule(settings.scenario.walk).size())) {
  largest_state_ = core::FilterState::kRobotDimension;
  for (const core::FeatureSpec& feature : settings.scenario.features) {
    feature_kinds_[feature.id] = feature.kind == core::FeatureKind::kLandmark
                                     ? msg::FeatureState_Constants::KIND_LANDMARK
                                     : msg::FeatureState_Constants::KIND_OBJECT;
    largest_state_ += 6;  // an object with its velocity is the largest slot
    if (feature.kind == core::FeatureKind::kObject) ++objects_;
  }
}

Rejection SampleChecks::InstantAndStamp(std::uint32_t instant, const Time& stamp,
                                        bool may_be_last) const {
  const std::uint32_t end = may_be_last ? instants_ : instants_ - 1;
  if (instant >= end) {
    return "instant " + std::to_string(instant) + " is past the run's last (" +
           std::to_string(end - 1) + ")";
  }
  if (stamp.nanosec >= 1000000000u) {
    return "stamp nanosec " + std::to_string(stamp.nanosec) + " is not below 1e9";
  }
  if (settings_.mode == Mode::kLockstep) {
    // Lockstep stamps are simulation time: instant k's data is stamped k / rate.
    const Time expected = InstantStamp(static_cast<int>(instant), settings_.rate_hz);
    if (stamp.sec != expected.sec || stamp.nanosec != expected.nanosec) {
      return "stamp " + Describe(Seconds(stamp)) + " s is not instant " + std::to_string(instant) +
             "'s (" + Describe(Seconds(expected)) + " s)";
    }
    return std::nullopt;
  }
  // Real time: not from the future, and not from before the run could have started (a
  // restarted service gets its peers' backlogs, from the start of the run).
  const double off = Seconds(stamp) - Seconds(transport::detail::WallClockNow());
  const double tolerance = static_cast<double>(kClockTolerance.count());
  const double run_length = static_cast<double>(instants_) / settings_.rate_hz;
  if (off > tolerance) {
    return "stamp is " + Describe(off) + " s in the future (more than " + Describe(tolerance) +
           " s from this clock)";
  }
  if (-off > run_length + tolerance) {
    return "stamp is " + Describe(-off) + " s in the past, before this run of " +
           Describe(run_length) + " s began";
  }
  return std::nullopt;
}

Rejection SampleChecks::Direction(double pan, double tilt, core::CameraIndex camera) const {
  const core::ViewGrid grid = core::CameraGrid(settings_.scenario, camera);
  constexpr double kDegree = std::numbers::pi / 180.0;
  constexpr double kSlack = 1e-9;  // radians: rounding of the grid's own directions
  if (!Finite(pan) || !Finite(tilt)) {
    return "pan " + Describe(pan) + " / tilt " + Describe(tilt) + " is not finite";
  }
  if (pan < grid.pan_min_deg * kDegree - kSlack || pan > grid.pan_max_deg * kDegree + kSlack ||
      tilt < grid.tilt_min_deg * kDegree - kSlack || tilt > grid.tilt_max_deg * kDegree + kSlack) {
    return "pan " + Describe(pan / kDegree) + " deg / tilt " + Describe(tilt / kDegree) +
           " deg is outside the head's limits (pan " + Describe(grid.pan_min_deg) + " to " +
           Describe(grid.pan_max_deg) + ", tilt " + Describe(grid.tilt_min_deg) + " to " +
           Describe(grid.tilt_max_deg) + " deg)";
  }
  return std::nullopt;
}

Rejection SampleChecks::Feature(std::uint32_t id, std::uint8_t kind) const {
  const auto known = feature_kinds_.find(id);
  if (known == feature_kinds_.end()) {
    return "feature id " + std::to_string(id) + " is not in the scenario";
  }
  if (known->second != kind) {
    return "feature " + std::to_string(id) + " has kind " + std::to_string(kind) +
           ", the scenario says " + std::to_string(known->second);
  }
  return std::nullopt;
}

namespace {

// A control u of eq. (5): a step, not a number out of range.
Rejection StepControl(const std::string& name, const std::array<double, 3>& control) {
  for (const double value : control) {
    if (!Finite(value) || std::abs(value) > kLargestControl) {
      return name + " " + Describe(value) + " is not a step";
    }
  }
  return std::nullopt;
}

}  // namespace

Rejection SampleChecks::Tick(const msg::Tick& tick) const {
  if (Rejection why = InstantAndStamp(tick.instant, tick.header.stamp)) return why;
  if (!IsFoot(tick.support_foot)) {
    return "support foot code " + std::to_string(tick.support_foot) + " is neither foot";
  }
  if (Rejection why = StepControl("control", tick.control)) return why;
  if (Rejection why = StepControl("next_control", tick.next_control)) return why;
  if (tick.last_instant != (tick.instant + 1 == instants_)) {
    return "last_instant is " + std::string(tick.last_instant ? "set" : "unset") + " at instant " +
           std::to_string(tick.instant) + " of " + std::to_string(instants_);
  }
  return std::nullopt;
}

Rejection SampleChecks::Truth(const msg::GroundTruth& truth) const {
  if (Rejection why = InstantAndStamp(truth.instant, truth.header.stamp)) return why;
  if (!IsFoot(truth.support_foot)) {
    return "support foot code " + std::to_string(truth.support_foot) + " is neither foot";
  }
  if (!FinitePoint(truth.support_foot_pose.position) || !FinitePoint(truth.head_pose.position) ||
      !Finite(truth.support_foot_heading)) {
    return "a pose is not finite";
  }
  // Every object, and the landmarks a camera could reach (core::TruthWithinReach).
  if (truth.features.size() > feature_kinds_.size()) {
    return std::to_string(truth.features.size()) + " features, the scenario has " +
           std::to_string(feature_kinds_.size());
  }
  std::set<std::uint32_t> seen;
  std::size_t objects = 0;
  for (const msg::FeatureState& feature : truth.features) {
    if (Rejection why = Feature(feature.id, feature.kind)) return why;
    if (!seen.insert(feature.id).second) {
      return "feature " + std::to_string(feature.id) + " is there twice";
    }
    if (!FinitePoint(feature.position)) {
      return "feature " + std::to_string(feature.id) + " position is not finite";
    }
    if (feature.kind == msg::FeatureState_Constants::KIND_OBJECT) ++objects;
  }
  if (objects != objects_) {
    return std::to_string(objects) + " objects, the scenario has " + std::to_string(objects_);
  }
  return std::nullopt;
}

Rejection SampleChecks::Measurement(const msg::StereoMeasurement& measurement,
                                    core::CameraIndex camera) const {
  const std::string& name = core::CameraName(settings_.scenario, camera);
  if (measurement.camera != name)
    return "camera '" + measurement.camera + "' on camera " + name + "'s topic";
  if (Rejection why = InstantAndStamp(measurement.instant, measurement.header.stamp)) return why;
  if (Rejection why = Direction(measurement.pan, measurement.tilt, camera)) return why;
  if (!Finite(measurement.compute_time)) return "compute_time is not finite";
  if (measurement.observations.size() > feature_kinds_.size()) {
    return std::to_string(measurement.observations.size()) + " observations, the scenario has " +
           std::to_string(feature_kinds_.size()) + " features";
  }
  std::set<std::uint32_t> seen;
  for (const msg::FeatureObservation& feature : measurement.observations) {
    const std::string which = "feature " + std::to_string(feature.feature_id);
    if (Rejection why = Feature(feature.feature_id, feature.kind)) return why;
    if (!seen.insert(feature.feature_id).second) return which + " is observed twice";
    // Finite, but not necessarily in front: the camera model draws the triangulated point
    // with Gaussian noise along the ray (stereo_camera.hpp), so a far feature's measured
    // depth may be negative. Such a sample is the model's own, not a malformed one.
    if (!FinitePoint(feature.position_camera)) return which + " position is not finite";
    if (!AllFinite(feature.position_covariance) || !AllFinite(feature.left_pixel) ||
        !AllFinite(feature.right_pixel) || !Finite(feature.pixel_sigma) ||
        feature.pixel_sigma <= 0.0) {
      return which + " has a pixel or covariance that is not finite (or a sigma <= 0)";
    }
  }
  return std::nullopt;
}

Rejection SampleChecks::Command(const msg::ViewCommand& command, core::CameraIndex camera) const {
  const std::string& name = core::CameraName(settings_.scenario, camera);
  if (command.camera != name)
    return "camera '" + command.camera + "' on camera " + name + "'s topic";
  if (Rejection why = InstantAndStamp(command.instant, command.header.stamp)) return why;
  if (Rejection why = Direction(command.pan, command.tilt, camera)) return why;
  if (command.task != msg::ViewCommand_Constants::TASK_SL &&
      command.task != msg::ViewCommand_Constants::TASK_OT) {
    return "task code " + std::to_string(command.task) + " is neither task";
  }
  if (command.has_target && feature_kinds_.count(command.target_id) == 0) {
    return "target " + std::to_string(command.target_id) + " is not in the scenario";
  }
  if (!Finite(command.information_before) || !Finite(command.predicted_gain) ||
      !Finite(command.planning_time)) {
    return "information, gain or planning time is not finite";
  }
  return std::nullopt;
}

Rejection SampleChecks::Bid(const msg::TaskBid& bid) const {
  if (Rejection why = InstantAndStamp(bid.instant, bid.header.stamp)) return why;
  if (bid.task != msg::ViewCommand_Constants::TASK_SL &&
      bid.task != msg::ViewCommand_Constants::TASK_OT) {
    return "task code " + std::to_string(bid.task) + " is neither task";
  }
  if ((bid.task == msg::ViewCommand_Constants::TASK_OT) != bid.has_object) {
    return "a bid with an object exactly when it tracks one";
  }
  if (bid.has_object && feature_kinds_.count(bid.object_id) == 0) {
    return "object " + std::to_string(bid.object_id) + " is not in the scenario";
  }
  core::TaskBid parsed;
  try {
    parsed = FromBid(settings_.scenario, bid);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  for (const core::CameraIndex camera : parsed.directions.cameras()) {
    const core::ViewDirection& direction = parsed.directions[camera];
    if (Rejection why = Direction(direction.pan, direction.tilt, camera)) return why;
  }
  for (const double gain : bid.relative_gains) {
    if (!(gain >= 0.0 && gain <= 1.0)) return "a relative gain outside [0, 1]";
  }
  if (bid.relative_gains.front() != 0.0) return "a gain from no camera";
  if (!Finite(bid.weight) || bid.weight < 0.0 || !Finite(bid.distance) ||
      !Finite(bid.information_before) || !Finite(bid.planning_time)) {
    return "weight, distance, information or planning time is not finite";
  }
  return std::nullopt;
}

Rejection SampleChecks::Estimate(const msg::Estimate& estimate, std::uint8_t filter) const {
  if (estimate.filter != filter) {
    return "filter code " + std::to_string(estimate.filter) + " on the topic of filter " +
           std::to_string(filter);
  }
  if (estimate.prior && estimate.instant != 0)
    return "a prior of instant " + std::to_string(estimate.instant);
  if (Rejection why = InstantAndStamp(estimate.instant, estimate.header.stamp)) return why;
  if (estimate.predicted_through > estimate.instant) {
    return "predicted through " + std::to_string(estimate.predicted_through) +
           " instants before instant " + std::to_string(estimate.instant);
  }
  if (!IsFoot(estimate.support_foot)) {
    return "support foot code " + std::to_string(estimate.support_foot) + " is neither foot";
  }
  if (!AllFinite(estimate.robot) || !AllFinite(estimate.robot_covariance) ||
      !Finite(estimate.compute_time)) {
    return "the robot's pose or covariance is not finite";
  }
  if (Rejection why = StepControl("next_control", estimate.next_control)) return why;
  if (estimate.dimension > largest_state_ || estimate.features.size() > feature_kinds_.size()) {
    return "a state of " + std::to_string(estimate.dimension) + " entries and " +
           std::to_string(estimate.features.size()) + " features, the scenario allows " +
           std::to_string(largest_state_) + " and " + std::to_string(feature_kinds_.size());
  }
  for (const msg::FeatureEstimate& feature : estimate.features) {
    if (Rejection why = Feature(feature.id, feature.kind)) return why;
  }
  for (const double value : estimate.covariance) {
    if (!Finite(value)) return "the covariance is not finite";
  }
  try {
    const core::FilterState state = FromEstimate(estimate);  // sizes and offsets
    if (!state.mean.allFinite()) return "the mean is not finite";
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return std::nullopt;
}

Rejection SampleChecks::Control(const msg::RunControl& control) const {
  if (control.command != msg::RunControl_Constants::START &&
      control.command != msg::RunControl_Constants::STOP &&
      control.command != msg::RunControl_Constants::ABORT) {
    return "command code " + std::to_string(control.command) + " is unknown";
  }
  const std::string strategy = core::StrategyName(settings_.strategy);
  if (control.strategy != strategy || control.seed != settings_.seed) {
    return "a command for " + control.strategy + " seed " + std::to_string(control.seed) +
           ", this service runs " + strategy + " seed " + std::to_string(settings_.seed);
  }
  return std::nullopt;
}

}  // namespace viewplan::services
