// The services' runtime: lossless wire conversions, CDR sizes, the checks of every sample
// taken in, the service loop (rejections, the lockstep timeout), ROS 2 outputs, the result
// files' atomic writes and summaries, stage times. (The estimator's checkpoint and the
// recorder's run files are tested beside their services: tests/estimator, tests/recorder.)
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
#include "planner_service.hpp"
#include "service_test_support.hpp"
#include "viewplan/core/active_set.hpp"
#include "viewplan/core/estimator.hpp"
#include "viewplan/core/scenario.hpp"
#include "viewplan/core/simulation.hpp"
#include "viewplan/core/world.hpp"
#include "viewplan/services/results.hpp"
#include "viewplan/services/ros_outputs.hpp"
#include "viewplan/services/service_registry.hpp"
#include "viewplan/services/stage_times.hpp"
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

TEST(WireConvert, AnEstimateCarriesTheFilterStateBitForBit) {
  // The static scenario: S3's localization filter holds the still object too.
  core::Estimator estimator(core::PaperStaticScenario(), core::Strategy::kS3, 1);
  core::World world(core::PaperStaticScenario(), 3);
  std::mt19937_64 rng(5);
  const core::StereoIntrinsics wide = core::MakeIntrinsics(core::PaperWideCamera());
  for (const core::Instant& instant : world.schedule()) {
    if (instant.index == 8) break;
    world.Advance();
    estimator.Predict(instant);
    estimator.Correct(core::kWideCamera, {0.3, -0.2}, world.Observe(wide, {0.3, -0.2}, rng));
  }
  const msg::Estimate localization =
      ToEstimate(estimator.localization(), msg::Estimate_Constants::FILTER_LOCALIZATION, 7, false,
                 std::nullopt);
  const core::FilterState back = FromEstimate(localization);
  EXPECT_EQ(back.mean, estimator.localization().mean);
  EXPECT_EQ(back.covariance, estimator.localization().covariance);
  EXPECT_EQ(back.support, estimator.localization().support);
  ASSERT_EQ(back.features.size(), estimator.localization().features.size());
  int still = 0;
  for (std::size_t i = 0; i < back.features.size(); ++i) {
    EXPECT_EQ(back.features[i].still, estimator.localization().features[i].still) << i;
    still += back.features[i].still;
  }
  EXPECT_EQ(still, 1);  // the object at (5.5, 4)
  msg::Estimate landmark_still = localization;
  landmark_still.features.front().still = true;  // a landmark: refused
  EXPECT_THROW(FromEstimate(landmark_still), std::invalid_argument);

  const msg::Estimate tracker = ToEstimate(
      *estimator.tracker(), msg::Estimate_Constants::FILTER_TRACKER, 7, false, estimator.robot());
  const core::RobotPrior robot = RobotOf(tracker);
  EXPECT_EQ(robot.covariance, estimator.robot().covariance);
  EXPECT_EQ(robot.X_WF.theta, estimator.robot().X_WF.theta);
  EXPECT_FALSE(FromEstimate(tracker).has_robot);
}

TEST(WireConvert, AnInconsistentEstimateIsRefused) {
  msg::Estimate estimate =
      ToEstimate(core::FilterState::WithRobot({}, core::Foot::kLeft, core::Matrix3d::Identity()),
                 msg::Estimate_Constants::FILTER_COUPLED, 0, true, std::nullopt);
  estimate.covariance.pop_back();
  EXPECT_THROW(FromEstimate(estimate), std::invalid_argument);
  estimate =
      ToEstimate(core::FilterState::WithRobot({}, core::Foot::kLeft, core::Matrix3d::Identity()),
                 msg::Estimate_Constants::FILTER_COUPLED, 0, true, std::nullopt);
  msg::FeatureEstimate extra;  // claims a feature the state has no room for
  extra.state_offset = 3;
  extra.state_dimension = 3;
  estimate.features.push_back(extra);
  EXPECT_THROW(FromEstimate(estimate), std::invalid_argument);
  estimate.features.back() = {};  // outside the covariance: a landmark's mean only
  EXPECT_NO_THROW(FromEstimate(estimate));
  estimate.features.back().kind = msg::FeatureState_Constants::KIND_OBJECT;  // objects never are
  EXPECT_THROW(FromEstimate(estimate), std::invalid_argument);
}

