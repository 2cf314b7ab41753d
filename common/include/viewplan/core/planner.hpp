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
  /// The task's measure v on a covariance of `predicted`'s state (eq. 1 or 3).
  std::function<double(const Eigen::MatrixXd& covariance)> measure;
};

struct PlanResult {
  ViewDirection direction;
  double information_before = 0.0;  ///< v^s: the measure of the prior
  double information_after = 0.0;   ///< v^{s+1|s} at the chosen direction
  double gain = 0.0;                ///< v^s - v^{s+1|s} >= 0
  int candidates = 0;               ///< directions evaluated (within the slew limit)
  int distinct_visible_sets = 0;    ///< filter updates actually computed
};

enum class PlannerMode {
  /// A feature's information does not depend on where in the image it falls (the camera's
  /// line-of-sight noise model), so the predicted covariance depends only on which
  /// features are visible: one update per distinct visible set.
  kGroupByVisibleSet,
  /// One covariance update per direction: the reference the fast mode is tested against.
  kNaivePerCell,
};

/// Eqs. (2) and (4): argmax over the grid of v^s - v^{s+1|s}. Gains within 1e-9 (relative)
/// of the best tie; ties go to the smallest head motion from `current`, then to the
/// smaller pan, then the smaller tilt, so the result is deterministic.
PlanResult PlanView(const PlanningProblem& problem, const ViewGrid& grid,
                    const ViewDirection& current,
                    PlannerMode mode = PlannerMode::kGroupByVisibleSet);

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
