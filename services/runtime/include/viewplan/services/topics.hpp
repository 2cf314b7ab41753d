// The run's topics, their QoS and who is in a run: the one place that says which process
// talks to which (docs/architecture.md has the same table). They carry ROS 2's "rt/"
// prefix, so that ROS 2 tools with the interface package (ros2/viewplan_msgs) can echo
// those in the default partition; the ROS 2 namespace option does not move them.
//
// Isolation of S3's planners is structural: the estimator publishes the localization
// filter on its own topic in partition "sl" and the tracker on another in partition "ot";
// the sl planner's reader is in partition "sl" only, the ot planner's in "ot" only, so
// neither can receive what only the other needs.
#pragma once

#include <string>
#include <vector>

#include "viewplan/core/roles.hpp"
#include "viewplan/core/scenario.hpp"
#include "viewplan/transport/transport.hpp"

namespace viewplan::services::topics {

inline constexpr const char* kRunControl = "rt/viewplan/run/control";
inline constexpr const char* kRunStatus = "rt/viewplan/run/status";
inline constexpr const char* kTick = "rt/viewplan/world/tick";
inline constexpr const char* kTruth = "rt/viewplan/world/truth";
inline constexpr const char* kCoupledEstimate = "rt/viewplan/estimate/coupled";
inline constexpr const char* kLocalizationEstimate = "rt/viewplan/estimate/localization";
inline constexpr const char* kTrackerEstimate = "rt/viewplan/estimate/tracker";
/// S4: every task planner's bid, for the assignment (core/task_bids.hpp).
inline constexpr const char* kTaskBids = "rt/viewplan/plan/bids";

inline constexpr const char* kSelfLocalizationPartition = "sl";
inline constexpr const char* kObjectTrackingPartition = "ot";

/// viewplan/camera/<name>/command and .../measurement, `camera` a camera's name
/// (core::CameraName).
std::string CameraCommand(const std::string& camera);
std::string CameraMeasurement(const std::string& camera);

/// Lockstep topics: reliable, transient-local, deep enough for a whole run, so that a
/// reader that matches late still receives everything (no start-up race).
transport::Qos LockstepQos(std::vector<std::string> partitions = {});
/// Real time: how many instants a service may fall behind its newest input before older
/// samples leave the writers' histories (LockstepQos's depth); one further behind skips
/// to the newest instant (issue 38, item 5).
int LockstepHistory();
/// Run control (latched: a late joiner sees the last command).
transport::Qos ControlQos();
/// A service's reader of run control: room for other writers' samples beside START.
transport::Qos ControlReaderQos();
/// Service status: each writer keeps its last state for late joiners; readers keep many.
transport::Qos StatusWriterQos();
transport::Qos StatusReaderQos();

}  // namespace viewplan::services::topics

namespace viewplan::services {

/// S4's planner instance of moving object `object`: "object_<id>".
std::string ObjectPlannerName(std::uint32_t object);

}  // namespace viewplan::services
