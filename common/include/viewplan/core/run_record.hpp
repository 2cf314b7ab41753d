// What a run leaves: one record per instant (errors, measures, views) and the run's means.
// The recorder service and Simulate() make them the same way.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "viewplan/core/ekf.hpp"
#include "viewplan/core/view_planner.hpp"
#include "viewplan/core/world.hpp"

namespace viewplan::core {

/// One object's outcome at an instant (issue 39: per-object errors).
struct ObjectRecord {
  std::uint32_t id = 0;
  double error = 0.0;     ///< |estimated - true| position [m]
  double nees = 0.0;      ///< e^T P^-1 e of its position (3 dof)
  double v_ot = 0.0;      ///< eq. (3) of its estimate after the update
  bool measured = false;  ///< a camera whose object measurements its filter takes measured it
};

/// One instant's outcome.
struct InstantRecord {
  int instant = 0;
  int step = 0;
  bool foot_change = false;
  Vector3d true_head = Vector3d::Zero(), estimated_head = Vector3d::Zero();
  Pose2 true_foot, estimated_foot;
  double head_error = 0.0;              ///< |estimated - true| head position [m]
  double foot_error = 0.0;              ///< support foot position [m]
  double object_error = 0.0;            ///< mean over moving-or-not objects [m]; 0 without objects
  double v_sl = 0.0;                    ///< eq. (1) after the update
  double v_ot = 0.0;                    ///< eq. (3) of the plan's target after the update (S1-S3)
  double foot_nees = 0.0;               ///< e^T P^-1 e of the foot position (2 dof)
  double object_nees = 0.0;             ///< e^T P^-1 e of each object's position (3 dof), mean
  std::vector<ObjectRecord> objects;    ///< each object a filter holds, in the truth's order
  PerCamera<ViewDirection> directions;  ///< where each camera looked
  std::optional<Task> task;
  PerCamera<CameraDuty> duties;  ///< what each camera served (DutiesOf the plan)
  PerCamera<int> observations;   ///< how many features each camera measured
  int planner_updates = 0;
};

/// One object's means over a run's instants.
struct ObjectMeans {
  std::uint32_t id = 0;
  double error = 0.0;              ///< over the instants a filter held it [m]
  double nees = 0.0;               ///< the same instants'
  double measured_fraction = 0.0;  ///< of the run's instants, those a camera measured it at
};

/// Means over a run's instants.
struct RunMeans {
  double head_error = 0.0;
  double foot_error = 0.0;
  double object_error = 0.0;
  double foot_nees = 0.0;
  double object_nees = 0.0;
  std::vector<ObjectMeans> objects;  ///< in the order they first came
};

struct RunResult {
  std::vector<InstantRecord> instants;
  RunMeans means;
};

/// A run's sums, added one instant at a time in the instants' order: the means
/// SummarizeRun gives, to the bit, without keeping the records (the recorder of a long run).
class RunTotals {
 public:
  void Add(const InstantRecord& record);
  std::size_t instants() const { return instants_; }
  /// All zero before the first instant.
  RunMeans Means() const;

 private:
  struct ObjectSums {
    std::uint32_t id = 0;
    double error = 0.0, nees = 0.0;
    std::size_t instants = 0, measured = 0;
  };
  std::size_t instants_ = 0;
  RunMeans sums_;
  std::vector<ObjectSums> objects_;  // in the order they first came
};

/// The features each camera measured at an instant, by id, in its measurement's order.
using MeasuredIds = PerCamera<std::vector<std::uint32_t>>;

/// The outcome of `instant`, from the truth and the filters after its measurements, the
/// plan its views came from and what each camera measured; `object_cameras` (the
/// strategy's) says whose measurements of an object its filter takes, which is when the
/// object counts as measured. The recorder service calls this with what it received.
InstantRecord RecordInstant(const WalkConfig& walk, const Instant& instant, const Truth& truth,
                            const FilterState& localization, const FilterState& objects,
                            const Plan& plan, const MeasuredIds& measured,
                            ObjectCameras object_cameras);
/// The same, with the objects looked up in `object_states` in turn (S4's trackers and its
/// localization filter: Estimator::object_states).
InstantRecord RecordInstant(const WalkConfig& walk, const Instant& instant, const Truth& truth,
                            const FilterState& localization,
                            const std::vector<const FilterState*>& object_states, const Plan& plan,
                            const MeasuredIds& measured, ObjectCameras object_cameras);

/// Fills the run's means from its instants.
void SummarizeRun(RunResult& result);

}  // namespace viewplan::core