TEST(WireConvert, ARangeLimitedEstimateCarriesTheActiveBlockAndEveryMean) {
  // Issue 38: the paper's dynamic world with ranges on the cameras; after some instants the
  // estimate carries the covariance of the robot, the object and the landmarks in reach,
  // bit for bit the filter's, and the others' means.
  core::Scenario scenario = core::PaperDynamicScenario();
  scenario.cameras[core::kWideCamera].max_range = 2.0;
  scenario.cameras[core::kTeleCamera].max_range = 2.5;
  // The estimator holds the far landmarks out (core::DeferredLandmarks); the dense one is
  // the reference: the same block, and the same means of every feature.
  core::Estimator estimator(scenario, core::Strategy::kS1, 1);
  ASSERT_GT(estimator.deferred().size(), 0U);
  core::Estimator dense(scenario, core::Strategy::kS1, 1, core::LandmarkDeferral::kNone);
  const double reach = core::ReachOf(core::CameraIntrinsics(scenario), scenario.walk);
  EXPECT_DOUBLE_EQ(reach, 2.5 + core::HeadMotionBound(scenario.walk));
  const core::FilterState& full = dense.localization();
  const msg::Estimate estimate = ToActiveEstimate(estimator.localization(), scenario.walk, reach,
                                                  msg::Estimate_Constants::FILTER_COUPLED, 0, true);
  const core::FilterState block = FromEstimate(estimate);
  const std::vector<int> active = core::ActiveFeatures(full, scenario.walk, reach);
  ASSERT_EQ(block.features.size(), active.size());
  ASSERT_LT(active.size(), full.features.size());  // the far landmarks are out of reach
  const core::FilterState expected = core::MarginalOf(full, active);
  EXPECT_EQ(block.mean, expected.mean);
  EXPECT_EQ(block.covariance, expected.covariance);
  // The held landmarks are not sent (at their priors: the scenario's positions), and the
  // scenario gives them back.
  EXPECT_EQ(
      block.features.size() + PassiveFeaturesOf(estimate).size() + estimator.deferred().size(),
      full.features.size());
  const std::vector<core::TrueFeature> passive =
      PassiveFeaturesOf(estimate, scenario, estimator.priors());
  EXPECT_EQ(block.features.size() + passive.size(), full.features.size());
  for (const core::TrueFeature& feature : passive) {
    const core::FeatureSlot* slot = full.Find(feature.id);
    ASSERT_NE(slot, nullptr);
    EXPECT_EQ(slot->kind, core::FeatureKind::kLandmark);
    EXPECT_EQ(feature.position, full.position(*slot));
  }
  // Without ranges every feature is active: the estimate is ToEstimate's, to the byte.
  core::Estimator paper(core::PaperDynamicScenario(), core::Strategy::kS1, 1);
  const double unlimited =
      core::ReachOf(core::CameraIntrinsics(core::PaperDynamicScenario()), scenario.walk);
  const msg::Estimate whole = ToActiveEstimate(paper.localization(), scenario.walk, unlimited,
                                               msg::Estimate_Constants::FILTER_COUPLED, 0, true);
  const msg::Estimate reference = ToEstimate(
      paper.localization(), msg::Estimate_Constants::FILTER_COUPLED, 0, true, std::nullopt);
  EXPECT_EQ(whole.dimension, reference.dimension);
  EXPECT_EQ(whole.covariance, reference.covariance);
  EXPECT_EQ(whole.features.size(), reference.features.size());
}

TEST(WireConvert, GroundTruthKeepsTheHeadingExactly) {
  core::World world(core::PaperDynamicScenario(), 11);
  for (int i = 0; i < 10; ++i) world.Advance();
  const core::Truth back = FromGroundTruth(ToGroundTruth(world.truth()));
  EXPECT_EQ(back.X_WF.theta, world.truth().X_WF.theta);
  EXPECT_EQ(back.head, world.truth().head);
  ASSERT_EQ(back.features.size(), world.truth().features.size());
  EXPECT_EQ(back.features[4].position, world.truth().features[4].position);
}

TEST(CdrSize, CountsClassicCdrWithItsAlignment) {
  wire::builtin_interfaces::msg::Time stamp{};
  EXPECT_EQ(transport::CdrSize(stamp), 4u + 8u);  // encapsulation, sec, nanosec
  wire::std_msgs::msg::Header header{};
  header.frame_id = "map";
  EXPECT_EQ(transport::CdrSize(header), 4u + 8u + 4u + 4u);  // + length, "map\0"
  wire::std_msgs::msg::Header empty_frame{};
  EXPECT_EQ(transport::CdrSize(empty_frame), 4u + 8u + 4u + 1u);
}

