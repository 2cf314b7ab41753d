#include "viewplan/core/camera_assignment.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace viewplan::core {

namespace {

std::size_t Subsets(int cameras) { return std::size_t{1} << cameras; }

// The cameras of each task under `task_of_camera`.
std::vector<CameraSet> CamerasOfTasks(std::size_t tasks, const std::vector<int>& task_of_camera) {
  std::vector<CameraSet> sets(tasks, 0);
  for (std::size_t c = 0; c < task_of_camera.size(); ++c) {
    sets[static_cast<std::size_t>(task_of_camera[c])] |= CameraSet{1} << c;
  }
  return sets;
}

bool IsAssignmentOf(const AssignmentProblem& problem, const std::vector<int>& task_of_camera) {
  if (task_of_camera.size() != static_cast<std::size_t>(problem.cameras)) return false;
  for (const int task : task_of_camera) {
    if (task < 0 || static_cast<std::size_t>(task) >= problem.gains.size()) return false;
  }
  return true;
}

Assignment Scored(const AssignmentProblem& problem, std::vector<int> task_of_camera) {
  const double gain = TotalGain(problem, task_of_camera);
  return {std::move(task_of_camera), gain};
}

}  // namespace

void CheckAssignmentProblem(const AssignmentProblem& problem) {
  if (problem.cameras < 1 || problem.cameras > kMaxAssignedCameras) {
    throw std::invalid_argument("camera assignment: " + std::to_string(problem.cameras) +
                                " cameras (1 to " + std::to_string(kMaxAssignedCameras) + ")");
  }
  if (problem.gains.empty()) throw std::invalid_argument("camera assignment: no task");
  for (std::size_t t = 0; t < problem.gains.size(); ++t) {
    const std::vector<double>& gains = problem.gains[t];
    const std::string task = "camera assignment: task " + std::to_string(t);
    if (gains.size() != Subsets(problem.cameras)) {
      throw std::invalid_argument(task + " has " + std::to_string(gains.size()) +
                                  " gains, not one per subset of cameras (" +
                                  std::to_string(Subsets(problem.cameras)) + ")");
    }
    for (const double gain : gains) {
      if (!std::isfinite(gain))
        throw std::invalid_argument(task + " has a gain that is not finite");
    }
    if (gains[0] != 0.0) throw std::invalid_argument(task + " gains something from no camera");
  }
}

double TotalGain(const AssignmentProblem& problem, const std::vector<int>& task_of_camera) {
  const std::vector<CameraSet> sets = CamerasOfTasks(problem.gains.size(), task_of_camera);
  double total = 0.0;
  for (std::size_t t = 0; t < sets.size(); ++t) total += problem.gains[t][sets[t]];
  return total;
}

Assignment AssignByEnumeration(const AssignmentProblem& problem) {
  CheckAssignmentProblem(problem);
  const auto tasks = static_cast<int>(problem.gains.size());
  std::vector<int> candidate(static_cast<std::size_t>(problem.cameras), 0);
  Assignment best = Scored(problem, candidate);
  // Count through the M^N assignments in base M, camera 0 the most significant digit, so
  // that they come in lexicographic order.
  while (true) {
    int digit = problem.cameras - 1;
    while (digit >= 0 && candidate[static_cast<std::size_t>(digit)] == tasks - 1) {
      candidate[static_cast<std::size_t>(digit--)] = 0;
    }
    if (digit < 0) return best;
    ++candidate[static_cast<std::size_t>(digit)];
    const double gain = TotalGain(problem, candidate);
    if (gain > best.gain) best = {candidate, gain};
  }
}

Assignment AssignExactly(const AssignmentProblem& problem) {
  CheckAssignmentProblem(problem);
  const std::size_t tasks = problem.gains.size();
  const CameraSet all = static_cast<CameraSet>(Subsets(problem.cameras) - 1);
  // best[t][S]: the most tasks 0..t can gain from the cameras of S (each camera of S to one
  // of them); chosen[t][S]: the cameras of S that task t takes in it.
  std::vector<std::vector<double>> best(tasks, std::vector<double>(all + 1));
  std::vector<std::vector<CameraSet>> chosen(tasks, std::vector<CameraSet>(all + 1));
  for (CameraSet set = 0; set <= all; ++set) {
    best[0][set] = problem.gains[0][set];
    chosen[0][set] = set;
  }
  for (std::size_t t = 1; t < tasks; ++t) {
    for (CameraSet set = 0; set <= all; ++set) {
      // Task t takes none of `set`, unless a subset `mine` gains strictly more: of equal
      // gains the cameras go to the earlier tasks (localization is task 0 in S4).
      best[t][set] = best[t - 1][set] + problem.gains[t][0];
      chosen[t][set] = 0;
      for (CameraSet mine = set; mine != 0; mine = (mine - 1) & set) {
        const double gain = best[t - 1][set & ~mine] + problem.gains[t][mine];
        if (gain > best[t][set]) {
          best[t][set] = gain;
          chosen[t][set] = mine;
        }
      }
    }
  }
  std::vector<int> task_of_camera(static_cast<std::size_t>(problem.cameras), 0);
  CameraSet left = all;
  for (std::size_t t = tasks; t-- > 0;) {
    const CameraSet mine = chosen[t][left];
    for (int c = 0; c < problem.cameras; ++c) {
      if (mine & (CameraSet{1} << c))
        task_of_camera[static_cast<std::size_t>(c)] = static_cast<int>(t);
    }
    left &= ~mine;
  }
  return Scored(problem, std::move(task_of_camera));
}

Assignment AssignGreedily(const AssignmentProblem& problem) {
  CheckAssignmentProblem(problem);
  std::vector<CameraSet> sets(problem.gains.size(), 0);
  std::vector<int> task_of_camera(static_cast<std::size_t>(problem.cameras), 0);
  for (int c = 0; c < problem.cameras; ++c) {
    const CameraSet camera = CameraSet{1} << c;
    std::size_t best_task = 0;
    double best_rise = 0.0;
    for (std::size_t t = 0; t < sets.size(); ++t) {
      const double rise = problem.gains[t][sets[t] | camera] - problem.gains[t][sets[t]];
      if (t == 0 || rise > best_rise) {
        best_task = t;
        best_rise = rise;
      }
    }
    sets[best_task] |= camera;
    task_of_camera[static_cast<std::size_t>(c)] = static_cast<int>(best_task);
  }
  return Scored(problem, std::move(task_of_camera));
}

Assignment KeepUnlessBeaten(const AssignmentProblem& problem, const Assignment& best,
                            const std::vector<int>& previous, double margin) {
  if (!IsAssignmentOf(problem, previous)) return best;
  Assignment kept = Scored(problem, previous);
  return best.gain > (1.0 + margin) * kept.gain ? best : kept;
}

}  // namespace viewplan::core
