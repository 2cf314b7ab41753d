#include "viewplan/services/service_main.hpp"

#include <atomic>
#include <csignal>
#include <iostream>

#include "viewplan/core/scenario_yaml.hpp"
#include "viewplan/services/ros_outputs.hpp"
#include "viewplan/services/service_registry.hpp"

namespace viewplan::services {

namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};

extern "C" void OnSignal(int signal_number) {
  g_signal = signal_number;
  g_stop = true;
}

}  // namespace

void AddRunOptions(CLI::App& app, ProcessOptions& options) {
  app.add_option("--scenario", options.scenario_path, "scenario YAML file")->capture_default_str();
  app.add_option("--strategy", options.strategy, "S1, S2 or S3")->capture_default_str();
  app.add_option("--seed", options.seed, "run seed (walk and camera noise)")->capture_default_str();
  app.add_option("--domain", options.domain, "DDS domain id of the run (0-232)")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  app.add_option("--mode", options.mode, "lockstep or realtime")->capture_default_str();
  app.add_option("--rate", options.rate_hz, "real-time mode: instants per second")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--timeout", options.timeout_s,
                 "lockstep: seconds to wait for an expected message before failing")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--ros-namespace", options.ros_namespace,
                 "namespace of the ROS 2 topics (rt/<namespace>/...)")
      ->capture_default_str();
  app.add_flag("--accept-external-commands", options.accept_external_commands,
               "cameras: take pan/tilt from rt/<ns>/camera/<name>/external_command "
               "(sensor_msgs/JointState) once one has come");
  app.add_option("--ros-subscribers", options.ros_subscribers,
                 "report READY only when every ROS 2 topic of this service has this many "
                 "subscribers")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  app.add_option("--timing-dir", options.timing_dir,
                 "write this service's receive and compute times to DIR/<service>.csv when "
                 "the run stops (viewplan bench latency)");
  app.add_option("--checkpoint", options.checkpoint_path,
                 "estimator: keep its filters in FILE after every instant and resume from it "
                 "when started again (real time; `viewplan run --restarts` gives it one)");
}

int RunServiceProcess(const std::string& name, const ProcessOptions& options) {
  RunSettings settings;
  try {
    settings.scenario_path = options.scenario_path;
    settings.scenario = LoadScenarioFile(options.scenario_path);
    settings.strategy = ParseStrategy(options.strategy);
    settings.seed = options.seed;
    settings.mode = ParseMode(options.mode);
    settings.rate_hz = options.rate_hz;
    settings.timeout = std::chrono::milliseconds(static_cast<long>(options.timeout_s * 1000.0));
    ros::CheckNamespace(options.ros_namespace);
    settings.ros_namespace = options.ros_namespace;
    settings.accept_external_commands = options.accept_external_commands;
    settings.ros_subscribers = options.ros_subscribers;
    settings.timing_dir = options.timing_dir;
    settings.checkpoint_path = options.checkpoint_path;
  } catch (const std::exception& error) {
    std::cerr << name << ": " << error.what() << "\n";
    return kExitUsage;
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  try {
    auto participant = transport::CreateDdsParticipant({options.domain, name});
    std::unique_ptr<Service> service = MakeService(name, *participant, settings, options.out_dir);
    LoopOptions loop;
    loop.name = name;
    loop.mode = settings.mode;
    loop.timeout = settings.timeout;
    loop.rate_hz = settings.rate_hz;
    loop.settings = &settings;
    loop.ros_subscribers = settings.ros_subscribers;
    loop.timing_path = TimingPath(settings, name);
    return RunService(*participant, *service, loop, g_stop, g_signal);
  } catch (const std::invalid_argument& error) {
    std::cerr << name << ": " << error.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& error) {
    std::cerr << name << ": " << error.what() << "\n";
    return kExitFailed;
  }
}

}  // namespace viewplan::services
