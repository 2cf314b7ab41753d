// viewplan_estimator: the strategy's estimator, a coupled EKF (S1/S2) or the decoupled
// localization filter and object tracker (S3). Publishes the estimates the planners need.
#include "viewplan/services/service_main.hpp"

int main(int argc, char** argv) {
  CLI::App app{"viewplan_estimator: the hybrid EKF(s) of a viewplan run"};
  viewplan::services::ProcessOptions options;
  viewplan::services::AddRunOptions(app, options);
  VIEWPLAN_CLI_PARSE(app, argc, argv);
  return viewplan::services::RunServiceProcess("estimator", options);
}
