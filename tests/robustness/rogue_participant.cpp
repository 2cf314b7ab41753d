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

// The rogue: its writers, one on every topic of a run, and what it makes its samples of.
class Rogue {
 public:
  Rogue(std::uint32_t domain, const std::string& scenario_path, double rate_hz)
      : settings_(SettingsOf(scenario_path)),
        scenario_(settings_.scenario),
        world_(scenario_, 987654321),  // not the run's seed: other numbers
        schedule_(world_.schedule()),
        truths_(TruthsOf(world_)),
        decoupled_(scenario_, core::Strategy::kS3, 1),
        coupled_(scenario_, core::Strategy::kS1, 1),
        rate_hz_(rate_hz),
        participant_(transport::CreateDdsParticipant({domain, "rogue"})),
        ticks_(participant_->CreateWriter<msg::Tick>(topics::kTick, RogueQos())),
        truth_(participant_->CreateWriter<msg::GroundTruth>(topics::kTruth, RogueQos())),
        control_(
            participant_->CreateWriter<msg::RunControl>(topics::kRunControl, topics::ControlQos())),
        status_(participant_->CreateWriter<msg::ServiceStatus>(topics::kRunStatus,
                                                               topics::StatusWriterQos())),
        coupled_estimates_(
            participant_->CreateWriter<msg::Estimate>(topics::kCoupledEstimate, RogueQos())),
        localization_estimates_(participant_->CreateWriter<msg::Estimate>(
            topics::kLocalizationEstimate, RogueQos({topics::kSelfLocalizationPartition}))),
        tracker_estimates_(participant_->CreateWriter<msg::Estimate>(
            topics::kTrackerEstimate, RogueQos({topics::kObjectTrackingPartition}))) {
    for (const core::StereoCameraConfig& camera : scenario_.cameras) {
      measurements_.push_back(participant_->CreateWriter<msg::StereoMeasurement>(
          topics::CameraMeasurement(camera.name), RogueQos()));
      commands_.push_back(participant_->CreateWriter<msg::ViewCommand>(
          topics::CameraCommand(camera.name), RogueQos()));
    }
  }

  /// Whether each writer has matched the readers an S3 run's services have on its topic
  /// (the supervisor reads the status).
  bool ReachesEveryReader() const {
    return ticks_.Status().matched >= 1 && truth_.Status().matched >= 3 &&
           measurements_[0].Status().matched >= 2 && measurements_[1].Status().matched >= 2 &&
           commands_[0].Status().matched >= 3 && commands_[1].Status().matched >= 3 &&
           localization_estimates_.Status().matched >= 2 &&
           tracker_estimates_.Status().matched >= 2 && control_.Status().matched >= 7;
  }

  /// One round of bad samples on every topic, of instant round % the run's length.
  void SendRound(std::uint64_t round) {
    const auto k = static_cast<int>(round % schedule_.size());
    const auto stamp = services::InstantStamp(k, settings_.rate_hz);
    // Huge sequences once a second only: a flood of megabytes would only measure the host.
    const bool huge = round % static_cast<std::uint64_t>(std::max(1.0, rate_hz_)) == 0;
    SendTicksAndTruth(k, stamp, huge);
    for (const core::CameraIndex c : core::CameraIndices(scenario_.cameras.size())) {
      SendMeasurements(c, k, stamp, huge);
      SendCommands(c, k, stamp);
    }
    SendEstimates(coupled_estimates_, coupled_.localization(),
                  msg::Estimate_Constants::FILTER_COUPLED, std::nullopt, k, stamp, huge);
    SendEstimates(localization_estimates_, decoupled_.localization(),
                  msg::Estimate_Constants::FILTER_LOCALIZATION, std::nullopt, k, stamp, huge);
    SendEstimates(tracker_estimates_, *decoupled_.tracker(),
                  msg::Estimate_Constants::FILTER_TRACKER, decoupled_.robot(), k, stamp, huge);
    if (round % 10 == 0) SendControlAndStatus();  // a few: they are latched
    participant_->Dispatch(std::chrono::milliseconds(0));
  }

  std::uint64_t sent() const { return sent_; }

 private:
  using Stamp = viewplan::wire::builtin_interfaces::msg::Time;

