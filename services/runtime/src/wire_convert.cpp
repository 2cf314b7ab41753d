#include "viewplan/services/wire_convert.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <unordered_set>

#include "viewplan/core/active_set.hpp"
#include "viewplan/services/topics.hpp"

namespace viewplan::services {

namespace {

/// The entries of an n x n symmetric matrix's upper triangle, the estimate's covariance.
std::size_t PackedSize(int n) {
  const auto size = static_cast<std::size_t>(n);
  return size * (size + 1) / 2;
}

std::uint8_t FootCode(core::Foot foot) {
  return foot == core::Foot::kLeft ? msg::Tick_Constants::LEFT_FOOT
                                   : msg::Tick_Constants::RIGHT_FOOT;
}

core::Foot FootOf(std::uint8_t code) {
  if (code == msg::Tick_Constants::LEFT_FOOT) return core::Foot::kLeft;
  if (code == msg::Tick_Constants::RIGHT_FOOT) return core::Foot::kRight;
  throw std::invalid_argument("support foot code " + std::to_string(code) + " is neither foot");
}

std::uint8_t KindCode(core::FeatureKind kind) {
  return kind == core::FeatureKind::kLandmark ? msg::FeatureState_Constants::KIND_LANDMARK
                                              : msg::FeatureState_Constants::KIND_OBJECT;
}

core::FeatureKind KindOf(std::uint8_t code) {
  if (code == msg::FeatureState_Constants::KIND_LANDMARK) return core::FeatureKind::kLandmark;
  if (code == msg::FeatureState_Constants::KIND_OBJECT) return core::FeatureKind::kObject;
  throw std::invalid_argument("feature kind code " + std::to_string(code) + " is unknown");
}

wire::geometry_msgs::msg::Point PointOf(const core::Vector3d& p) { return {p.x(), p.y(), p.z()}; }
core::Vector3d VectorOf(const wire::geometry_msgs::msg::Point& p) { return {p.x, p.y, p.z}; }

wire::geometry_msgs::msg::Pose PoseOf(const core::Vector3d& position, double heading) {
  wire::geometry_msgs::msg::Pose pose;
  pose.position = PointOf(position);
  pose.orientation.x = 0.0;
  pose.orientation.y = 0.0;
  pose.orientation.z = std::sin(0.5 * heading);
  pose.orientation.w = std::cos(0.5 * heading);
  return pose;
}

}  // namespace

wire::builtin_interfaces::msg::Time InstantStamp(int instant, double rate_hz) {
  const auto since_start = std::chrono::nanoseconds(
      static_cast<std::int64_t>(std::llround(1e9 * static_cast<double>(instant) / rate_hz)));
  wire::builtin_interfaces::msg::Time stamp;
  stamp.sec = static_cast<std::int32_t>(since_start.count() / 1000000000);
  stamp.nanosec = static_cast<std::uint32_t>(since_start.count() % 1000000000);
  return stamp;
}

wire::builtin_interfaces::msg::Time StampFor(const RunSettings& settings, int instant) {
  return settings.mode == Mode::kLockstep ? InstantStamp(instant, settings.rate_hz)
                                          : transport::detail::WallClockNow();
}

std::chrono::nanoseconds AgeOf(const wire::builtin_interfaces::msg::Time& stamp) {
  const auto now = transport::detail::WallClockNow();
  return std::chrono::seconds(static_cast<std::int64_t>(now.sec) - stamp.sec) +
         std::chrono::nanoseconds(static_cast<std::int64_t>(now.nanosec) -
                                  static_cast<std::int64_t>(stamp.nanosec));
}

msg::Tick ToTick(const std::vector<core::Instant>& schedule, std::size_t index) {
  const core::Instant& instant = schedule.at(index);
  const bool last_instant = index + 1 == schedule.size();
  msg::Tick tick;
  tick.header.frame_id = "world";
  tick.instant = static_cast<std::uint32_t>(instant.index);
  tick.step = static_cast<std::uint32_t>(instant.step);
  tick.phase = static_cast<std::uint8_t>(instant.phase);
  tick.foot_change = instant.foot_change;
  tick.support_foot = FootCode(instant.support);
  tick.control = {instant.control.x, instant.control.y, instant.control.theta};
  tick.last_instant = last_instant;
  if (!last_instant && schedule[index + 1].foot_change) {
    const core::Pose2& next = schedule[index + 1].control;
    tick.next_control = {next.x, next.y, next.theta};
  }
  return tick;
}

core::Pose2 NextControlOf(const msg::Tick& tick) {
  return {tick.next_control[0], tick.next_control[1], tick.next_control[2]};
}

core::Pose2 NextControlOf(const msg::Estimate& estimate) {
  return {estimate.next_control[0], estimate.next_control[1], estimate.next_control[2]};
}

core::Instant FromTick(const msg::Tick& tick) {
  core::Instant instant;
  instant.index = static_cast<int>(tick.instant);
  instant.step = static_cast<int>(tick.step);
  instant.phase = tick.phase;
  instant.foot_change = tick.foot_change;
  instant.support = FootOf(tick.support_foot);
  instant.control = {tick.control[0], tick.control[1], tick.control[2]};
  return instant;
}

msg::GroundTruth ToGroundTruth(const core::Truth& truth) {
  msg::GroundTruth message;
  message.header.frame_id = "world";
  message.instant = static_cast<std::uint32_t>(truth.instant);
  message.support_foot = FootCode(truth.support);
  message.support_foot_pose = PoseOf({truth.X_WF.x, truth.X_WF.y, 0.0}, truth.X_WF.theta);
  message.support_foot_heading = truth.X_WF.theta;
  message.head_pose = PoseOf(truth.head, truth.X_WF.theta);
  for (const core::TrueFeature& feature : truth.features) {
    msg::FeatureState state;
    state.id = feature.id;
    state.kind = KindCode(feature.kind);
    state.position = PointOf(feature.position);
    message.features.push_back(state);
  }
  return message;
}

core::Truth FromGroundTruth(const msg::GroundTruth& message) {
  core::Truth truth;
  truth.instant = static_cast<int>(message.instant);
  truth.support = FootOf(message.support_foot);
  truth.X_WF = {message.support_foot_pose.position.x, message.support_foot_pose.position.y,
                message.support_foot_heading};
  truth.head = VectorOf(message.head_pose.position);
  for (const msg::FeatureState& state : message.features) {
    truth.features.push_back({state.id, KindOf(state.kind), VectorOf(state.position)});
  }
  return truth;
}

msg::Estimate ToEstimate(const core::FilterState& state, std::uint8_t filter, int instant,
                         bool prior, const std::optional<core::RobotPrior>& consider) {
  msg::Estimate estimate;
  estimate.header.frame_id = "world";
  estimate.instant = static_cast<std::uint32_t>(instant);
  estimate.prior = prior;
  estimate.filter = filter;
  core::RobotPrior robot;
  if (state.has_robot) {
    robot = {state.robot(), state.support, state.robot_covariance()};
  } else if (consider) {
    robot = *consider;
  }
  estimate.support_foot = FootCode(robot.support);
  estimate.robot = {robot.X_WF.x, robot.X_WF.y, robot.X_WF.theta};
  for (int row = 0; row < 3; ++row) {
    for (int column = 0; column < 3; ++column) {
      estimate.robot_covariance[static_cast<std::size_t>(3 * row + column)] =
          robot.covariance(row, column);
    }
  }
  for (const core::FeatureSlot& slot : state.features) {
    msg::FeatureEstimate feature;
    feature.id = slot.id;
    feature.kind = KindCode(slot.kind);
    feature.position = PointOf(state.mean.segment<3>(slot.offset));
    if (slot.dimension == 6) {
      const core::Vector3d v = state.mean.segment<3>(slot.offset + 3);
      feature.velocity = {v.x(), v.y(), v.z()};
    }
    feature.state_offset = static_cast<std::uint32_t>(slot.offset);
    feature.state_dimension = static_cast<std::uint8_t>(slot.dimension);
    feature.still = slot.still;
    estimate.features.push_back(feature);
  }
  const int n = state.dimension();
  estimate.dimension = static_cast<std::uint32_t>(n);
  // The upper triangle, row by row: the filter keeps its covariance exactly symmetric but
  // for the robot's block, which robot_covariance carries whole (FromEstimate).
  estimate.covariance.clear();
  estimate.covariance.reserve(PackedSize(n));
  for (int row = 0; row < n; ++row) {
    for (int column = row; column < n; ++column) {
      estimate.covariance.push_back(state.covariance(row, column));
    }
  }
  return estimate;
}

namespace {

/// A landmark outside the estimate's block: its mean only (no velocity, not still).
msg::FeatureEstimate PassiveFeature(std::uint32_t id, core::FeatureKind kind,
                                    const core::Vector3d& position) {
  msg::FeatureEstimate feature;
  feature.id = id;
  feature.kind = KindCode(kind);
  feature.position = PointOf(position);
  return feature;
}

}  // namespace

msg::Estimate ToActiveEstimate(const core::FilterState& state, const core::WalkConfig& walk,
                               double reach, std::uint8_t filter, int instant, bool prior,
                               const core::PassiveLandmarks& parked) {
  const std::vector<int> active = core::ActiveFeatures(state, walk, reach);
  msg::Estimate estimate;
  if (core::ActiveIsWhole(state, active)) {
    estimate = ToEstimate(state, filter, instant, prior, std::nullopt);  // no copy of the state
  } else {
    estimate = ToEstimate(core::MarginalOf(state, active), filter, instant, prior, std::nullopt);
    std::vector<bool> in_block(state.features.size(), false);
    for (const int index : active) in_block[static_cast<std::size_t>(index)] = true;
    for (std::size_t i = 0; i < state.features.size(); ++i) {
      if (in_block[i]) continue;
      const core::FeatureSlot& slot = state.features[i];
      estimate.features.push_back(PassiveFeature(slot.id, slot.kind, state.position(slot)));
    }
  }
  const std::vector<std::uint32_t> ids = parked.ids();
  const std::vector<core::Vector3d> means = parked.Means(state);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    estimate.features.push_back(PassiveFeature(ids[i], core::FeatureKind::kLandmark, means[i]));
  }
  return estimate;
}

