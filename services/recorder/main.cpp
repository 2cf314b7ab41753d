// viewplan_recorder: collects truth, estimates, commands and measurements of a run and
// writes its per-instant CSV and summary JSON into --out/runs.
#include "viewplan/services/service_main.hpp"

int main(int argc, char** argv) {
  CLI::App app{"viewplan_recorder: writes the results of a viewplan run"};
  viewplan::services::ProcessOptions options;
  viewplan::services::AddRunOptions(app, options);
  app.add_option("--out", options.out_dir, "results folder")->capture_default_str();
  VIEWPLAN_CLI_PARSE(app, argc, argv);
  return viewplan::services::RunServiceProcess("recorder", options);
}
