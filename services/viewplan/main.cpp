// viewplan: the main job.
//
//   viewplan run      one strategy, one seed: every service as its own process over DDS
//                     (or as threads in this process with --transport inproc)
//   viewplan compare  S1, S2 and S3 over many seeds, with a progress display
//   viewplan sweep    compares over the cross product of scenario values (sweep.hpp)
//   viewplan bench latency
//                     the system in real time: per-hop latency and jitter against a raw
//                     DDS baseline, deadline misses, CPU per process (bench_latency.hpp)
//
// Both write a results folder (services/runtime/include/viewplan/services/results.hpp).
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_latency.hpp"
#include "bin_dirs.hpp"
#include "process.hpp"
#include "supervisor.hpp"
#include "sweep.hpp"
#include "viewplan/core/scenario_yaml.hpp"
#include "viewplan/services/cli_parse.hpp"
#include "viewplan/services/results.hpp"
#include "viewplan/services/ros_outputs.hpp"
#include "viewplan/services/topics.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
namespace services = viewplan::services;
namespace core = viewplan::core;
using viewplan::cli::SelfDirectory;
using viewplan::cli::Spawn;
using viewplan::cli::WaitFor;

std::atomic<bool> g_interrupted{false};
extern "C" void OnSignal(int) { g_interrupted = true; }

int MakeFigures(const std::string& out_dir) {
  return viewplan::cli::RunFiguresScript("viewplan_figures.py", out_dir);
}

struct CommonOptions {
  std::string scenario = VIEWPLAN_SOURCE_DIR "/scenarios/paper_dynamic.yaml";
  std::string mode = "lockstep";
  std::string transport = "dds";
  double rate_hz = 100.0;
  double timeout_s = 10.0;
  std::string ros_namespace = "/viewplan";
  bool external_commands = false;
  int ros_subscribers = 0;
  std::string out_dir;
  bool no_figures = false;
  bool external_services = false;
  double start_timeout_s = 30.0;
  std::string security_dir;
  int restarts = 0;
  double restart_delay_s = 0.5;
};

void AddCommon(CLI::App& app, CommonOptions& options) {
  app.add_option("--scenario", options.scenario, "scenario YAML file")->capture_default_str();
  app.add_option("--mode", options.mode, "lockstep (deterministic) or realtime")
      ->check(CLI::IsMember({"lockstep", "realtime"}))
      ->capture_default_str();
  app.add_option("--transport", options.transport,
                 "dds: every service its own process; inproc: threads in this process")
      ->check(CLI::IsMember({"dds", "inproc"}))
      ->capture_default_str();
  app.add_option("--rate", options.rate_hz, "real-time mode: instants per second")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--timeout", options.timeout_s,
                 "lockstep: seconds a service waits for an expected message")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--ros-namespace", options.ros_namespace,
                 "namespace of the ROS 2 topics (rt/<namespace>/...), see docs/ros2.md")
      ->capture_default_str();
  app.add_flag("--no-figures", options.no_figures, "skip the PNG figures");
  app.add_option("--security", options.security_dir,
                 "DDS Security: every process authenticated, its topics access-controlled and "
                 "encrypted, with the profile in DIR (made by deploy/security/make-security.sh; "
                 "docs/reliability.md)");
}

/// Creates the results folder and checks that files can be made in it, before anything
/// runs (a folder that cannot be written was found only by the recorder, after the
/// services had started). Says why not, or nothing.
std::optional<std::string> CannotWriteInto(const std::string& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) return "cannot create the results folder " + dir + ": " + error.message();
  const fs::path probe = fs::path(dir) / ".viewplan-write-test";
  if (std::FILE* file = std::fopen(probe.c_str(), "w")) {
    std::fclose(file);
    fs::remove(probe, error);
    return std::nullopt;
  }
  return "cannot write into the results folder " + dir + ": " + std::strerror(errno);
}

/// Every identity of the run must be in the DDS Security profile in `dir`.
void CheckSecurityProfile(const std::string& dir, core::Strategy strategy) {
  services::SecurityEnvironment(dir, "supervisor");
  for (const services::ServiceSpec& spec : services::ServicesOf(strategy)) {
    services::SecurityEnvironment(dir, services::SecurityIdentity(spec.name));
  }
}