// Every kind of bad sample is rejected, saying why; the run's own samples pass.
class SampleChecksTest : public ::testing::Test {
 protected:
  SampleChecksTest() : settings_(PaperSettings(core::Strategy::kS3, 1)), checks_(settings_) {
    core::World world(settings_.scenario, 1);
    world.Advance();
    world.Advance();  // instant 1
    truth_ = ToGroundTruth(world.truth());
    truth_.header.stamp = StampFor(settings_, 1);
    tick_ = ToTick(world.schedule(), 1);
    tick_.header.stamp = truth_.header.stamp;
    const core::StereoIntrinsics camera =
        core::MakeIntrinsics(settings_.scenario.cameras[core::kWideCamera]);
    measurement_ =
        ToMeasurement("wide", camera, 1, {0.0, 0.0}, 1, world.truth(), {{1, {0.1, 0.2, 3.0}}});
    measurement_.header.stamp = truth_.header.stamp;
    command_ = ToCommand(settings_.scenario, core::kWideCamera, 1, {0.2, -0.1}, std::nullopt,
                         std::nullopt, 0.0, 0.5, 3, 0.001);
    command_.header.stamp = truth_.header.stamp;
    const core::Estimator estimator(settings_.scenario, settings_.strategy, settings_.seed);
    estimate_ = ToEstimate(estimator.localization(), msg::Estimate_Constants::FILTER_LOCALIZATION,
                           1, false, std::nullopt);
    estimate_.header.stamp = truth_.header.stamp;
  }

  /// The reason `check` gives for `sample` with `defect` applied; fails if it passes.
  template <class T, class Check, class Defect>
  std::string Why(T sample, Check check, Defect defect) {
    defect(sample);
    const Rejection why = check(sample);
    EXPECT_TRUE(why.has_value());
    return why.value_or("(accepted)");
  }

  RunSettings settings_;
  SampleChecks checks_;
  msg::GroundTruth truth_;
  msg::Tick tick_;
  msg::StereoMeasurement measurement_;
  msg::ViewCommand command_;
  msg::Estimate estimate_;
};

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST_F(SampleChecksTest, TheRunsOwnSamplesPass) {
  EXPECT_EQ(checks_.Tick(tick_), std::nullopt);
  EXPECT_EQ(checks_.Truth(truth_), std::nullopt);
  EXPECT_EQ(checks_.Measurement(measurement_, core::kWideCamera), std::nullopt);
  EXPECT_EQ(checks_.Command(command_, core::kWideCamera), std::nullopt);
  EXPECT_EQ(checks_.Estimate(estimate_, msg::Estimate_Constants::FILTER_LOCALIZATION),
            std::nullopt);
}

// The wide camera's triangulation noise grows with the square of the range (sigma_r about
// 45 m at 70 m), so the measured depth of a far landmark is often negative: a sample of the
// model, which the checks must pass. (They once rejected it, and every such rejection held
// the real-time estimator back for StaleAfter: half the deadlines missed at 100 Hz.)
TEST_F(SampleChecksTest, EveryMeasurementTheCameraModelMakesPasses) {
  settings_.scenario = FarLandmarkScenario();
  const SampleChecks checks(settings_);
  const core::StereoIntrinsics camera =
      core::MakeIntrinsics(settings_.scenario.cameras[core::kWideCamera]);
  int behind = 0;
  int measured = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    core::World world(settings_.scenario, seed);
    std::mt19937_64 rng(seed);
    const core::Truth& truth = world.truth();
    for (const core::TrueFeature& feature : truth.features) {
      const core::Vector3d offset = feature.position - truth.head;
      const core::ViewDirection toward{std::atan2(offset.y(), offset.x()) - truth.X_WF.theta,
                                       std::atan2(offset.z(), offset.head<2>().norm())};
      const std::vector<core::Observation> seen = core::Observe(truth, camera, toward, rng);
      for (const core::Observation& observation : seen) behind += observation.p_C.z() <= 0.0;
      msg::StereoMeasurement measurement = ToMeasurement("wide", camera, 0, toward, 0, truth, seen);
      measurement.header.stamp = StampFor(settings_, 0);
      measured += !seen.empty();
      EXPECT_EQ(checks.Measurement(measurement, core::kWideCamera), std::nullopt);
    }
  }
  EXPECT_GT(measured, 500);
  EXPECT_GT(behind, 10) << "the scene no longer makes negative depths: the test tests nothing";
}

