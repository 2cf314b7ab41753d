// One run of a strategy, in pieces that the services own one each: the World (truth and
// the simulated cameras), the Estimator (coupled for S1/S2, decoupled for S3) and the
// ViewPlanner (the sl and ot planners, and for S1/S2 the task decision). Simulate()
// wires them together in one process.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "viewplan/core/ekf.hpp"
#include "viewplan/core/information.hpp"
#include "viewplan/core/planner.hpp"
#include "viewplan/core/scenario.hpp"

namespace viewplan::core {

enum class CameraRole { kWide, kTele };
enum class Task { kSelfLocalization, kObjectTracking };

/// The independent random streams of a run, derived from its seed: the walk's and each
/// camera's, so that a camera in its own process draws the same noise.
std::uint64_t StreamSeed(std::uint64_t run_seed, std::uint64_t stream);
inline constexpr std::uint64_t kWalkStream = 1;
inline constexpr std::uint64_t kWideCameraStream = 2;
inline constexpr std::uint64_t kTeleCameraStream = 3;

struct TrueFeature {
  std::uint32_t id;
  FeatureKind kind;
  Vector3d position;
};

struct Truth {
  int instant = -1;  ///< -1: the start, before the first instant
  Pose2 X_WF;
  Foot support = Foot::kRight;
  Vector3d head = Vector3d::Zero();
  std::vector<TrueFeature> features;
};

class World {
 public:
  World(const Scenario& scenario, std::uint64_t seed);

  const std::vector<Instant>& schedule() const { return schedule_; }
  /// Moves the truth to the next instant (foot change, object motion).
  void Advance();
  const Truth& truth() const { return truth_; }

  /// What `camera` sees now from `direction`; see core::Observe.
  std::vector<Observation> Observe(const StereoIntrinsics& camera, const ViewDirection& direction,
                                   std::mt19937_64& rng) const;

 private:
  Scenario scenario_;
  std::vector<Instant> schedule_;
  TrueWalk walk_;
  std::mt19937_64 rng_;
  Truth truth_;
};

/// What `camera` sees of `truth` from `direction` (relative to the true body heading),
/// with the line-of-sight noise drawn from `rng`. A camera service calls this with the
/// truth it received; the in-process World with its own.
std::vector<Observation> Observe(const Truth& truth, const StereoIntrinsics& camera,
                                 const ViewDirection& direction, std::mt19937_64& rng);

/// The prediction of eq. (5) for `instant`, of one filter: the foot change with the
/// nominal step if the state holds the robot, and one instant of object motion if it
/// holds objects. The estimator and the planners predict with this same function.
void PredictState(FilterState& state, const Scenario& scenario, const Instant& instant);

/// The robot pose of a consider parameter, predicted to `instant` (a foot change moves it).
RobotPrior PredictRobot(const RobotPrior& robot, const Scenario& scenario, const Instant& instant);

class Estimator {
 public:
  Estimator(const Scenario& scenario, Strategy strategy);

  /// The prediction of eq. (5) for `instant`: the foot change with the nominal step, if
  /// any, and one instant of object motion.
  void Predict(const Instant& instant);
  /// A camera's observations. Coupled: everything it saw corrects the joint state.
  /// Decoupled: the wide camera's landmarks and static objects correct the localization
  /// filter; the tele camera's static objects correct it too, then its objects the tracker
  /// (robot as a consider parameter); the rest (moving objects seen by the wide camera,
  /// landmarks seen by the tele camera) is unused.
  void Correct(CameraRole role, const ViewDirection& direction,
               const std::vector<Observation>& observations);

  bool decoupled() const { return tracker_.has_value(); }
  /// The state with the robot: the joint state (coupled) or the localization filter.
  const FilterState& localization() const { return localization_; }
  /// The object tracker (decoupled only).
  const FilterState* tracker() const { return tracker_ ? &*tracker_ : nullptr; }
  /// The state that holds the objects.
  const FilterState& objects() const { return tracker_ ? *tracker_ : localization_; }
  RobotPrior robot() const;
  /// Takes up the filters where an earlier estimator of the same run left them (its
  /// checkpoint). The tracker must be given exactly when the strategy is decoupled.
  void Restore(FilterState localization, std::optional<FilterState> tracker);

 private:
  /// The observations of features the localization filter holds as static objects.
  std::vector<Observation> StaticObjectsOf(const std::vector<Observation>& observations) const;

