// `viewplan services`: the services a run of a strategy on a scenario has, one a line as
//   NAME EXECUTABLE [ARGUMENTS...]
// (e.g. `camera/wide viewplan_camera --name wide`), in the order `viewplan run` starts
// them. Each service's own registration says which of its services a run has
// (service_registry.hpp); scripts that start a run's services themselves (the tests that
// supervise with --external-services, the two-host and lost-link tests) read this list
// instead of writing one.
#pragma once

#include <string>

#include "viewplan/services/run_settings.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace viewplan::cli {

struct ServicesListOptions {
  services::RunSettings settings;  ///< its scenario and strategy (the one settings list)
};

/// Adds the subcommand `name`, which describes one run by its scenario and strategy (filling
/// `settings`), to `app`: `viewplan services` and `viewplan compose`.
CLI::App* AddRunDescriptionCommand(CLI::App& app, const std::string& name, const std::string& help,
                                   services::RunSettings& settings);

/// Loads and checks `settings`; false, said on stderr as "viewplan NAME: why", if they are bad.
bool LoadRunDescription(const std::string& name, services::RunSettings& settings);

/// Adds `viewplan services` and its options (filling `options`) to `app`.
CLI::App* AddServicesCommand(CLI::App& app, ServicesListOptions& options);

/// Prints the list; 0, or 2 (said on stderr, naming the setting) for a bad scenario or a
/// strategy the scenario refuses.
int ListServices(ServicesListOptions& options);

}  // namespace viewplan::cli