TEST_F(SampleChecksTest, EachDefectOfATickTruthOrMeasurementIsRejectedWithItsReason) {
  const auto tick = [this](const msg::Tick& t) { return checks_.Tick(t); };
  EXPECT_THAT(Why(tick_, tick, [](msg::Tick& t) { t.control[2] = kNaN; }),
              ::testing::HasSubstr("is not a step"));
  EXPECT_THAT(Why(tick_, tick, [](msg::Tick& t) { t.next_control[0] = 1e9; }),
              ::testing::HasSubstr("next_control 1e+09 is not a step"));
  EXPECT_THAT(Why(tick_, tick, [](msg::Tick& t) { t.header.stamp.sec += 3600; }),
              ::testing::HasSubstr("is not instant 1's"));
  EXPECT_THAT(Why(tick_, tick, [](msg::Tick& t) { t.instant = 5000; }),
              ::testing::HasSubstr("past the run's last"));
  EXPECT_THAT(Why(tick_, tick, [](msg::Tick& t) { t.support_foot = 9; }),
              ::testing::HasSubstr("neither foot"));

  const auto truth = [this](const msg::GroundTruth& t) { return checks_.Truth(t); };
  EXPECT_THAT(Why(truth_, truth, [](msg::GroundTruth& t) { t.head_pose.position.z = kInf; }),
              ::testing::HasSubstr("not finite"));
  EXPECT_THAT(Why(truth_, truth, [](msg::GroundTruth& t) { t.features[0].id = 999; }),
              ::testing::HasSubstr("feature id 999 is not in the scenario"));
  EXPECT_THAT(Why(truth_, truth, [](msg::GroundTruth& t) { t.features.resize(20000); }),
              ::testing::HasSubstr("20000 features, the scenario has 5"));
  // A truth within the cameras' reach leaves landmarks out (core::TruthWithinReach), never
  // an object.
  const auto without = [](msg::GroundTruth t, std::uint8_t kind) {
    const auto at = std::find_if(t.features.begin(), t.features.end(),
                                 [kind](const msg::FeatureState& f) { return f.kind == kind; });
    if (at != t.features.end()) t.features.erase(at);
    return t;
  };
  const msg::GroundTruth no_landmark = without(truth_, msg::FeatureState_Constants::KIND_LANDMARK);
  ASSERT_LT(no_landmark.features.size(), truth_.features.size());
  EXPECT_EQ(checks_.Truth(no_landmark), std::nullopt);
  const msg::GroundTruth no_object = without(truth_, msg::FeatureState_Constants::KIND_OBJECT);
  ASSERT_LT(no_object.features.size(), truth_.features.size());
  EXPECT_THAT(checks_.Truth(no_object).value_or(""),
              ::testing::HasSubstr("0 objects, the scenario has 1"));

  const auto seen = [this](const msg::StereoMeasurement& m) {
    return checks_.Measurement(m, core::kWideCamera);
  };
  EXPECT_THAT(Why(measurement_, seen, [](msg::StereoMeasurement& m) { m.camera = "tele"; }),
              ::testing::HasSubstr("camera 'tele' on camera wide's topic"));
  EXPECT_THAT(Why(measurement_, seen, [](msg::StereoMeasurement& m) { m.tilt = 1.2; }),
              ::testing::HasSubstr("outside the head's limits"));
  EXPECT_THAT(
      Why(measurement_, seen, [](msg::StereoMeasurement& m) { m.observations[0].feature_id = 77; }),
      ::testing::HasSubstr("feature id 77 is not in the scenario"));
  EXPECT_THAT(Why(measurement_, seen,
                  [](msg::StereoMeasurement& m) { m.observations.push_back(m.observations[0]); }),
              ::testing::HasSubstr("observed twice"));
  EXPECT_THAT(Why(measurement_, seen,
                  [](msg::StereoMeasurement& m) { m.observations[0].position_camera.z = kInf; }),
              ::testing::HasSubstr("position is not finite"));
  EXPECT_THAT(
      Why(measurement_, seen,
          [](msg::StereoMeasurement& m) { m.observations[0].position_covariance[4] = kNaN; }),
      ::testing::HasSubstr("covariance that is not finite"));
  EXPECT_THAT(
      Why(measurement_, seen, [](msg::StereoMeasurement& m) { m.observations.resize(100000); }),
      ::testing::HasSubstr("100000 observations"));
}

