// One run of a strategy in one process: the World (truth and the simulated cameras), the
// Estimator (coupled for S1/S2, decoupled for S3) and the ViewPlanner (the sl and ot
// planners, and for S1/S2 the task decision), which the services own one each, wired
// together by Simulate().
#pragma once

#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "viewplan/core/estimator.hpp"
#include "viewplan/core/run_record.hpp"
#include "viewplan/core/scenario.hpp"
#include "viewplan/core/view_planner.hpp"
#include "viewplan/core/world.hpp"

namespace viewplan::core {

/// What `camera` measures of `truth` from `direction`, drawing its noise from
/// `rng`. The image model's comes from the imaging library (imaging::ObserverFor), which the
/// core does not link.
using CameraObserver = std::function<std::vector<Observation>(
    CameraIndex camera, const Truth& truth, const ViewDirection& direction, std::mt19937_64& rng)>;

/// core::Observe with each camera's intrinsics: the geometric model. Throws
/// std::invalid_argument when a camera of `scenario` has another model.
CameraObserver GeometricObserver(const Scenario& scenario);

/// A whole run of `strategy` on `scenario` for `seed`, in this process; the cameras measure
/// through `observe` (GeometricObserver(scenario) when empty).
RunResult Simulate(const Scenario& scenario, Strategy strategy, std::uint64_t seed,
                   const CameraObserver& observe = {});

}  // namespace viewplan::core
