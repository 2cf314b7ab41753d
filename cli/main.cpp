// viewplan: the main job.
//
//   viewplan run      one strategy, one seed: every service as its own process over DDS
//                     (or as threads in this process with --transport inproc)
//   viewplan compare  S1, S2 and S3 over many seeds, with a progress display
//   viewplan sweep    compares over the cross product of scenario values (sweep.hpp)
//   viewplan services, viewplan compose
//                     the services a run has, and its compose file (compose_file.hpp)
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
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_latency.hpp"
#include "bin_dirs.hpp"
#include "compare_runs.hpp"
#include "compose_file.hpp"
#include "process.hpp"
#include "replay.hpp"
#include "scenario_command.hpp"
#include "services_list.hpp"
#include "supervisor.hpp"
#include "sweep.hpp"
#include "viewplan/services/cli_parse.hpp"
#include "viewplan/services/results.hpp"
#include "viewplan/services/service_registry.hpp"
#include "viewplan/services/setting_options.hpp"
#include "viewplan/services/topics.hpp"
#include "viewplan/transport/ros_discovery.hpp"
#include "viewplan/transport/transport.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
namespace services = viewplan::services;
namespace core = viewplan::core;
using viewplan::cli::DomainLease;
using viewplan::cli::LeaseFreeDomain;
using viewplan::cli::RunOutcome;
using viewplan::cli::SecurityEnvironment;
using viewplan::cli::SecurityIdentity;
using viewplan::cli::SelfDirectory;
using viewplan::cli::Spawn;
using viewplan::cli::SuperviseRun;
using viewplan::cli::SupervisorOptions;
using viewplan::cli::TransportKind;
using viewplan::cli::WaitFor;

std::atomic<bool> g_interrupted{false};
extern "C" void OnSignal(int) { g_interrupted = true; }

int MakeFigures(const std::string& out_dir) {
  return viewplan::cli::RunFiguresScript("viewplan_figures.py", out_dir);
}

// What `viewplan run` and `viewplan compare` take besides the run settings themselves.
struct CommonOptions {
  services::RunSettings settings;  // those of RunCommandSettings or CompareCommandSettings
  std::string transport = "dds";
  std::string out_dir;
  bool no_figures = false;
  bool external_services = false;
  double start_timeout_s = 30.0;
  std::string security_dir;
  int restarts = 0;
  double restart_delay_s = 0.5;
};