TEST_F(SampleChecksTest, EachDefectOfACommandEstimateOrControlIsRejectedWithItsReason) {
  const auto command = [this](const msg::ViewCommand& c) {
    return checks_.Command(c, core::kWideCamera);
  };
  EXPECT_THAT(Why(command_, command, [](msg::ViewCommand& c) { c.pan = -2.7; }),
              ::testing::HasSubstr("outside the head's limits"));
  EXPECT_THAT(Why(command_, command, [](msg::ViewCommand& c) { c.pan = kNaN; }),
              ::testing::HasSubstr("not finite"));
  EXPECT_THAT(Why(command_, command, [](msg::ViewCommand& c) { c.header.stamp.sec -= 1; }),
              ::testing::HasSubstr("is not instant 1's"));
  EXPECT_THAT(Why(command_, command, [](msg::ViewCommand& c) { c.task = 4; }),
              ::testing::HasSubstr("task code 4"));
  EXPECT_THAT(Why(command_, command, [](msg::ViewCommand& c) { c.predicted_gain = kInf; }),
              ::testing::HasSubstr("not finite"));

  const auto estimate = [this](const msg::Estimate& e) {
    return checks_.Estimate(e, msg::Estimate_Constants::FILTER_LOCALIZATION);
  };
  EXPECT_THAT(Why(estimate_, estimate, [](msg::Estimate& e) { e.next_control[2] = kNaN; }),
              ::testing::HasSubstr("next_control"));
  EXPECT_THAT(Why(estimate_, estimate, [](msg::Estimate& e) { e.covariance[7] = kNaN; }),
              ::testing::HasSubstr("covariance is not finite"));
  EXPECT_THAT(Why(estimate_, estimate, [](msg::Estimate& e) { e.features[0].position.x = kNaN; }),
              ::testing::HasSubstr("mean is not finite"));
  EXPECT_THAT(Why(estimate_, estimate, [](msg::Estimate& e) { e.filter = 2; }),
              ::testing::HasSubstr("filter code 2"));
  EXPECT_THAT(Why(estimate_, estimate, [](msg::Estimate& e) { e.dimension = 4000; }),
              ::testing::HasSubstr("a state of 4000 entries"));
  EXPECT_THAT(Why(estimate_, estimate, [](msg::Estimate& e) { e.dimension += 3; }),
              ::testing::HasSubstr("covariance entries"));
  EXPECT_THAT(Why(estimate_, estimate, [](msg::Estimate& e) { e.features[0].id = 4242; }),
              ::testing::HasSubstr("feature id 4242"));

  msg::RunControl control;
  control.command = msg::RunControl_Constants::STOP;
  control.strategy = "S3";
  control.seed = 1;
  EXPECT_EQ(checks_.Control(control), std::nullopt);
  const auto run_control = [this](const msg::RunControl& c) { return checks_.Control(c); };
  EXPECT_THAT(Why(control, run_control, [](msg::RunControl& c) { c.seed = 2; }),
              ::testing::HasSubstr("S3 seed 2, this service runs S3 seed 1"));
  EXPECT_THAT(Why(control, run_control, [](msg::RunControl& c) { c.command = 0; }),
              ::testing::HasSubstr("command code 0"));
}

