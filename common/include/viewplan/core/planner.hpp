// The information-gain view planner (paper eqs. 2 and 4): over a grid of pan/tilt
// directions, the one whose predicted measurement most decreases the task's measure.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>

#include "viewplan/core/ekf.hpp"

namespace viewplan::core {

/// Candidate directions, relative to the body heading. Defaults: DESIGN.md §2.
struct ViewGrid {
  double pan_min_deg = -150.0;
  double pan_max_deg = 150.0;
  double tilt_min_deg = -60.0;
  double tilt_max_deg = 30.0;
  double resolution_deg = 1.0;
  /// Largest change of pan or of tilt from one instant to the next; none by default (as
  /// in the paper).
  std::optional<double> max_slew_deg;
  /// The planner counts a feature as visible only this far inside the image border
  /// (as an angle from the border). Ties go to the smallest head motion, which puts the
  /// chosen direction at the edge of the directions that see a set; without a margin
  /// the smallest pose error then takes the feature out of view (assumption).
  double visibility_margin_deg = 2.0;

  bool operator==(const ViewGrid&) const = default;
};

struct ViewDirection {
  double pan = 0.0;   ///< [rad], + to the left
  double tilt = 0.0;  ///< [rad], + up
};

/// What one camera's planner decides about.
struct PlanningProblem {
  const FilterState* predicted = nullptr;  ///< the prior at the instant planned for
  const WalkConfig* walk = nullptr;
  const StereoIntrinsics* camera = nullptr;
  /// A second camera fixed to the first (strategy S1): both look in the same direction and
  /// both measurements count. Its observations feed the same features (`usable`).
  const StereoIntrinsics* coupled_camera = nullptr;
  /// For a state without the robot: the robot pose, as a consider parameter.
  std::optional<RobotPrior> consider;
  /// Which features this camera's observations would feed to the filter.
  std::function<bool(const FeatureSlot&)> usable;
  /// The task's measure v (eq. 1 or 3) reads one 3x3 block of `predicted`'s covariance,
  /// the one at this offset: the robot's (0) or an object's position.
  int measured_offset = 0;
  std::function<double(const Matrix3d& block)> measure;
};

struct PlanResult {
  ViewDirection direction;
  double information_before = 0.0;  ///< v^s: the measure of the prior
  double information_after = 0.0;   ///< v^{s+1|s} at the chosen direction
  double gain = 0.0;                ///< v^s - v^{s+1|s} >= 0
  int candidates = 0;               ///< directions within the slew limit
  int covariance_updates = 0;       ///< predicted updates actually computed
};

enum class PlannerMode {
  /// Exact, by branch and bound over rectangles of the grid: a rectangle's cameras see no
  /// more than the features in its visibility cone, and more features never lower the
  /// gain (see planner.cpp), so the gain of that set bounds every direction inside; a
  /// rectangle whose bound is below the best direction found so far is not searched.
  kBranchAndBound,
  /// A feature's information does not depend on where in the image it falls (the camera's
  /// line-of-sight noise model), so the predicted covariance depends only on which
  /// features are visible: one block update per distinct visible set of the grid.
  kGroupByVisibleSet,
  /// One update of the whole covariance per direction (Joseph form, camera frame): the
  /// reference the other modes are tested against.
  kNaivePerCell,
};

/// Eqs. (2) and (4): argmax over the grid of v^s - v^{s+1|s}. Every direction whose gain
/// is within 1e-9 (relative) of the best one ties with it; among the ties the head takes
/// the smallest motion from `current` (within 1e-12 rad), then the smallest pan, then the
/// smallest tilt, so the result is deterministic and the same in every mode.
PlanResult PlanView(const PlanningProblem& problem, const ViewGrid& grid,
                    const ViewDirection& current, PlannerMode mode = PlannerMode::kBranchAndBound);

/// The task's measure after each camera looks in its own direction (strategy S2's joint
/// prediction); `problem.camera` and `coupled_camera` are ignored.
struct CameraView {
  const StereoIntrinsics* camera = nullptr;
  ViewDirection direction;
};
double MeasureAfterViews(const PlanningProblem& problem, const std::vector<CameraView>& views,
                         double visibility_margin_deg);

/// The grid's directions, pan-major.
std::vector<ViewDirection> GridDirections(const ViewGrid& grid);

}  // namespace viewplan::core
