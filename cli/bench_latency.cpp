#include "bench_latency.hpp"

#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "process.hpp"
#include "supervisor.hpp"
#include "viewplan/core/scenario_yaml.hpp"
#include "viewplan/core/walking.hpp"
#include "viewplan/services/results.hpp"
#include "viewplan/services/setting_options.hpp"
#include "viewplan/transport/transport.hpp"

namespace viewplan::cli {

namespace {

namespace fs = std::filesystem;
namespace services = viewplan::services;

// ---------------------------------------------------------------- the machine

/// "0,1" or "0-1,3" -> CPU numbers; throws std::invalid_argument.
std::vector<int> ParseCpuList(const std::string& text) {
  std::vector<int> cpus;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    const auto dash = item.find('-');
    try {
      const int first = std::stoi(item.substr(0, dash));
      const int last = dash == std::string::npos ? first : std::stoi(item.substr(dash + 1));
      if (first < 0 || last < first || last >= CPU_SETSIZE) throw std::out_of_range(item);
      for (int cpu = first; cpu <= last; ++cpu) cpus.push_back(cpu);
    } catch (const std::logic_error&) {
      throw std::invalid_argument("--cpus wants a list like 0,1 or 0-1, got '" + text + "'");
    }
  }
  if (cpus.empty()) throw std::invalid_argument("--cpus is empty");
  return cpus;
}

/// Pins this process (and so every process it starts) to `cpus`; throws with the reason.
void PinTo(const std::vector<int>& cpus) {
  cpu_set_t set;
  CPU_ZERO(&set);
  for (int cpu : cpus) CPU_SET(cpu, &set);
  if (sched_setaffinity(0, sizeof set, &set) != 0) {
    throw std::runtime_error("cannot pin to CPUs (--cpus): " + std::string(std::strerror(errno)) +
                             " (does this machine have them? see nproc)");
  }
}

/// A process that keeps one CPU busy until it is destroyed (the --load option).
class BusyLoop {
 public:
  explicit BusyLoop(int cpu) {
    pid_ = fork();
    if (pid_ == 0) {
      cpu_set_t set;
      CPU_ZERO(&set);
      CPU_SET(cpu, &set);
      sched_setaffinity(0, sizeof set, &set);
      volatile std::uint64_t spin = 0;
      while (true) spin = spin + 1;
    }
    if (pid_ < 0)
      throw std::runtime_error("cannot start the CPU load: " + std::string(strerror(errno)));
  }
  BusyLoop(const BusyLoop&) = delete;
  BusyLoop& operator=(const BusyLoop&) = delete;
  ~BusyLoop() {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }

