// Which task each camera serves this instant: the assignment of issue 20's strategy S4.
// Every camera serves one task; a task may get several cameras or none. Each task's planner
// predicts the relative gain (v - v')/v (DESIGN.md §2's task decision, of the paper's measures
// of eqs. 1 and 3) it would get from every set of cameras, each camera at the direction
// that planner chose for it; the assignment maximizes their sum. The gains of one task are
// not additive over cameras (a second camera on a task adds less than the first), so this
// is not a matching: each task's gain is given per subset of cameras.
//
// Three solvers: by enumeration of all M^N assignments (the reference), exact by dynamic
// programming over subsets (O(M 3^N), what S4 uses for a few cameras), and greedy by
// marginal gain (O(M N^2); for monotone submodular gains at least half the optimum, and
// its loss is what tests and benchmarks measure).
#pragma once

#include <cstdint>
#include <vector>

namespace viewplan::core {

/// The cameras' subsets are bit masks: bit c is camera c.
using CameraSet = std::uint32_t;

/// gains[t][S]: task t's predicted relative gain from the cameras of S; gains[t][0] = 0.
struct AssignmentProblem {
  int cameras = 0;                         ///< N, at most kMaxAssignedCameras
  std::vector<std::vector<double>> gains;  ///< M tasks x 2^N subsets
};

inline constexpr int kMaxAssignedCameras = 12;

struct Assignment {
  std::vector<int> task_of_camera;  ///< N entries, each a task index
  double gain = 0.0;                ///< the summed gain of the tasks
  bool operator==(const Assignment&) const = default;
};

/// Throws std::invalid_argument unless the problem has 1 to kMaxAssignedCameras cameras,
/// at least one task, 2^N finite gains per task and gains[t][0] = 0.
void CheckAssignmentProblem(const AssignmentProblem& problem);

/// The summed gain of `task_of_camera`: sum over tasks of gains[t][cameras given t].
double TotalGain(const AssignmentProblem& problem, const std::vector<int>& task_of_camera);

/// Every one of the M^N assignments; of equal gains, the first in lexicographic order of
/// task_of_camera.
Assignment AssignByEnumeration(const AssignmentProblem& problem);

/// The optimum by dynamic programming over subsets: best(t, S) = max over T within S of
/// best(t - 1, S \ T) + gains[t][T]. The same gain as AssignByEnumeration, to rounding; of
/// equal gains, cameras go to the earlier tasks.
Assignment AssignExactly(const AssignmentProblem& problem);

/// Cameras in turn (0 .. N-1), each to the task whose gain it raises most given the cameras
/// placed before it.
Assignment AssignGreedily(const AssignmentProblem& problem);

/// Hysteresis against flip-flopping: `previous` (of the last instant, if it is an
/// assignment of this problem's cameras and tasks) is kept unless `best` beats its gain
/// here by more than `margin` (relative: best.gain > (1 + margin) * previous gain).
Assignment KeepUnlessBeaten(const AssignmentProblem& problem, const Assignment& best,
                            const std::vector<int>& previous, double margin);

}  // namespace viewplan::core
