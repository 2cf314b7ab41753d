// The estimator service alone: real time's lost and skipped instants, and its checkpoint
// (estimator_checkpoint.hpp), which a restarted estimator resumes from.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "estimator_checkpoint.hpp"
#include "estimator_service.hpp"
#include "service_test_support.hpp"
#include "viewplan/core/estimator.hpp"
#include "viewplan/core/scenario.hpp"
#include "viewplan/core/world.hpp"
#include "viewplan/services/topics.hpp"
#include "viewplan/services/wire_convert.hpp"

namespace viewplan::services {
namespace {

namespace fs = std::filesystem;

// A restarted estimator whose next instant's tick has left the world's history (its
// restart took longer than the 256 instants the history holds at the run's rate) waited
// for that tick for ever, and so did the run (issue 19's soak). In real time it estimates
// that instant from the walk's schedule once a later tick has gone stale; lockstep, where
// every tick comes, waits.
TEST(Estimator, InRealTimeALostTickIsTakenFromTheSchedule) {
  for (const Mode mode : {Mode::kRealtime, Mode::kLockstep}) {
    RunSettings settings = PaperSettings(core::Strategy::kS3, 1);
    settings.mode = mode;
    settings.rate_hz = 100.0;  // StaleAfter: 50 ms
    auto network = transport::CreateInProcessNetwork();
    auto own = transport::CreateInProcessParticipant(network, {0, "estimator"});
    auto world = transport::CreateInProcessParticipant(network, {0, "world"});
    EstimatorService estimator(*own, settings);
    auto ticks = world->CreateWriter<msg::Tick>(topics::kTick, topics::LockstepQos());
    estimator.Start();
    const std::vector<core::Instant> schedule = core::Schedule(settings.scenario.walk);
    for (std::size_t k = 3; k <= 5; ++k) {  // instants 0 to 2 are lost
      msg::Tick tick = ToTick(schedule, k);
      tick.header.stamp = StampFor(settings, static_cast<int>(k));
      ticks.Write(tick);
    }
    ::testing::internal::CaptureStderr();
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(400);
    while (std::chrono::steady_clock::now() < until) {
      own->Dispatch(std::chrono::milliseconds(10));
      estimator.Poll(std::chrono::steady_clock::now());
    }
    const std::string log = ::testing::internal::GetCapturedStderr();
    if (mode == Mode::kRealtime) {
      EXPECT_EQ(estimator.last_instant(), 5);  // 0-2 from the schedule, 3-5 from their ticks
      EXPECT_THAT(log, ::testing::HasSubstr("tick of instant 0 had left its history"));
    } else {
      EXPECT_EQ(estimator.last_instant(), -1);
      EXPECT_EQ(log, "");
    }
  }
}

// Issue 38, item 5: an estimator more than its topics' history behind its newest input
// predicts through to it and publishes none of the instants it skipped; in lockstep it
// never skips (it waits for every measurement).
TEST(Estimator, InRealTimeOneFallenBehindItsHistorySkipsToTheNewestInstant) {
  for (const Mode mode : {Mode::kRealtime, Mode::kLockstep}) {
    RunSettings settings = PaperSettings(core::Strategy::kS1, 1);
    settings.scenario = core::PaperDynamicScenario(6);
    settings.scenario.walk.steps = 60;  // 359 instants, more than the history (256)
    settings.scenario.grid.resolution_deg = 3.0;
    settings.mode = mode;
    settings.rate_hz = 100.0;
    auto network = transport::CreateInProcessNetwork();
    auto own = transport::CreateInProcessParticipant(network, {0, "estimator"});
    auto peer = transport::CreateInProcessParticipant(network, {0, "world"});
    EstimatorService estimator(*own, settings);
    auto ticks = peer->CreateWriter<msg::Tick>(topics::kTick, topics::LockstepQos());
    std::vector<int> published;
    auto estimates = peer->CreateReader<msg::Estimate>(
        topics::kCoupledEstimate, topics::LockstepQos(), [&](const msg::Estimate& estimate) {
          if (!estimate.prior) published.push_back(static_cast<int>(estimate.instant));
        });
    estimator.Start();
    const std::vector<core::Instant> schedule = core::Schedule(settings.scenario.walk);
    const int newest = 299;
    ASSERT_GT(static_cast<int>(schedule.size()), newest);
    ::testing::internal::CaptureStderr();
    for (int k = 0; k <= newest; ++k) {  // no camera measures: every instant waits for them
      msg::Tick tick = ToTick(schedule, static_cast<std::size_t>(k));
      tick.header.stamp = StampFor(settings, k);
      ticks.Write(tick);
      if (k % 50 == 0) own->Dispatch(std::chrono::milliseconds(0));  // none left in a queue
    }
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(400);
    while (std::chrono::steady_clock::now() < until) {
      own->Dispatch(std::chrono::milliseconds(10));
      estimator.Poll(std::chrono::steady_clock::now());
      peer->Dispatch(std::chrono::milliseconds(0));
    }
    const std::string log = ::testing::internal::GetCapturedStderr();
    if (mode == Mode::kRealtime) {
      // Tick 257 came with 0 next: 257 instants behind, it predicted through 0-256.
      EXPECT_EQ(estimator.last_instant(), newest);
      EXPECT_THAT(log, ::testing::HasSubstr("predicted through instants 0-256 without their "
                                            "measurements and published none of them"));
      ASSERT_FALSE(published.empty());
      EXPECT_EQ(published.front(), 257);
      EXPECT_EQ(published.back(), newest);
      EXPECT_EQ(published.size(), static_cast<std::size_t>(newest - 257 + 1));
    } else {
      EXPECT_EQ(estimator.last_instant(), -1);
      EXPECT_TRUE(published.empty());
      EXPECT_EQ(log.find("published none"), std::string::npos);
    }
  }
}

// A restarted estimator resumes from its checkpoint: the same filters, bit for bit.
TEST(Checkpoint, KeepsTheFiltersBitForBitAndOnlyForItsRun) {
  RunSettings settings = PaperSettings(core::Strategy::kS3, 4);
  settings.scenario = core::PaperStaticScenario();  // a still object in both filters
  core::Estimator estimator(settings.scenario, settings.strategy, settings.seed);
  core::World world(settings.scenario, 4);
  world.Advance();
  estimator.Predict(world.schedule()[0]);
  std::mt19937_64 rng(1);
  const core::StereoIntrinsics tele =
      core::MakeIntrinsics(settings.scenario.cameras[core::kTeleCamera]);
  estimator.Correct(core::kTeleCamera, {0.6, 0.0},
                    core::Observe(world.truth(), tele, {0.6, 0.0}, rng));
  const fs::path path = TemporaryDirectory("checkpoint");
  fs::create_directories(path);
  const std::string file = (path / "estimator.checkpoint").string();
  EXPECT_EQ(ReadCheckpoint(file, settings), std::nullopt);  // none yet
  const core::Pose2 next_control{0.3, -0.2, 1.0 / 3.0};     // a steered step: every bit kept
  WriteCheckpoint(file, settings,
                  {0, estimator.localization(), *estimator.tracker(), next_control});
  const std::optional<EstimatorCheckpoint> read = ReadCheckpoint(file, settings);
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(read->instant, 0);
  EXPECT_EQ(read->next_control.x, next_control.x);
  EXPECT_EQ(read->next_control.y, next_control.y);
  EXPECT_EQ(read->next_control.theta, next_control.theta);
  for (const auto& [a, b] : {std::pair{&read->localization, &estimator.localization()},
                             std::pair{&*read->tracker, estimator.tracker()}}) {
    EXPECT_EQ(a->has_robot, b->has_robot);
    ASSERT_EQ(a->features.size(), b->features.size());
    for (std::size_t i = 0; i < a->features.size(); ++i) {
      EXPECT_EQ(a->features[i].still, b->features[i].still);
    }
    EXPECT_TRUE(b->features.back().still);
    EXPECT_TRUE(a->mean == b->mean);  // exact equality
    EXPECT_TRUE(a->covariance == b->covariance);
  }
  settings.seed = 5;  // another run's checkpoint is refused, not resumed from
  EXPECT_THROW(ReadCheckpoint(file, settings), std::runtime_error);
  fs::remove_all(path);
}

}  // namespace
}  // namespace viewplan::services
