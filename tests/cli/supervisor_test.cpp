// Runs supervised in one process: an in-process run gives exactly what core::Simulate
// gives, in lockstep and in real time with time to spare; the timing log; every service
// registered.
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
#include "run_files.hpp"
#include "service_test_support.hpp"
#include "supervisor.hpp"
#include "viewplan/core/scenario.hpp"
#include "viewplan/core/simulation.hpp"
#include "viewplan/services/joined.hpp"
#include "viewplan/services/results.hpp"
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
using cli::RunOutcome;
using cli::SuperviseRun;
using cli::SupervisorOptions;
using cli::TransportKind;

/// Runs `settings` with every service a thread over the in-memory transport, checks that
/// its run CSV is exactly core::Simulate's, and returns that CSV.
std::string ExpectInProcessRunIsSimulate(const RunSettings& settings, const std::string& label) {
  SupervisorOptions options;
  options.settings = settings;
  options.transport = TransportKind::kInProcess;
  options.out_dir = TemporaryDirectory(label).string();
  const std::atomic<bool> interrupted{false};
  const RunOutcome outcome = SuperviseRun(options, interrupted);
  EXPECT_EQ(outcome.exit_code, 0) << outcome.message;
  const core::RunResult expected =
      core::Simulate(settings.scenario, settings.strategy, settings.seed);
  const std::string run = RunName(settings.strategy, settings.seed);
  const std::string csv = ReadFile(fs::path(options.out_dir) / "runs" / (run + ".csv"));
  EXPECT_EQ(csv, RunCsv(settings.scenario, settings.strategy, expected));
  EXPECT_TRUE(fs::exists(fs::path(options.out_dir) / "runs" / (run + ".json")));
  fs::remove_all(options.out_dir);
  return csv;
}

class InProcessRun : public ::testing::TestWithParam<core::Strategy> {};

