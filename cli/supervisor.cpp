#include "supervisor.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <thread>
#include <vector>

#include "process.hpp"
#include "viewplan/services/results.hpp"
#include "viewplan/services/service_main.hpp"
#include "viewplan/services/service_registry.hpp"
#include "viewplan/services/setting_options.hpp"
#include "viewplan/services/topics.hpp"
#include "viewplan/wire/viewplan_msgs/msg/RunControl.hpp"
#include "viewplan/wire/viewplan_msgs/msg/ServiceStatus.hpp"

namespace viewplan::cli {

namespace {

namespace fs = std::filesystem;
// The run protocol it speaks is the services' (services/runtime/).
namespace topics = services::topics;
using services::AllSettings;
using services::kExitFailed;
using services::Mode;
using services::RunName;
using services::RunSettings;
using services::ServiceFileStem;
using services::ServicesOf;
using services::ServiceSpec;
using services::SettingArguments;
using Clock = std::chrono::steady_clock;
using Status = wire::viewplan_msgs::msg::ServiceStatus;
using Control = wire::viewplan_msgs::msg::RunControl;
namespace StatusCode = wire::viewplan_msgs::msg::ServiceStatus_Constants;
namespace ControlCode = wire::viewplan_msgs::msg::RunControl_Constants;

/// How long after the recorder's DONE the run stops without every other service's: more
/// than a service waits for its acknowledgments before its DONE (service.cpp's 2 s).
constexpr std::chrono::seconds kStopGrace{3};

/// How a service ended, once it has.
struct Ended {
  std::string name;
  int exit_code = 0;
  std::string how;  // "exited with code 3", "was killed by signal 9"
};

/// Starts the services and tells when one ends.
class Launcher {
 public:
  virtual ~Launcher() = default;
  virtual void Start(const ServiceSpec& spec) = 0;
  /// Services that have ended since the last call.
  virtual std::vector<Ended> Reap() = 0;
  /// Asks every running service to stop (SIGTERM / the stop flag).
  virtual void TerminateAll() = 0;
  /// Forces whatever still runs to end (SIGKILL); threads cannot be, and are waited for.
  virtual void KillAll() = 0;
  virtual bool AnyRunning() const = 0;
  virtual std::string Describe(const std::string& name) const = 0;
  /// CPU time (user + system) of each service that has ended, in seconds; empty for
  /// threads, which share the process's.
  virtual std::map<std::string, double> CpuSeconds() const { return {}; }
};

std::string LogName(const std::string& service) { return ServiceFileStem(service) + ".log"; }

class ProcessLauncher final : public Launcher {
 public:
  ProcessLauncher(const SupervisorOptions& options, std::vector<std::string> common_arguments)
      : options_(options),
        common_(std::move(common_arguments)),
        log_dir_(fs::path(options.out_dir) / "logs" /
                 RunName(options.settings.strategy, options.settings.seed)) {
    fs::create_directories(log_dir_);
    if (options.restarts > 0 && options.settings.mode == Mode::kRealtime) {
      // A restarted estimator or assigner resumes from its checkpoint; a new run starts
      // without one.
      for (const std::string service : {"estimator", "assigner"}) {
        checkpoints_[service] = (log_dir_ / (service + ".checkpoint")).string();
        fs::remove(checkpoints_[service]);
      }
    }
  }

