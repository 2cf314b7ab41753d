// A rogue participant: joins a run's DDS domain and, until it is stopped, writes bad
// samples on every topic of the run (docs/reliability.md). Each sample is a plausible one
// of its own (from a world with another seed, so a sample that got through would change
// the run's numbers) with one thing broken: NaN and infinite values, huge sequences,
// unknown feature ids, another camera's name, stamps from the future and the past,
// views outside the head's limits, instants past the end, unknown codes, commands and
// statuses for another run.
//
//   rogue_participant --domain D --scenario FILE [--rate HZ] [--duration S]
//
// It prints "rogue: reaches every reader" once each topic's writer has matched the readers
// an S3 run has on it (its services started, the supervisor not yet), so that a test can
// start the run only when every service is sure to get the rogue's samples.
#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <thread>

#include "viewplan/core/estimator.hpp"
#include "viewplan/services/run_settings.hpp"
#include "viewplan/services/topics.hpp"
#include "viewplan/services/wire_convert.hpp"
#include "viewplan/transport/transport.hpp"
#include "viewplan/wire/viewplan_msgs/msg/RunControl.hpp"
#include "viewplan/wire/viewplan_msgs/msg/ServiceStatus.hpp"

namespace {

namespace core = viewplan::core;
namespace services = viewplan::services;
namespace topics = viewplan::services::topics;
namespace transport = viewplan::transport;
namespace msg = viewplan::wire::viewplan_msgs::msg;

std::atomic<bool> g_stop{false};
extern "C" void OnSignal(int) { g_stop = true; }

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint32_t kFarInstant = 1000000;
constexpr std::size_t kHuge = 20000;  // entries of a huge sequence (about 1 MB)

// Its writers keep little history: a late reader must not get megabytes of it.
transport::Qos RogueQos(std::vector<std::string> partitions = {}) {
  transport::Qos qos = topics::LockstepQos(std::move(partitions));
  qos.depth = 4;
  return qos;
}

void Future(viewplan::wire::builtin_interfaces::msg::Time& stamp) { stamp.sec += 3600; }
void Past(viewplan::wire::builtin_interfaces::msg::Time& stamp) { stamp.sec -= 3600; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"viewplan's rogue participant: bad samples on every topic of a run"};
  std::uint32_t domain = 0;
  std::string scenario_path;
  double rate_hz = 50.0;
  double duration_s = 600.0;
  app.add_option("--domain", domain, "DDS domain id of the run")->required();
  app.add_option("--scenario", scenario_path, "the run's scenario file")->required();
  app.add_option("--rate", rate_hz, "rounds of bad samples per second")->capture_default_str();
  app.add_option("--duration", duration_s, "seconds before it stops by itself")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);

  services::RunSettings settings;
  settings.scenario = services::LoadScenarioFile(scenario_path);
  const core::Scenario& scenario = settings.scenario;
  core::World world(scenario, 987654321);  // not the run's seed: other numbers
  const std::vector<core::Instant> schedule = world.schedule();
  std::vector<core::Truth> truths;
  for (std::size_t k = 0; k < schedule.size(); ++k) {
    world.Advance();
    truths.push_back(world.truth());
  }
  const core::Estimator decoupled(scenario, core::Strategy::kS3);
  const core::Estimator coupled(scenario, core::Strategy::kS1);
  std::mt19937_64 rng(42);

  auto participant = transport::CreateDdsParticipant({domain, "rogue"});
  auto ticks = participant->CreateWriter<msg::Tick>(topics::kTick, RogueQos());
  auto truth_writer = participant->CreateWriter<msg::GroundTruth>(topics::kTruth, RogueQos());
  auto control =
      participant->CreateWriter<msg::RunControl>(topics::kRunControl, topics::ControlQos());
  auto status =
      participant->CreateWriter<msg::ServiceStatus>(topics::kRunStatus, topics::StatusWriterQos());
  auto coupled_estimates =
      participant->CreateWriter<msg::Estimate>(topics::kCoupledEstimate, RogueQos());
  auto localization_estimates = participant->CreateWriter<msg::Estimate>(
      topics::kLocalizationEstimate, RogueQos({topics::kSelfLocalizationPartition}));
  auto tracker_estimates = participant->CreateWriter<msg::Estimate>(
      topics::kTrackerEstimate, RogueQos({topics::kObjectTrackingPartition}));
  std::vector<transport::Writer<msg::StereoMeasurement>> measurements;
  std::vector<transport::Writer<msg::ViewCommand>> commands;
  for (const core::StereoCameraConfig& camera : scenario.cameras) {
    measurements.push_back(participant->CreateWriter<msg::StereoMeasurement>(
        topics::CameraMeasurement(camera.name), RogueQos()));
    commands.push_back(participant->CreateWriter<msg::ViewCommand>(
        topics::CameraCommand(camera.name), RogueQos()));
  }

  // The readers of an S3 run's services on each topic (the supervisor reads the status).
  const auto reaches_every_reader = [&] {
    return ticks.Status().matched >= 1 && truth_writer.Status().matched >= 3 &&
           measurements[0].Status().matched >= 2 && measurements[1].Status().matched >= 2 &&
           commands[0].Status().matched >= 3 && commands[1].Status().matched >= 3 &&
           localization_estimates.Status().matched >= 2 &&
           tracker_estimates.Status().matched >= 2 && control.Status().matched >= 7;
  };
  bool reported = false;
  std::uint64_t sent = 0;
  const auto period = std::chrono::duration<double>(1.0 / rate_hz);
  const auto started = std::chrono::steady_clock::now();
  for (std::uint64_t round = 0; !g_stop; ++round) {
    const auto now = std::chrono::steady_clock::now();
    if (now - started > std::chrono::duration<double>(duration_s)) break;
    const auto k = static_cast<int>(round % schedule.size());
    const auto stamp = services::InstantStamp(k, settings.rate_hz);
    // Huge sequences once a second only: a flood of megabytes would only measure the host.
    const bool huge = round % static_cast<std::uint64_t>(std::max(1.0, rate_hz)) == 0;
    const auto send = [&sent](auto& writer, auto sample, const auto& breaks) {
      breaks(sample);
      writer.Write(sample);
      ++sent;
    };

    msg::Tick tick = services::ToTick(schedule[k], k + 1 == static_cast<int>(schedule.size()));
    tick.header.stamp = stamp;
    send(ticks, tick, [](msg::Tick& t) { t.control[0] = kNaN; });
    send(ticks, tick, [](msg::Tick& t) { Future(t.header.stamp); });
    send(ticks, tick, [](msg::Tick& t) { Past(t.header.stamp); });
    send(ticks, tick, [](msg::Tick& t) { t.support_foot = 7; });
    send(ticks, tick, [](msg::Tick& t) { t.instant = kFarInstant; });

    msg::GroundTruth truth = services::ToGroundTruth(truths[static_cast<std::size_t>(k)]);
    truth.header.stamp = stamp;
    send(truth_writer, truth, [](msg::GroundTruth& t) { t.head_pose.position.x = kNaN; });
    send(truth_writer, truth, [](msg::GroundTruth& t) { t.features.at(0).id = 999; });
    send(truth_writer, truth, [](msg::GroundTruth& t) { Future(t.header.stamp); });
    send(truth_writer, truth, [](msg::GroundTruth& t) { t.support_foot_heading = kInf; });
    if (huge) {
      send(truth_writer, truth, [](msg::GroundTruth& t) { t.features.resize(kHuge); });
    }

    for (const core::CameraIndex c : core::CameraIndices(scenario.cameras.size())) {
      const std::string& name = scenario.cameras[c].name;
      const core::StereoIntrinsics camera = core::MakeIntrinsics(scenario.cameras[c]);
      const core::Truth& seen_truth = truths[static_cast<std::size_t>(k)];
      const core::ViewDirection ahead{0.0, 0.0};
      msg::StereoMeasurement measurement =
          services::ToMeasurement(name, camera, k, ahead, static_cast<std::uint32_t>(k), seen_truth,
                                  core::Observe(seen_truth, camera, ahead, rng));
      measurement.header.stamp = stamp;
      if (measurement.observations.empty()) {
        msg::FeatureObservation one;
        one.feature_id = scenario.features.at(0).id;
        one.position_camera.z = 2.0;
        one.pixel_sigma = 0.5;
        measurement.observations.push_back(one);
      }
      auto& to_estimator = measurements[c];
      send(to_estimator, measurement,
           [&name](msg::StereoMeasurement& m) { m.camera = name == "wide" ? "tele" : "wide"; });
      send(to_estimator, measurement, [](msg::StereoMeasurement& m) { m.pan = kNaN; });
      send(to_estimator, measurement, [](msg::StereoMeasurement& m) { m.pan = 3.0; });
      send(to_estimator, measurement,
           [](msg::StereoMeasurement& m) { m.observations.at(0).feature_id = 999; });
      send(to_estimator, measurement,
           [](msg::StereoMeasurement& m) { m.observations.at(0).position_camera.x = kInf; });
      send(to_estimator, measurement, [](msg::StereoMeasurement& m) { Past(m.header.stamp); });
      if (huge) {
        send(to_estimator, measurement,
             [](msg::StereoMeasurement& m) { m.observations.resize(kHuge, m.observations.at(0)); });
      }

      msg::ViewCommand command = services::ToCommand(scenario, c, k, {0.1, -0.1}, std::nullopt,
                                                     std::nullopt, 0.0, 0.0, 1, 0.0);
      command.header.stamp = stamp;
      auto& to_camera = commands[c];
      send(to_camera, command,
           [&name](msg::ViewCommand& m) { m.camera = name == "wide" ? "tele" : "wide"; });
      send(to_camera, command, [](msg::ViewCommand& m) { m.pan = 3.0; });  // beyond 150 deg
      send(to_camera, command, [](msg::ViewCommand& m) { m.tilt = -kInf; });
      send(to_camera, command, [](msg::ViewCommand& m) { m.pan = kNaN; });
      send(to_camera, command, [](msg::ViewCommand& m) { Future(m.header.stamp); });
      send(to_camera, command, [](msg::ViewCommand& m) { m.instant = kFarInstant; });
      send(to_camera, command, [](msg::ViewCommand& m) { m.task = 9; });
    }

    const auto estimates = [&](transport::Writer<msg::Estimate>& writer,
                               const core::FilterState& state, std::uint8_t filter,
                               const std::optional<core::RobotPrior>& consider) {
      msg::Estimate estimate = services::ToEstimate(state, filter, k, false, consider);
      estimate.header.stamp = stamp;
      send(writer, estimate, [](msg::Estimate& e) { e.covariance.at(0) = kNaN; });
      send(writer, estimate, [](msg::Estimate& e) { e.robot[0] = kInf; });
      send(writer, estimate, [](msg::Estimate& e) { e.dimension = 2999; });
      send(writer, estimate, [](msg::Estimate& e) { e.features.at(0).id = 999; });
      send(writer, estimate, [](msg::Estimate& e) { e.filter = 7; });
      send(writer, estimate, [](msg::Estimate& e) { Future(e.header.stamp); });
      if (huge) {
        send(writer, estimate, [](msg::Estimate& e) {
          e.dimension = 300;
          e.covariance.assign(300 * 300, 0.0);
        });
      }
    };
    estimates(coupled_estimates, coupled.localization(), msg::Estimate_Constants::FILTER_COUPLED,
              std::nullopt);
    estimates(localization_estimates, decoupled.localization(),
              msg::Estimate_Constants::FILTER_LOCALIZATION, std::nullopt);
    estimates(tracker_estimates, *decoupled.tracker(), msg::Estimate_Constants::FILTER_TRACKER,
              decoupled.robot());

    if (round % 10 == 0) {  // control and status: a few, they are latched
      msg::RunControl command;
      command.strategy = "S3";
      command.seed = 999999;
      send(control, command, [](msg::RunControl& m) { m.command = 9; });
      send(control, command,
           [](msg::RunControl& m) { m.command = msg::RunControl_Constants::ABORT; });
      send(control, command, [](msg::RunControl& m) {
        m.command = msg::RunControl_Constants::STOP;
        m.strategy = "S9";
        m.seed = 1;
      });
      msg::ServiceStatus fake;
      send(status, fake, [](msg::ServiceStatus& m) {
        m.service = "camera/wide";
        m.state = 77;
      });
      send(status, fake, [](msg::ServiceStatus& m) {
        m.service = "intruder";
        m.state = msg::ServiceStatus_Constants::FAILED;
        m.message = "a made-up failure";
      });
    }
    participant->Dispatch(std::chrono::milliseconds(0));
    if (!reported && reaches_every_reader()) {
      std::printf("rogue: reaches every reader\n");
      std::fflush(stdout);
      reported = true;
    }
    std::this_thread::sleep_until(now +
                                  std::chrono::duration_cast<std::chrono::nanoseconds>(period));
  }
  std::printf("rogue: wrote %llu bad samples\n", static_cast<unsigned long long>(sent));
  return 0;
}
