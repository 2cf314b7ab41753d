// Where the filters' means start (filter.initial_error, scenario.hpp). A filter's prior is a
// Gaussian about its initial mean with the covariance of FilterConfig's sigmas. Started at
// the truth (kZero, the paper's figures) its initial error is zero whatever the prior says,
// and its NEES starts low; started at a draw of the prior about the truth (kSampled) the
// initial error is what the prior says, as a consistency test wants (docs/results.md,
// "Filter consistency").
#pragma once

#include <cstdint>
#include <vector>

#include "viewplan/core/geometry.hpp"
#include "viewplan/core/scenario.hpp"

namespace viewplan::core {

/// The run's stream of the initial errors (StreamSeed, world.hpp): its own, so that the
/// world's and the cameras' noise are the same whatever filter.initial_error is.
inline constexpr std::uint64_t kInitialErrorStream = 1000;

struct PriorMeans {
  Pose2 start_foot;                ///< the robot's start foot
  std::vector<Vector3d> features;  ///< each feature's position, in scenario.features' order
};

/// The truth (kZero), or a draw about it (kSampled, from `seed`'s kInitialErrorStream):
/// the start foot's x and y with robot_position_sigma and its heading with
/// robot_heading_sigma, each landmark's position with landmark_sigma, each object's with
/// object_sigma, drawn in that order. Every filter that holds a feature starts it at the
/// same mean. An object's velocity is not here: it starts at zero either way.
PriorMeans PriorMeansOf(const Scenario& scenario, std::uint64_t seed);

}  // namespace viewplan::core