std::vector<core::TrueFeature> PassiveFeaturesOf(const msg::Estimate& estimate) {
  std::vector<core::TrueFeature> passive;
  for (const msg::FeatureEstimate& feature : estimate.features) {
    if (feature.state_dimension == 0) {
      passive.push_back({feature.id, KindOf(feature.kind), VectorOf(feature.position)});
    }
  }
  return passive;
}

std::vector<core::TrueFeature> PassiveFeaturesOf(const msg::Estimate& estimate,
                                                 const core::Scenario& scenario,
                                                 const core::PriorMeans& priors) {
  std::vector<core::TrueFeature> passive = PassiveFeaturesOf(estimate);
  std::unordered_set<std::uint32_t> sent;
  for (const msg::FeatureEstimate& feature : estimate.features) sent.insert(feature.id);
  for (std::size_t i = 0; i < scenario.features.size(); ++i) {
    const core::FeatureSpec& spec = scenario.features[i];
    if (spec.kind == core::FeatureKind::kLandmark && sent.count(spec.id) == 0) {
      passive.push_back({spec.id, spec.kind, priors.features[i]});  // held at its prior
    }
  }
  return passive;
}

core::FilterState FromEstimate(const msg::Estimate& estimate) {
  const bool has_robot = estimate.filter != msg::Estimate_Constants::FILTER_TRACKER;
  if (estimate.filter > msg::Estimate_Constants::FILTER_TRACKER) {
    throw std::invalid_argument("estimate filter code " + std::to_string(estimate.filter) +
                                " is unknown");
  }
  const int n = static_cast<int>(estimate.dimension);
  if (n < 0 || n > 3000 || estimate.covariance.size() != PackedSize(n)) {
    throw std::invalid_argument("estimate of dimension " + std::to_string(estimate.dimension) +
                                " carries " + std::to_string(estimate.covariance.size()) +
                                " covariance entries");
  }
  core::FilterState state =
      has_robot
          ? core::FilterState::WithRobot({estimate.robot[0], estimate.robot[1], estimate.robot[2]},
                                         FootOf(estimate.support_foot), core::Matrix3d::Zero())
          : core::FilterState::WithoutRobot();
  state.mean.conservativeResize(n);
  int expected_offset = has_robot ? core::FilterState::kRobotDimension : 0;
  for (const msg::FeatureEstimate& feature : estimate.features) {
    const int offset = static_cast<int>(feature.state_offset);
    const int dimension = feature.state_dimension;
    if (dimension == 0) {  // a passive landmark: its mean only (PassiveFeaturesOf)
      if (KindOf(feature.kind) != core::FeatureKind::kLandmark || offset != 0 || feature.still) {
        throw std::invalid_argument("estimate feature " + std::to_string(feature.id) +
                                    " is outside the covariance but not a landmark");
      }
      continue;
    }
    if (offset != expected_offset || (dimension != 3 && dimension != 6) || offset + dimension > n) {
      throw std::invalid_argument(
          "estimate feature " + std::to_string(feature.id) + " has state offset " +
          std::to_string(offset) + " and size " + std::to_string(dimension) + ", expected offset " +
          std::to_string(expected_offset) + " in a state of " + std::to_string(n));
    }
    state.mean.segment<3>(offset) = VectorOf(feature.position);
    if (dimension == 6) {
      state.mean.segment<3>(offset + 3) =
          core::Vector3d(feature.velocity.x, feature.velocity.y, feature.velocity.z);
    }
    const core::FeatureKind kind = KindOf(feature.kind);
    if (feature.still && (kind != core::FeatureKind::kObject || dimension != 3)) {
      throw std::invalid_argument("estimate feature " + std::to_string(feature.id) +
                                  " is still but not an object with a position state");
    }
    state.features.push_back({feature.id, kind, offset, dimension, feature.still});
    expected_offset += dimension;
  }
  if (expected_offset != n) {
    throw std::invalid_argument("estimate features fill " + std::to_string(expected_offset) +
                                " of its " + std::to_string(n) + " state entries");
  }
  state.covariance.resize(n, n);
  std::size_t entry = 0;
  for (int row = 0; row < n; ++row) {
    for (int column = row; column < n; ++column) {
      state.covariance(row, column) = state.covariance(column, row) = estimate.covariance[entry++];
    }
  }
  // The one block the filter does not keep exactly symmetric is the robot's (a prediction's
  // F P F^T + G Q G^T, to the last bit): robot_covariance carries it whole.
  if (has_robot) state.covariance.topLeftCorner<3, 3>() = RobotOf(estimate).covariance;
  return state;
}

