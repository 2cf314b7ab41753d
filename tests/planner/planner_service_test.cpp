// The planner service: structural isolation of S3's planners, and estimates planned in
// the run's order whatever order they come in.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "camera_service.hpp"
#include "estimator_service.hpp"
#include "planner_service.hpp"
#include "recorder_service.hpp"
#include "service_test_support.hpp"
#include "supervisor.hpp"
#include "viewplan/core/scenario.hpp"
#include "viewplan/core/simulation.hpp"
#include "viewplan/services/ros_outputs.hpp"
#include "viewplan/services/service_registry.hpp"
#include "viewplan/services/timing_log.hpp"
#include "viewplan/services/topics.hpp"
#include "viewplan/services/wire_convert.hpp"
#include "viewplan/transport/cdr_size.hpp"
#include "viewplan/wire/std_msgs/msg/Header.hpp"
#include "viewplan/wire/viewplan_msgs/msg/RunControl.hpp"
#include "viewplan/wire/viewplan_msgs/msg/ServiceStatus.hpp"

namespace viewplan::services {
namespace {

namespace fs = std::filesystem;

TEST(Isolation, EachS3PlannerCanReceiveOnlyItsOwnFilter) {
  auto network = transport::CreateInProcessNetwork();
  auto estimator_participant = transport::CreateInProcessParticipant(network, {0, "estimator"});
  auto spy = transport::CreateInProcessParticipant(network, {0, "spy"});
  EstimatorService estimator(*estimator_participant, PaperSettings(core::Strategy::kS3, 1));
  // What the sl planner's reader could see (partition sl), on both estimate topics; and
  // the same for the ot planner.
  int sl_sees_tracker = 0, sl_sees_localization = 0, ot_sees_localization = 0, ot_sees_tracker = 0;
  const auto count = [](int& counter) { return [&counter](const msg::Estimate&) { ++counter; }; };
  auto r1 = spy->CreateReader<msg::Estimate>(
      topics::kTrackerEstimate, topics::LockstepQos({topics::kSelfLocalizationPartition}),
      count(sl_sees_tracker));
  auto r2 = spy->CreateReader<msg::Estimate>(
      topics::kLocalizationEstimate, topics::LockstepQos({topics::kSelfLocalizationPartition}),
      count(sl_sees_localization));
  auto r3 = spy->CreateReader<msg::Estimate>(
      topics::kLocalizationEstimate, topics::LockstepQos({topics::kObjectTrackingPartition}),
      count(ot_sees_localization));
  auto r4 = spy->CreateReader<msg::Estimate>(
      topics::kTrackerEstimate, topics::LockstepQos({topics::kObjectTrackingPartition}),
      count(ot_sees_tracker));
  estimator.Start();  // publishes the priors
  for (int i = 0; i < 5; ++i) spy->Dispatch(std::chrono::milliseconds(20));
  EXPECT_EQ(sl_sees_localization, 1);
  EXPECT_EQ(ot_sees_tracker, 1);
  EXPECT_EQ(sl_sees_tracker, 0);
  EXPECT_EQ(ot_sees_localization, 0);
}

// A planner whose reader matched late gets the estimator's history, and a vendor may hand
// over a newer estimate before the prior (seen with Cyclone in real time): it plans every
// instant all the same, in order.
TEST(Planner, EstimatesThatComeOutOfOrderArePlannedInOrder) {
  auto network = transport::CreateInProcessNetwork();
  auto planner_participant = transport::CreateInProcessParticipant(network, {0, "planner/sl"});
  auto estimator_participant = transport::CreateInProcessParticipant(network, {0, "estimator"});
  const RunSettings settings = PaperSettings(core::Strategy::kS3, 1);
  PlannerService planner(*planner_participant, settings, PlannerTask::kSelfLocalization);
  std::vector<std::uint32_t> commanded;
  auto commands = estimator_participant->CreateReader<msg::ViewCommand>(
      topics::CameraCommand("wide"), topics::LockstepQos(),
      [&commanded](const msg::ViewCommand& command) { commanded.push_back(command.instant); });
  auto writer = estimator_participant->CreateWriter<msg::Estimate>(
      topics::kLocalizationEstimate, topics::LockstepQos({topics::kSelfLocalizationPartition}));
  const core::Estimator estimator(settings.scenario, settings.strategy, settings.seed);
  const auto estimate = [&](int instant, bool prior) {
    msg::Estimate sample =
        ToEstimate(estimator.localization(), msg::Estimate_Constants::FILTER_LOCALIZATION, instant,
                   prior, std::nullopt);
    sample.header.stamp = StampFor(settings, instant);  // as the estimator stamps it
    return sample;
  };
  for (auto [instant, prior] : {std::pair{1, false}, {0, false}, {0, true}, {2, false}}) {
    msg::Estimate sample = estimate(instant, prior);
    writer.Write(sample);
  }
  msg::Estimate repeat = estimate(1, false);
  writer.Write(repeat);
  for (int i = 0; i < 5; ++i) {
    planner_participant->Dispatch(std::chrono::milliseconds(10));
    estimator_participant->Dispatch(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(commanded, (std::vector<std::uint32_t>{0, 1, 2, 3}));
  EXPECT_EQ(planner.last_instant(), 2);
  EXPECT_EQ(planner.rejected_samples(), 1u);  // the repeat
}

}  // namespace
}  // namespace viewplan::services