/// The supervisor's options for `viewplan run`, checked before anything runs. Throws for
/// a usage error (a bad scenario, option or combination), which ends the run with 2.
services::SupervisorOptions RunOptionsFrom(const CommonOptions& common, const std::string& strategy,
                                           std::uint64_t seed, std::optional<std::uint32_t> domain,
                                           const std::vector<std::string>& bin_dir_for,
                                           bool quiet) {
  services::SupervisorOptions options;
  options.settings.scenario_path = common.scenario;
  options.settings.scenario = services::LoadScenarioFile(common.scenario);
  options.settings.strategy = services::ParseStrategy(strategy);
  options.settings.seed = seed;
  options.settings.mode = services::ParseMode(common.mode);
  options.settings.rate_hz = common.rate_hz;
  options.settings.timeout =
      std::chrono::milliseconds(static_cast<long>(common.timeout_s * 1000.0));
  services::ros::CheckNamespace(common.ros_namespace);
  options.settings.accept_external_commands = common.external_commands;
  options.settings.ros_subscribers = common.ros_subscribers;
  options.settings.ros_namespace = common.ros_namespace;
  options.bin_dir_for = viewplan::cli::BinDirsFor(options.settings.strategy, bin_dir_for);
  options.transport = common.transport == "inproc" ? services::TransportKind::kInProcess
                                                   : services::TransportKind::kDds;
  const bool dds = options.transport == services::TransportKind::kDds;
  if (!bin_dir_for.empty() && (!dds || common.external_services)) {
    throw std::invalid_argument(
        "--bin-dir-for is for runs that start their services as processes (--transport dds, "
        "without --external-services)");
  }
  if (!common.security_dir.empty()) {
    if (!dds) throw std::invalid_argument("--security is for DDS runs (--transport dds)");
    CheckSecurityProfile(common.security_dir, options.settings.strategy);
    options.security_dir = fs::absolute(common.security_dir).string();
  }
  options.out_dir = common.out_dir.empty() ? "results/" + options.settings.scenario.name + "-" +
                                                 strategy + "-seed" + std::to_string(seed)
                                           : common.out_dir;
  options.bin_dir = SelfDirectory();
  options.progress = !quiet && isatty(STDERR_FILENO);
  options.launch_services = !common.external_services;
  options.restarts = common.restarts;
  options.restart_delay =
      std::chrono::milliseconds(static_cast<long>(common.restart_delay_s * 1000.0));
  if (common.restarts > 0 && options.settings.mode != services::Mode::kRealtime) {
    throw std::invalid_argument(
        "--restarts is for real-time runs (--mode realtime): in lockstep every message is "
        "needed, so a death ends the run");
  }
  options.start_timeout =
      std::chrono::milliseconds(static_cast<long>(common.start_timeout_s * 1000.0));
  if (common.external_services && (!domain || !dds)) {
    throw std::invalid_argument(
        "--external-services needs --domain (the services' domain) and --transport dds");
  }
  if (const auto why_not = CannotWriteInto(options.out_dir)) throw std::invalid_argument(*why_not);
  return options;
}

int Run(const CommonOptions& common, const std::string& strategy, std::uint64_t seed,
        std::optional<std::uint32_t> domain, const std::vector<std::string>& bin_dir_for,
        bool no_report, bool quiet) {
  services::SupervisorOptions options;
  try {
    options = RunOptionsFrom(common, strategy, seed, domain, bin_dir_for, quiet);
  } catch (const std::exception& error) {
    std::cerr << "viewplan run: " << error.what() << "\n";
    return 2;
  }
  std::optional<services::DomainLease> lease;
  if (domain) {
    options.domain = *domain;
  } else if (options.transport == services::TransportKind::kDds) {
    try {
      lease.emplace(services::LeaseFreeDomain());
    } catch (const std::exception& error) {
      std::cerr << "viewplan run: " << error.what() << "\n";
      return 1;
    }
    options.domain = lease->domain;
  }
  if (!quiet) {
    std::cerr << "viewplan run: " << options.settings.scenario.name << ", " << strategy << ", seed "
              << seed << ", " << common.mode << ", "
              << (options.transport == services::TransportKind::kDds
                      ? "DDS domain " + std::to_string(options.domain)
                      : std::string("in-process"))
              << "\n";
  }
  services::RunOutcome outcome;
  try {
    outcome = services::SuperviseRun(options, g_interrupted);
  } catch (const std::exception& error) {  // e.g. its own participant (a bad DDS profile)
    outcome = {1, error.what(), {}};
  }
  if (outcome.exit_code != 0) {
    std::cerr << "viewplan run: FAILED: " << outcome.message << "\n";
    return outcome.exit_code;
  }
  // Always said when something was rejected or had to be killed, even with --quiet.
  if (!quiet || outcome.message.find(";") != std::string::npos) {
    std::cerr << "viewplan run: " << outcome.message << "\n";
  }
  if (no_report) return 0;
  try {
    const std::string table = services::WriteSummary(options.out_dir);
    if (!quiet) std::cout << table;
  } catch (const std::exception& error) {
    std::cerr << "viewplan run: " << error.what() << "\n";
    return 1;
  }
  if (!common.no_figures && MakeFigures(options.out_dir) != 0) return 1;
  std::cout << "results: " << fs::absolute(options.out_dir).string() << "\n";
  return 0;
}

