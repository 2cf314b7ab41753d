// What the services' unit tests share: the paper's settings on a coarse grid, a scene
// with far landmarks, temporary folders.
#pragma once

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "viewplan/core/scenario.hpp"
#include "viewplan/services/run_settings.hpp"
#include "viewplan/transport/transport.hpp"

namespace viewplan::services {

inline RunSettings PaperSettings(core::Strategy strategy, std::uint64_t seed) {
  RunSettings settings;
  settings.scenario_path = "(in memory)";
  settings.scenario = core::PaperDynamicScenario();
  // A coarser grid keeps the test in seconds; equality does not depend on it.
  settings.scenario.grid.resolution_deg = 3.0;
  settings.strategy = strategy;
  settings.seed = seed;
  return settings;
}

/// The paper's dynamic scene with its four landmarks moved 60-80 m away, where the wide
/// camera's measured depth is often negative (its noise is Gaussian along the ray).
inline core::Scenario FarLandmarkScenario() {
  core::Scenario scenario = core::PaperDynamicScenario();
  const core::Vector3d far[] = {{70, 30, 0.5}, {75, -25, 0.5}, {-50, 45, 0.5}, {-50, -45, 0.5}};
  int next = 0;
  for (core::FeatureSpec& feature : scenario.features) {
    if (feature.kind == core::FeatureKind::kLandmark && next < 4) feature.position = far[next++];
  }
  return scenario;
}

/// A service's participant and a spy's beside it on one in-memory network: the spy feeds
/// the service and keeps what it sends (a service's unit test derives its fixture from this,
/// then constructs the service on `own`).
struct ServiceAndSpy {
  explicit ServiceAndSpy(const std::string& service_name)
      : network(transport::CreateInProcessNetwork()),
        own(transport::CreateInProcessParticipant(network, {0, service_name})),
        spy(transport::CreateInProcessParticipant(network, {0, "spy"})) {}
  /// Lets what either side wrote reach the other's handlers: a few dispatch rounds each.
  void Exchange() const {
    for (int i = 0; i < 3; ++i) {
      own->Dispatch(std::chrono::milliseconds(1));
      spy->Dispatch(std::chrono::milliseconds(1));
    }
  }

  std::shared_ptr<transport::InProcessNetwork> network;
  std::unique_ptr<transport::Participant> own, spy;
};

inline std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

inline std::filesystem::path TemporaryDirectory(const std::string& name) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("viewplan-services-test-" + name + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(path);
  return path;
}

}  // namespace viewplan::services
