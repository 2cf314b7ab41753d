// The estimator's checkpoint (docs/reliability.md): after each instant it estimates in a
// real-time run it writes its filters to a file, so that when it is killed and started
// again it resumes from the last state it published, exactly (every double in hex), and
// then catches up from its peers' backlogs. The file is replaced by rename, so a kill in
// the middle of a write leaves the previous checkpoint whole.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "viewplan/core/ekf.hpp"
#include "viewplan/services/run_settings.hpp"

namespace viewplan::services {

struct EstimatorCheckpoint {
  int instant = -1;  ///< the last instant estimated
  core::FilterState localization;
  std::optional<core::FilterState> tracker;
  core::Pose2 next_control;  ///< the control of instant + 1 (Estimate.next_control)
};

/// Writes `checkpoint` of the run `settings` describes to `path` (temporary file, rename).
/// Throws std::runtime_error naming the path on failure.
void WriteCheckpoint(const std::string& path, const RunSettings& settings,
                     const EstimatorCheckpoint& checkpoint);

/// The checkpoint at `path`, or nothing if there is none. Throws std::runtime_error naming
/// the file if it is damaged or of another run (strategy, seed or scenario).
std::optional<EstimatorCheckpoint> ReadCheckpoint(const std::string& path,
                                                  const RunSettings& settings);

}  // namespace viewplan::services
