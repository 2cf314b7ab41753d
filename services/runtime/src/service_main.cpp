#include "viewplan/services/service_main.hpp"

#include <malloc.h>

#include <atomic>
#include <csignal>
#include <iostream>

#include "viewplan/services/run_faults.hpp"
#include "viewplan/services/service_registry.hpp"
#include "viewplan/services/setting_options.hpp"
#include "viewplan/transport/ros_graph.hpp"
#include "viewplan/transport/transport.hpp"

namespace viewplan::services {

namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};

extern "C" void OnServiceSignal(int signal_number) {
  g_signal = signal_number;
  g_stop = true;
}

/// Real-time Linux practice for the heap: large blocks (a covariance of a large map is
/// megabytes, copied as the filter grows, an estimate on the wire too) come from the heap,
/// not from a fresh mmap each, and freed memory is kept, not trimmed: otherwise every such
/// allocation faults its pages in again (a third of the live estimator's time on floor_1000
/// at 100 Hz, docs/benchmarks.md). The process keeps its peak heap.
void KeepHeapPagesMapped() {
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, -1);
}

}  // namespace

void AddRunOptions(CLI::App& app, ProcessOptions& options) {
  AddSettingOptions(app, options.settings, AllSettings(), /*from_environment=*/true);
  app.add_flag_callback(
      "--dds-vendor",
      [] {
        std::cout << transport::DdsVendorName() << "\n";
        throw CLI::Success();
      },
      "print the DDS vendor this executable was built with (cyclonedds or fastdds) and exit");
}

int RunServiceOn(std::unique_ptr<transport::Participant>& participant, const std::string& name,
                 const RunSettings& settings, const std::string& out_dir,
                 const std::atomic<bool>& stop, const std::atomic<int>& signal_number) {
  const RunFaults faults(name, settings, participant);
  const transport::RosGraphPresence ros_node(
      *participant, {RosNodeNameOf(name), settings.ros_namespace}, settings.ros_distro);
  std::unique_ptr<Service> service = MakeService(name, *participant, settings, out_dir);
  return RunService(*participant, *service, LoopOptionsFor(name, settings), stop, signal_number);
}

int RunServiceProcess(const std::string& name, const ProcessOptions& options) {
  RunSettings settings = options.settings;
  try {
    LoadAndCheckSettings(settings);
  } catch (const std::exception& error) {
    std::cerr << name << ": " << error.what() << "\n";
    return kExitUsage;
  }
  std::signal(SIGINT, OnServiceSignal);
  std::signal(SIGTERM, OnServiceSignal);
  KeepHeapPagesMapped();
  try {
    std::unique_ptr<transport::Participant> participant =
        transport::CreateDdsParticipant({settings.domain, name, !settings.udp_only});
    return RunServiceOn(participant, name, settings, options.out_dir, g_stop, g_signal);
  } catch (const std::invalid_argument& error) {
    std::cerr << name << ": " << error.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& error) {
    std::cerr << name << ": " << error.what() << "\n";
    return kExitFailed;
  }
}

}  // namespace viewplan::services
