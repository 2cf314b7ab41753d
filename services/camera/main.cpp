// viewplan_camera --name NAME: one stereo camera of the scenario (wide, tele, or one the
// scenario adds) on its pan/tilt head. Applies its
// view command and publishes the stereo measurements of what is in its field of view.
#include "viewplan/services/service_main.hpp"

int main(int argc, char** argv) {
  CLI::App app{"viewplan_camera: one simulated stereo camera of a viewplan run"};
  viewplan::services::ProcessOptions options;
  viewplan::services::AddRunOptions(app, options);
  std::string name;
  app.add_option("--name", name, "which camera of the scenario: wide, tele, or one it adds")
      ->required();
  VIEWPLAN_CLI_PARSE(app, argc, argv);
  return viewplan::services::RunServiceProcess("camera/" + name, options);
}
