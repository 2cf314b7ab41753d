// viewplan_transport_demo: proves that two processes talk over the configured DDS vendor.
// With no --role it starts a listener and a talker as two child processes on a fresh
// domain, and reports what the listener received and how long each sample took.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "viewplan/transport/transport.hpp"
#include "viewplan/wire/viewplan_msgs/msg/Tick.hpp"

extern char** environ;

namespace {

namespace transport = viewplan::transport;
using Tick = viewplan::wire::viewplan_msgs::msg::Tick;

constexpr const char* kTopic = "viewplan/demo/tick";
constexpr auto kMatchTimeout = std::chrono::seconds(20);

double SecondsOf(const viewplan::wire::builtin_interfaces::msg::Time& time) {
  return time.sec + time.nanosec * 1e-9;
}

int RunTalker(std::uint32_t domain, int count, double rate_hz) {
  auto participant = transport::CreateDdsParticipant({domain, "demo/talker"});
  auto writer =
      participant->CreateWriter<Tick>(kTopic, transport::QosFor(transport::QosProfile::kLockstep));
  if (!transport::WaitForMatched(writer, 1, kMatchTimeout)) {
    std::cerr << "talker: no listener matched on domain " << domain << " within "
              << kMatchTimeout.count() << " s\n";
    return 1;
  }
  const auto period = std::chrono::duration<double>(1.0 / rate_hz);
  for (int instant = 0; instant < count; ++instant) {
    Tick tick;
    tick.instant = static_cast<std::uint32_t>(instant);
    tick.step = static_cast<std::uint32_t>(instant / 3);
    tick.phase = static_cast<std::uint8_t>(instant % 3);
    tick.last_instant = instant + 1 == count;
    writer.Write(tick);
    std::this_thread::sleep_for(period);
  }
  // Stay until the listener has left, so that no sample is lost with the talker.
  const auto deadline = std::chrono::steady_clock::now() + kMatchTimeout;
  while (writer.Status().matched > 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return 0;
}

int RunListener(std::uint32_t domain, int count) {
  auto participant = transport::CreateDdsParticipant({domain, "demo/listener"});
  std::vector<double> latencies;
  std::uint64_t expected_sequence = 1;
  int out_of_order = 0;
  bool done = false;
  auto reader = participant->CreateReader<Tick>(
      kTopic, transport::QosFor(transport::QosProfile::kLockstep), [&](const Tick& tick) {
        const auto now = transport::detail::WallClockNow();
        latencies.push_back(SecondsOf(now) - SecondsOf(tick.info.send_stamp));
        if (tick.info.sequence_number != expected_sequence) ++out_of_order;
        expected_sequence = tick.info.sequence_number + 1;
        done = tick.last_instant;
      });
  const auto deadline = std::chrono::steady_clock::now() + 2 * kMatchTimeout;
  while (!done && std::chrono::steady_clock::now() < deadline) {
    participant->Dispatch(std::chrono::milliseconds(100));
  }
  std::sort(latencies.begin(), latencies.end());
  const auto percentile = [&](double p) {
    return latencies.empty()
               ? 0.0
               : latencies[static_cast<std::size_t>(p * static_cast<double>(latencies.size() - 1))];
  };
  std::printf("listener (%s, domain %u): received %zu of %d ticks, %d out of sequence\n",
              std::string(transport::DdsVendorName()).c_str(), domain, latencies.size(), count,
              out_of_order);
  std::printf("one-way latency: p50 %.1f us, p90 %.1f us, max %.1f us\n", percentile(0.5) * 1e6,
              percentile(0.9) * 1e6, percentile(1.0) * 1e6);
  return static_cast<int>(latencies.size()) == count && out_of_order == 0 ? 0 : 1;
}

pid_t Spawn(const std::vector<std::string>& arguments) {
  std::vector<char*> argv;
  for (const std::string& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, "/proc/self/exe", nullptr, nullptr, argv.data(), environ) != 0) {
    throw std::runtime_error("cannot start " + arguments.front());
  }
  return pid;
}

int Wait(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"viewplan_transport_demo: two processes exchange ticks over DDS"};
  std::string role = "both";
  // 80..100: clear of the test trees' ids (10..69), and below 102, so that its ports
  // (7400 + 250 * id) stay under Linux's ephemeral range (32768-60999).
  std::uint32_t domain = 80 + static_cast<std::uint32_t>(getpid() % 21);
  int count = 30;
  double rate_hz = 50.0;
  app.add_option("--role", role, "talker, listener, or both (as two child processes)")
      ->check(CLI::IsMember({"talker", "listener", "both"}));
  app.add_option("--domain", domain, "DDS domain id (default: 80-100, derived from the pid)")
      ->check(CLI::Range(0, 232));
  app.add_option("--count", count, "ticks to send")->check(CLI::Range(1, 1000000));
  app.add_option("--rate", rate_hz, "ticks per second")->check(CLI::Range(0.1, 10000.0));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);  // prints the help or the error
    return code == 0 ? 0 : 2;          // a bad argument is a configuration error
  }

  try {
    if (role == "talker") return RunTalker(domain, count, rate_hz);
    if (role == "listener") return RunListener(domain, count);
    std::printf("viewplan transport demo: vendor %s, domain %u, %d ticks at %.0f Hz\n",
                std::string(transport::DdsVendorName()).c_str(), domain, count, rate_hz);
    std::fflush(stdout);  // before the children write to the same stream
    const std::vector<std::string> common = {"--domain", std::to_string(domain),
                                             "--count",  std::to_string(count),
                                             "--rate",   std::to_string(rate_hz)};
    std::vector<std::string> listener = {"viewplan_transport_demo", "--role", "listener"};
    std::vector<std::string> talker = {"viewplan_transport_demo", "--role", "talker"};
    listener.insert(listener.end(), common.begin(), common.end());
    talker.insert(talker.end(), common.begin(), common.end());
    const pid_t listener_pid = Spawn(listener);
    const pid_t talker_pid = Spawn(talker);
    const int talker_status = Wait(talker_pid);
    const int listener_status = Wait(listener_pid);
    if (talker_status != 0 || listener_status != 0) {
      std::fprintf(stderr, "demo failed: talker exit %d, listener exit %d\n", talker_status,
                   listener_status);
      return 1;
    }
    std::printf("demo ok: two processes talked over %s\n",
                std::string(transport::DdsVendorName()).c_str());
    return 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "viewplan_transport_demo: %s\n", error.what());
    return 2;
  }
}