  static services::RunSettings SettingsOf(const std::string& scenario_path) {
    services::RunSettings settings;
    settings.scenario = services::LoadScenarioFile(scenario_path);
    return settings;
  }
  static std::vector<core::Truth> TruthsOf(core::World world) {
    std::vector<core::Truth> truths;
    for (std::size_t k = 0; k < world.schedule().size(); ++k) {
      world.Advance();
      truths.push_back(world.truth());
    }
    return truths;
  }

  /// Writes `sample` broken by `breaks`.
  template <class Writer, class Sample, class Breaks>
  void Send(Writer& writer, Sample sample, const Breaks& breaks) {
    breaks(sample);
    writer.Write(sample);
    ++sent_;
  }

  void SendTicksAndTruth(int k, const Stamp& stamp, bool huge) {
    msg::Tick tick = services::ToTick(schedule_, static_cast<std::size_t>(k));
    tick.header.stamp = stamp;
    Send(ticks_, tick, [](msg::Tick& t) { t.control[0] = kNaN; });
    Send(ticks_, tick, [](msg::Tick& t) { t.next_control[1] = kNaN; });
    Send(ticks_, tick, [](msg::Tick& t) { Future(t.header.stamp); });
    Send(ticks_, tick, [](msg::Tick& t) { Past(t.header.stamp); });
    Send(ticks_, tick, [](msg::Tick& t) { t.support_foot = 7; });
    Send(ticks_, tick, [](msg::Tick& t) { t.instant = kFarInstant; });

    msg::GroundTruth truth = services::ToGroundTruth(truths_[static_cast<std::size_t>(k)]);
    truth.header.stamp = stamp;
    Send(truth_, truth, [](msg::GroundTruth& t) { t.head_pose.position.x = kNaN; });
    Send(truth_, truth, [](msg::GroundTruth& t) { t.features.at(0).id = 999; });
    Send(truth_, truth, [](msg::GroundTruth& t) { Future(t.header.stamp); });
    Send(truth_, truth, [](msg::GroundTruth& t) { t.support_foot_heading = kInf; });
    if (huge) Send(truth_, truth, [](msg::GroundTruth& t) { t.features.resize(kHuge); });
  }

  void SendMeasurements(core::CameraIndex c, int k, const Stamp& stamp, bool huge) {
    const std::string& name = scenario_.cameras[c].name;
    const core::StereoIntrinsics camera = core::MakeIntrinsics(scenario_.cameras[c]);
    const core::Truth& seen_truth = truths_[static_cast<std::size_t>(k)];
    const core::ViewDirection ahead{0.0, 0.0};
    msg::StereoMeasurement measurement =
        services::ToMeasurement(name, camera, k, ahead, static_cast<std::uint32_t>(k), seen_truth,
                                core::Observe(seen_truth, camera, ahead, rng_));
    measurement.header.stamp = stamp;
    if (measurement.observations.empty()) {
      msg::FeatureObservation one;
      one.feature_id = scenario_.features.at(0).id;
      one.position_camera.z = 2.0;
      one.pixel_sigma = 0.5;
      measurement.observations.push_back(one);
    }
    auto& to_estimator = measurements_[c];
    Send(to_estimator, measurement,
         [&name](msg::StereoMeasurement& m) { m.camera = name == "wide" ? "tele" : "wide"; });
    Send(to_estimator, measurement, [](msg::StereoMeasurement& m) { m.pan = kNaN; });
    Send(to_estimator, measurement, [](msg::StereoMeasurement& m) { m.pan = 3.0; });
    Send(to_estimator, measurement,
         [](msg::StereoMeasurement& m) { m.observations.at(0).feature_id = 999; });
    Send(to_estimator, measurement,
         [](msg::StereoMeasurement& m) { m.observations.at(0).position_camera.x = kInf; });
    Send(to_estimator, measurement, [](msg::StereoMeasurement& m) { Past(m.header.stamp); });
    if (huge) {
      Send(to_estimator, measurement,
           [](msg::StereoMeasurement& m) { m.observations.resize(kHuge, m.observations.at(0)); });
    }
  }