  Scenario scenario_;
  StereoIntrinsics wide_;
  StereoIntrinsics tele_;
  FilterState localization_;
  std::optional<FilterState> tracker_;
};

/// One camera's view planned for one task (S3's planners each make one).
struct CameraPlan {
  ViewDirection direction;
  double information_before = 0.0;      ///< v^s of the task
  double gain = 0.0;                    ///< predicted decrease of v
  std::optional<std::uint32_t> target;  ///< the object the ot task looks after
  int filter_updates = 0;               ///< covariance updates computed
};

/// The directions planned for the next instant.
struct Plan {
  ViewDirection wide;
  ViewDirection tele;
  std::optional<Task> task;             ///< S1/S2: the task both cameras serve
  std::optional<std::uint32_t> target;  ///< the object the ot task looks after
  double sl_gain = 0.0;                 ///< predicted decrease of v_sl
  double ot_gain = 0.0;                 ///< predicted decrease of v_ot
  int filter_updates = 0;               ///< covariance updates computed
};

/// The view planners. Each entry point sees only what its process receives: in S3 the sl
/// planner the localization filter, the ot planner the tracker and the robot pose; in
/// S1/S2 the task-decision coordinator the joint filter. Each predicts the state it is
/// given to `next` (PredictState) before planning.
class ViewPlanner {
 public:
  ViewPlanner(const Scenario& scenario, Strategy strategy);

  /// S3's sl planner: the wide camera's view for `next` (eqs. 1, 2).
  CameraPlan PlanSelfLocalization(const FilterState& localization, const Instant& next,
                                  const ViewDirection& current) const;
  /// S3's ot planner: the tele camera's view for `next` on the nearest object (eqs. 3, 4),
  /// with the robot pose as a consider parameter. Without objects it keeps `current`.
  CameraPlan PlanObjectTracking(const FilterState& tracker, const RobotPrior& robot,
                                const Instant& next, const ViewDirection& current);
  /// S1/S2's task-decision coordinator: one task for both cameras, and their views.
  Plan PlanCoupled(const FilterState& joint, const Instant& next, const Plan& current);

  /// Whichever of the above the strategy uses, from an estimator in this process.
  Plan PlanFor(const Estimator& estimator, const Instant& next, const Plan& current);

 private:
  Scenario scenario_;
  Strategy strategy_;
  StereoIntrinsics wide_;
  StereoIntrinsics tele_;
  NearestObjectSelector selector_;
  int decisions_ = 0;
};

/// One instant's outcome.
struct InstantRecord {
  int instant = 0;
  int step = 0;
  bool foot_change = false;
  Vector3d true_head, estimated_head;
  Pose2 true_foot, estimated_foot;
  double head_error = 0.0;    ///< |estimated - true| head position [m]
  double foot_error = 0.0;    ///< support foot position [m]
  double object_error = 0.0;  ///< mean over moving-or-not objects [m]; 0 without objects
  double v_sl = 0.0;          ///< eq. (1) after the update
  double v_ot = 0.0;          ///< eq. (3) of the tracked object after the update
  double foot_nees = 0.0;     ///< e^T P^-1 e of the foot position (2 dof)
  double object_nees = 0.0;   ///< e^T P^-1 e of each object's position (3 dof), mean
  ViewDirection wide, tele;
  std::optional<Task> task;
  int wide_observations = 0;
  int tele_observations = 0;
  int planner_updates = 0;
};

struct RunResult {
  std::vector<InstantRecord> instants;
  double mean_head_error = 0.0;
  double mean_foot_error = 0.0;
  double mean_object_error = 0.0;
  double mean_foot_nees = 0.0;
  double mean_object_nees = 0.0;
};

/// The outcome of `instant`, from the truth and the filters after its measurements, and
/// the plan its views came from. The recorder service calls this with what it received.
InstantRecord RecordInstant(const WalkConfig& walk, const Instant& instant, const Truth& truth,
                            const FilterState& localization, const FilterState& objects,
                            const Plan& plan, int wide_observations, int tele_observations);

/// Fills the run's means from its instants.
void SummarizeRun(RunResult& result);

/// A whole run of `strategy` on `scenario` for `seed`, in this process.
RunResult Simulate(const Scenario& scenario, Strategy strategy, std::uint64_t seed);

}  // namespace viewplan::core
