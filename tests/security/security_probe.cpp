// A participant that tries to take part in a secure run from outside (security.sh): with
// whatever DDS Security identity its environment gives it (none, or one from the
// profile), it listens to the truth and tries to command the wide camera until SIGTERM or
// SIGINT (or --seconds), and says what it got:
//
//   security_probe --domain D [--seconds S]
//   -> "received N truth samples; matched W truth writers; command writer: matched M readers"
//   -> "truth reader: refused (<why>); command writer: refused (<why>)"
#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <optional>
#include <string>

#include "viewplan/services/topics.hpp"
#include "viewplan/services/wire_convert.hpp"
#include "viewplan/transport/transport.hpp"

namespace {

namespace core = viewplan::core;
namespace services = viewplan::services;
namespace topics = viewplan::services::topics;
namespace transport = viewplan::transport;
namespace msg = viewplan::wire::viewplan_msgs::msg;

std::atomic<bool> g_stop{false};
extern "C" void OnSignal(int) { g_stop = true; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"viewplan's security probe: what an outside participant can read and write"};
  std::uint32_t domain = 0;
  double seconds = 60.0;
  app.add_option("--domain", domain, "DDS domain id of the run")->required();
  app.add_option("--seconds", seconds, "the most it listens and writes (SIGTERM ends it sooner)")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGTERM, OnSignal);
  std::signal(SIGINT, OnSignal);

  std::unique_ptr<transport::Participant> participant;
  try {
    participant = transport::CreateDdsParticipant({domain, "probe"});
  } catch (const std::exception& error) {
    std::printf("no participant (%s)\n", error.what());
    return 0;
  }
  std::size_t truths = 0;
  std::optional<transport::Reader<msg::GroundTruth>> reader;
  std::string no_reader;
  try {
    reader.emplace(participant->CreateReader<msg::GroundTruth>(
        topics::kTruth, topics::LockstepQos(), [&truths](const msg::GroundTruth&) { ++truths; }));
  } catch (const std::exception& error) {
    no_reader = error.what();
  }
  std::optional<transport::Writer<msg::ViewCommand>> writer;
  std::string refused;
  try {
    writer.emplace(participant->CreateWriter<msg::ViewCommand>(topics::CameraCommand("wide"),
                                                               topics::LockstepQos()));
  } catch (const std::exception& error) {
    refused = error.what();
  }
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  std::uint32_t instant = 0;
  while (!g_stop && std::chrono::steady_clock::now() < end) {
    participant->Dispatch(std::chrono::milliseconds(50));
    if (writer) {
      // Well-formed commands, straight up: a camera that took one would say so.
      msg::ViewCommand command =
          services::ToCommand(core::Scenario{}, core::kWideCamera, 1 + instant++ % 50, {0.0, 0.5},
                              std::nullopt, std::nullopt, 0.0, 0.0, 1, 0.0);
      command.header.stamp = transport::detail::WallClockNow();
      writer->Write(command);
    }
  }
  if (reader) {
    std::printf("received %zu truth samples; matched %d truth writers; ", truths,
                reader->Status().matched);
  } else {
    std::printf("truth reader: refused (%s); ", no_reader.c_str());
  }
  if (writer) {
    std::printf("command writer: matched %d readers\n", writer->Status().matched);
  } else {
    std::printf("command writer: refused (%s)\n", refused.c_str());
  }
  return 0;
}
