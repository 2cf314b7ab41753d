#include "viewplan/core/run_record.hpp"

#include <Eigen/Cholesky>
#include <algorithm>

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

// Whether a camera whose object measurements the objects' filter takes measured `id`.
bool Measured(const MeasuredIds& measured, ObjectCameras object_cameras, std::uint32_t id) {
  for (const CameraIndex camera : measured.cameras()) {
    if (!TakesObjectsOf(object_cameras, camera)) continue;
    for (const std::uint32_t seen : measured[camera]) {
      if (seen == id) return true;
    }
  }
  return false;
}

}  // namespace

InstantRecord RecordInstant(const WalkConfig& walk, const Instant& instant, const Truth& truth,
                            const FilterState& localization, const FilterState& objects,
                            const Plan& plan, const MeasuredIds& measured,
                            ObjectCameras object_cameras) {
  return RecordInstant(walk, instant, truth, localization, std::vector{&objects}, plan, measured,
                       object_cameras);
}

InstantRecord RecordInstant(const WalkConfig& walk, const Instant& instant, const Truth& truth,
                            const FilterState& localization,
                            const std::vector<const FilterState*>& object_states, const Plan& plan,
                            const MeasuredIds& measured, ObjectCameras object_cameras) {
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
    ObjectRecord& object = record.objects.emplace_back();
    object.id = feature.id;
    object.error = error.norm();
    const Matrix3d covariance = objects->position_covariance(*slot);
    object.nees = error.dot(covariance.ldlt().solve(error));
    object.v_ot = ObjectTrackingMeasure(covariance);
    object.measured = Measured(measured, object_cameras, feature.id);
    record.object_error += object.error;
    record.object_nees += object.nees;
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
  record.observations = PerCamera<int>(measured.size());
  for (const CameraIndex camera : measured.cameras()) {
    record.observations[camera] = static_cast<int>(measured[camera].size());
  }
  record.planner_updates = plan.filter_updates;
  return record;
}

void RunTotals::Add(const InstantRecord& record) {
  sums_.head_error += record.head_error;
  sums_.foot_error += record.foot_error;
  sums_.object_error += record.object_error;
  sums_.foot_nees += record.foot_nees;
  sums_.object_nees += record.object_nees;
  for (const ObjectRecord& object : record.objects) {
    auto sums = std::find_if(objects_.begin(), objects_.end(),
                             [&object](const ObjectSums& s) { return s.id == object.id; });
    if (sums == objects_.end()) sums = objects_.insert(objects_.end(), ObjectSums{object.id});
    sums->error += object.error;
    sums->nees += object.nees;
    ++sums->instants;
    sums->measured += object.measured ? 1 : 0;
  }
  ++instants_;
}

RunMeans RunTotals::Means() const {
  if (instants_ == 0) return {};
  const double count = static_cast<double>(instants_);
  RunMeans means{sums_.head_error / count, sums_.foot_error / count,  sums_.object_error / count,
                 sums_.foot_nees / count,  sums_.object_nees / count, {}};
  for (const ObjectSums& object : objects_) {
    const double held = static_cast<double>(object.instants);
    means.objects.push_back({object.id, object.error / held, object.nees / held,
                             static_cast<double>(object.measured) / count});
  }
  return means;
}

void SummarizeRun(RunResult& result) {
  RunTotals totals;
  for (const InstantRecord& record : result.instants) totals.Add(record);
  result.means = totals.Means();
}

}  // namespace viewplan::core