core::RobotPrior RobotOf(const msg::Estimate& estimate) {
  core::RobotPrior robot;
  robot.X_WF = {estimate.robot[0], estimate.robot[1], estimate.robot[2]};
  robot.support = FootOf(estimate.support_foot);
  for (int row = 0; row < 3; ++row) {
    for (int column = 0; column < 3; ++column) {
      robot.covariance(row, column) =
          estimate.robot_covariance[static_cast<std::size_t>(3 * row + column)];
    }
  }
  return robot;
}

msg::StereoMeasurement ToMeasurement(const std::string& name, const core::StereoIntrinsics& camera,
                                     int instant, const core::ViewDirection& direction,
                                     std::uint32_t command_instant, const core::Truth& truth,
                                     const std::vector<core::Observation>& observations) {
  msg::StereoMeasurement measurement;
  measurement.header.frame_id = name + "_optical";
  measurement.camera = name;
  measurement.instant = static_cast<std::uint32_t>(instant);
  measurement.pan = direction.pan;
  measurement.tilt = direction.tilt;
  measurement.command_instant = command_instant;
  const core::CameraPose X_WC = core::CameraPoseInWorld(truth.head, truth.X_WF.theta, direction.pan,
                                                        direction.tilt, camera.mount_offset);
  for (const core::Observation& observation : observations) {
    msg::FeatureObservation feature;
    feature.feature_id = observation.feature_id;
    for (const core::TrueFeature& known : truth.features) {
      if (known.id == observation.feature_id) feature.kind = KindCode(known.kind);
    }
    const Eigen::Vector4d pixels = core::ProjectStereo(camera, observation.p_C);
    feature.left_pixel = {pixels[0], pixels[1]};
    feature.right_pixel = {pixels[2], pixels[3]};
    feature.pixel_sigma = camera.pixel_sigma;
    feature.position_camera = PointOf(observation.p_C);
    const core::Matrix3d noise =
        X_WC.R_WC.transpose() *
        core::TriangulationCovarianceWorld(camera, X_WC.R_WC * observation.p_C) * X_WC.R_WC;
    for (int row = 0; row < 3; ++row) {
      for (int column = 0; column < 3; ++column) {
        feature.position_covariance[static_cast<std::size_t>(3 * row + column)] =
            noise(row, column);
      }
    }
    measurement.observations.push_back(feature);
  }
  return measurement;
}

