// The recorder service alone: real time's instants it cannot record, counted, and the run's
// files it writes as the run goes (run_files.hpp).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "recorder_service.hpp"
#include "run_files.hpp"
#include "service_test_support.hpp"
#include "viewplan/core/scenario.hpp"
#include "viewplan/core/simulation.hpp"
#include "viewplan/core/world.hpp"
#include "viewplan/services/results.hpp"
#include "viewplan/services/topics.hpp"
#include "viewplan/services/wire_convert.hpp"

namespace viewplan::services {
namespace {

namespace fs = std::filesystem;

// A recorder fed truths and (coupled) estimates in real time, no camera or planner up, so
// that each instant is recorded StaleAfter after its estimate, without views.
struct RealTimeRecorderFeed {
  explicit RealTimeRecorderFeed(int steps, const fs::path& out)
      : settings(Settings(steps)),
        network(transport::CreateInProcessNetwork()),
        own(transport::CreateInProcessParticipant(network, {0, "recorder"})),
        peer(transport::CreateInProcessParticipant(network, {0, "estimator"})),
        recorder(*own, settings, out.string()),
        truths(peer->CreateWriter<msg::GroundTruth>(topics::kTruth, topics::LockstepQos())),
        estimates(
            peer->CreateWriter<msg::Estimate>(topics::kCoupledEstimate, topics::LockstepQos())),
        world(settings.scenario, 5),
        filter(settings.scenario, core::Strategy::kS1, settings.seed) {
    recorder.Start();
  }
  static RunSettings Settings(int steps) {
    RunSettings settings = PaperSettings(core::Strategy::kS1, 1);
    settings.scenario = core::PaperDynamicScenario(6);
    settings.scenario.walk.steps = steps;
    settings.mode = Mode::kRealtime;
    settings.rate_hz = 100.0;  // StaleAfter: 50 ms
    return settings;
  }
  int instants() const { return static_cast<int>(world.schedule().size()); }
  void Truth(int k) {
    while (advanced <= k) {
      world.Advance();
      ++advanced;
    }
    msg::GroundTruth truth = ToGroundTruth(world.truth());
    truth.header.stamp = StampFor(settings, k);
    truths.Write(truth);
  }
  void Estimate(int k) {
    msg::Estimate estimate = ToEstimate(
        filter.localization(), msg::Estimate_Constants::FILTER_COUPLED, k, false, std::nullopt);
    estimate.header.stamp = StampFor(settings, k);
    estimates.Write(estimate);
  }
  void RunFor(std::chrono::milliseconds time) {
    const auto until = std::chrono::steady_clock::now() + time;
    while (std::chrono::steady_clock::now() < until && !recorder.Finished()) {
      own->Dispatch(std::chrono::milliseconds(10));
      recorder.Poll(std::chrono::steady_clock::now());
    }
  }
  RunSettings settings;
  std::shared_ptr<transport::InProcessNetwork> network;
  std::unique_ptr<transport::Participant> own, peer;
  RecorderService recorder;
  transport::Writer<msg::GroundTruth> truths;
  transport::Writer<msg::Estimate> estimates;
  core::World world;
  int advanced = 0;
  core::Estimator filter;
};

std::vector<int> RecordedInstants(const fs::path& csv) {
  std::istringstream rows(ReadFile(csv));
  std::string row;
  std::getline(rows, row);  // the header
  std::vector<int> instants;
  while (std::getline(rows, row)) instants.push_back(std::stoi(row.substr(0, row.find(','))));
  return instants;
}

TEST(Recorder, InRealTimeAnInstantWhoseEstimateIsOvertakenIsNotRecordedAndIsCounted) {
  const fs::path dir = TemporaryDirectory("recorder-lost-estimate");
  RealTimeRecorderFeed feed(24, dir);  // 143 instants
  for (int k = 0; k < feed.instants(); ++k) {
    feed.Truth(k);
    if (k != 2) feed.Estimate(k);  // the estimate of instant 2 is lost
    if (k % 50 == 0) feed.own->Dispatch(std::chrono::milliseconds(0));
  }
  ::testing::internal::CaptureStderr();
  feed.RunFor(std::chrono::seconds(5));
  ::testing::internal::GetCapturedStderr();
  ASSERT_TRUE(feed.recorder.Finished()) << feed.recorder.WaitingFor().value_or("");
  const std::string run = RunName(core::Strategy::kS1, 1);
  const std::vector<int> recorded = RecordedInstants(dir / "runs" / (run + ".csv"));
  ASSERT_EQ(recorded.size(), static_cast<std::size_t>(feed.instants() - 1));
  EXPECT_EQ(recorded[1], 1);
  EXPECT_EQ(recorded[2], 3);  // 2 is not there
  const auto json = nlohmann::json::parse(ReadFile(dir / "runs" / (run + ".json")));
  EXPECT_EQ(json.at("instants"), feed.instants() - 1);
  EXPECT_EQ(json.at("instants_not_recorded").at("without_estimate"), 1);
  EXPECT_EQ(json.at("instants_not_recorded").at("recorder_behind"), 0);
  EXPECT_THAT(WriteSummary(dir.string()), ::testing::HasSubstr("S1: 1 instant(s) not recorded"));
  fs::remove_all(dir);
}

TEST(Recorder, InRealTimeOneFallenBehindItsHistorySkipsToTheNewestEstimate) {
  const fs::path dir = TemporaryDirectory("recorder-behind");
  RealTimeRecorderFeed feed(60, dir);  // 359 instants
  // Instant 0's truth never comes and none after it: the recorder waits at 0 while the
  // estimates pile up, until 257 of them are more than the history.
  ::testing::internal::CaptureStderr();
  for (int k = 0; k < feed.instants(); ++k) {
    if (k > 300) feed.Truth(k);
    feed.Estimate(k);
    if (k % 50 == 0) feed.own->Dispatch(std::chrono::milliseconds(0));
  }
  feed.RunFor(std::chrono::seconds(5));
  const std::string log = ::testing::internal::GetCapturedStderr();
  ASSERT_TRUE(feed.recorder.Finished()) << feed.recorder.WaitingFor().value_or("");
  EXPECT_THAT(log, ::testing::HasSubstr("recorder: 257 instants behind the newest estimate, more "
                                        "than its topics' history of 256: skipped instants "
                                        "0-256, 257 of them estimated"));
  const std::string run = RunName(core::Strategy::kS1, 1);
  const std::vector<int> recorded = RecordedInstants(dir / "runs" / (run + ".csv"));
  ASSERT_FALSE(recorded.empty());
  EXPECT_EQ(recorded.front(), 301);
  EXPECT_EQ(recorded.back(), feed.instants() - 1);
  const auto json = nlohmann::json::parse(ReadFile(dir / "runs" / (run + ".json")));
  const auto& skipped = json.at("instants_not_recorded");
  // 0-256 skipped by the recorder itself; 257-300 had no truth, a later one having come.
  EXPECT_EQ(skipped.at("recorder_behind"), 257);
  EXPECT_EQ(skipped.at("without_estimate"), 300 - 257 + 1);
  EXPECT_EQ(json.at("instants"), feed.instants() - 301);
  fs::remove_all(dir);
}

bool HasTemporaryFile(const fs::path& dir) {
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.path().string().find(".tmp.") != std::string::npos) return true;
  }
  return false;
}

