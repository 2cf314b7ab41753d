#include "viewplan/core/task_problems.hpp"

#include "viewplan/core/information.hpp"

namespace viewplan::core {

PlanningProblem SelfLocalizationProblem(const FilterState& predicted, const WalkConfig& walk) {
  PlanningProblem sl;
  sl.predicted = &predicted;
  sl.walk = &walk;
  sl.measured_offset = 0;
  sl.measure = [&walk, X_WF = predicted.robot(), support = predicted.support](const Matrix3d& P) {
    return SelfLocalizationMeasure(P, walk, X_WF, support);
  };
  return sl;
}

PlanningProblem ObjectTrackingProblem(const FilterState& predicted, const WalkConfig& walk,
                                      std::uint32_t target, std::optional<RobotPrior> consider) {
  PlanningProblem ot;
  ot.predicted = &predicted;
  ot.walk = &walk;
  ot.consider = std::move(consider);
  ot.measured_offset = predicted.Find(target)->offset;
  ot.measure = [](const Matrix3d& P) { return ObjectTrackingMeasure(P); };
  return ot;
}

double RelativeGain(const PlanResult& plan) {
  return plan.information_before > 0.0 ? plan.gain / plan.information_before : 0.0;
}

}  // namespace viewplan::core
