// What the services' unit tests share: the paper's settings on a coarse grid, a scene
// with far landmarks, temporary folders.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "viewplan/core/scenario.hpp"
#include "viewplan/services/run_settings.hpp"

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