  void Start(const ServiceSpec& spec) override {
    const auto dir = options_.bin_dir_for.find(spec.name);
    const std::string executable =
        (fs::path(dir != options_.bin_dir_for.end() ? dir->second : options_.bin_dir) /
         spec.executable)
            .string();
    if (access(executable.c_str(), X_OK) != 0) {
      throw std::runtime_error("cannot start " + spec.name + ": " + executable +
                               " is not an executable (was it built?)");
    }
    std::vector<std::string> arguments = {executable};
    arguments.insert(arguments.end(), spec.arguments.begin(), spec.arguments.end());
    arguments.insert(arguments.end(), common_.begin(), common_.end());
    if (spec.name == "recorder") {
      arguments.push_back("--out");
      arguments.push_back(options_.out_dir);
    }
    if (const auto checkpoint = checkpoints_.find(spec.name); checkpoint != checkpoints_.end()) {
      arguments.push_back("--checkpoint");
      arguments.push_back(checkpoint->second);
    }
    const std::string log = (log_dir_ / LogName(spec.name)).string();
    // A restarted service goes on with the log of its first life.
    const bool restart = std::any_of(children_.begin(), children_.end(),
                                     [&](const Child& child) { return child.name == spec.name; });
    // Its environment: this one's, with its own DDS Security identity when secure.
    std::vector<std::string> environment;
    std::vector<std::string> secure;
    if (!options_.security_dir.empty()) {
      secure = SecurityEnvironment(options_.security_dir, SecurityIdentity(spec.name));
    }
    for (char** variable = environ; *variable != nullptr; ++variable) {
      const std::string entry = *variable;
      const bool replaced = std::any_of(secure.begin(), secure.end(), [&](const std::string& s) {
        return entry.compare(0, s.find('=') + 1, s, 0, s.find('=') + 1) == 0;
      });
      if (!replaced) environment.push_back(entry);
    }
    environment.insert(environment.end(), secure.begin(), secure.end());
    int pid = 0;
    try {
      pid = cli::StartProcess({arguments, log, restart, false, environment});
    } catch (const std::runtime_error& error) {
      throw std::runtime_error("cannot start " + spec.name + " (" + executable +
                               "): " + error.what());
    }
    children_.push_back({spec.name, executable, log, pid, true});
  }

  std::vector<Ended> Reap() override {
    std::vector<Ended> ended;
    for (Child& child : children_) {
      if (!child.running) continue;
      int status = 0;
      rusage usage{};
      if (wait4(child.pid, &status, WNOHANG, &usage) != child.pid) continue;
      child.running = false;
      child.cpu_seconds = CpuSecondsOf(usage);
      Ended end{child.name, 0, ""};
      if (WIFSIGNALED(status)) {
        end.exit_code = 128 + WTERMSIG(status);
        end.how = "was killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
                  strsignal(WTERMSIG(status)) + ")";
      } else {
        end.exit_code = WEXITSTATUS(status);
        end.how = "exited with code " + std::to_string(end.exit_code);
      }
      ended.push_back(end);
    }
    return ended;
  }

  void TerminateAll() override {
    for (const Child& child : children_) {
      if (child.running) kill(child.pid, SIGTERM);
    }
  }

  void KillAll() override {
    for (Child& child : children_) {
      if (!child.running) continue;
      kill(child.pid, SIGKILL);
      rusage usage{};
      wait4(child.pid, nullptr, 0, &usage);
      child.running = false;
      child.cpu_seconds = CpuSecondsOf(usage);
    }
  }

  bool AnyRunning() const override {
    for (const Child& child : children_) {
      if (child.running) return true;
    }
    return false;
  }

  std::string Describe(const std::string& name) const override {
    for (auto child = children_.rbegin(); child != children_.rend(); ++child) {  // its last life
      if (child->name == name) {
        return name + " (" + fs::path(child->executable).filename().string() + ", pid " +
               std::to_string(child->pid) + ", log " + child->log + ")";
      }
    }
    return name;
  }

  std::map<std::string, double> CpuSeconds() const override {
    std::map<std::string, double> seconds;
    for (const Child& child : children_) {
      if (!child.running) seconds[child.name] += child.cpu_seconds;  // every life
    }
    return seconds;
  }

  ~ProcessLauncher() override { KillAll(); }

 private:
  std::map<std::string, std::string> checkpoints_;  // by service, when they may be restarted
  struct Child {
    std::string name, executable, log;
    pid_t pid;
    bool running;
    double cpu_seconds = 0.0;
  };
  static double CpuSecondsOf(const rusage& usage) {
    const auto seconds = [](const timeval& time) {
      return static_cast<double>(time.tv_sec) + static_cast<double>(time.tv_usec) * 1e-6;
    };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
  }
  const SupervisorOptions& options_;
  std::vector<std::string> common_;
  fs::path log_dir_;
  std::vector<Child> children_;
};

/// Services started by someone else (a container engine): nothing to start, reap or
/// signal; what they do is known only from the status topic, and ABORT stops them. One
/// runs while its status writer is matched (so STOP and ABORT have reached them all when
/// none is left).
class ExternalLauncher final : public Launcher {
 public:
  void Start(const ServiceSpec&) override {}
  std::vector<Ended> Reap() override { return {}; }
  void TerminateAll() override {}
  void KillAll() override {}
  void WatchStatusWriters(std::function<std::int32_t()> matched) { matched_ = std::move(matched); }
  bool AnyRunning() const override { return matched_ && matched_() > 0; }
  std::string Describe(const std::string& name) const override {
    return name + " (started outside this supervisor)";
  }