TEST(RunFiles, RunFilesStreamTheBytesOfTheWholeRunsCsv) {
  const RunSettings settings = PaperSettings(core::Strategy::kS1, 3);
  const core::RunResult run = core::Simulate(settings.scenario, settings.strategy, 3);
  const fs::path dir = TemporaryDirectory("streamed");
  const fs::path csv = dir / "runs" / (RunName(settings.strategy, 3) + ".csv");
  {
    RunFiles files(dir.string(), settings);
    for (const core::InstantRecord& record : run.instants) files.Add(record, {}, {});
    EXPECT_FALSE(fs::exists(csv));  // a half-written run is not under its name
    EXPECT_TRUE(HasTemporaryFile(dir));
    files.Finish({});
  }
  EXPECT_EQ(ReadFile(csv), RunCsv(settings.scenario, settings.strategy, run));
  EXPECT_FALSE(HasTemporaryFile(dir));
  const auto json =
      nlohmann::json::parse(ReadFile(dir / "runs" / (RunName(settings.strategy, 3) + ".json")));
  EXPECT_EQ(json.at("instants"), run.instants.size());
  EXPECT_EQ(json.at("mean_head_error").get<double>(), run.means.head_error);  // the same sums
  fs::remove_all(dir);
}

// Issue 39: S4 has a tracker per object and no one tracked object, so its CSV has a v_ot
// column per moving object (eq. 3 of its tracker) instead of v_ot; S1-S3 keep the one.
TEST(RunFiles, S4sCsvHasAVotColumnPerMovingObject) {
  RunSettings settings = PaperSettings(core::Strategy::kS4, 2);
  settings.scenario = core::PaperMultiObjectScenario();
  settings.scenario.grid.resolution_deg = 5.0;
  settings.scenario.walk.steps = 3;
  const core::RunResult run = core::Simulate(settings.scenario, settings.strategy, 2);
  const std::string csv = RunCsv(settings.scenario, settings.strategy, run);
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_NE(header.find(",v_sl,v_ot_100,v_ot_101,foot_nees,"), std::string::npos) << header;
  EXPECT_EQ(header.find(",v_ot,"), std::string::npos) << header;
  const std::string first_row = csv.substr(header.size() + 1, csv.find('\n', header.size() + 1));
  char v_ot_100[32];
  std::snprintf(v_ot_100, sizeof v_ot_100, ",%.17g,", run.instants[0].objects.at(0).v_ot);
  EXPECT_NE(first_row.find(v_ot_100), std::string::npos) << first_row;
  EXPECT_NE(RunCsv(settings.scenario, core::Strategy::kS3, run).find(",v_sl,v_ot,foot_nees,"),
            std::string::npos);
}

