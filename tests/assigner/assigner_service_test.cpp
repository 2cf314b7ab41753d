// The assigner service alone (issue 43, item 5): S4's cameras assigned from the planners'
// bids of an instant, once every task's bid is in, and each camera sent its task's
// direction; a bid it cannot take is refused, never waited for.
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <vector>

#include "assigner_service.hpp"
#include "service_test_support.hpp"
#include "viewplan/core/task_bids.hpp"
#include "viewplan/services/topics.hpp"
#include "viewplan/services/wire_convert.hpp"

namespace viewplan::services {
namespace {

constexpr std::uint32_t kObject = 100;  // the paper's dynamic scene's walking person

struct AssignerUnderTest : ServiceAndSpy {
  explicit AssignerUnderTest(const RunSettings& run_settings)
      : ServiceAndSpy("assigner"),
        settings(run_settings),
        assigner(*own, settings),
        bid_writer(spy->CreateWriter<msg::TaskBid>(topics::kTaskBids, topics::LockstepQos())) {
    for (const core::CameraIndex camera : core::CameraIndices(settings.scenario.cameras.size())) {
      readers.push_back(spy->CreateReader<msg::ViewCommand>(
          topics::CameraCommand(core::CameraName(settings.scenario, camera)), topics::LockstepQos(),
          [this, camera](const msg::ViewCommand& command) {
            commands[camera].push_back(command);
          }));
    }
  }
  /// A bid of the task (localization without `object`) for `instant`: each camera pointed
  /// at `pan` + its index / 10, and `gains` by subset of cameras (bit c: camera c).
  void Bid(std::optional<std::uint32_t> object, int instant, double pan,
           std::vector<double> gains) {
    core::TaskBid bid;
    bid.duty = object ? core::CameraDuty{core::Task::kObjectTracking, object}
                      : core::CameraDuty{core::Task::kSelfLocalization, std::nullopt};
    bid.directions = core::PerCamera<core::ViewDirection>(2);
    bid.directions[core::kWideCamera] = {pan, 0.0};
    bid.directions[core::kTeleCamera] = {pan + 0.1, 0.0};
    bid.relative_gains = std::move(gains);
    bid.information_before = 1.0;
    msg::TaskBid wire = ToBid(settings.scenario, bid, instant, 0.0);
    wire.header.stamp = StampFor(settings, instant);
    bid_writer.Write(wire);
    Exchange();
  }

  RunSettings settings;
  AssignerService assigner;
  transport::Writer<msg::TaskBid> bid_writer;
  std::map<core::CameraIndex, std::vector<msg::ViewCommand>> commands;
  std::vector<transport::Reader<msg::ViewCommand>> readers;
};

// Localization gains most from the wide camera, the object from the tele: each camera goes
// to its task, with that task's direction for it, once both bids of the instant are in,
// and instants are assigned in order whatever order their bids come in.
TEST(AssignerService, EachCameraGoesToTheTaskItServesBestOnceEveryBidIsIn) {
  AssignerUnderTest test(PaperSettings(core::Strategy::kS4, 1));
  const std::vector<double> sl_gains = {0.0, 0.5, 0.1, 0.55};  // wide, tele, both
  const std::vector<double> ot_gains = {0.0, 0.05, 0.6, 0.62};
  test.Bid(std::nullopt, 1, 0.2, sl_gains);  // instant 1's come first
  test.Bid(kObject, 1, -0.4, ot_gains);
  test.Bid(std::nullopt, 0, 0.2, sl_gains);
  EXPECT_TRUE(test.commands.empty());
  EXPECT_NE(test.assigner.WaitingFor().value_or("").find("planner/object_100"), std::string::npos)
      << test.assigner.WaitingFor().value_or("(nothing)");
  test.Bid(kObject, 0, -0.4, ot_gains);
  for (const core::CameraIndex camera : {core::kWideCamera, core::kTeleCamera}) {
    ASSERT_EQ(test.commands[camera].size(), 2U);
    EXPECT_EQ(test.commands[camera][0].instant, 0U);
    EXPECT_EQ(test.commands[camera][1].instant, 1U);
  }
  const msg::ViewCommand& wide = test.commands[core::kWideCamera][0];
  const msg::ViewCommand& tele = test.commands[core::kTeleCamera][0];
  EXPECT_EQ(wide.task, msg::ViewCommand_Constants::TASK_SL);
  EXPECT_DOUBLE_EQ(wide.pan, 0.2);  // the sl bid's direction for the wide camera
  EXPECT_EQ(tele.task, msg::ViewCommand_Constants::TASK_OT);
  EXPECT_TRUE(tele.has_target && tele.target_id == kObject);
  EXPECT_DOUBLE_EQ(tele.pan, -0.4 + 0.1);  // the object bid's direction for the tele camera
  EXPECT_TRUE(test.assigner.last_instant() == 1);
}

// A second bid of a task for an instant, and a bid for an object that is no moving object of
// the scenario, are refused (the first bid is kept); neither is waited for.
TEST(AssignerService, ASecondBidAndABidForAnUnknownObjectAreRefused) {
  AssignerUnderTest test(PaperSettings(core::Strategy::kS4, 1));
  test.Bid(std::nullopt, 0, 0.2, {0.0, 0.5, 0.1, 0.55});
  test.Bid(std::nullopt, 0, 0.9, {0.0, 0.9, 0.9, 0.9});  // a second one: refused
  test.Bid(7, 0, 0.0, {0.0, 0.9, 0.9, 0.9});             // no such object: refused
  EXPECT_TRUE(test.commands.empty());
  test.Bid(kObject, 0, -0.4, {0.0, 0.05, 0.6, 0.62});
  ASSERT_EQ(test.commands[core::kWideCamera].size(), 1U);
  EXPECT_DOUBLE_EQ(test.commands[core::kWideCamera][0].pan, 0.2);  // the first sl bid's
}

}  // namespace
}  // namespace viewplan::services