 private:
  std::function<std::int32_t()> matched_;
};

class ThreadLauncher final : public Launcher {
 public:
  ThreadLauncher(const SupervisorOptions& options,
                 std::shared_ptr<transport::InProcessNetwork> network)
      : options_(options), network_(std::move(network)) {}

  void Start(const ServiceSpec& spec) override {
    auto worker = std::make_unique<Worker>();
    worker->name = spec.name;
    Worker* raw = worker.get();
    worker->thread = std::thread([this, raw] {
      int code = kExitFailed;
      try {
        std::unique_ptr<transport::Participant> participant =
            transport::CreateInProcessParticipant(network_, {options_.settings.domain, raw->name});
        code = RunServiceOn(participant, raw->name, options_.settings, options_.out_dir, stop_,
                            signal_);
      } catch (const std::exception& error) {
        std::cerr << raw->name << ": " << error.what() << "\n";
      }
      raw->exit_code = code;
      raw->finished = true;
    });
    workers_.push_back(std::move(worker));
  }

  std::vector<Ended> Reap() override {
    std::vector<Ended> ended;
    for (auto& worker : workers_) {
      if (worker->reaped || !worker->finished) continue;
      worker->thread.join();
      worker->reaped = true;
      ended.push_back({worker->name, worker->exit_code,
                       "ended with code " + std::to_string(worker->exit_code)});
    }
    return ended;
  }

  void TerminateAll() override {
    signal_ = SIGTERM;
    stop_ = true;
  }

  void KillAll() override {
    TerminateAll();
    for (auto& worker : workers_) {
      if (worker->thread.joinable()) worker->thread.join();
      worker->reaped = true;
    }
  }

  bool AnyRunning() const override {
    for (const auto& worker : workers_) {
      if (!worker->reaped) return true;
    }
    return false;
  }

  std::string Describe(const std::string& name) const override { return name + " (thread)"; }

  ~ThreadLauncher() override { KillAll(); }

 private:
  struct Worker {
    std::string name;
    std::thread thread;
    std::atomic<bool> finished{false};
    std::atomic<int> exit_code{0};
    bool reaped = false;
  };
  const SupervisorOptions& options_;
  std::shared_ptr<transport::InProcessNetwork> network_;
  std::atomic<bool> stop_{false};
  std::atomic<int> signal_{0};
  std::vector<std::unique_ptr<Worker>> workers_;
};

void RemoveRunFiles(const SupervisorOptions& options) {
  const fs::path base = fs::path(options.out_dir) / "runs" /
                        RunName(options.settings.strategy, options.settings.seed);
  std::error_code ignored;
  fs::remove(base.string() + ".json", ignored);
  fs::remove(base.string() + ".csv", ignored);
  fs::remove(base.string() + "-features.csv", ignored);
}

const char* StateName(std::uint8_t state) {
  switch (state) {
    case StatusCode::STARTING:
      return "STARTING";
    case StatusCode::READY:
      return "READY";
    case StatusCode::RUNNING:
      return "RUNNING";
    case StatusCode::DONE:
      return "DONE";
    case StatusCode::FAILED:
      return "FAILED";
  }
  return "?";
}

// The supervisor's own participant. With DDS Security it joins under its own identity,
// which the vendor reads from the environment when the participant is created; then the
// environment is as it was, for the services it starts.
std::unique_ptr<transport::Participant> CreateSupervisorParticipant(const std::string& security_dir,
                                                                    const RunSettings& settings) {
  std::vector<std::pair<std::string, std::optional<std::string>>> saved;
  if (!security_dir.empty()) {
    for (const std::string& variable : SecurityEnvironment(security_dir, "supervisor")) {
      const std::string name = variable.substr(0, variable.find('='));
      const char* before = std::getenv(name.c_str());
      saved.emplace_back(name, before ? std::optional<std::string>(before) : std::nullopt);
      setenv(name.c_str(), variable.substr(name.size() + 1).c_str(), 1);
    }
  }
  auto participant =
      transport::CreateDdsParticipant({settings.domain, "supervisor", !settings.udp_only});
  for (const auto& [name, before] : saved) {
    if (before) {
      setenv(name.c_str(), before->c_str(), 1);
    } else {
      unsetenv(name.c_str());
    }
  }
  return participant;
}

/// One run from the supervisor's side of the run protocol (docs/architecture.md): start
/// the services, START when all are READY, STOP when all are DONE, wait for them
/// to exit; restart a dead one if allowed, else stop them all and say why.
class Supervision {
 public:
  Supervision(const SupervisorOptions& options, const std::atomic<bool>& interrupted);
  RunOutcome Run();

