// The planning problems of the two kinds of task: self-localization (eqs. 1, 2) and the
// tracking of one object (eqs. 3, 4). Every strategy's planner plans with these.
#pragma once

#include <cstdint>
#include <optional>

#include "viewplan/core/planner.hpp"

namespace viewplan::core {

/// Eq. (2)'s problem: the robot's block of `predicted` (a state with the robot), measured
/// by eq. (1). The problem's camera is left for the caller.
PlanningProblem SelfLocalizationProblem(const FilterState& predicted, const WalkConfig& walk);

/// Eq. (4)'s problem: the position block of object `target` of `predicted`, measured by
/// eq. (3); `consider` is the robot pose when `predicted` does not hold the robot. The
/// problem's camera is left for the caller.
PlanningProblem ObjectTrackingProblem(const FilterState& predicted, const WalkConfig& walk,
                                      std::uint32_t target, std::optional<RobotPrior> consider);

/// (v - v') / v of a plan: the decrease of the task's measure relative to the measure, 0
/// when the measure is 0. The tasks' measures have different scales, so S1/S2's task
/// decision and S4's assignment compare these (DESIGN.md §2).
double RelativeGain(const PlanResult& plan);

}  // namespace viewplan::core