  void SendCommands(core::CameraIndex c, int k, const Stamp& stamp) {
    const std::string& name = scenario_.cameras[c].name;
    msg::ViewCommand command = services::ToCommand(scenario_, c, k, {0.1, -0.1}, std::nullopt,
                                                   std::nullopt, 0.0, 0.0, 1, 0.0);
    command.header.stamp = stamp;
    auto& to_camera = commands_[c];
    Send(to_camera, command,
         [&name](msg::ViewCommand& m) { m.camera = name == "wide" ? "tele" : "wide"; });
    Send(to_camera, command, [](msg::ViewCommand& m) { m.pan = 3.0; });  // beyond 150 deg
    Send(to_camera, command, [](msg::ViewCommand& m) { m.tilt = -kInf; });
    Send(to_camera, command, [](msg::ViewCommand& m) { m.pan = kNaN; });
    Send(to_camera, command, [](msg::ViewCommand& m) { Future(m.header.stamp); });
    Send(to_camera, command, [](msg::ViewCommand& m) { m.instant = kFarInstant; });
    Send(to_camera, command, [](msg::ViewCommand& m) { m.task = 9; });
  }

  void SendEstimates(transport::Writer<msg::Estimate>& writer, const core::FilterState& state,
                     std::uint8_t filter, const std::optional<core::RobotPrior>& consider, int k,
                     const Stamp& stamp, bool huge) {
    msg::Estimate estimate = services::ToEstimate(state, filter, k, false, consider);
    estimate.header.stamp = stamp;
    Send(writer, estimate, [](msg::Estimate& e) { e.covariance.at(0) = kNaN; });
    Send(writer, estimate, [](msg::Estimate& e) { e.robot[0] = kInf; });
    Send(writer, estimate, [](msg::Estimate& e) { e.dimension = 2999; });
    Send(writer, estimate, [](msg::Estimate& e) { e.features.at(0).id = 999; });
    Send(writer, estimate, [](msg::Estimate& e) { e.filter = 7; });
    Send(writer, estimate, [](msg::Estimate& e) { Future(e.header.stamp); });
    if (huge) {
      Send(writer, estimate, [](msg::Estimate& e) {
        e.dimension = 300;
        e.covariance.assign(300 * 301 / 2, 0.0);  // a whole one, of that dimension
      });
    }
  }

  void SendControlAndStatus() {
    msg::RunControl command;
    command.strategy = "S3";
    command.seed = 999999;
    Send(control_, command, [](msg::RunControl& m) { m.command = 9; });
    Send(control_, command,
         [](msg::RunControl& m) { m.command = msg::RunControl_Constants::ABORT; });
    Send(control_, command, [](msg::RunControl& m) {
      m.command = msg::RunControl_Constants::STOP;
      m.strategy = "S9";
      m.seed = 1;
    });
    msg::ServiceStatus fake;
    Send(status_, fake, [](msg::ServiceStatus& m) {
      m.service = "camera/wide";
      m.state = 77;
    });
    Send(status_, fake, [](msg::ServiceStatus& m) {
      m.service = "intruder";
      m.state = msg::ServiceStatus_Constants::FAILED;
      m.message = "a made-up failure";
    });
  }

  services::RunSettings settings_;
  const core::Scenario& scenario_;
  core::World world_;
  std::vector<core::Instant> schedule_;
  std::vector<core::Truth> truths_;
  const core::Estimator decoupled_, coupled_;
  double rate_hz_;
  std::mt19937_64 rng_{42};
  std::uint64_t sent_ = 0;
  std::unique_ptr<transport::Participant> participant_;
  transport::Writer<msg::Tick> ticks_;
  transport::Writer<msg::GroundTruth> truth_;
  transport::Writer<msg::RunControl> control_;
  transport::Writer<msg::ServiceStatus> status_;
  transport::Writer<msg::Estimate> coupled_estimates_, localization_estimates_, tracker_estimates_;
  std::vector<transport::Writer<msg::StereoMeasurement>> measurements_;
  std::vector<transport::Writer<msg::ViewCommand>> commands_;
};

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

  Rogue rogue(domain, scenario_path, rate_hz);
  bool reported = false;
  const auto period = std::chrono::duration<double>(1.0 / rate_hz);
  const auto started = std::chrono::steady_clock::now();
  for (std::uint64_t round = 0; !g_stop; ++round) {
    const auto now = std::chrono::steady_clock::now();
    if (now - started > std::chrono::duration<double>(duration_s)) break;
    rogue.SendRound(round);
    if (!reported && rogue.ReachesEveryReader()) {
      std::printf("rogue: reaches every reader\n");
      std::fflush(stdout);
      reported = true;
    }
    std::this_thread::sleep_until(now +
                                  std::chrono::duration_cast<std::chrono::nanoseconds>(period));
  }
  std::printf("rogue: wrote %llu bad samples\n", static_cast<unsigned long long>(rogue.sent()));
  return 0;
}