void AddCommon(CLI::App& app, CommonOptions& options, const services::SettingNames& settings) {
  services::AddSettingOptions(app, options.settings, settings, /*from_environment=*/false);
  app.add_option("--transport", options.transport,
                 "dds: every service its own process; inproc: threads in this process")
      ->check(CLI::IsMember({"dds", "inproc"}))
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
void CheckSecurityProfile(const std::string& dir, const services::RunSettings& settings) {
  SecurityEnvironment(dir, "supervisor");
  // Fast DDS 2.9.1 authenticates reliably only with all discovery on one receive thread,
  // the layout make-security.sh makes by default (docs/reliability.md, "Security").
  std::string layout = "network (made before make-security.sh had --layout)";
  if (std::ifstream file(fs::path(dir) / "layout"); file) std::getline(file, layout);
  if (viewplan::transport::DdsVendorName() == "fastdds" && layout != "one-host") {
    throw std::invalid_argument(
        "--security " + dir + ": its Fast DDS discovery (layout " + layout +
        ") stalls on Fast DDS 2.9.1 in most runs; make it with "
        "deploy/security/make-security.sh DIR (layout one-host), or use a Cyclone DDS build");
  }
  for (const services::ServiceSpec& spec :
       services::ServicesOf(settings.strategy, settings.scenario)) {
    SecurityEnvironment(dir, SecurityIdentity(spec.name));
  }
}

/// The DDS vendor `executable` was built with (it says, asked with --dds-vendor); "" when
/// it does not answer.
std::string VendorOf(const std::string& executable) {
  const fs::path answer =
      fs::temp_directory_path() / ("viewplan-vendor-" + std::to_string(getpid()) + ".txt");
  int status = -1;
  try {
    const int pid = viewplan::cli::StartProcess(
        {{executable, "--dds-vendor"}, answer.string(), false, false, std::nullopt});
    waitpid(pid, &status, 0);
  } catch (const std::exception&) {
    return "";
  }
  std::string vendor;
  if (std::ifstream file(answer); file) std::getline(file, vendor);
  fs::remove(answer);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? vendor : "";
}

/// A secure run takes every service from builds of this build's vendor: Cyclone DDS 0.10
/// and Fast DDS 2.9.1 fail each other's DDS Security handshake (docs/reliability.md).
void CheckSecureVendors(const SupervisorOptions& options) {
  const std::string own(viewplan::transport::DdsVendorName());
  std::map<std::string, std::string> vendors;  // by executable: both cameras ask one
  for (const services::ServiceSpec& spec :
       services::ServicesOf(options.settings.strategy, options.settings.scenario)) {
    const auto dir = options.bin_dir_for.find(spec.name);
    if (dir == options.bin_dir_for.end()) continue;
    const std::string executable = (fs::path(dir->second) / spec.executable).string();
    auto [known, asked] = vendors.try_emplace(executable);
    if (asked) known->second = VendorOf(executable);
    if (const std::string& vendor = known->second; vendor != own) {
      throw std::invalid_argument(
          "--security with --bin-dir-for " + spec.name + "=" + dir->second + ": that build's " +
          "vendor is " + (vendor.empty() ? "unknown" : vendor) + ", this one's " + own +
          "; Cyclone DDS 0.10 and Fast DDS 2.9.1 fail each other's security handshake, so a "
          "secure run takes every service from builds of one vendor (docs/reliability.md)");
    }
  }
}

/// The supervisor's options for `viewplan run`, checked before anything runs. Throws for
/// a usage error (a bad scenario, option or combination), which ends the run with 2.
SupervisorOptions RunOptionsFrom(const CommonOptions& common, std::optional<std::uint32_t> domain,
                                 const std::vector<std::string>& bin_dir_for, bool quiet) {
  SupervisorOptions options;
  options.settings = common.settings;
  if (domain) options.settings.domain = *domain;
  services::LoadAndCheckSettings(options.settings);
  options.bin_dir_for =
      viewplan::cli::BinDirsFor(options.settings.strategy, options.settings.scenario, bin_dir_for);
  options.transport =
      common.transport == "inproc" ? TransportKind::kInProcess : TransportKind::kDds;
  const bool dds = options.transport == TransportKind::kDds;
  if (!bin_dir_for.empty() && (!dds || common.external_services)) {
    throw std::invalid_argument(
        "--bin-dir-for is for runs that start their services as processes (--transport dds, "
        "without --external-services)");
  }
  if (!common.security_dir.empty()) {
    if (!dds) throw std::invalid_argument("--security is for DDS runs (--transport dds)");
    CheckSecurityProfile(common.security_dir, options.settings);
    CheckSecureVendors(options);
    options.security_dir = fs::absolute(common.security_dir).string();
  }
  options.out_dir = common.out_dir.empty()
                        ? "results/" + options.settings.scenario.name + "-" +
                              services::RunName(options.settings.strategy, options.settings.seed)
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

int Run(const CommonOptions& common, std::optional<std::uint32_t> domain,
        const std::vector<std::string>& bin_dir_for, bool no_report, bool quiet) {
  SupervisorOptions options;
  try {
    if (!domain) domain = viewplan::transport::RosDomainIdFromEnvironment();  // docs/ros2.md
    options = RunOptionsFrom(common, domain, bin_dir_for, quiet);
  } catch (const std::exception& error) {
    std::cerr << "viewplan run: " << error.what() << "\n";
    return 2;
  }
  std::optional<DomainLease> lease;
  if (!domain && options.transport == TransportKind::kDds) {
    try {
      lease.emplace(LeaseFreeDomain());
    } catch (const std::exception& error) {
      std::cerr << "viewplan run: " << error.what() << "\n";
      return 1;
    }
    options.settings.domain = lease->domain;
  }
  if (!quiet) {
    const services::RunSettings& settings = options.settings;
    std::cerr << "viewplan run: " << settings.scenario.name << ", "
              << core::StrategyName(settings.strategy) << ", seed " << settings.seed << ", "
              << services::ModeName(settings.mode) << ", "
              << (options.transport == TransportKind::kDds
                      ? "DDS domain " + std::to_string(settings.domain)
                      : std::string("in-process"))
              << "\n";
  }
  RunOutcome outcome;
  try {
    outcome = SuperviseRun(options, g_interrupted);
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

// One `viewplan run` of a compare: "S3 seed 7" and its command line.
struct CompareRun {
  std::string name;
  std::vector<std::string> command;
};

// Every run of a compare, seed by seed, each strategy in turn: compare's own settings
// (CompareCommandSettings), the run's strategy and seed, one results folder.
std::vector<CompareRun> CompareQueue(const CommonOptions& common, const std::string& out_dir,
                                     const std::vector<std::string>& strategies, int seeds,
                                     std::uint64_t first_seed) {
  std::vector<std::string> shared =
      services::SettingArguments(common.settings, services::CompareCommandSettings());
  for (const std::string& argument :
       {std::string("--transport"), common.transport, std::string("--out"), out_dir,
        std::string("--no-report"), std::string("--quiet"), std::string("--security"),
        common.security_dir}) {
    shared.push_back(argument);
  }
  std::vector<CompareRun> runs;
  for (int i = 0; i < seeds; ++i) {
    const std::string seed = std::to_string(first_seed + static_cast<std::uint64_t>(i));
    for (const std::string& strategy : strategies) {
      CompareRun run{strategy + " seed " + seed,
                     {(fs::path(SelfDirectory()) / "viewplan").string(), "run", "--strategy",
                      strategy, "--seed", seed}};
      run.command.insert(run.command.end(), shared.begin(), shared.end());
      runs.push_back(std::move(run));
    }
  }
  return runs;
}

int Compare(const CommonOptions& common, const viewplan::cli::CompareRuns& runs) {
  core::Scenario scenario;
  try {
    scenario = services::LoadScenarioFile(common.settings.scenario_path);
  } catch (const std::exception& error) {
    std::cerr << "viewplan compare: " << error.what() << "\n";
    return 2;
  }
  for (const std::string& name : runs.strategies) {
    // Before any run: a strategy the scenario cannot take would fail every one of its runs.
    if (const auto refusal = core::StrategyRefusal(scenario, core::ParseStrategy(name))) {
      std::cerr << "viewplan compare: --strategies: " << *refusal << "\n";
      return 2;
    }
  }
  const std::string out_dir =
      common.out_dir.empty() ? "results/" + scenario.name + "-compare" : common.out_dir;
  if (const auto why_not = CannotWriteInto(out_dir)) {
    std::cerr << "viewplan compare: " << *why_not << "\n";
    return 2;
  }
  std::error_code ignored;
  fs::remove_all(fs::path(out_dir) / "runs", ignored);
  const std::vector<CompareRun> queue =
      CompareQueue(common, out_dir, runs.strategies, runs.seeds, runs.first_seed);
  std::vector<std::vector<std::string>> commands;
  for (const CompareRun& run : queue) commands.push_back(run.command);
  std::vector<std::string> failures;
  std::size_t done = 0;
  const bool tty = isatty(STDERR_FILENO);
  const bool finished = viewplan::cli::RunAtMost(
      runs.jobs, commands, g_interrupted, [&](std::size_t index, int exit_code) {
        ++done;
        if (exit_code != 0) {
          failures.push_back(queue[index].name + (exit_code < 0
                                                      ? ": cannot start"
                                                      : " failed (see " + out_dir + "/logs/)"));
        }
        std::fprintf(stderr,
                     tty ? "\rviewplan compare: %zu/%zu runs done, %zu failed"
                         : "viewplan compare: %zu/%zu runs done, %zu failed\n",
                     done, queue.size(), failures.size());
      });
  if (tty) std::fprintf(stderr, "\n");
  if (!finished) {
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

// `viewplan run`'s options: the run settings, and what the supervisor takes besides.
struct RunCommand {
  CommonOptions common;
  std::optional<std::uint32_t> domain;
  std::vector<std::string> bin_dir_for;
  bool no_report = false, quiet = false;
};

CLI::App* AddRunCommand(CLI::App& app, RunCommand& run) {
  CLI::App* command =
      app.add_subcommand("run", "run one strategy on one seed, every service a process");
  AddCommon(*command, run.common, services::RunCommandSettings());
  command
      ->add_option("--domain", run.domain,
                   "DDS domain id (0-232); default: ROS_DOMAIN_ID, else a free one in 70-101, "
                   "held while running")
      ->check(CLI::Range(0, 232));
  command->add_option("--out", run.common.out_dir,
                      "results folder (default results/<scenario>-<strategy>-seed<N>)");
  command->add_option(
      "--bin-dir-for", run.bin_dir_for,
      "SERVICE=DIR: take that service's executable from DIR (mixed-vendor runs); "
      "SERVICE is a service of the run (camera/wide) or a kind (camera: all of them)");
  command->add_flag("--external-services", run.common.external_services,
                    "start no service: supervise the ones started elsewhere on --domain (one "
                    "container each: deploy/docker-compose.yml, docs/deploy.md)");
  command
      ->add_option("--start-timeout", run.common.start_timeout_s,
                   "seconds to wait for every service to report READY")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command
      ->add_option("--restarts", run.common.restarts,
                   "real time: start a camera, planner or estimator that dies up to N times "
                   "again; it joins at the present instant, and the run's results count what "
                   "it missed (docs/reliability.md)")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  command
      ->add_option("--restart-delay", run.common.restart_delay_s,
                   "seconds a dead service stays down before it is started again")
      ->check(CLI::Range(0.0, 3600.0))
      ->capture_default_str();
  command->add_flag("--no-report", run.no_report, "write only the run's files (used by compare)");
  command->add_flag("--quiet", run.quiet, "no progress or table");
  return command;
}

struct CompareCommand {
  CommonOptions common;
  viewplan::cli::CompareRuns runs;
};

CLI::App* AddCompareCommand(CLI::App& app, CompareCommand& compare) {
  CLI::App* command = app.add_subcommand(
      "compare", "run strategies (S1, S2 and S3 unless --strategies) over many seeds");
  // Many runs, read for their means: no recording unless asked for.
  compare.common.settings.record = services::Record::kNone;
  AddCommon(*command, compare.common, services::CompareCommandSettings());
  viewplan::cli::AddCompareRunOptions(*command, compare.runs, "strategy");
  command->add_option("--out", compare.common.out_dir,
                      "results folder (default results/<scenario>-compare)");
  return command;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "viewplan: multi-camera view direction planning for a walking robot.\n"
      "With no subcommand: `viewplan run` (the paper's dynamic scenario, S3, lockstep, over DDS)."};
  app.require_subcommand(0, 1);
  RunCommand run;
  AddRunCommand(app, run);
  CompareCommand compare;
  CLI::App* compare_command = AddCompareCommand(app, compare);
  viewplan::cli::SweepOptions sweep_options;
  CLI::App* sweep = viewplan::cli::AddSweepCommand(app, sweep_options);

  viewplan::cli::LatencyBenchOptions bench_options;
  CLI::App* latency = viewplan::cli::AddBenchLatencyCommand(app, bench_options);
  viewplan::cli::ReplayOptions replay_options;
  CLI::App* replay = viewplan::cli::AddReplayCommand(app, replay_options);
  viewplan::cli::ServicesListOptions services_options;
  CLI::App* services_command = viewplan::cli::AddServicesCommand(app, services_options);
  viewplan::cli::ComposeOptions compose_options;
  CLI::App* compose_command = viewplan::cli::AddComposeCommand(app, compose_options);
  viewplan::cli::ScenarioCommandOptions scenario_options;
  CLI::App* scenario_command = viewplan::cli::AddScenarioCommand(app, scenario_options);

  VIEWPLAN_CLI_PARSE(app, argc, argv);
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  if (*latency) {
    bench_options.bin_dir = SelfDirectory();
    return viewplan::cli::BenchLatency(bench_options, g_interrupted);
  }
  if (*replay) return viewplan::cli::Replay(replay_options, g_interrupted);
  if (*services_command) return viewplan::cli::ListServices(services_options);
  if (*compose_command) return viewplan::cli::WriteComposeFile(compose_options);
  if (*scenario_command) return viewplan::cli::RunScenarioCommand(scenario_options);
  if (*compare_command) {
    return Compare(compare.common, compare.runs);
  }
  if (*sweep) return viewplan::cli::Sweep(sweep_options, g_interrupted);
  return Run(run.common, run.domain, run.bin_dir_for, run.no_report, run.quiet);
}