std::vector<core::Observation> ObservationsOf(const msg::StereoMeasurement& measurement) {
  std::vector<core::Observation> observations;
  observations.reserve(measurement.observations.size());
  for (const msg::FeatureObservation& feature : measurement.observations) {
    observations.push_back({feature.feature_id, VectorOf(feature.position_camera)});
  }
  return observations;
}

std::uint8_t TaskCode(core::Task task) {
  return task == core::Task::kSelfLocalization ? msg::ViewCommand_Constants::TASK_SL
                                               : msg::ViewCommand_Constants::TASK_OT;
}

core::Task TaskOfCode(std::uint8_t code) {
  return code == msg::ViewCommand_Constants::TASK_OT ? core::Task::kObjectTracking
                                                     : core::Task::kSelfLocalization;
}

msg::ViewCommand ToCommand(const core::Scenario& scenario, core::CameraIndex camera, int instant,
                           const core::ViewDirection& direction, std::optional<core::Task> task,
                           std::optional<std::uint32_t> target, double information_before,
                           double gain, int filter_updates, double planning_time) {
  msg::ViewCommand command;
  command.header.frame_id = "base_link";
  command.camera = core::CameraName(scenario, camera);
  command.instant = static_cast<std::uint32_t>(instant);
  command.pan = direction.pan;
  command.tilt = direction.tilt;
  command.task = TaskCode(task.value_or(camera == core::kWideCamera ? core::Task::kSelfLocalization
                                                                    : core::Task::kObjectTracking));
  command.has_target = target.has_value();
  command.target_id = target.value_or(0);
  command.information_before = information_before;
  command.predicted_gain = gain;
  command.filter_updates = static_cast<std::uint32_t>(filter_updates);
  command.planning_time = planning_time;
  return command;
}

