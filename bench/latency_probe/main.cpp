// viewplan_latency_probe: the raw-DDS baseline of `viewplan bench latency`. One process
// sends, another receives, through the same transport layer, QoS (the lockstep topics':
// reliable, transient-local, depth 256) and Dispatch() loop as the services, with nothing
// else running: what one hop costs on this vendor, for each payload size asked for.
//
//   viewplan_latency_probe --role receive --domain D --bytes 2136,552 --count N --out FILE
//   viewplan_latency_probe --role send    --domain D --bytes 2136,552 --count N --rate 100
//
// Each period the sender writes one sample of each size, spread evenly over the period
// (as the hops of an instant are). The receiver writes FILE as CSV (bytes,send_ns,
// receive_ns, one row a sample) once it has count samples of each size, or when nothing
// came for --idle seconds, and exits 0 if it got them all.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>
#include <vector>

#include "viewplan/services/cli_parse.hpp"
#include "viewplan/services/results.hpp"
#include "viewplan/services/timing_log.hpp"
#include "viewplan/services/topics.hpp"
#include "viewplan/transport/cdr_size.hpp"
#include "viewplan/transport/transport.hpp"
#include "viewplan/wire/sensor_msgs/msg/CompressedImage.hpp"

namespace {

namespace transport = viewplan::transport;
namespace services = viewplan::services;
using Sample = viewplan::wire::sensor_msgs::msg::CompressedImage;
using Clock = std::chrono::steady_clock;

constexpr const char* kTopic = "rt/viewplan/bench/probe";

/// A sample whose CDR size is `bytes` (or the smallest possible, if that is less).
Sample SampleOfSize(std::size_t bytes) {
  Sample sample;
  sample.format = "probe";
  const std::size_t empty = transport::CdrSize(sample);
  sample.data.assign(bytes > empty ? bytes - empty : 0, 0x5a);
  return sample;
}

int Send(transport::Participant& participant, const std::vector<std::size_t>& sizes, int count,
         double rate_hz) {
  auto writer = participant.CreateWriter<Sample>(kTopic, services::topics::LockstepQos());
  if (!transport::WaitForMatched(writer, 1, std::chrono::seconds(20))) {
    std::cerr << "viewplan_latency_probe: no receiver matched " << kTopic << " within 20 s\n";
    return 1;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // let the match settle
  std::vector<Sample> samples;
  for (std::size_t bytes : sizes) samples.push_back(SampleOfSize(bytes));
  const auto period = std::chrono::duration<double>(1.0 / rate_hz);
  const auto start = Clock::now();
  for (int i = 0; i < count; ++i) {
    for (std::size_t j = 0; j < samples.size(); ++j) {
      const auto due =
          start + std::chrono::duration_cast<Clock::duration>(
                      period * (i + static_cast<double>(j) / static_cast<double>(samples.size())));
      std::this_thread::sleep_until(due);
      samples[j].header.stamp = transport::detail::WallClockNow();
      writer.WriteAsIs(samples[j]);
    }
  }
  // Stay until the receiver has everything (reliable delivery needs the writer alive).
  const auto deadline = Clock::now() + std::chrono::seconds(10);
  while (writer.Status().matched > 0 && Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return 0;
}

int Receive(transport::Participant& participant, const std::vector<std::size_t>& sizes, int count,
            double idle_s, const std::string& out) {
  struct Row {
    std::uint32_t bytes;
    std::int64_t send_ns, receive_ns;
  };
  std::vector<Row> rows;
  rows.reserve(sizes.size() * static_cast<std::size_t>(count));
  auto reader = participant.CreateReader<Sample>(
      kTopic, services::topics::LockstepQos(), [&rows](const Sample& sample) {
        const std::int64_t now = services::WallClockNanoseconds();
        if (rows.size() < rows.capacity()) {
          rows.push_back({static_cast<std::uint32_t>(transport::CdrSize(sample)),
                          services::Nanoseconds(sample.header.stamp), now});
        }
      });
  const std::size_t wanted = rows.capacity();
  auto last = Clock::now();
  std::size_t seen = 0;
  while (rows.size() < wanted) {
    participant.Dispatch(std::chrono::milliseconds(50));
    if (rows.size() != seen) {
      seen = rows.size();
      last = Clock::now();
    } else if (seen > 0 && Clock::now() - last > std::chrono::duration<double>(idle_s)) {
      break;
    } else if (seen == 0 && Clock::now() - last > std::chrono::seconds(30)) {
      break;
    }
  }
  std::string text = "bytes,send_ns,receive_ns\n";
  char line[96];
  for (const Row& row : rows) {
    std::snprintf(line, sizeof line, "%u,%lld,%lld\n", row.bytes,
                  static_cast<long long>(row.send_ns), static_cast<long long>(row.receive_ns));
    text += line;
  }
  services::WriteFileAtomically(out, text);
  if (rows.size() < wanted) {
    std::cerr << "viewplan_latency_probe: received " << rows.size() << " of " << wanted
              << " samples\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "viewplan_latency_probe: raw one-way DDS latency (the baseline of "
      "`viewplan bench latency`)"};
  std::string role, out;
  std::uint32_t domain = 0;
  std::vector<std::size_t> sizes;
  int count = 1000;
  double rate_hz = 100.0, idle_s = 5.0;
  app.add_option("--role", role, "send or receive")
      ->required()
      ->check(CLI::IsMember({"send", "receive"}));
  app.add_option("--domain", domain, "DDS domain id")->required()->check(CLI::Range(0, 232));
  app.add_option("--bytes", sizes, "payload sizes (CDR bytes), comma-separated")
      ->required()
      ->delimiter(',')
      ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 24));
  app.add_option("--count", count, "samples of each size")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  app.add_option("--rate", rate_hz, "periods per second (sender)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--idle", idle_s, "receiver: give up after this long without a sample [s]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--out", out, "receiver: CSV file to write");
  VIEWPLAN_CLI_PARSE(app, argc, argv);
  if (role == "receive" && out.empty()) {
    std::cerr << "viewplan_latency_probe: --role receive needs --out FILE\n";
    return 2;
  }
  try {
    auto participant = transport::CreateDdsParticipant({domain, "latency_probe/" + role});
    return role == "send" ? Send(*participant, sizes, count, rate_hz)
                          : Receive(*participant, sizes, count, idle_s, out);
  } catch (const std::exception& error) {
    std::cerr << "viewplan_latency_probe: " << error.what() << "\n";
    return 1;
  }
}
