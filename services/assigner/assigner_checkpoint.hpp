// S4's assigner's checkpoint (docs/reliability.md): after each instant it assigns in a
// real-time run with restarts it writes that instant and each camera's task, so that when
// it is killed and started again it takes up the assignment where it left it: the
// hysteresis of core::AssignCameras is against the last assignment. Replaced by rename, so
// a kill during a write leaves the previous one whole.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "viewplan/services/run_settings.hpp"

namespace viewplan::services {

struct AssignerCheckpoint {
  int instant = -1;                 ///< the last instant assigned
  std::vector<int> task_of_camera;  ///< its assignment, as core::CameraAssignment has it
};

/// Writes `checkpoint` of the run `settings` describes to `path`. Throws std::runtime_error
/// naming the path on failure.
void WriteAssignerCheckpoint(const std::string& path, const RunSettings& settings,
                             const AssignerCheckpoint& checkpoint);

/// The checkpoint at `path`, or nothing if there is none. Throws std::runtime_error naming
/// the file if it is damaged or of another run (strategy, seed, scenario, camera count).
std::optional<AssignerCheckpoint> ReadAssignerCheckpoint(const std::string& path,
                                                         const RunSettings& settings);

}  // namespace viewplan::services