 private:
  enum class Phase { kStarting, kRunning, kStopping };

  void OnStatus(const Status& status);
  void Send(std::uint8_t command, const std::string& reason);
  /// Sends ABORT, stops every service (killing those still there after 3 s), and removes
  /// the run's files.
  RunOutcome Abort(const std::string& message);
  /// A service that ended: restarted later if it may be, else what ends the run (except
  /// a clean exit after STOP).
  std::optional<std::string> OnEnded(const Ended& ended);
  std::optional<std::string> StartDueRestarts(Clock::time_point now);
  /// Starting: START once every service is READY (or fail after the start timeout).
  std::optional<std::string> StartWhenReady(Clock::time_point now);
  /// Running: STOP once the recorder is DONE and every other service too (or kStopGrace
  /// after the recorder), and the progress line.
  void StopWhenDone(Clock::time_point now);
  /// Every service has said DONE, or is dead and waiting for its restart.
  bool AllDone() const;
  RunOutcome Completed() const;
  /// The instants the recorder has recorded so far.
  int Recorded() const;
  /// Why the run ended on a signal, with how far it had got (what a user who pressed
  /// Ctrl-C wants to know, and what tests that end a run early check).
  std::string Interrupted() const;

  const SupervisorOptions& options_;
  RunSettings settings_;  // the run's, and what the supervisor adds (udp_only)
  const std::atomic<bool>& interrupted_;
  const std::vector<ServiceSpec> services_;
  const std::string run_name_;
  const int instants_;
  const bool may_restart_;
  std::shared_ptr<transport::InProcessNetwork> network_;  // in-process runs only
  std::unique_ptr<transport::Participant> participant_;
  std::optional<transport::RosGraphPresence> ros_node_;  // before the endpoints it announces
  std::unique_ptr<Launcher> launcher_;
  std::map<std::string, Status> states_;
  std::uint64_t ignored_statuses_ = 0;
  std::string failure_;  // a service said FAILED
  std::optional<transport::Reader<Status>> status_reader_;
  std::optional<transport::Writer<Control>> control_writer_;