 private:
  pid_t pid_ = -1;
};

/// Switches this process (and what it starts) to SCHED_FIFO; what happened, in words.
std::string TryFifo() {
  sched_param param{};
  param.sched_priority = 10;
  if (sched_setscheduler(0, SCHED_FIFO, &param) == 0) return "SCHED_FIFO, priority 10";
  return std::string("SCHED_OTHER: SCHED_FIFO was asked for but is not permitted here (") +
         std::strerror(errno) + ")";
}

// ---------------------------------------------------------------- the numbers

struct Stats {
  std::size_t count = 0;
  double p50 = 0, p90 = 0, p99 = 0, p999 = 0, max = 0;
  double jitter() const { return p99 - p50; }
};

/// Nearest-rank percentiles of `values`.
Stats Describe(std::vector<double> values) {
  Stats stats;
  stats.count = values.size();
  if (values.empty()) return stats;
  std::sort(values.begin(), values.end());
  const auto at = [&values](double q) {
    const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
    return values[std::min(values.size() - 1, rank == 0 ? 0 : rank - 1)];
  };
  stats.p50 = at(0.50);
  stats.p90 = at(0.90);
  stats.p99 = at(0.99);
  stats.p999 = at(0.999);
  stats.max = values.back();
  return stats;
}

double Median(std::vector<double> values) { return values.empty() ? 0.0 : Describe(values).p50; }

struct TimingRow {
  std::string event;
  std::uint32_t instant = 0;
  std::int64_t send_ns = 0, receive_ns = 0;
  std::uint32_t bytes = 0;
  double value = 0;
};

std::vector<TimingRow> ReadTiming(const fs::path& path) {
  std::ifstream file(path);
  if (!file)
    throw std::runtime_error("no timing file " + path.string() + " (did the service run?)");
  std::vector<TimingRow> rows;
  std::string line;
  std::getline(file, line);  // header
  while (std::getline(file, line)) {
    TimingRow row;
    char event[32] = {};
    long long send = 0, receive = 0;
    if (std::sscanf(line.c_str(), "%31[^,],%u,%lld,%lld,%u,%lf", event, &row.instant, &send,
                    &receive, &row.bytes, &row.value) != 6) {
      throw std::runtime_error("malformed line in " + path.string() + ": " + line);
    }
    row.event = event;
    row.send_ns = send;
    row.receive_ns = receive;
    rows.push_back(row);
  }
  return rows;
}

/// One hop: latencies [µs] and payload sizes of the messages that made it.
struct Hop {
  std::string name;
  std::vector<double> latency_us;
  std::vector<double> bytes;
  void Add(const TimingRow& row) {
    latency_us.push_back(static_cast<double>(row.receive_ns - row.send_ns) / 1e3);
    bytes.push_back(row.bytes);
  }
};

std::string Us(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", value);
  return text;
}

std::string Ratio(double value, double baseline) {
  if (baseline <= 0) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.2f×", value / baseline);
  return text;
}

// ---------------------------------------------------------------- the baseline

/// Raw one-way latencies [µs] by payload size, from two viewplan_latency_probe processes.
std::map<std::uint32_t, std::vector<double>> MeasureBaseline(
    const LatencyBenchOptions& options, std::uint32_t domain,
    const std::vector<std::uint32_t>& sizes, const fs::path& out) {
  std::string list;
  for (std::uint32_t size : sizes) list += (list.empty() ? "" : ",") + std::to_string(size);
  const int count =
      std::max(1, static_cast<int>(std::lround(options.settings.rate_hz * options.baseline_s)));
  const std::string probe = (fs::path(options.bin_dir) / "viewplan_latency_probe").string();
  const std::string csv = (out / "baseline.csv").string();
  const std::vector<std::string> common = {"--domain", std::to_string(domain), "--bytes", list,
                                           "--count",  std::to_string(count)};
  std::vector<std::string> receive = {probe, "--role", "receive", "--out", csv};
  receive.insert(receive.end(), common.begin(), common.end());
  std::vector<std::string> send = {probe, "--role", "send", "--rate",
                                   std::to_string(options.settings.rate_hz)};
  send.insert(send.end(), common.begin(), common.end());
  const int receiver = Spawn(receive, false, (out / "logs" / "probe-receive.log").string());
  const int sender = Spawn(send, false, (out / "logs" / "probe-send.log").string());
  if (receiver < 0 || sender < 0) throw std::runtime_error("cannot start " + probe);
  const int send_code = WaitFor(sender);
  const int receive_code = WaitFor(receiver);
  if (send_code != 0 || receive_code != 0) {
    throw std::runtime_error("the raw-DDS baseline failed (see " + (out / "logs").string() +
                             "/probe-*.log)");
  }
  std::map<std::uint32_t, std::vector<double>> latencies;
  std::ifstream file(csv);
  std::string line;
  std::getline(file, line);
  while (std::getline(file, line)) {
    unsigned bytes = 0;
    long long sent = 0, received = 0;
    if (std::sscanf(line.c_str(), "%u,%lld,%lld", &bytes, &sent, &received) == 3) {
      latencies[bytes].push_back(static_cast<double>(received - sent) / 1e3);
    }
  }
  return latencies;
}

}  // namespace

