#include "viewplan/core/run_record.hpp"

#include <Eigen/Cholesky>

namespace viewplan::core {

namespace {

// The first of `states` that holds `id`, and its slot there.
std::pair<const FilterState*, const FeatureSlot*> FindIn(
    const std::vector<const FilterState*>& states, std::uint32_t id) {
  for (const FilterState* state : states) {
    if (const FeatureSlot* slot = state->Find(id)) return {state, slot};
  }
  return {nullptr, nullptr};
}

}  // namespace

InstantRecord RecordInstant(const WalkConfig& walk, const Instant& instant, const Truth& truth,
                            const FilterState& localization, const FilterState& objects,
                            const Plan& plan, const PerCamera<int>& observations) {
  return RecordInstant(walk, instant, truth, localization, std::vector{&objects}, plan,
                       observations);
}

InstantRecord RecordInstant(const WalkConfig& walk, const Instant& instant, const Truth& truth,
                            const FilterState& localization,
                            const std::vector<const FilterState*>& object_states, const Plan& plan,
                            const PerCamera<int>& observations) {
  InstantRecord record;
  record.instant = instant.index;
  record.step = instant.step;
  record.foot_change = instant.foot_change;
  record.true_foot = truth.X_WF;
  record.true_head = truth.head;
  record.estimated_foot = localization.robot();
  record.estimated_head = HeadInWorld(walk, record.estimated_foot, localization.support);
  record.head_error = (record.estimated_head - record.true_head).norm();
  const Vector2d foot_error(record.estimated_foot.x - truth.X_WF.x,
                            record.estimated_foot.y - truth.X_WF.y);
  record.foot_error = foot_error.norm();
  record.foot_nees =
      foot_error.dot(localization.covariance.topLeftCorner<2, 2>().ldlt().solve(foot_error));
  record.v_sl = SelfLocalizationMeasure(localization.robot_covariance(), walk,
                                        record.estimated_foot, localization.support);
  int counted = 0;
  for (const TrueFeature& feature : truth.features) {
    if (feature.kind != FeatureKind::kObject) continue;
    const auto [objects, slot] = FindIn(object_states, feature.id);
    if (slot == nullptr) continue;
    const Vector3d error = objects->position(*slot) - feature.position;
    record.object_error += error.norm();
    record.object_nees += error.dot(objects->position_covariance(*slot).ldlt().solve(error));
    ++counted;
  }
  if (counted > 0) {
    record.object_error /= counted;
    record.object_nees /= counted;
  }
  if (plan.target) {
    if (const auto [objects, slot] = FindIn(object_states, *plan.target); slot != nullptr) {
      record.v_ot = ObjectTrackingMeasure(objects->position_covariance(*slot));
    }
  }
  record.directions = plan.directions;
  record.task = plan.task;
  record.duties = DutiesOf(plan);
  record.observations = observations;
  record.planner_updates = plan.filter_updates;
  return record;
}

void RunTotals::Add(const InstantRecord& record) {
  sums_.head_error += record.head_error;
  sums_.foot_error += record.foot_error;
  sums_.object_error += record.object_error;
  sums_.foot_nees += record.foot_nees;
  sums_.object_nees += record.object_nees;
  ++instants_;
}

RunMeans RunTotals::Means() const {
  if (instants_ == 0) return {};
  const double count = static_cast<double>(instants_);
  return {sums_.head_error / count, sums_.foot_error / count, sums_.object_error / count,
          sums_.foot_nees / count, sums_.object_nees / count};
}

void SummarizeRun(RunResult& result) {
  RunTotals totals;
  for (const InstantRecord& record : result.instants) totals.Add(record);
  result.means = totals.Means();
}

}  // namespace viewplan::core
