// viewplan_planner --task sl|ot|decide: a view-direction planner. In S3, `sl` plans the
// wide camera from the localization filter and `ot` the tele camera from the object
// tracker, each alone; in S1/S2, `decide` is the task-decision coordinator for both.
#include "viewplan/services/service_main.hpp"

int main(int argc, char** argv) {
  CLI::App app{"viewplan_planner: an information-gain view planner of a viewplan run"};
  viewplan::services::ProcessOptions options;
  viewplan::services::AddRunOptions(app, options);
  std::string task;
  app.add_option("--task", task, "sl, ot (S3) or decide (S1/S2)")
      ->required()
      ->check(CLI::IsMember({"sl", "ot", "decide"}));
  CLI11_PARSE(app, argc, argv);
  return viewplan::services::RunServiceProcess("planner/" + task, options);
}
