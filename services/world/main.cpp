// viewplan_world: owns the simulated truth of a run (the walk, the objects' motion) and
// advances it instant by instant: in lockstep when both cameras' commands for the next
// instant are in, in real time on a clock. Publishes ticks and ground truth.
#include "viewplan/services/service_main.hpp"

int main(int argc, char** argv) {
  CLI::App app{"viewplan_world: the simulated world of a viewplan run (ticks, ground truth)"};
  viewplan::services::ProcessOptions options;
  viewplan::services::AddRunOptions(app, options);
  VIEWPLAN_CLI_PARSE(app, argc, argv);
  return viewplan::services::RunServiceProcess("world", options);
}