TEST_P(InProcessRun, GivesExactlyWhatSimulateGives) {
  ExpectInProcessRunIsSimulate(PaperSettings(GetParam(), 4), core::StrategyName(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Strategies, InProcessRun,
                         ::testing::Values(core::Strategy::kS1, core::Strategy::kS2,
                                           core::Strategy::kS3, core::Strategy::kS4),
                         [](const auto& param_info) {
                           return core::StrategyName(param_info.param);
                         });

// S4 with two moving objects: three task planners and the assignment, each a service,
// give exactly what one process gives.
TEST(InProcessRunS4, TwoObjectsGiveExactlyWhatSimulateGives) {
  RunSettings settings = PaperSettings(core::Strategy::kS4, 5);
  settings.scenario = core::PaperMultiObjectScenario();
  settings.scenario.grid.resolution_deg = 3.0;
  const std::string csv = ExpectInProcessRunIsSimulate(settings, "S4-two-objects");
  EXPECT_NE(csv.find("ot:101"), std::string::npos) << "the second object was never assigned";
}

// filter.initial_error: sampled (prior_means.hpp): the estimator service and the recorder
// draw the filters' initial means from the run's seed, as core::Simulate does; with ranged
// cameras, so that landmarks wait out of the filter at their drawn priors.
TEST(InProcessRun, WithSampledInitialErrorsGivesExactlyWhatSimulateGives) {
  for (const core::Strategy strategy : {core::Strategy::kS1, core::Strategy::kS3}) {
    RunSettings settings = PaperSettings(strategy, 6);
    settings.scenario.filter.initial_error = core::InitialError::kSampled;
    settings.scenario.grid.resolution_deg = 3.0;
    settings.scenario.cameras[core::kWideCamera].max_range = 2.0;
    settings.scenario.cameras[core::kTeleCamera].max_range = 2.5;
    ExpectInProcessRunIsSimulate(settings, std::string("sampled-") + core::StrategyName(strategy));
  }
}

// Real time, with services that take no time against the period: every instant's commands
// reach the cameras before the instant is due, so no deadline is missed, no sample is
// rejected, no instant goes without a measurement or a command, and the run is exactly the
// lockstep one. The far scene makes the wide camera measure negative depths, which once
// held the estimator back for StaleAfter at every such measurement (half the deadlines
// missed at 100 Hz); see EveryMeasurementTheCameraModelMakesPasses. A held-back estimator
// misses here too (StaleAfter is longer than a period at any rate), and so does an instant
// 0 due at START (its commands are planned from the prior the estimator publishes then).
TEST(RealTime, WithTimeToSpareNoCommandIsLateAndTheRunIsTheLockstepOne) {
  RunSettings settings = PaperSettings(core::Strategy::kS3, 3);
  settings.scenario = FarLandmarkScenario();
  settings.scenario.grid.resolution_deg = 3.0;
  settings.scenario.walk.steps = 10;
  settings.mode = Mode::kRealtime;
  settings.rate_hz = 5.0;  // a 200 ms period: the services' work is well under 1 % of it
  SupervisorOptions options;
  options.settings = settings;
  options.transport = TransportKind::kInProcess;
  options.out_dir = TemporaryDirectory("realtime").string();
  const std::atomic<bool> interrupted{false};
  const RunOutcome outcome = SuperviseRun(options, interrupted);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.message;
  EXPECT_EQ(outcome.message.find("rejected"), std::string::npos) << outcome.message;

  const std::string run = RunName(settings.strategy, settings.seed);
  const auto report =
      nlohmann::json::parse(ReadFile(fs::path(options.out_dir) / "runs" / (run + ".json")));
  EXPECT_EQ(report.at("deadline_misses"), 0) << report.dump();
  for (const char* gap : {"instants_without_measurement", "instants_without_command"}) {
    EXPECT_EQ(report.at(gap).at("wide"), 0) << gap;
    EXPECT_EQ(report.at(gap).at("tele"), 0) << gap;
  }
  const core::RunResult lockstep = core::Simulate(settings.scenario, settings.strategy, 3);
  EXPECT_EQ(ReadFile(fs::path(options.out_dir) / "runs" / (run + ".csv")),
            RunCsv(settings.scenario, settings.strategy, lockstep));
  fs::remove_all(options.out_dir);
}

// Ctrl-C (SIGINT or SIGTERM to viewplan) before every service is READY: the run fails,
// says so, and leaves no results behind. (Later, it says how many instants it had
// recorded: tests/network/ros_discovery_settings.sh.)
TEST(Interrupt, BeforeTheStartTheRunFailsAndSaysItWasStarting) {
  SupervisorOptions options;
  options.settings = PaperSettings(core::Strategy::kS1, 1);
  options.transport = TransportKind::kInProcess;
  options.out_dir = TemporaryDirectory("interrupted").string();
  const std::atomic<bool> interrupted{true};
  const RunOutcome outcome = SuperviseRun(options, interrupted);
  EXPECT_EQ(outcome.exit_code, 1);
  EXPECT_EQ(outcome.message, "interrupted while starting (not every service READY)");
  const std::string run = RunName(options.settings.strategy, options.settings.seed);
  EXPECT_FALSE(fs::exists(fs::path(options.out_dir) / "runs" / (run + ".csv")));
  fs::remove_all(options.out_dir);
}

std::map<std::string, int> CountEvents(const fs::path& csv, bool* receive_after_send) {
  std::map<std::string, int> counts;
  std::ifstream file(csv);
  std::string line;
  std::getline(file, line);
  while (std::getline(file, line)) {
    std::stringstream fields(line);
    std::string event, instant, send, receive;
    std::getline(fields, event, ',');
    std::getline(fields, instant, ',');
    std::getline(fields, send, ',');
    std::getline(fields, receive, ',');
    ++counts[event];
    if (std::stoll(receive) < std::stoll(send)) *receive_after_send = false;
  }
  return counts;
}

// The latency benchmark's records: every hop of every instant, and the science unchanged.
TEST(Timing, ARunRecordsEveryHopOfEveryInstantAndGivesTheSameResults) {
  RunSettings settings = PaperSettings(core::Strategy::kS3, 2);
  const fs::path dir = TemporaryDirectory("timing");
  settings.timing_dir = (dir / "timing").string();
  SupervisorOptions options;
  options.settings = settings;
  options.transport = TransportKind::kInProcess;
  options.out_dir = (dir / "out").string();
  const std::atomic<bool> interrupted{false};
  const RunOutcome outcome = SuperviseRun(options, interrupted);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.message;
  const core::RunResult expected = core::Simulate(settings.scenario, settings.strategy, 2);
  EXPECT_EQ(ReadFile(fs::path(options.out_dir) / "runs" / (RunName(settings.strategy, 2) + ".csv")),
            RunCsv(settings.scenario, settings.strategy, expected));

  const int instants = static_cast<int>(expected.instants.size());
  bool ordered = true;
  for (const char* camera : {"camera-wide", "camera-tele"}) {
    SCOPED_TRACE(camera);
    const auto counts = CountEvents(dir / "timing" / (std::string(camera) + ".csv"), &ordered);
    EXPECT_EQ(counts.at("truth"), instants);
    EXPECT_EQ(counts.at("command"), instants);
    EXPECT_EQ(counts.at("compute"), instants);
    EXPECT_EQ(counts.count("deadline_miss"), 0u);  // lockstep never misses
  }
  const auto estimator = CountEvents(dir / "timing" / "estimator.csv", &ordered);
  EXPECT_EQ(estimator.at("measurement"), 2 * instants);
  EXPECT_EQ(estimator.at("compute"), instants);
  for (const char* planner : {"planner-sl", "planner-ot"}) {
    SCOPED_TRACE(planner);
    const auto counts = CountEvents(dir / "timing" / (std::string(planner) + ".csv"), &ordered);
    EXPECT_EQ(counts.at("estimate"), instants);  // after each instant; not the prior
    EXPECT_EQ(counts.at("compute"), instants);   // from the prior and all but the last estimate
  }
  EXPECT_TRUE(ordered) << "a message was received before it was sent";
  fs::remove_all(dir);
}

TEST(Timing, AFullLogDropsRecordsInsteadOfGrowing) {
  TimingLog log;
  log.Computed(0, 1.0);  // not enabled: nothing
  EXPECT_TRUE(log.records().empty());
  EXPECT_EQ(log.dropped(), 0u);
  log.Enable(2);
  for (std::uint32_t instant = 0; instant < 3; ++instant) log.Computed(instant, 0.5);
  EXPECT_EQ(log.records().size(), 2u);
  EXPECT_EQ(log.records().capacity(), 2u);
  EXPECT_EQ(log.dropped(), 1u);
}

// Each service registers itself from its own folder; this test links them all.
TEST(ServiceRegistry, KnowsEveryLinkedServiceAndNamesThemForAnUnknownOne) {
  EXPECT_THAT(RegisteredServices(),
              ::testing::UnorderedElementsAre("world", "camera/<name>", "estimator", "planner/sl",
                                              "planner/ot", "planner/decide", "planner/object_<id>",
                                              "assigner", "recorder"));
  auto network = transport::CreateInProcessNetwork();
  auto participant = transport::CreateInProcessParticipant(network, {0, "camera/tele"});
  const RunSettings settings = PaperSettings(core::Strategy::kS3, 1);
  EXPECT_EQ(MakeService("camera/tele", *participant, settings, "")->name(), "camera/tele");
  // S4's object planners: "object_" and a number, nothing else.
  const RunSettings s4 = PaperSettings(core::Strategy::kS4, 1);
  EXPECT_EQ(MakeService("planner/object_100", *participant, s4, "")->name(), "planner/object_100");
  for (const char* bad : {"camera/Wide", "camera", "world/wide", "bogus", "planner/object_",
                          "planner/object_1x", "planner/object_<id>"}) {
    try {
      MakeService(bad, *participant, settings, "");
      ADD_FAILURE() << bad << " was made";
    } catch (const std::invalid_argument& error) {
      EXPECT_THAT(error.what(), ::testing::HasSubstr(std::string("unknown service '") + bad));
      EXPECT_THAT(error.what(), ::testing::HasSubstr("camera/<name>, estimator"));
    }
  }
  // A camera's name is any the scenario gives one: a camera it lacks is named as such.
  try {
    MakeService("camera/rear", *participant, settings, "");
    ADD_FAILURE() << "camera/rear was made";
  } catch (const std::invalid_argument& error) {
    EXPECT_THAT(error.what(), ::testing::HasSubstr("no camera 'rear' (it has: wide, tele)"));
  }
}

// Each kind's registration says which of its services a run has (issue 43, item 2): the
// list `viewplan run` starts and `viewplan services` prints, in data-flow order.
std::vector<std::string> NamesOf(core::Strategy strategy, const core::Scenario& scenario) {
  std::vector<std::string> names;
  for (const ServiceSpec& spec : ServicesOf(strategy, scenario)) {
    names.push_back(spec.name + " " + spec.executable +
                    (spec.arguments.empty() ? "" : " " + Joined(spec.arguments, " ")));
  }
  return names;
}

TEST(ServiceRegistry, EachRunsServicesComeFromTheRegisteredKindsInDataFlowOrder) {
  const core::Scenario paper = core::PaperDynamicScenario();
  const std::vector<std::string> head = {
      "world viewplan_world", "camera/wide viewplan_camera --name wide",
      "camera/tele viewplan_camera --name tele", "estimator viewplan_estimator"};
  const auto run = [&head](std::vector<std::string> planners) {
    std::vector<std::string> all = head;
    all.insert(all.end(), planners.begin(), planners.end());
    all.push_back("recorder viewplan_recorder");
    return all;
  };
  for (const core::Strategy coupled : {core::Strategy::kS1, core::Strategy::kS2}) {
    EXPECT_EQ(NamesOf(coupled, paper), run({"planner/decide viewplan_planner --task decide"}));
  }
  EXPECT_EQ(NamesOf(core::Strategy::kS3, paper), run({"planner/sl viewplan_planner --task sl",
                                                      "planner/ot viewplan_planner --task ot"}));
  const core::Scenario objects = core::PaperMultiObjectScenario();
  std::vector<std::string> s4 = {"planner/sl viewplan_planner --task sl"};
  for (const std::uint32_t object : core::MovingObjects(objects)) {
    const std::string task = ObjectPlannerName(object);
    s4.push_back("planner/" + task + " viewplan_planner --task " + task);
  }
  ASSERT_EQ(s4.size(), 3u);  // two moving objects
  s4.push_back("assigner viewplan_assigner");
  EXPECT_EQ(NamesOf(core::Strategy::kS4, objects), run(s4));
  // A camera service per camera of the scenario, in its order.
  core::Scenario three = paper;
  three.cameras.push_back(three.cameras.back());
  three.cameras.back().name = "rear";
  const std::vector<std::string> names = NamesOf(core::Strategy::kS3, three);
  EXPECT_EQ(names.at(3), "camera/rear viewplan_camera --name rear");
  EXPECT_EQ(names.at(4), "estimator viewplan_estimator");
}

}  // namespace
}  // namespace viewplan::services