// S4's bids (issue 20): a real one crosses the wire unchanged and passes; each defect is
// rejected with its reason.
TEST_F(SampleChecksTest, ABidCrossesTheWireExactlyAndEachDefectIsRejected) {
  const core::Scenario scenario = core::PaperMultiObjectScenario();
  const core::Estimator estimator(scenario, core::Strategy::kS4, 1);
  const core::TaskBid bid = core::BidForObject(
      scenario, core::CameraIntrinsics(scenario), estimator.object_trackers()[1], estimator.robot(),
      core::Schedule(scenario.walk)[1], core::PerCamera<core::ViewDirection>(2));
  msg::TaskBid wire = ToBid(scenario, bid, 1, 0.002);
  wire.header.stamp = truth_.header.stamp;
  const core::TaskBid back = FromBid(scenario, wire);
  EXPECT_EQ(back.duty, bid.duty);
  EXPECT_EQ(back.relative_gains, bid.relative_gains);
  EXPECT_EQ(back.weight, bid.weight);
  EXPECT_EQ(back.distance, bid.distance);
  for (const core::CameraIndex camera : bid.directions.cameras()) {
    EXPECT_EQ(back.directions[camera].pan, bid.directions[camera].pan);
    EXPECT_EQ(back.directions[camera].tilt, bid.directions[camera].tilt);
  }
  const SampleChecks checks(settings_);  // the dynamic scene has object 100, not 101
  wire.object_id = 100;
  EXPECT_EQ(checks.Bid(wire), std::nullopt);
  const auto check = [&checks](const msg::TaskBid& b) { return checks.Bid(b); };
  EXPECT_THAT(Why(wire, check, [](msg::TaskBid& b) { b.object_id = 101; }),
              ::testing::HasSubstr("object 101 is not in the scenario"));
  EXPECT_THAT(Why(wire, check, [](msg::TaskBid& b) { b.relative_gains[2] = 1.5; }),
              ::testing::HasSubstr("outside [0, 1]"));
  EXPECT_THAT(Why(wire, check, [](msg::TaskBid& b) { b.relative_gains.pop_back(); }),
              ::testing::HasSubstr("gains"));
  EXPECT_THAT(Why(wire, check, [](msg::TaskBid& b) { b.cameras[0] = "tele"; }),
              ::testing::HasSubstr("not wide"));
  EXPECT_THAT(Why(wire, check, [](msg::TaskBid& b) { b.pan[1] = -2.7; }),
              ::testing::HasSubstr("outside the head's limits"));
  EXPECT_THAT(Why(wire, check, [](msg::TaskBid& b) { b.has_object = false; }),
              ::testing::HasSubstr("exactly when it tracks one"));
  EXPECT_THAT(Why(wire, check, [](msg::TaskBid& b) { b.weight = kNaN; }),
              ::testing::HasSubstr("not finite"));
}

TEST_F(SampleChecksTest, RealTimeStampsMayBeOffOnlyByTheClockTolerance) {
  settings_.mode = Mode::kRealtime;
  const SampleChecks checks(settings_);
  msg::ViewCommand command = command_;
  command.header.stamp = transport::detail::WallClockNow();
  EXPECT_EQ(checks.Command(command, core::kWideCamera), std::nullopt);
  command.header.stamp.sec += 60;
  EXPECT_THAT(checks.Command(command, core::kWideCamera).value_or(""),
              ::testing::HasSubstr("s in the future"));
  command.header.stamp.sec -= 60 + 10;  // the run lasts 0.71 s; then the clock tolerance
  EXPECT_THAT(checks.Command(command, core::kWideCamera).value_or(""),
              ::testing::HasSubstr("s in the past, before this run"));
  command.header.stamp.sec += 6;  // a backlog: from this run
  EXPECT_EQ(checks.Command(command, core::kWideCamera), std::nullopt);
}

// A flood of bad samples is counted in full but logged at most once a second per topic.
TEST(Service, RejectionsAreCountedAndTheirLogLinesRateLimited) {
  auto network = transport::CreateInProcessNetwork();
  auto participant = transport::CreateInProcessParticipant(network, {0, "planner/sl"});
  PlannerService planner(*participant, PaperSettings(core::Strategy::kS3, 1),
                         PlannerTask::kSelfLocalization);
  planner.set_name("planner/sl");
  ::testing::internal::CaptureStderr();
  for (int i = 0; i < 1000; ++i) planner.Accept("rt/a", "bad " + std::to_string(i));
  planner.Accept("rt/b", std::string("worse"));
  EXPECT_TRUE(planner.Accept("rt/a", std::nullopt));
  const std::string log = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(planner.rejected_samples(), 1001u);
  EXPECT_EQ(planner.rejected_by_topic(),
            (std::map<std::string, std::uint64_t>{{"rt/a", 1000}, {"rt/b", 1}}));
  EXPECT_EQ(log,
            "planner/sl: rejected a sample on rt/a: bad 0; 1 rejected on this topic\n"
            "planner/sl: rejected a sample on rt/b: worse; 1 rejected on this topic\n");
}

