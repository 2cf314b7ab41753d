// viewplan_assigner: strategy S4's assignment. Reads every task planner's bid for an
// instant (viewplan/plan/bids), gives each camera the task that maximizes the summed gain
// (with hysteresis) and commands it to that task's direction.
#include "viewplan/services/service_main.hpp"

int main(int argc, char** argv) {
  CLI::App app{"viewplan_assigner: S4's camera-to-task assignment in a viewplan run"};
  viewplan::services::ProcessOptions options;
  viewplan::services::AddRunOptions(app, options);
  VIEWPLAN_CLI_PARSE(app, argc, argv);
  return viewplan::services::RunServiceProcess("assigner", options);
}
