// Checks of every sample a service takes from the network (docs/reliability.md). DDS lets
// any participant on the domain write any topic; without DDS Security (deploy/security/)
// nothing but these checks stands between a confused or hostile peer and the filters.
// A sample that fails one is dropped and counted (ServiceStatus.rejected_samples), with a
// rate-limited log line naming the topic and the reason (Service::Accept); it is never
// applied, so a run with such a peer gives the same numbers as one without.
//
// Each check returns why the sample is rejected, or nothing when it may be used. They
// catch what is malformed (NaN, infinities, sequences longer than the scenario allows),
// what is not of this run (unknown feature ids, another camera's name, instants past the
// end, stamps that are not the instant's), and what is impossible (a view outside the
// head's limits). A well-formed sample with wrong numbers passes: only authentication
// (DDS Security) can tell who wrote it.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "viewplan/services/run_settings.hpp"
#include "viewplan/services/wire_convert.hpp"
#include "viewplan/wire/viewplan_msgs/msg/RunControl.hpp"
#include "viewplan/wire/viewplan_msgs/msg/ServiceStatus.hpp"

namespace viewplan::services {

using Rejection = std::optional<std::string>;

class SampleChecks {
 public:
  explicit SampleChecks(const RunSettings& settings);

  Rejection Tick(const msg::Tick& tick) const;
  Rejection Truth(const msg::GroundTruth& truth) const;
  Rejection Measurement(const msg::StereoMeasurement& measurement, core::CameraIndex camera) const;
  Rejection Command(const msg::ViewCommand& command, core::CameraIndex camera) const;
  /// S4: a task planner's bid (directions within the head's limits, gains in [0, 1]).
  Rejection Bid(const msg::TaskBid& bid) const;
  /// `filter` is the Estimate_Constants filter the topic carries.
  Rejection Estimate(const msg::Estimate& estimate, std::uint8_t filter) const;
  /// Commands for another run (strategy or seed) are not for this service.
  Rejection Control(const msg::RunControl& control) const;

  /// Real time: how far a header stamp may be from this host's clock.
  static constexpr std::chrono::seconds kClockTolerance{5};

 private:
  Rejection InstantAndStamp(std::uint32_t instant, const wire::builtin_interfaces::msg::Time& stamp,
                            bool may_be_last = true) const;
  /// Within `camera`'s limits (core::CameraGrid).
  Rejection Direction(double pan, double tilt, core::CameraIndex camera) const;
  Rejection Feature(std::uint32_t id, std::uint8_t kind) const;

  RunSettings settings_;
  std::uint32_t instants_ = 0;
  std::map<std::uint32_t, std::uint8_t> feature_kinds_;  // id -> FeatureState kind code
  std::uint32_t largest_state_ = 0;                      // robot and every feature
  std::size_t objects_ = 0;                              // the scenario's objects
};

}  // namespace viewplan::services