int Compare(const CommonOptions& common, const std::vector<std::string>& strategies, int seeds,
            std::uint64_t first_seed, int jobs) {
  core::Scenario scenario;
  try {
    scenario = services::LoadScenarioFile(common.scenario);
  } catch (const std::exception& error) {
    std::cerr << "viewplan compare: " << error.what() << "\n";
    return 2;
  }
  const std::string out_dir =
      common.out_dir.empty() ? "results/" + scenario.name + "-compare" : common.out_dir;
  if (const auto why_not = CannotWriteInto(out_dir)) {
    std::cerr << "viewplan compare: " << *why_not << "\n";
    return 2;
  }
  std::error_code ignored;
  fs::remove_all(fs::path(out_dir) / "runs", ignored);
  struct Job {
    std::string strategy;
    std::uint64_t seed;
  };
  std::vector<Job> queue;
  for (int i = 0; i < seeds; ++i) {
    for (const std::string& strategy : strategies) {
      queue.push_back({strategy, first_seed + static_cast<std::uint64_t>(i)});
    }
  }
  char timeout[32], rate[32];
  std::snprintf(timeout, sizeof timeout, "%g", common.timeout_s);
  std::snprintf(rate, sizeof rate, "%g", common.rate_hz);
  std::map<int, Job> running;
  std::size_t next = 0, done = 0;
  std::vector<std::string> failures;
  const bool tty = isatty(STDERR_FILENO);
  while (done < queue.size()) {
    while (!g_interrupted && running.size() < static_cast<std::size_t>(jobs) &&
           next < queue.size()) {
      const Job& job = queue[next++];
      const int pid = Spawn({(fs::path(SelfDirectory()) / "viewplan").string(),
                             "run",
                             "--scenario",
                             common.scenario,
                             "--strategy",
                             job.strategy,
                             "--seed",
                             std::to_string(job.seed),
                             "--mode",
                             common.mode,
                             "--transport",
                             common.transport,
                             "--rate",
                             rate,
                             "--timeout",
                             timeout,
                             "--ros-namespace",
                             common.ros_namespace,
                             "--out",
                             out_dir,
                             "--no-report",
                             "--quiet",
                             "--security",
                             common.security_dir},
                            true);
      if (pid < 0) {
        failures.push_back(job.strategy + " seed " + std::to_string(job.seed) + ": cannot start");
        ++done;
        continue;
      }
      running[pid] = job;
    }
    if (running.empty()) break;
    int status = 0;
    const int pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    const auto found = running.find(pid);
    if (found == running.end()) continue;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      failures.push_back(found->second.strategy + " seed " + std::to_string(found->second.seed) +
                         " failed (see " + out_dir + "/logs/)");
    }
    running.erase(found);
    ++done;
    std::fprintf(stderr,
                 tty ? "\rviewplan compare: %zu/%zu runs done, %zu failed"
                     : "viewplan compare: %zu/%zu runs done, %zu failed\n",
                 done, queue.size(), failures.size());
  }
  if (tty) std::fprintf(stderr, "\n");
  if (g_interrupted) {
    for (const auto& [pid, job] : running) kill(pid, SIGTERM);
    for (const auto& [pid, job] : running) WaitFor(pid);
    std::cerr << "viewplan compare: interrupted; no summary written\n";
    return 130;
  }
  if (!failures.empty()) {
    for (const std::string& failure : failures)
      std::cerr << "viewplan compare: " << failure << "\n";
    std::cerr << "viewplan compare: " << failures.size() << " of " << queue.size()
              << " runs failed; no summary written\n";
    return 1;
  }
  try {
    std::cout << services::WriteSummary(out_dir);
  } catch (const std::exception& error) {
    std::cerr << "viewplan compare: " << error.what() << "\n";
    return 1;
  }
  if (!common.no_figures && MakeFigures(out_dir) != 0) return 1;
  std::cout << "results: " << fs::absolute(out_dir).string() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "viewplan: multi-camera view direction planning for a walking robot.\n"
      "With no subcommand: `viewplan run` (the paper's dynamic scenario, S3, lockstep, over DDS)."};
  app.require_subcommand(0, 1);

  CommonOptions run_common;
  std::string strategy = "S3";
  std::uint64_t seed = 1;
  std::optional<std::uint32_t> domain;
  std::vector<std::string> bin_dir_for;
  bool no_report = false, quiet = false;
  CLI::App* run =
      app.add_subcommand("run", "run one strategy on one seed, every service a process");
  AddCommon(*run, run_common);
  run->add_option("--strategy", strategy, "S1, S2 or S3")
      ->check(CLI::IsMember({"S1", "S2", "S3"}))
      ->capture_default_str();
  run->add_option("--seed", seed, "run seed")
      ->check(services::NotNegative())
      ->capture_default_str();
  run->add_option("--domain", domain,
                  "DDS domain id (0-232); default: a free one in 70-101, held while running")
      ->check(CLI::Range(0, 232));
  run->add_option("--out", run_common.out_dir,
                  "results folder (default results/<scenario>-<strategy>-seed<N>)");
  run->add_option("--bin-dir-for", bin_dir_for,
                  "SERVICE=DIR: take that service's executable from DIR (mixed-vendor runs); "
                  "SERVICE is a service of the run (camera/wide) or a kind (camera: all of them)");
  run->add_flag("--external-commands", run_common.external_commands,
                "cameras take pan/tilt from ROS 2 (rt/<ns>/camera/<name>/external_command, "
                "sensor_msgs/JointState) once one has come; see docs/ros2.md");
  run->add_option("--ros-subscribers", run_common.ros_subscribers,
                  "start only when every ROS 2 topic has this many subscribers (a viewer, a "
                  "recorder), so they see the whole run")
      ->check(CLI::Range(0, 1000));
  run->add_flag("--external-services", run_common.external_services,
                "start no service: supervise the ones started elsewhere on --domain (one "
                "container each: deploy/docker-compose.yml, docs/deploy.md)");
  run->add_option("--start-timeout", run_common.start_timeout_s,
                  "seconds to wait for every service to report READY")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  run->add_option("--restarts", run_common.restarts,
                  "real time: start a camera, planner or estimator that dies up to N times "
                  "again; it joins at the present instant, and the run's results count what "
                  "it missed (docs/reliability.md)")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  run->add_option("--restart-delay", run_common.restart_delay_s,
                  "seconds a dead service stays down before it is started again")
      ->check(CLI::Range(0.0, 3600.0))
      ->capture_default_str();
  run->add_flag("--no-report", no_report, "write only the run's files (used by compare)");
  run->add_flag("--quiet", quiet, "no progress or table");

  CommonOptions compare_common;
  int seeds = 20;
  std::uint64_t first_seed = 1;
  int jobs = 2;
  std::vector<std::string> strategies = {"S1", "S2", "S3"};
  CLI::App* compare = app.add_subcommand("compare", "run S1, S2 and S3 over many seeds");
  AddCommon(*compare, compare_common);
  compare->add_option("--seeds", seeds, "seeds per strategy")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  compare->add_option("--first-seed", first_seed, "first seed")
      ->check(services::NotNegative())
      ->capture_default_str();
  compare->add_option("--jobs", jobs, "runs at a time")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  compare->add_option("--strategies", strategies, "strategies to run")
      ->delimiter(',')
      ->check(CLI::IsMember({"S1", "S2", "S3"}))
      ->capture_default_str();
  compare->add_option("--out", compare_common.out_dir,
                      "results folder (default results/<scenario>-compare)");

  viewplan::cli::SweepOptions sweep_options;
  CLI::App* sweep = viewplan::cli::AddSweepCommand(app, sweep_options);

  viewplan::cli::LatencyBenchOptions bench_options;
  CLI::App* latency = viewplan::cli::AddBenchLatencyCommand(app, bench_options);

  VIEWPLAN_CLI_PARSE(app, argc, argv);
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  if (*latency) {
    bench_options.bin_dir = SelfDirectory();
    return viewplan::cli::BenchLatency(bench_options, g_interrupted);
  }
  if (*compare) return Compare(compare_common, strategies, seeds, first_seed, jobs);
  if (*sweep) return viewplan::cli::Sweep(sweep_options, g_interrupted);
  return Run(run_common, strategy, seed, domain, bin_dir_for, no_report, quiet);
}
