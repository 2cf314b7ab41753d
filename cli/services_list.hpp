// `viewplan services`: the services a run of a strategy on a scenario has, one a line as
//   NAME EXECUTABLE [ARGUMENTS...]
// (e.g. `camera/wide viewplan_camera --name wide`), in the order `viewplan run` starts
// them. Each service's own registration says which of its services a run has
// (service_registry.hpp); scripts that start a run's services themselves (the tests that
// supervise with --external-services, the two-host and lost-link tests) read this list
// instead of writing one.
#pragma once

#include "viewplan/services/run_settings.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace viewplan::cli {

struct ServicesListOptions {
  services::RunSettings settings;  ///< its scenario and strategy (the one settings list)
};

/// Adds `viewplan services` and its options (filling `options`) to `app`.
CLI::App* AddServicesCommand(CLI::App& app, ServicesListOptions& options);

/// Prints the list; 0, or 2 (said on stderr, naming the setting) for a bad scenario or a
/// strategy the scenario refuses.
int ListServices(ServicesListOptions& options);

}  // namespace viewplan::cli