CLI::App* AddBenchLatencyCommand(CLI::App& app, LatencyBenchOptions& options) {
  CLI::App* bench = app.add_subcommand("bench", "benchmarks (docs/benchmarks.md)");
  bench->require_subcommand(1);
  CLI::App* latency = bench->add_subcommand(
      "latency",
      "the whole system in real time on this build's DDS vendor: per-hop and end-to-end "
      "latency and jitter, each hop next to the vendor's raw one-way latency for the same "
      "payload (measured in the same invocation), deadline misses, CPU per process; the "
      "scenario's walk is lengthened to fill --warmup and --duration at --rate");
  services::AddSettingOptions(*latency, options.settings, {"scenario", "strategy", "rate"},
                              /*from_environment=*/false);
  latency->add_option("--duration", options.duration_s, "seconds of the system run")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  latency
      ->add_option("--baseline-duration", options.baseline_s,
                   "seconds of the raw-DDS baseline (at --rate)")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  latency
      ->add_option("--warmup", options.warmup_s,
                   "seconds at the start not counted (DDS discovery settling)")
      ->check(CLI::Range(0.0, 600.0))
      ->capture_default_str();
  latency->add_option("--cpus", options.cpus, "CPUs to pin everything to, as for taskset -c")
      ->capture_default_str();
  latency->add_flag("--load", options.load,
                    "keep the last of --cpus busy with a spinning process during the run");
  latency->add_flag("--fifo", options.fifo,
                    "run the services under SCHED_FIFO (the report says if it was refused)");
  latency
      ->add_option("--domain", options.domain,
                   "DDS domain id (0-232); default: a free one in 70-101")
      ->check(CLI::Range(0, 232));
  latency->add_option("--out", options.out_dir,
                      "output folder (default results/bench-latency-<vendor>)");
  return latency;
}

namespace {

// The run the benchmark measures: the scenario's walk lengthened to --warmup + --duration
// at --rate, real time, every service timing its messages. Throws std::invalid_argument
// for bad options.
SupervisorOptions BenchRun(const LatencyBenchOptions& options, const fs::path& out) {
  SupervisorOptions run;
  run.settings = options.settings;
  core::Scenario scenario = services::LoadScenarioFile(options.settings.scenario_path);
  const double rate_hz = options.settings.rate_hz;
  if (!(rate_hz >= 1.0 && rate_hz <= 10000.0)) {
    std::ostringstream why;
    why << "--rate: " << rate_hz << " is not in [1, 10000] (instants per second)";
    throw std::invalid_argument(why.str());
  }
  const int wanted =
      std::max(2, static_cast<int>(std::lround(rate_hz * (options.warmup_s + options.duration_s))));
  const int per_step = scenario.walk.measurements_per_step;
  scenario.walk.steps = (wanted + 1 + per_step - 1) / per_step;
  fs::create_directories(out / "logs");
  run.settings.scenario_path = (out / "scenario.yaml").string();
  services::WriteFileAtomically(run.settings.scenario_path, core::ScenarioYaml(scenario));
  run.settings.scenario = std::move(scenario);  // what the file reads back as
  run.settings.seed = 1;
  run.settings.mode = services::Mode::kRealtime;
  // The services' path as measured before recordings existed: the recorder's ROS 2
  // subscriptions would add a reader to every ROS 2 topic (docs/benchmarks.md).
  run.settings.record = services::Record::kNone;
  run.settings.timing_dir = (out / "timing").string();
  run.transport = TransportKind::kDds;
  run.out_dir = (out / "run").string();
  run.bin_dir = options.bin_dir;
  std::error_code ignored;
  fs::remove_all(run.settings.timing_dir, ignored);
  return run;
}

// What the services' timing files say, from the first counted instant on.
struct Measured {
  Hop world_camera{"world → camera (truth)", {}, {}};
  Hop camera_estimator{"camera → estimator (measurement)", {}, {}};
  // One estimate hop per receiver: S3's two filters' estimates differ in size by orders
  // of magnitude on a large map (4.8 MB against 3 kB at 256 landmarks).
  std::map<std::string, Hop> estimator_planner;
  Hop planner_assigner{"planner → assigner (bid)", {}, {}};  // S4's
  Hop planner_camera{"planner → camera (command)", {}, {}};  // S4: the assigner's
  std::vector<double> end_to_end_us;
  std::map<std::uint32_t, double> compute_s;  // estimator + planners, per instant
  std::size_t misses = 0, warmup_misses = 0;

