// Between the science core's types and the wire types. Every double crosses unchanged, so
// a service that rebuilds a filter state from an Estimate plans from exactly the state
// the estimator holds: a distributed lockstep run gives the same numbers as Simulate().
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "viewplan/core/passive_landmarks.hpp"
#include "viewplan/core/prior_means.hpp"
#include "viewplan/core/roles.hpp"
#include "viewplan/core/task_bids.hpp"
#include "viewplan/core/world.hpp"
#include "viewplan/services/run_settings.hpp"
#include "viewplan/wire/viewplan_msgs/msg/Estimate.hpp"
#include "viewplan/wire/viewplan_msgs/msg/GroundTruth.hpp"
#include "viewplan/wire/viewplan_msgs/msg/StereoMeasurement.hpp"
#include "viewplan/wire/viewplan_msgs/msg/TaskBid.hpp"
#include "viewplan/wire/viewplan_msgs/msg/Tick.hpp"
#include "viewplan/wire/viewplan_msgs/msg/ViewCommand.hpp"

namespace viewplan::services {

namespace msg = wire::viewplan_msgs::msg;

/// Simulation time of an instant, for header stamps: instant k at k / rate seconds.
wire::builtin_interfaces::msg::Time InstantStamp(int instant, double rate_hz);
/// The header stamp of data of `instant`: simulation time in lockstep, wall-clock time in
/// real-time mode (docs/ros2.md).
wire::builtin_interfaces::msg::Time StampFor(const RunSettings& settings, int instant);

/// How long ago a wall-clock stamp was (real time), by this host's clock.
std::chrono::nanoseconds AgeOf(const wire::builtin_interfaces::msg::Time& stamp);

/// The tick of `schedule[index]`: its instant, and the control of the one after it.
msg::Tick ToTick(const std::vector<core::Instant>& schedule, std::size_t index);
core::Instant FromTick(const msg::Tick& tick);
/// The control of the instant after the tick's (Tick.next_control), or the estimate's.
core::Pose2 NextControlOf(const msg::Tick& tick);
core::Pose2 NextControlOf(const msg::Estimate& estimate);

msg::GroundTruth ToGroundTruth(const core::Truth& truth);
core::Truth FromGroundTruth(const msg::GroundTruth& truth);

/// An Estimate of `state` after `instant` (or the prior). `filter` is one of
/// Estimate_Constants; a tracker carries the robot pose `consider` with it.
msg::Estimate ToEstimate(const core::FilterState& state, std::uint8_t filter, int instant,
                         bool prior, const std::optional<core::RobotPrior>& consider);
/// The Estimate of a filter with a robot as the wire carries it (issue 38): the covariance
/// of its active block only (core::ActiveFeatures with `reach`), and the mean of every
/// feature the filter holds; a landmark outside the block has state_dimension 0 (and
/// state_offset 0). The landmarks the filter holds out (core::DeferredLandmarks) are not
/// sent: they are at their priors (PassiveFeaturesOf with the priors gives them back); those
/// `parked` parks out of `state` are sent with their means (state_dimension 0). Where every
/// feature is active (no camera has a max_range) it is ToEstimate(state, ...).
msg::Estimate ToActiveEstimate(const core::FilterState& state, const core::WalkConfig& walk,
                               double reach, std::uint8_t filter, int instant, bool prior,
                               const core::PassiveLandmarks& parked = {});
/// The filter state an Estimate describes: its covariance's block (the features with a
/// state_dimension; PassiveFeaturesOf gives the others). Throws std::invalid_argument if it
/// is inconsistent (sizes, offsets), so a bad sample is rejected, not planned on.
core::FilterState FromEstimate(const msg::Estimate& estimate);
/// The landmarks an Estimate carries outside its covariance (state_dimension 0): their
/// means only, for the recorder's full-map errors.
std::vector<core::TrueFeature> PassiveFeaturesOf(const msg::Estimate& estimate);
/// Those, and every landmark of `scenario` the estimate lacks (held out of the filter at
/// its prior: its mean in `priors`, core::PriorMeansOf of the run): the whole map's
/// estimate outside the block.
std::vector<core::TrueFeature> PassiveFeaturesOf(const msg::Estimate& estimate,
                                                 const core::Scenario& scenario,
                                                 const core::PriorMeans& priors);
/// The robot pose an Estimate carries (a tracker's consider parameter).
core::RobotPrior RobotOf(const msg::Estimate& estimate);

/// A camera's measurement: the triangulated observations with their noise, and the
/// stereo pixels they come from.
/// `name` is the camera's (core::CameraName).
msg::StereoMeasurement ToMeasurement(const std::string& name, const core::StereoIntrinsics& camera,
                                     int instant, const core::ViewDirection& direction,
                                     std::uint32_t command_instant, const core::Truth& truth,
                                     const std::vector<core::Observation>& observations);
std::vector<core::Observation> ObservationsOf(const msg::StereoMeasurement& measurement);

/// ViewCommand_Constants' TASK_SL or TASK_OT for a task, and back (a code that is neither,
/// which the sample checks refuse, reads as TASK_SL).
std::uint8_t TaskCode(core::Task task);
core::Task TaskOfCode(std::uint8_t code);

/// A planner's command to `scenario`'s `camera` for `instant`. Without a task the camera
/// serves S3's: the wide camera self-localization, any other object tracking.
msg::ViewCommand ToCommand(const core::Scenario& scenario, core::CameraIndex camera, int instant,
                           const core::ViewDirection& direction, std::optional<core::Task> task,
                           std::optional<std::uint32_t> target, double information_before,
                           double gain, int filter_updates, double planning_time);
core::ViewDirection DirectionOf(const msg::ViewCommand& command);
/// The task and object a command sends its camera to.
core::CameraDuty DutyOf(const msg::ViewCommand& command);

/// An S4 task planner's bid for `instant`, its cameras named in `scenario`'s order.
msg::TaskBid ToBid(const core::Scenario& scenario, const core::TaskBid& bid, int instant,
                   double planning_time);
/// The bid a TaskBid carries. Throws std::invalid_argument unless it has one direction per
/// camera of `scenario`, named in its order, and one gain per subset of them.
core::TaskBid FromBid(const core::Scenario& scenario, const msg::TaskBid& bid);

}  // namespace viewplan::services