core::ViewDirection DirectionOf(const msg::ViewCommand& command) {
  return {command.pan, command.tilt};
}

core::CameraDuty DutyOf(const msg::ViewCommand& command) {
  return {TaskOfCode(command.task),
          command.has_target ? std::optional<std::uint32_t>(command.target_id) : std::nullopt};
}

msg::TaskBid ToBid(const core::Scenario& scenario, const core::TaskBid& bid, int instant,
                   double planning_time) {
  msg::TaskBid wire;
  wire.header.frame_id = "base_link";
  wire.instant = static_cast<std::uint32_t>(instant);
  wire.task = TaskCode(bid.duty.task);
  wire.has_object = bid.duty.object.has_value();
  wire.object_id = bid.duty.object.value_or(0);
  wire.weight = bid.weight;
  wire.distance = bid.distance;
  wire.information_before = bid.information_before;
  for (const core::CameraIndex camera : bid.directions.cameras()) {
    wire.cameras.push_back(core::CameraName(scenario, camera));
    wire.pan.push_back(bid.directions[camera].pan);
    wire.tilt.push_back(bid.directions[camera].tilt);
  }
  wire.relative_gains = bid.relative_gains;
  wire.filter_updates = static_cast<std::uint32_t>(bid.filter_updates);
  wire.planning_time = planning_time;
  return wire;
}

core::TaskBid FromBid(const core::Scenario& scenario, const msg::TaskBid& wire) {
  const std::size_t cameras = scenario.cameras.size();
  if (wire.cameras.size() != cameras || wire.pan.size() != cameras || wire.tilt.size() != cameras ||
      wire.relative_gains.size() != std::size_t{1} << cameras) {
    throw std::invalid_argument("a bid of " + std::to_string(wire.cameras.size()) + " cameras, " +
                                std::to_string(wire.relative_gains.size()) +
                                " gains: the run has " + std::to_string(cameras) + " cameras");
  }
  core::TaskBid bid;
  bid.duty.task = TaskOfCode(wire.task);
  if (wire.has_object) bid.duty.object = wire.object_id;
  bid.weight = wire.weight;
  bid.distance = wire.distance;
  bid.information_before = wire.information_before;
  bid.directions = core::PerCamera<core::ViewDirection>(cameras);
  for (const core::CameraIndex c : core::CameraIndices(cameras)) {
    if (wire.cameras[c] != core::CameraName(scenario, c)) {
      throw std::invalid_argument("a bid's camera " + std::to_string(c) + " is '" +
                                  wire.cameras[c] + "', not " + core::CameraName(scenario, c));
    }
    bid.directions[c] = {wire.pan[c], wire.tilt[c]};
  }
  bid.relative_gains = wire.relative_gains;
  bid.filter_updates = static_cast<int>(wire.filter_updates);
  return bid;
}

}  // namespace viewplan::services