  std::vector<Hop*> Hops() {
    std::vector<Hop*> hops = {&world_camera, &camera_estimator};
    for (auto& [receiver, hop] : estimator_planner) hops.push_back(&hop);
    if (!planner_assigner.latency_us.empty()) hops.push_back(&planner_assigner);
    hops.push_back(&planner_camera);
    return hops;
  }
};

Measured ReadTimingDir(const std::string& timing_dir, std::uint32_t first_counted) {
  Measured m;
  std::map<std::uint32_t, std::int64_t> truth_sent;
  std::map<std::uint32_t, std::vector<std::int64_t>> command_received;
  std::size_t cameras = 0;
  for (const auto& entry : fs::directory_iterator(timing_dir)) {
    const std::string name = entry.path().stem().string();
    cameras += name.rfind("camera", 0) == 0 ? 1 : 0;
    for (const TimingRow& row : ReadTiming(entry.path())) {
      if (row.instant < first_counted) {
        if (row.event == "deadline_miss") ++m.warmup_misses;
        continue;
      }
      if (row.event == "truth") {
        m.world_camera.Add(row);
        truth_sent[row.instant] = row.send_ns;
      } else if (row.event == "command") {
        m.planner_camera.Add(row);
        command_received[row.instant].push_back(row.receive_ns);
      } else if (row.event == "measurement") {
        m.camera_estimator.Add(row);
      } else if (row.event == "bid") {
        m.planner_assigner.Add(row);
      } else if (row.event == "estimate") {
        Hop& hop = m.estimator_planner[name];
        hop.name = "estimator → " + name + " (estimate)";
        hop.Add(row);
      } else if (row.event == "deadline_miss") {
        ++m.misses;
      } else if (row.event == "compute" && name.rfind("camera", 0) != 0) {
        m.compute_s[row.instant] += row.value;
      }
    }
  }
  if (!m.planner_assigner.latency_us.empty()) m.planner_camera.name = "assigner → camera (command)";
  // End to end: the world sends instant k; every camera holds its command for k + 1.
  for (const auto& [instant, sent] : truth_sent) {
    const auto commands = command_received.find(instant + 1);
    if (commands == command_received.end() || commands->second.size() != cameras) continue;
    const std::int64_t last = *std::max_element(commands->second.begin(), commands->second.end());
    m.end_to_end_us.push_back(static_cast<double>(last - sent) / 1e3);
  }
  return m;
}

// S4: the late bids per task the run's .json counts ("sl 3, object_100 0"); empty otherwise.
std::string LateBidsOf(const std::string& out_dir) {
  std::string text;
  for (const auto& entry : fs::directory_iterator(fs::path(out_dir) / "runs")) {
    if (entry.path().extension() != ".json") continue;
    std::ifstream file(entry.path());
    const nlohmann::json run = nlohmann::json::parse(file, nullptr, /*allow_exceptions=*/false);
    if (!run.is_object() || !run.contains("late_bids")) continue;
    for (const auto& [task, count] : run.at("late_bids").items()) {
      text += (text.empty() ? "" : ", ") + task + " " + std::to_string(count.get<std::uint64_t>());
    }
  }
  return text;
}

// How the host ran the benchmark, for the report.
struct Conditions {
  std::string vendor, cpus, scheduling;
  std::optional<int> load_cpu;
  int instants = 0, counted = 0, cameras = 0;
  std::uint32_t first_counted = 0;
  std::string late_bids;  ///< S4: the run's late bids per task, as its .json counts them
  double wall_s = 0.0;
};

// The table of hops against their baselines: report.md's rows, and hops.csv.
void HopTable(Measured& m, const std::vector<std::uint32_t>& sizes,
              std::map<std::uint32_t, std::vector<double>>& baseline, std::ostream& report,
              std::ostream& csv) {
  csv << "hop,count,bytes,p50_us,p90_us,p99_us,p99_9_us,max_us,jitter_us,baseline_p50_us,"
         "baseline_p99_us\n";
  report << "| hop | n | bytes | p50 | p90 | p99 | p99.9 | max | jitter (p99−p50) | "
            "baseline p50 | baseline p99 | p50 ratio | p99 ratio |\n"
         << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  const std::vector<Hop*> hops = m.Hops();
  for (std::size_t i = 0; i < hops.size(); ++i) {
    const Stats stats = Describe(hops[i]->latency_us);
    const Stats base = Describe(baseline[sizes[i]]);
    report << "| " << hops[i]->name << " | " << stats.count << " | " << sizes[i] << " | "
           << Us(stats.p50) << " | " << Us(stats.p90) << " | " << Us(stats.p99) << " | "
           << Us(stats.p999) << " | " << Us(stats.max) << " | " << Us(stats.jitter()) << " | "
           << Us(base.p50) << " | " << Us(base.p99) << " | " << Ratio(stats.p50, base.p50) << " | "
           << Ratio(stats.p99, base.p99) << " |\n";
    csv << '"' << hops[i]->name << "\"," << stats.count << ',' << sizes[i] << ',' << stats.p50
        << ',' << stats.p90 << ',' << stats.p99 << ',' << stats.p999 << ',' << stats.max << ','
        << stats.jitter() << ',' << base.p50 << ',' << base.p99 << "\n";
  }
  const Stats e2e = Describe(m.end_to_end_us);
  report << "| **end to end** (truth k sent → every camera's command for k+1 received) | "
         << e2e.count << " | | " << Us(e2e.p50) << " | " << Us(e2e.p90) << " | " << Us(e2e.p99)
         << " | " << Us(e2e.p999) << " | " << Us(e2e.max) << " | " << Us(e2e.jitter())
         << " | | | | |\n\n";
  csv << "\"end to end\"," << e2e.count << ",," << e2e.p50 << ',' << e2e.p90 << ',' << e2e.p99
      << ',' << e2e.p999 << ',' << e2e.max << ',' << e2e.jitter() << ",,\n";
}

// report.md: the conditions, the hop table, deadline misses, compute and CPU use.
std::string Report(const LatencyBenchOptions& options, const Conditions& c, Measured& m,
                   const std::vector<std::uint32_t>& sizes,
                   std::map<std::uint32_t, std::vector<double>>& baseline,
                   const std::map<std::string, double>& cpu_seconds, std::ostream& csv) {
  std::ostringstream report;
  report << "# Latency: " << c.vendor << ", " << core::StrategyName(options.settings.strategy)
         << ", " << options.settings.rate_hz << " Hz, " << c.counted << " instants counted after "
         << c.first_counted << " of warm-up\n\n"
         << "CPUs " << c.cpus
         << (c.load_cpu ? " (busy loop on CPU " + std::to_string(*c.load_cpu) + ")" : "") << ", "
         << c.scheduling << ". Latencies in µs, from a message's send stamp to the "
         << "receiving service's handler (wall clock, one machine). Baseline: the same vendor, "
         << "QoS and payload between two otherwise idle probe processes, "
         << std::lround(options.settings.rate_hz * options.baseline_s)
         << " samples per size, measured "
         << "right after the run.\n\n";
  HopTable(m, sizes, baseline, report, csv);
  std::vector<double> compute_ms;
  for (const auto& [instant, seconds] : m.compute_s) compute_ms.push_back(seconds * 1e3);
  const Stats compute = Describe(compute_ms);
  char line[512];
  std::snprintf(line, sizeof line,
                "Deadline misses: %zu of %d camera measurements (%.2f %%) were made without "
                "their instant's command (period %.1f ms); %zu more in the %u warm-up "
                "instants, not counted.\n\n"
                "Compute per instant (estimator update + planners), ms: p50 %.3f, p99 %.3f, "
                "max %.3f.\n\n",
                m.misses, c.cameras * c.counted,
                100.0 * static_cast<double>(m.misses) / (c.cameras * c.counted),
                1e3 / options.settings.rate_hz, m.warmup_misses, c.first_counted, compute.p50,
                compute.p99, compute.max);
  if (!c.late_bids.empty()) {
    report << "Late bids (a task's bid not in at the assigner's deadline: assigned from its last "
              "bid), over the whole run: "
           << c.late_bids << ".\n\n";
  }
  report << line << "| process | CPU time [s] | CPU use (% of one core, over " << Us(c.wall_s)
         << " s) |\n|---|---|---|\n";
  for (const auto& [name, seconds] : cpu_seconds) {
    std::snprintf(line, sizeof line, "| %s | %.2f | %.1f |\n", name.c_str(), seconds,
                  100.0 * seconds / c.wall_s);
    report << line;
  }
  return report.str();
}

// The benchmark after its options are checked: the run, its hops, the baseline, the report.
int MeasureAndReport(const LatencyBenchOptions& options, const std::vector<int>& cpus,
                     SupervisorOptions& run, const fs::path& out,
                     const std::atomic<bool>& interrupted) {
  Conditions c;
  c.vendor = transport::DdsVendorName();
  c.cpus = options.cpus;
  c.instants = static_cast<int>(core::Schedule(run.settings.scenario.walk).size());
  c.cameras = static_cast<int>(run.settings.scenario.cameras.size());
  PinTo(cpus);
  std::optional<BusyLoop> load;
  if (options.load) {
    load.emplace(cpus.back());  // before SCHED_FIFO: the load stays normal
    c.load_cpu = cpus.back();
  }
  c.scheduling = options.fifo ? TryFifo() : "SCHED_OTHER";
  std::optional<DomainLease> lease;
  if (!options.domain) lease.emplace(LeaseFreeDomain());
  run.settings.domain = options.domain ? *options.domain : lease->domain;
  std::cerr << "viewplan bench latency: " << c.vendor << ", "
            << core::StrategyName(options.settings.strategy) << ", " << c.instants
            << " instants at " << options.settings.rate_hz << " Hz, CPUs " << options.cpus
            << (c.load_cpu ? " with a busy loop on CPU " + std::to_string(*c.load_cpu) : "") << ", "
            << c.scheduling << ", DDS domain " << run.settings.domain << "\n";
  const auto started = std::chrono::steady_clock::now();
  const RunOutcome outcome = SuperviseRun(run, interrupted);
  c.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (outcome.exit_code != 0) throw std::runtime_error("the run FAILED: " + outcome.message);

  // The first instants are not counted: while DDS discovery settles, samples written
  // before a reader matched arrive late, as history.
  c.first_counted = static_cast<std::uint32_t>(
      std::min<long>(c.instants - 1, std::lround(options.settings.rate_hz * options.warmup_s)));
  c.counted = c.instants - static_cast<int>(c.first_counted);
  Measured m = ReadTimingDir(run.settings.timing_dir, c.first_counted);
  c.late_bids = LateBidsOf(run.out_dir);
  // The baseline, with each hop's median payload.
  std::vector<std::uint32_t> sizes;
  for (const Hop* hop : m.Hops()) sizes.push_back(static_cast<std::uint32_t>(Median(hop->bytes)));
  std::map<std::uint32_t, std::vector<double>> baseline =
      MeasureBaseline(options, run.settings.domain, sizes, out);
  std::ostringstream csv;
  const std::string report = Report(options, c, m, sizes, baseline, outcome.cpu_seconds, csv);
  services::WriteFileAtomically((out / "report.md").string(), report);
  services::WriteFileAtomically((out / "hops.csv").string(), csv.str());
  std::cout << report << "\nreport: " << fs::absolute(out / "report.md").string() << "\n";
  return 0;
}

}  // namespace

int BenchLatency(const LatencyBenchOptions& options, const std::atomic<bool>& interrupted) {
  const fs::path out =
      options.out_dir.empty()
          ? fs::path("results") / ("bench-latency-" + std::string(transport::DdsVendorName()))
          : fs::path(options.out_dir);
  SupervisorOptions run;
  std::vector<int> cpus;
  try {
    cpus = ParseCpuList(options.cpus);
    run = BenchRun(options, out);
  } catch (const std::invalid_argument& error) {
    std::cerr << "viewplan bench latency: " << error.what() << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "viewplan bench latency: " << error.what() << "\n";
    return 1;
  }
  try {
    return MeasureAndReport(options, cpus, run, out, interrupted);
  } catch (const std::exception& error) {
    std::cerr << "viewplan bench latency: " << error.what() << "\n";
    return 1;
  }
}

}  // namespace viewplan::cli
