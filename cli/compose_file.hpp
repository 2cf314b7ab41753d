// `viewplan compose`: the compose file of one run, every service in its own container, made
// from the services the run has (ServicesOf: its cameras, planners, assigner), so that any
// scenario and strategy runs in containers (issue 40). deploy/docker-compose.yml and
// deploy/docker-compose.secure.yml are its output for the paper's S3 run, which a lint test
// checks (tests/compose/compose_services_check.py).
#pragma once

#include <string>

#include "viewplan/services/run_settings.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace viewplan::cli {

struct ComposeOptions {
  services::RunSettings settings;     ///< its scenario and strategy (the one settings list)
  std::string vendor = "cyclonedds";  ///< the image the file runs unless VIEWPLAN_DDS says
  bool secure = false;  ///< the DDS Security overlay instead of the stack (docs/deploy.md)
};

/// Adds `viewplan compose` and its options (filling `options`) to `app`.
CLI::App* AddComposeCommand(CLI::App& app, ComposeOptions& options);

/// The compose file (or with `secure`, its security overlay) of the run `options` names.
/// `settings` must be loaded (LoadAndCheckSettings).
std::string ComposeFile(const ComposeOptions& options);

/// Prints ComposeFile to standard output; 0, or 2 (said on stderr, naming the setting) for
/// a bad scenario or a strategy the scenario refuses.
int WriteComposeFile(ComposeOptions& options);

}  // namespace viewplan::cli