TEST(Lockstep, AMissingMessageIsReportedByTopicAndSender) {
  auto network = transport::CreateInProcessNetwork();
  auto camera_participant = transport::CreateInProcessParticipant(network, {0, "camera/tele"});
  auto supervisor = transport::CreateInProcessParticipant(network, {0, "supervisor"});
  std::optional<wire::viewplan_msgs::msg::ServiceStatus> failed;
  auto status = supervisor->CreateReader<wire::viewplan_msgs::msg::ServiceStatus>(
      topics::kRunStatus, topics::StatusReaderQos(), [&](const auto& message) {
        if (message.state == wire::viewplan_msgs::msg::ServiceStatus_Constants::FAILED) {
          failed = message;
        }
      });
  auto control = supervisor->CreateWriter<wire::viewplan_msgs::msg::RunControl>(
      topics::kRunControl, topics::ControlQos());
  wire::viewplan_msgs::msg::RunControl start;
  start.command = wire::viewplan_msgs::msg::RunControl_Constants::START;
  start.strategy = "S3";  // the run's: a service takes run control for its own run only
  start.seed = 1;
  control.Write(start);

  RunSettings settings = PaperSettings(core::Strategy::kS3, 1);
  settings.timeout = std::chrono::milliseconds(300);
  settings.record = Record::kNone;  // no recorder to wait for as a ROS 2 subscriber
  CameraService camera(*camera_participant, settings, core::kTeleCamera);
  const LoopOptions loop = LoopOptionsFor("camera/tele", settings);
  const std::atomic<bool> stop{false};
  const std::atomic<int> signal_number{0};
  const auto begun = std::chrono::steady_clock::now();
  EXPECT_EQ(RunService(*camera_participant, camera, loop, stop, signal_number), kExitTimedOut);
  EXPECT_LT(std::chrono::steady_clock::now() - begun, std::chrono::seconds(5));
  for (int i = 0; i < 5 && !failed; ++i) supervisor->Dispatch(std::chrono::milliseconds(20));
  ASSERT_TRUE(failed.has_value());
  EXPECT_EQ(failed->service, "camera/tele");
  EXPECT_NE(failed->message.find("rt/viewplan/world/truth of instant 0 (from world)"),
            std::string::npos)
      << failed->message;
}

TEST(RosOutputs, NamespacesAreChecked) {
  EXPECT_NO_THROW(ros::CheckNamespace("/viewplan"));
  EXPECT_NO_THROW(ros::CheckNamespace("/robot_1/viewplan"));
  for (const char* bad : {"", "/", "viewplan", "/viewplan/", "//a", "/1a", "/a-b", "/a b"}) {
    EXPECT_THROW(ros::CheckNamespace(bad), std::invalid_argument) << "'" << bad << "'";
  }
  EXPECT_EQ(ros::Topic("/viewplan", "robot/pose"), "rt/viewplan/robot/pose");
}

TEST(RosOutputs, TfQosIsTf2s) {
  // tf2_ros: DynamicBroadcasterQoS (reliable, volatile, 100), StaticBroadcasterQoS
  // (reliable, transient local, 1).
  const transport::Qos tf = ros::TfQos(), tf_static = ros::TfStaticQos();
  EXPECT_EQ(tf.reliability, transport::Reliability::kReliable);
  EXPECT_EQ(tf.durability, transport::Durability::kVolatile);
  EXPECT_EQ(tf.depth, 100);
  EXPECT_EQ(tf_static.reliability, transport::Reliability::kReliable);
  EXPECT_EQ(tf_static.durability, transport::Durability::kTransientLocal);
  EXPECT_EQ(tf_static.depth, 1);
  EXPECT_TRUE(tf.partitions.empty() && tf_static.partitions.empty());  // ROS 2 uses none
}

TEST(RosOutputs, CameraFramesComposeToTheModelsCameraPose) {
  // world -> base_footprint (heading) -> head -> camera_link (pan, tilt) -> optical must be
  // the camera pose the science core observes with.
  const double heading = 0.3;
  const core::ViewDirection direction{0.7, -0.25};
  const core::CameraPose expected =
      core::CameraPoseInWorld({1.0, 2.0, 1.5}, heading, direction.pan, direction.tilt);
  const core::Matrix3d chained =
      core::RotationZ(heading) * ros::CameraLinkRotation(direction) * ros::LinkToOptical();
  EXPECT_TRUE(chained.isApprox(expected.R_WC, 1e-12)) << chained << "\n" << expected.R_WC;
}

