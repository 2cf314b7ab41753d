// Scenes of any size for the benchmarks: the paper's dynamic world with more landmarks and
// objects, placed at random (seeded) along both sides of the walk.
#pragma once

#include <random>
#include <vector>

#include "viewplan/core/scenario.hpp"

namespace viewplan::bench {

/// The paper's dynamic scene with `landmarks` landmarks (the paper's four first, then more
/// 2.5 to 5 m either side of the path, 0.2 to 1.2 m high, over its 10 m) and `objects`
/// objects (the paper's first, then more beside the path walking against the robot at
/// 3 cm per step), on a grid of `resolution_deg`.
inline core::Scenario ScaledScene(int landmarks, int objects, double resolution_deg) {
  using core::FeatureKind;
  using core::FeatureSpec;
  core::Scenario scenario = core::PaperDynamicScenario();
  scenario.name = "scaled";
  scenario.grid.resolution_deg = resolution_deg;
  std::vector<FeatureSpec> features;
  int added_landmarks = 0, added_objects = 0;
  for (const FeatureSpec& feature : scenario.features) {
    if (feature.kind == FeatureKind::kLandmark && added_landmarks < landmarks) {
      features.push_back(feature);
      ++added_landmarks;
    }
    if (feature.kind == FeatureKind::kObject && added_objects < objects) {
      features.push_back(feature);
      ++added_objects;
    }
  }
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> x(-1.0, 9.0), side(2.5, 5.0), z(0.2, 1.2);
  std::uint32_t id = 1000;
  for (; added_landmarks < landmarks; ++added_landmarks) {
    const double y = (added_landmarks % 2 == 0 ? 1.0 : -1.0) * side(rng) + 1.0;
    features.push_back({id++, FeatureKind::kLandmark, {x(rng), y, z(rng)}, core::Vector3d::Zero()});
  }
  for (; added_objects < objects; ++added_objects) {
    const double y = (added_objects % 2 == 0 ? 1.0 : -1.0) * side(rng) + 1.0;
    features.push_back(
        {id++, FeatureKind::kObject, {x(rng), y, 0.5}, core::Vector3d(-0.03, 0.0, 0.0)});
  }
  scenario.features = features;
  return scenario;
}

}  // namespace viewplan::bench
