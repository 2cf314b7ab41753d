// viewplan_planner --task sl|ot|decide|object_<id>: a view-direction planner. In S3, `sl`
// plans the wide camera from the localization filter and `ot` the tele camera from the
// object tracker, each alone; in S1/S2, `decide` is the task-decision coordinator for both;
// in S4, `sl` and `object_<id>` (one per moving object) bid for both cameras, and
// viewplan_assigner assigns them.
// `--task none` fills a planner slot the strategy does not use (the second planner
// container of deploy/docker-compose.yml under S1/S2): it says so and exits 0.
#include <iostream>

#include "viewplan/services/service_main.hpp"

int main(int argc, char** argv) {
  CLI::App app{"viewplan_planner: an information-gain view planner of a viewplan run"};
  viewplan::services::ProcessOptions options;
  viewplan::services::AddRunOptions(app, options);
  std::string task;
  app.add_option("--task", task,
                 "sl, ot (S3), decide (S1/S2), object_<id> (S4: the moving object <id>), or none "
                 "(an unused slot)")
      ->required()
      ->check(CLI::IsMember({"sl", "ot", "decide", "none"}) |
              CLI::Validator(
                  [](std::string& name) {
                    const bool object =
                        name.rfind("object_", 0) == 0 && name.size() > 7 &&
                        name.find_first_not_of("0123456789", 7) == std::string::npos;
                    return object ? std::string() : "not object_<id>";
                  },
                  "object_<id>"));
  VIEWPLAN_CLI_PARSE(app, argc, argv);
  if (task == "none") {
    std::cout << "viewplan_planner: --task none: this strategy ("
              << viewplan::core::StrategyName(options.settings.strategy)
              << ") needs no planner here\n";
    return 0;
  }
  return viewplan::services::RunServiceProcess("planner/" + task, options);
}