TEST(Results, FilesAreWrittenWholeOrNotAtAll) {
  const fs::path dir = TemporaryDirectory("atomic");
  WriteFileAtomically((dir / "a" / "b.txt").string(), "content\n");
  EXPECT_EQ(ReadFile(dir / "a" / "b.txt"), "content\n");
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << entry.path();
  }
  EXPECT_THROW(WriteFileAtomically("/proc/viewplan-cannot-write-here/x", "y"), std::exception);
  fs::remove_all(dir);
}

// Issue 39: each object's error is the mean over the runs in which its filter took a
// measurement of it; one that no run measured is reported as never measured, not averaged.
TEST(Results, TheSummaryGivesEachObjectsErrorOverTheRunsThatMeasuredIt) {
  const fs::path dir = TemporaryDirectory("per-object");
  fs::create_directories(dir / "runs");
  const double errors[] = {0.1, 0.3, 0.9};  // object 100's; run 3 never measured it
  for (int seed = 1; seed <= 3; ++seed) {
    const nlohmann::json run = {
        {"scenario", "s"},
        {"scenario_file", "s.yaml"},
        {"mode", "lockstep"},
        {"strategy", "S3"},
        {"seed", seed},
        {"instants", 10},
        {"deadline_misses", 0},
        {"mean_head_error", 0.01},
        {"mean_foot_error", 0.01},
        {"mean_object_error", 0.5},
        {"mean_foot_nees", 2.0},
        {"mean_object_nees", 3.0},
        {"compute", {{"planning", {{"median_s", 0.001}}}, {"estimation", {{"median_s", 0.001}}}}},
        {"objects",
         {{{"id", 100},
           {"mean_error", errors[seed - 1]},
           {"mean_nees", 3.0},
           {"measured_fraction", seed == 3 ? 0.0 : 0.5}},
          {{"id", 101}, {"mean_error", 2.0}, {"mean_nees", 90.0}, {"measured_fraction", 0.0}}}}};
    std::ofstream(dir / "runs" / ("S3-seed" + std::to_string(seed) + ".json")) << run.dump();
  }
  WriteSummary(dir.string());
  const auto summary = nlohmann::json::parse(ReadFile(dir / "summary.json"));
  const auto& objects = summary.at("strategies").at("S3").at("objects");
  EXPECT_EQ(objects.at("100").at("runs_measured"), 2);
  EXPECT_NEAR(objects.at("100").at("error").at("mean").get<double>(), 0.2, 1e-12);
  EXPECT_NEAR(objects.at("100").at("measured_fraction").at("mean").get<double>(), 1.0 / 3, 1e-12);
  EXPECT_EQ(objects.at("101").at("runs_measured"), 0);
  EXPECT_TRUE(objects.at("101").at("error").is_null());
  EXPECT_THAT(ReadFile(dir / "report.md"),
              ::testing::HasSubstr("| S3 | 101 | 0 of 3 | never measured | never measured |"));
  fs::remove_all(dir);
}

TEST(StageTimes, BoundedSamplesDescribeAllOfAShortRunAndKeepTheMaximumOfALongOne) {
  StageSamples short_run;
  std::vector<double> all;
  for (int i = 0; i < 1001; ++i) {
    all.push_back(std::fmod(i * 0.37, 1.0));
    short_run.Add(all.back());
  }
  const StageTime exact = Describe(all);
  const StageTime described = short_run.Describe();
  EXPECT_EQ(described.median, exact.median);
  EXPECT_EQ(described.p90, exact.p90);
  EXPECT_EQ(described.max, exact.max);
  EXPECT_EQ(described.samples, 1001);

  StageSamples long_run;  // 4 x kKept uniform samples of [0, 1), one spike
  const int count = 4 * static_cast<int>(StageSamples::kKept);
  for (int i = 0; i < count; ++i) long_run.Add(i == 12345 ? 7.0 : (i % 1000) / 1000.0);
  const StageTime time = long_run.Describe();
  EXPECT_EQ(time.samples, count);
  EXPECT_EQ(time.max, 7.0);
  EXPECT_NEAR(time.median, 0.5, 0.02);
  EXPECT_NEAR(time.p90, 0.9, 0.02);
}

}  // namespace
}  // namespace viewplan::services
