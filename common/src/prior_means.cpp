#include "viewplan/core/prior_means.hpp"

#include <random>

#include "viewplan/core/world.hpp"

namespace viewplan::core {

PriorMeans PriorMeansOf(const Scenario& scenario, std::uint64_t seed) {
  PriorMeans means{scenario.walk.start_foot, {}};
  means.features.reserve(scenario.features.size());
  for (const FeatureSpec& feature : scenario.features) means.features.push_back(feature.position);
  const FilterConfig& filter = scenario.filter;
  if (filter.initial_error == InitialError::kZero) return means;

  std::mt19937_64 rng(StreamSeed(seed, kInitialErrorStream));
  std::normal_distribution<double> normal(0.0, 1.0);
  means.start_foot.x += filter.robot_position_sigma * normal(rng);
  means.start_foot.y += filter.robot_position_sigma * normal(rng);
  means.start_foot.theta += filter.robot_heading_sigma * normal(rng);
  for (std::size_t i = 0; i < scenario.features.size(); ++i) {
    const bool landmark = scenario.features[i].kind == FeatureKind::kLandmark;
    const double sigma = landmark ? filter.landmark_sigma : filter.object_sigma;
    for (int axis = 0; axis < 3; ++axis) means.features[i](axis) += sigma * normal(rng);
  }
  return means;
}

}  // namespace viewplan::core
