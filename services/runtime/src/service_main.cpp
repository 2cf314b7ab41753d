#include "viewplan/services/service_main.hpp"

#include <atomic>
#include <csignal>
#include <iostream>

#include "viewplan/services/run_faults.hpp"
#include "viewplan/services/service_registry.hpp"
#include "viewplan/services/setting_options.hpp"
#include "viewplan/transport/transport.hpp"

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
  AddSettingOptions(app, options.settings, AllSettings(), /*from_environment=*/true);
  app.add_flag_callback(
      "--dds-vendor",
      [] {
        std::cout << transport::DdsVendorName() << "\n";
        throw CLI::Success();
      },
      "print the DDS vendor this executable was built with (cyclonedds or fastdds) and exit");
}

int RunServiceProcess(const std::string& name, const ProcessOptions& options) {
  RunSettings settings = options.settings;
  try {
    LoadAndCheckSettings(settings);
  } catch (const std::exception& error) {
    std::cerr << name << ": " << error.what() << "\n";
    return kExitUsage;
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  try {
    std::unique_ptr<transport::Participant> participant =
        transport::CreateDdsParticipant({settings.domain, name, !settings.udp_only});
    const RunFaults faults(name, settings, participant);
    std::unique_ptr<Service> service = MakeService(name, *participant, settings, options.out_dir);
    return RunService(*participant, *service, LoopOptionsFor(name, settings), g_stop, g_signal);
  } catch (const std::invalid_argument& error) {
    std::cerr << name << ": " << error.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& error) {
    std::cerr << name << ": " << error.what() << "\n";
    return kExitFailed;
  }
}

}  // namespace viewplan::services