  Phase phase_ = Phase::kStarting;
  Clock::time_point started_;
  Clock::time_point stop_sent_;
  std::optional<Clock::time_point> recorded_;  // when the recorder said DONE
  Clock::time_point last_print_;
  bool hung_at_stop_ = false;
  std::map<std::string, int> restarted_;
  std::map<std::string, Clock::time_point> restart_due_;  // dead, to be started again
};

Supervision::Supervision(const SupervisorOptions& options, const std::atomic<bool>& interrupted)
    : options_(options),
      settings_(options.settings),
      interrupted_(interrupted),
      services_(ServicesOf(settings_.strategy, settings_.scenario)),
      run_name_(RunName(settings_.strategy, settings_.seed)),
      instants_(static_cast<int>(core::Schedule(settings_.scenario.walk).size())),
      may_restart_(options.restarts > 0 && settings_.mode == Mode::kRealtime &&
                   options.transport == TransportKind::kDds && options.launch_services) {
  // Fast DDS 2.9.1: a participant restarted after a kill could be left deaf on shared
  // memory (1 run in 24-40 failed); over UDP only none did (docs/reliability.md).
  if (may_restart_) settings_.udp_only = true;
  RemoveRunFiles(options_);
  if (!settings_.timing_dir.empty()) fs::create_directories(settings_.timing_dir);
  ExternalLauncher* external = nullptr;  // owned by launcher_
  if (options_.transport == TransportKind::kInProcess) {
    network_ = transport::CreateInProcessNetwork();
    participant_ =
        transport::CreateInProcessParticipant(network_, {options_.settings.domain, "supervisor"});
    launcher_ = std::make_unique<ThreadLauncher>(options_, network_);
  } else {
    participant_ = CreateSupervisorParticipant(options_.security_dir, settings_);
    if (options_.launch_services) {
      launcher_ =
          std::make_unique<ProcessLauncher>(options_, SettingArguments(settings_, AllSettings()));
    } else {
      external = new ExternalLauncher();
      launcher_.reset(external);
    }
  }
  ros_node_.emplace(*participant_, transport::RosNodeName{"supervisor", settings_.ros_namespace},
                    settings_.ros_distro);
  status_reader_.emplace(
      participant_->CreateReader<Status>(topics::kRunStatus, topics::StatusReaderQos(),
                                         [this](const Status& status) { OnStatus(status); }));
  if (external) {
    external->WatchStatusWriters([this] { return status_reader_->Status().matched; });
  }
  control_writer_.emplace(
      participant_->CreateWriter<Control>(topics::kRunControl, topics::ControlQos()));
}

void Supervision::OnStatus(const Status& status) {
  // Only this run's services, in a state they can be in: a stray or hostile writer must
  // not start, stop or fail the run with a made-up status.
  const bool ours = std::any_of(services_.begin(), services_.end(), [&](const ServiceSpec& spec) {
    return spec.name == status.service;
  });
  if (!ours || status.state > StatusCode::FAILED) {
    if (++ignored_statuses_ == 1 || ignored_statuses_ % 1000 == 0) {
      std::cerr << "viewplan run: ignored " << ignored_statuses_ << " status sample(s) on "
                << topics::kRunStatus << " (service '" << status.service << "', state "
                << static_cast<int>(status.state) << ") not of this run's services\n";
    }
    return;
  }
  states_[status.service] = status;
  if (status.state == StatusCode::FAILED && failure_.empty()) {
    failure_ = launcher_->Describe(status.service) + " failed: " + status.message;
  }
}

void Supervision::Send(std::uint8_t command, const std::string& reason) {
  Control control;
  control.command = command;
  control.run_name = run_name_;
  control.scenario = settings_.scenario_path;
  control.strategy = core::StrategyName(settings_.strategy);
  control.seed = settings_.seed;
  control.reason = reason;
  control_writer_->Write(control);
}

RunOutcome Supervision::Abort(const std::string& message) {
  Send(ControlCode::ABORT, message);
  launcher_->TerminateAll();
  const auto deadline = Clock::now() + std::chrono::seconds(3);
  while (launcher_->AnyRunning() && Clock::now() < deadline) {
    launcher_->Reap();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  launcher_->KillAll();
  RemoveRunFiles(options_);
  return RunOutcome{1, message, {}};
}

std::optional<std::string> Supervision::OnEnded(const Ended& ended) {
  if (phase_ == Phase::kStopping && ended.exit_code == 0) return std::nullopt;
  const auto state = states_.find(ended.name);
  std::string message = launcher_->Describe(ended.name) + " " + ended.how;
  // The world (the truth) and the recorder (the results) hold the run itself: they are
  // not restarted; the cameras, planners and estimator can take up where it is.
  const bool restartable = ended.name != "world" && ended.name != "recorder";
  if (may_restart_ && restartable && phase_ == Phase::kRunning &&
      restarted_[ended.name] < options_.restarts) {
    // Real time goes on without it; it comes back and joins at the present instant.
    ++restarted_[ended.name];
    std::cerr << "viewplan run: " << message
              << (state != states_.end()
                      ? " at instant " + std::to_string(state->second.last_instant)
                      : std::string())
              << "; restarting it in " << options_.restart_delay.count() << " ms ("
              << restarted_[ended.name] << " of " << options_.restarts << ")\n";
    restart_due_[ended.name] = Clock::now() + options_.restart_delay;
    return std::nullopt;
  }
  if (state != states_.end() && state->second.state == StatusCode::FAILED) {
    message += ": " + state->second.message;
  } else if (state != states_.end()) {
    message += " at instant " + std::to_string(state->second.last_instant) + " (last state " +
               StateName(state->second.state) + ")";
  }
  if (phase_ != Phase::kStopping) message += ", before the run was over";
  return message + "; stopped the other services";
}

std::optional<std::string> Supervision::StartDueRestarts(Clock::time_point now) {
  for (auto due = restart_due_.begin(); due != restart_due_.end();) {
    if (due->second > now) {
      ++due;
      continue;
    }
    const auto spec = std::find_if(services_.begin(), services_.end(),
                                   [&](const ServiceSpec& s) { return s.name == due->first; });
    try {
      launcher_->Start(*spec);
    } catch (const std::exception& error) {
      return due->first + " could not be restarted: " + error.what();
    }
    due = restart_due_.erase(due);
  }
  return std::nullopt;
}

std::optional<std::string> Supervision::StartWhenReady(Clock::time_point now) {
  std::string missing;
  for (const ServiceSpec& spec : services_) {
    const auto state = states_.find(spec.name);
    if (state == states_.end() || state->second.state == StatusCode::STARTING) {
      missing += (missing.empty() ? "" : ", ") + spec.name;
    }
  }
  if (missing.empty()) {
    Send(ControlCode::START, "");
    phase_ = Phase::kRunning;
  } else if (now - started_ > options_.start_timeout) {
    return "no READY within " + std::to_string(options_.start_timeout.count() / 1000) + " s from " +
           missing;
  }
  return std::nullopt;
}

bool Supervision::AllDone() const {
  return std::all_of(services_.begin(), services_.end(), [this](const ServiceSpec& spec) {
    const auto state = states_.find(spec.name);
    return (state != states_.end() && state->second.state == StatusCode::DONE) ||
           restart_due_.count(spec.name) > 0;
  });
}

void Supervision::StopWhenDone(Clock::time_point now) {
  const auto recorder = states_.find("recorder");
  if (!recorded_ && recorder != states_.end() && recorder->second.state == StatusCode::DONE) {
    recorded_ = now;
  }
  // A service says DONE once its samples are acknowledged (service.cpp), so a STOP after
  // every DONE reaches the recorder after every sample of the run: its run.mcap is
  // complete. In real time a service may never be done (a planner whose last estimate
  // was skipped): the results are, so the run stops kStopGrace after the recorder's DONE.
  if (recorded_ && (AllDone() || now - *recorded_ > kStopGrace)) {
    Send(ControlCode::STOP, "");
    phase_ = Phase::kStopping;
    stop_sent_ = now;
  }
  if (options_.progress && now - last_print_ > std::chrono::milliseconds(250)) {
    std::fprintf(stderr, "\r%s: instant %d/%d", run_name_.c_str(), Recorded(), instants_);
    last_print_ = now;
  }
}

int Supervision::Recorded() const {
  if (phase_ == Phase::kStarting) return 0;
  if (phase_ == Phase::kStopping) return instants_;
  const auto recorder = states_.find("recorder");
  if (recorder == states_.end()) return 0;
  return std::min(static_cast<int>(recorder->second.last_instant) + 1, instants_);
}

std::string Supervision::Interrupted() const {
  if (phase_ == Phase::kStarting) return "interrupted while starting (not every service READY)";
  return "interrupted with " + std::to_string(Recorded()) + " of " + std::to_string(instants_) +
         " instants recorded";
}

RunOutcome Supervision::Run() {
  try {
    for (const ServiceSpec& spec : services_) launcher_->Start(spec);
  } catch (const std::exception& error) {
    return Abort(error.what());
  }
  started_ = last_print_ = stop_sent_ = Clock::now();
  while (true) {
    participant_->Dispatch(std::chrono::milliseconds(20));
    if (interrupted_) return Abort(Interrupted());
    if (!failure_.empty()) return Abort(failure_);
    for (const Ended& ended : launcher_->Reap()) {
      if (const auto why = OnEnded(ended)) return Abort(*why);
    }
    const auto now = Clock::now();
    if (const auto why = StartDueRestarts(now)) return Abort(*why);
    if (phase_ == Phase::kStarting) {
      if (const auto why = StartWhenReady(now)) return Abort(*why);
    } else if (phase_ == Phase::kRunning) {
      StopWhenDone(now);
    } else if (!launcher_->AnyRunning()) {
      if (options_.progress) {
        std::fprintf(stderr, "\r%s: instant %d/%d\n", run_name_.c_str(), instants_, instants_);
      }
      break;
    }
    if (phase_ == Phase::kStopping && now - stop_sent_ > std::chrono::seconds(10)) {
      // The results are complete (the recorder is DONE); a service that hangs on its way
      // out is killed and reported, and the run still counts.
      launcher_->KillAll();
      hung_at_stop_ = true;
      break;
    }
  }
  return Completed();
}

RunOutcome Supervision::Completed() const {
  std::string message = run_name_ + " complete";
  if (hung_at_stop_) message += "; some services did not exit within 10 s of STOP and were killed";
  for (const auto& [name, count] : restarted_) {
    message += "; " + name + " was restarted " + std::to_string(count) + " time(s)";
  }
  for (const auto& [name, status] : states_) {
    if (status.rejected_samples > 0) {
      message +=
          "; " + name + " rejected " + std::to_string(status.rejected_samples) + " sample(s)";
    }
  }
  return {0, message, launcher_->CpuSeconds()};
}

}  // namespace

RunOutcome SuperviseRun(const SupervisorOptions& options, const std::atomic<bool>& interrupted) {
  return Supervision(options, interrupted).Run();
}

std::string SecurityIdentity(const std::string& service) { return ServiceFileStem(service); }

std::vector<std::string> SecurityEnvironment(const std::string& security_dir,
                                             const std::string& identity) {
  const fs::path dir = fs::absolute(security_dir);
  const fs::path cyclone = dir / "cyclonedds" / (identity + ".xml");
  const fs::path fast = dir / "fastdds" / (identity + ".xml");
  for (const fs::path& file : {cyclone, fast}) {
    if (!fs::is_regular_file(file)) {
      throw std::invalid_argument("--security " + security_dir + ": no " + file.string() +
                                  " (make the profile with deploy/security/make-security.sh)");
    }
  }
  std::string uri = "file://" + cyclone.string();
  if (const char* existing = std::getenv("CYCLONEDDS_URI"); existing && *existing) {
    uri = std::string(existing) + "," + uri;  // Cyclone reads both, in this order
  }
  return {"CYCLONEDDS_URI=" + uri, "FASTRTPS_DEFAULT_PROFILES_FILE=" + fast.string()};
}

DomainLease::~DomainLease() {
  if (fd >= 0) close(fd);
}

DomainLease LeaseFreeDomain() {
  constexpr std::uint32_t kFirst = VIEWPLAN_FIRST_LEASED_DOMAIN;  // tests' fixed ids are below
  constexpr std::uint32_t kLast = 101;  // ids above 101 have ports in the ephemeral range
  std::random_device random;
  const std::uint32_t offset = random() % (kLast - kFirst + 1);
  for (std::uint32_t i = 0; i <= kLast - kFirst; ++i) {
    const std::uint32_t domain = kFirst + (offset + i) % (kLast - kFirst + 1);
    const std::string path = "/tmp/viewplan-domain-" + std::to_string(domain) + ".lock";
    const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) continue;
    if (flock(fd, LOCK_EX | LOCK_NB) == 0) {
      DomainLease lease;
      lease.domain = domain;
      lease.fd = fd;
      return lease;
    }
    close(fd);
  }
  throw std::runtime_error("every DDS domain id from " + std::to_string(kFirst) + " to " +
                           std::to_string(kLast) + " is held by another viewplan run");
}

}  // namespace viewplan::cli
