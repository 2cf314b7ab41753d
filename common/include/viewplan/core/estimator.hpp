// The estimator of a run: coupled (one joint filter, S1/S2) or decoupled (localization
// filter and object tracker, S3; localization filter and one tracker per moving object,
// S4), and the prediction every filter shares (eq. 5).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "viewplan/core/deferred_landmarks.hpp"
#include "viewplan/core/ekf.hpp"
#include "viewplan/core/landmark_parking.hpp"
#include "viewplan/core/passive_landmarks.hpp"
#include "viewplan/core/planner.hpp"
#include "viewplan/core/prior_means.hpp"
#include "viewplan/core/roles.hpp"
#include "viewplan/core/scenario.hpp"

namespace viewplan::core {

/// The prediction of eq. (5) for `instant`, of one filter: the foot change with the
/// nominal step if the state holds the robot, and one instant of object motion if it
/// holds objects. The estimator and the planners predict with this same function.
void PredictState(FilterState& state, const Scenario& scenario, const Instant& instant);

/// The robot pose of a consider parameter, predicted to `instant` (a foot change moves it).
RobotPrior PredictRobot(const RobotPrior& robot, const Scenario& scenario, const Instant& instant);

/// S4's trackers as one state, block diagonal (they are independent), in their order:
/// what the estimator service publishes as the tracker estimate.
FilterState JoinTrackers(const std::vector<FilterState>& trackers);
/// The tracker of `object` out of a JoinTrackers state, exactly the one joined; throws
/// std::invalid_argument when `joined` does not hold it.
FilterState TrackerOf(const FilterState& joined, std::uint32_t object);

/// What the localization filter holds out of its update, exactly either way (kNone is the
/// dense reference): kCompressed the landmarks no camera whose landmarks it takes
/// (LocalizationReach) can reach yet, at their priors (deferred_landmarks.hpp), and those
/// that left that reach, parked (passive_landmarks.hpp, landmark_parking.hpp); kOutOfReach
/// only the former (a landmark once in stays in).
enum class LandmarkDeferral { kCompressed, kOutOfReach, kNone };

class Estimator {
 public:
  /// `seed`: the run's, which filter.initial_error's kSampled draws the initial means
  /// from (prior_means.hpp); kZero starts them at the truth whatever it is.
  Estimator(const Scenario& scenario, Strategy strategy, std::uint64_t seed,
            LandmarkDeferral deferral = LandmarkDeferral::kCompressed,
            const ParkingPolicy& parking = {});

  /// The prediction of eq. (5) for `instant`: the foot change with the nominal step, if
  /// any, and one instant of object motion; then the last instant's ContinueFold, if it
  /// was not called.
  void Predict(const Instant& instant);
  /// A camera's observations. Coupled: everything it saw corrects the joint state.
  /// Decoupled: the wide camera's landmarks and static objects correct the localization
  /// filter; the tele camera's static objects correct it too, then its objects the tracker
  /// (robot as a consider parameter); the rest (moving objects seen by the wide camera,
  /// landmarks seen by the tele camera) is unused. S4: every camera's landmarks and static
  /// objects correct the localization filter, then each moving object's observation its
  /// own tracker (robot as a consider parameter): nothing is unused.
  void Correct(CameraIndex camera, const ViewDirection& direction,
               const std::vector<Observation>& observations);

  /// The instant's share of the last epoch's fold (LandmarkParking), work no estimate of
  /// this instant depends on: a service does it once the instant's estimate is sent, off
  /// the path the planners wait on. Once an instant, after its corrections.
  void ContinueFold();

  /// S3's decoupling: a localization filter and one object tracker.
  bool decoupled() const { return tracker_.has_value(); }
  /// The state with the robot: the joint state (coupled) or the localization filter. It
  /// lacks the landmarks deferred() holds, which are exactly at their priors, and those
  /// parked() parks, and then has the ghost block after its features: its marginal over its
  /// features (MarginalOf, ActiveBlockOf) is a covariance, the whole is not.
  const FilterState& localization() const { return localization_; }
  /// localization() with the parked landmarks folded back (O(parked² · dim G)): the dense
  /// filter's but for the landmarks deferred() holds; what a checkpoint keeps.
  FilterState unparked_localization() const;
  /// The landmarks parked out of localization() (kCompressed).
  const PassiveLandmarks& parked() const { return parked_; }
  /// The landmarks no camera whose landmarks it takes has reached yet, held out of
  /// localization().
  const DeferredLandmarks& deferred() const { return deferred_; }
  /// Where the filters started (filter.initial_error).
  const PriorMeans& priors() const { return priors_; }
  /// S3's object tracker (S3 only).
  const FilterState* tracker() const { return tracker_ ? &*tracker_ : nullptr; }
  /// S4's trackers, one per moving object, each holding that object alone, in the
  /// scenario's order (empty for S1-S3).
  const std::vector<FilterState>& object_trackers() const { return object_trackers_; }
  /// The state that holds the objects (S1-S3).
  const FilterState& objects() const { return tracker_ ? *tracker_ : localization_; }
  /// Every state that holds objects, to look an object up in: S4's trackers then its
  /// localization filter (static objects), or objects() alone.
  std::vector<const FilterState*> object_states() const;
  /// What the estimator publishes (and checkpoints) as its tracker: S3's tracker, or S4's
  /// trackers joined (JoinTrackers); none for S1/S2.
  std::optional<FilterState> tracker_estimate() const;
  RobotPrior robot() const;
  /// Takes up the filters where an earlier estimator of the same run left them (its
  /// checkpoint: unparked_localization()). The tracker (tracker_estimate()) must be given
  /// exactly when the strategy is decoupled (S3, S4).
  void Restore(FilterState localization, std::optional<FilterState> tracker);

 private:
  /// S4's kind: a tracker per moving object.
  bool TrackerPerObject() const {
    return TraitsOf(strategy_).object_filters == ObjectFilters::kOnePerObject;
  }
  /// Corrects the localization filter, bringing in first the held and parked landmarks
  /// observed.
  void UpdateLocalization(const View& view, const std::vector<Observation>& observations);
  /// Brings in the held and parked landmarks now within reach of the head's estimate, and
  /// (after a prediction, `may_park`) parks those far behind when an epoch is due.
  void FollowReach(bool may_park);
  /// The observations of features the localization filter holds as static objects.
  std::vector<Observation> StaticObjectsOf(const std::vector<Observation>& observations) const;

  /// S4's correction (see Correct).
  void CorrectEveryTracker(const View& view, const std::vector<Observation>& observations);

  Scenario scenario_;
  Strategy strategy_;
  PerCamera<StereoIntrinsics> cameras_;
  PriorMeans priors_;
  FilterState localization_;
  DeferredLandmarks deferred_;
  LandmarkDeferral deferral_;
  LandmarkParking parking_;
  double reach_;  // LocalizationReach
  PassiveLandmarks parked_;
  bool fold_continued_ = false;  // ContinueFold was called since the last Predict
  std::optional<FilterState> tracker_;
  std::vector<FilterState> object_trackers_;
};

}  // namespace viewplan::core
