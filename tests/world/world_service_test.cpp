// The world service alone (issue 43, item 5): in lockstep an instant starts once every
// camera is commanded for it, and the truth and markers it sends are what DESIGN.md and
// docs/ros2.md say.
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "service_test_support.hpp"
#include "viewplan/core/world.hpp"
#include "viewplan/services/ros_outputs.hpp"
#include "viewplan/services/topics.hpp"
#include "viewplan/services/wire_convert.hpp"
#include "world_service.hpp"

namespace viewplan::services {
namespace {

/// A world service with a spy beside it that commands its cameras and keeps what it sends.
struct WorldUnderTest : ServiceAndSpy {
  explicit WorldUnderTest(const RunSettings& run_settings)
      : ServiceAndSpy("world"),
        settings(run_settings),
        world(*own, settings),
        truth_reader(spy->CreateReader<msg::GroundTruth>(
            topics::kTruth, topics::LockstepQos(),
            [this](const msg::GroundTruth& truth) { truths.push_back(truth); })),
        marker_reader(spy->CreateReader<ros::MarkerArray>(
            ros::TruthMarkersTopic(settings.ros_namespace), ros::DefaultQos(),
            [this](const ros::MarkerArray& markers) { marker_arrays.push_back(markers); })) {
    for (const core::CameraIndex camera : core::CameraIndices(settings.scenario.cameras.size())) {
      command_writers.push_back(spy->CreateWriter<msg::ViewCommand>(
          topics::CameraCommand(core::CameraName(settings.scenario, camera)),
          topics::LockstepQos()));
    }
  }
  void Command(core::CameraIndex camera, int instant) {
    msg::ViewCommand command =
        ToCommand(settings.scenario, camera, instant, {}, std::nullopt, std::nullopt, 0, 0, 0, 0);
    command.header.stamp = StampFor(settings, instant);
    command_writers[camera].Write(command);
    Exchange();
  }

  RunSettings settings;
  WorldService world;
  std::vector<msg::GroundTruth> truths;
  std::vector<ros::MarkerArray> marker_arrays;
  transport::Reader<msg::GroundTruth> truth_reader;
  transport::Reader<ros::MarkerArray> marker_reader;
  std::vector<transport::Writer<msg::ViewCommand>> command_writers;
};

// Lockstep: instant k's truth goes out once both cameras' commands for k are in, whatever
// order they come in; until then the world says what it waits for.
TEST(WorldService, InLockstepAnInstantStartsOnceEveryCameraIsCommandedForIt) {
  WorldUnderTest test(PaperSettings(core::Strategy::kS3, 1));
  test.world.Start();
  test.Exchange();
  EXPECT_TRUE(test.truths.empty());
  test.Command(core::kTeleCamera, 0);
  EXPECT_TRUE(test.truths.empty());
  test.Command(core::kWideCamera, 0);
  ASSERT_EQ(test.truths.size(), 1U);
  EXPECT_EQ(test.truths.back().instant, 0U);
  // Commands for 2 before 1: nothing starts until 1 is commanded, then both.
  test.Command(core::kWideCamera, 2);
  test.Command(core::kTeleCamera, 2);
  test.Command(core::kWideCamera, 1);
  EXPECT_EQ(test.truths.size(), 1U);
  EXPECT_NE(test.world.WaitingFor().value_or("").find("camera/tele/command for instant 1"),
            std::string::npos)
      << test.world.WaitingFor().value_or("(nothing)");
  test.Command(core::kTeleCamera, 1);
  ASSERT_EQ(test.truths.size(), 3U);
  EXPECT_EQ(test.truths[1].instant, 1U);
  EXPECT_EQ(test.truths[2].instant, 2U);
  EXPECT_EQ(test.world.last_instant(), 2);
}

// With ranged cameras the truth message carries the landmarks a camera could reach
// (core::TruthWithinReach) and every object; the markers carry the objects every instant
// and the landmarks at instants 0, kMapMarkersEvery, ... only.
TEST(WorldService, TheTruthCarriesWhatACameraCouldReachAndTheMarkersTheMapNowAndThen) {
  RunSettings settings = PaperSettings(core::Strategy::kS3, 1);
  settings.scenario.cameras[core::kWideCamera].max_range = 2.0;
  settings.scenario.cameras[core::kTeleCamera].max_range = 2.5;
  WorldUnderTest test(settings);
  test.world.Start();
  for (int k = 0; k < 2; ++k) {
    test.Command(core::kWideCamera, k);
    test.Command(core::kTeleCamera, k);
  }
  ASSERT_EQ(test.truths.size(), 2U);
  core::World world(settings.scenario, settings.seed);
  world.Advance();
  const core::Truth expected =
      core::TruthWithinReach(world.truth(), core::TruthReach(settings.scenario));
  ASSERT_LT(expected.features.size(), settings.scenario.features.size());  // some held out
  ASSERT_EQ(test.truths[0].features.size(), expected.features.size());
  for (std::size_t i = 0; i < expected.features.size(); ++i) {
    EXPECT_EQ(test.truths[0].features[i].id, expected.features[i].id);
  }
  ASSERT_EQ(test.marker_arrays.size(), 2U);
  const auto count = [](const ros::MarkerArray& markers, const std::string& ns) {
    int n = 0;
    for (const auto& marker : markers.markers) n += marker.ns == ns ? 1 : 0;
    return n;
  };
  EXPECT_EQ(count(test.marker_arrays[0], "truth/landmarks"), 4);  // the whole map, at 0
  EXPECT_EQ(count(test.marker_arrays[0], "truth/objects"), 1);
  EXPECT_EQ(count(test.marker_arrays[1], "truth/landmarks"), 0);  // not again at 1
  EXPECT_EQ(count(test.marker_arrays[1], "truth/objects"), 1);
}

}  // namespace
}  // namespace viewplan::services