// Issue 38's maps: a landmark outside the estimate's active block gets a row only where it
// changes (one held at its prior: its first instant's), every other feature a row each
// instant.
TEST(RunFiles, APassiveLandmarkHasARowOnlyWhereItChanges) {
  const RunSettings settings = PaperSettings(core::Strategy::kS3, 1);
  const fs::path dir = TemporaryDirectory("passive_rows");
  const core::TrueFeature object{7, core::FeatureKind::kObject, {1.0, 2.0, 1.5}};
  const core::TrueFeature landmark{9, core::FeatureKind::kLandmark, {5.0, 0.0, 1.0}};
  {
    RunFiles files(dir.string(), settings);
    for (int instant = 0; instant < 4; ++instant) {
      core::InstantRecord record;
      record.instant = instant;
      core::TrueFeature estimate = landmark;
      if (instant == 3) estimate.position.x() += 0.01;  // a correction reached it
      files.Add(record, {object, landmark}, {object}, {estimate});
    }
    files.Finish({});
  }
  std::istringstream rows(
      ReadFile(dir / "runs" / (RunName(settings.strategy, 1) + "-features.csv")));
  std::vector<std::string> lines;
  for (std::string line; std::getline(rows, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 1U + 4U + 2U);  // the header, the object's 4, the landmark's 2
  EXPECT_EQ(lines[2].rfind("0,9,landmark,", 0), 0U) << lines[2];
  EXPECT_EQ(lines[6].rfind("3,9,landmark,", 0), 0U) << lines[6];
  EXPECT_NE(lines[6].find(",5.0099999999999998,"), std::string::npos) << lines[6];
  fs::remove_all(dir);
}

// A landmark that was in the block and leaves it again gets a row then, even where its
// estimate is that of its last passive row: a reader carries the last row forward.
TEST(RunFiles, ALandmarkLeavingTheBlockGetsARowAgain) {
  const RunSettings settings = PaperSettings(core::Strategy::kS3, 1);
  const fs::path dir = TemporaryDirectory("passive_again");
  const core::TrueFeature landmark{9, core::FeatureKind::kLandmark, {5.0, 0.0, 1.0}};
  core::TrueFeature moved = landmark;
  moved.position.x() += 0.01;
  {
    RunFiles files(dir.string(), settings);
    core::InstantRecord record;
    files.Add(record, {landmark}, {}, {landmark});  // passive
    record.instant = 1;
    files.Add(record, {landmark}, {moved}, {});  // in the block, corrected
    record.instant = 2;
    files.Add(record, {landmark}, {}, {landmark});  // passive, back where it was
    files.Finish({});
  }
  std::istringstream rows(
      ReadFile(dir / "runs" / (RunName(settings.strategy, 1) + "-features.csv")));
  std::vector<std::string> lines;
  for (std::string line; std::getline(rows, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 1U + 3U);
  EXPECT_EQ(lines[3].rfind("2,9,landmark,", 0), 0U) << lines[3];
  fs::remove_all(dir);
}

TEST(RunFiles, AnUnfinishedRunLeavesNoFile) {
  const RunSettings settings = PaperSettings(core::Strategy::kS3, 1);
  const fs::path dir = TemporaryDirectory("unfinished");
  {
    RunFiles files(dir.string(), settings);
    files.Add(core::InstantRecord{}, {}, {});
  }
  EXPECT_TRUE(fs::is_empty(dir / "runs"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace viewplan::services
