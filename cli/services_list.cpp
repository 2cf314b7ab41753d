#include "services_list.hpp"

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "viewplan/services/service_registry.hpp"
#include "viewplan/services/setting_options.hpp"

namespace viewplan::cli {

CLI::App* AddServicesCommand(CLI::App& app, ServicesListOptions& options) {
  CLI::App* command = app.add_subcommand(
      "services",
      "print the services a run has, one a line: NAME EXECUTABLE [ARGUMENTS...], in the order "
      "`viewplan run` starts them (for scripts that start them themselves)");
  services::AddSettingOptions(*command, options.settings, {"scenario", "strategy"},
                              /*from_environment=*/false);
  return command;
}

int ListServices(ServicesListOptions& options) {
  try {
    services::LoadAndCheckSettings(options.settings);
  } catch (const std::exception& error) {
    std::cerr << "viewplan services: " << error.what() << "\n";
    return 2;
  }
  for (const services::ServiceSpec& spec :
       services::ServicesOf(options.settings.strategy, options.settings.scenario)) {
    std::cout << spec.name << ' ' << spec.executable;
    for (const std::string& argument : spec.arguments) std::cout << ' ' << argument;
    std::cout << '\n';
  }
  return 0;
}

}  // namespace viewplan::cli
