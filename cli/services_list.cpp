#include "services_list.hpp"

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "viewplan/services/service_registry.hpp"
#include "viewplan/services/setting_options.hpp"

namespace viewplan::cli {

CLI::App* AddRunDescriptionCommand(CLI::App& app, const std::string& name, const std::string& help,
                                   services::RunSettings& settings) {
  CLI::App* command = app.add_subcommand(name, help);
  services::AddSettingOptions(*command, settings, {"scenario", "strategy"},
                              /*from_environment=*/false);
  return command;
}

bool LoadRunDescription(const std::string& name, services::RunSettings& settings) {
  try {
    services::LoadAndCheckSettings(settings);
    return true;
  } catch (const std::exception& error) {
    std::cerr << "viewplan " << name << ": " << error.what() << "\n";
    return false;
  }
}

CLI::App* AddServicesCommand(CLI::App& app, ServicesListOptions& options) {
  return AddRunDescriptionCommand(
      app, "services",
      "print the services a run has, one a line: NAME EXECUTABLE [ARGUMENTS...], in the order "
      "`viewplan run` starts them (for scripts that start them themselves)",
      options.settings);
}

int ListServices(ServicesListOptions& options) {
  if (!LoadRunDescription("services", options.settings)) return 2;
  for (const services::ServiceSpec& spec :
       services::ServicesOf(options.settings.strategy, options.settings.scenario)) {
    std::cout << spec.name << ' ' << spec.executable;
    for (const std::string& argument : spec.arguments) std::cout << ' ' << argument;
    std::cout << '\n';
  }
  return 0;
}

}  // namespace viewplan::cli
