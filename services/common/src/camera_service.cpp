#include <chrono>
#include <limits>
#include <string>

#include "viewplan/services/services.hpp"
#include "viewplan/services/topics.hpp"

namespace viewplan::services {

namespace {

const core::StereoCameraConfig& ConfigOf(const core::Scenario& scenario, core::CameraRole role) {
  return role == core::CameraRole::kWide ? scenario.wide : scenario.tele;
}

// Real time, before any command has come: the camera looks straight ahead.
constexpr std::uint32_t kNoCommand = std::numeric_limits<std::uint32_t>::max();

}  // namespace

CameraService::CameraService(transport::Participant& participant, const RunSettings& settings,
                             core::CameraRole role)
    : settings_(settings),
      role_(role),
      intrinsics_(core::MakeIntrinsics(ConfigOf(settings.scenario, role))),
      rng_(core::StreamSeed(settings.seed, role == core::CameraRole::kWide
                                               ? core::kWideCameraStream
                                               : core::kTeleCameraStream)),
      instants_(static_cast<int>(core::Schedule(settings.scenario.walk).size())),
      // The command reader comes first, so that a dispatch round handles the commands that
      // have arrived before the truth they are for.
      command_reader_(participant.CreateReader<msg::ViewCommand>(
          topics::CameraCommand(role), topics::LockstepQos(),
          [this](const msg::ViewCommand& command) { OnCommand(command); })),
      measurement_writer_(participant.CreateWriter<msg::StereoMeasurement>(
          topics::CameraMeasurement(role), topics::LockstepQos())),
      truth_reader_(participant.CreateReader<msg::GroundTruth>(
          topics::kTruth, topics::LockstepQos(),
          [this](const msg::GroundTruth& truth) { OnTruth(truth); })) {}

void CameraService::OnCommand(const msg::ViewCommand& command) {
  if (command.instant >= static_cast<std::uint32_t>(instants_) ||
      command.camera != topics::CameraName(role_)) {
    ++rejected_;
    return;
  }
  if (!latest_command_ || command.instant >= latest_command_->instant) latest_command_ = command;
  commands_[command.instant] = command;
  MeasurePending();
}

void CameraService::OnTruth(const msg::GroundTruth& truth) {
  try {
    pending_truth_[truth.instant] = FromGroundTruth(truth);
  } catch (const std::invalid_argument&) {
    ++rejected_;
    return;
  }
  MeasurePending();
}

void CameraService::MeasurePending() {
  // Instants in order: the noise stream is drawn in the same order in every run.
  while (!pending_truth_.empty()) {
    const auto [instant, truth] = *pending_truth_.begin();
    if (static_cast<int>(instant) != last_instant_ + 1) return;
    core::ViewDirection direction;
    std::uint32_t command_instant = kNoCommand;
    if (settings_.mode == Mode::kLockstep) {
      const auto command = commands_.find(instant);
      if (command == commands_.end()) return;  // wait for it
      direction = DirectionOf(command->second);
      command_instant = instant;
    } else if (latest_command_) {
      // Real time: the newest direction that has come; an older one is a deadline miss.
      direction = DirectionOf(*latest_command_);
      command_instant = latest_command_->instant;
    }
    if (command_instant != instant) ++deadline_misses_;
    const auto started = std::chrono::steady_clock::now();
    const std::vector<core::Observation> seen = core::Observe(truth, intrinsics_, direction, rng_);
    msg::StereoMeasurement measurement = ToMeasurement(
        role_, intrinsics_, static_cast<int>(instant), direction, command_instant, truth, seen);
    measurement.header.stamp = InstantStamp(static_cast<int>(instant), settings_.rate_hz);
    measurement.compute_time =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    measurement_writer_.Write(measurement);
    last_instant_ = static_cast<int>(instant);
    pending_truth_.erase(pending_truth_.begin());
    commands_.erase(commands_.begin(), commands_.upper_bound(instant));
  }
}

bool CameraService::Finished() const { return last_instant_ + 1 == instants_; }

std::optional<std::string> CameraService::WaitingFor() const {
  if (Finished()) return std::nullopt;
  const auto next = static_cast<std::uint32_t>(last_instant_ + 1);
  if (pending_truth_.count(next) == 0) {
    return std::string(topics::kTruth) + " of instant " + std::to_string(next) + " (from world)";
  }
  return topics::CameraCommand(role_) + " for instant " + std::to_string(next) +
         " (from its planner)";
}

}  // namespace viewplan::services
