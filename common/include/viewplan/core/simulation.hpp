// One run of a strategy in one process: the World (truth and the simulated cameras), the
// Estimator (coupled for S1/S2, decoupled for S3) and the ViewPlanner (the sl and ot
// planners, and for S1/S2 the task decision), which the services own one each, wired
// together by Simulate().
#pragma once

#include <cstdint>

#include "viewplan/core/estimator.hpp"
#include "viewplan/core/run_record.hpp"
#include "viewplan/core/scenario.hpp"
#include "viewplan/core/view_planner.hpp"
#include "viewplan/core/world.hpp"

namespace viewplan::core {

/// A whole run of `strategy` on `scenario` for `seed`, in this process.
RunResult Simulate(const Scenario& scenario, Strategy strategy, std::uint64_t seed);

}  // namespace viewplan::core
