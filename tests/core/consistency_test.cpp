// The robot filter's consistency over 50 seeds (docs/results.md, "Filter consistency"), by the
// average-NEES test (Bar-Shalom, Li and Kirubarajan 2001, §5.4.2): for a consistent filter the
// average over N runs of an instant's foot NEES (2 dof) is a chi-square of 2N dof over N, so
// it lies in that distribution's 95 % interval at about 95 % of the instants. That can hold only
// where the initial error is what the prior says (filter.initial_error: sampled,
// prior_means.hpp) and the filter's models are the world's: the static scene, and the
// dynamic one with the constant-velocity object model (the paper's filter, which takes the
// walking object as static, is inconsistent either way: docs/results.md). A 3° grid keeps
// this to seconds.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "viewplan/core/simulation.hpp"

namespace viewplan::core {
namespace {

constexpr int kSeeds = 50;

/// The chi-square quantile of `dof` degrees of freedom at the standard normal's `z`
/// (Wilson and Hilferty 1931; for 100 dof within 0.1 of the exact 74.22 and 129.56).
double ChiSquareQuantile(double dof, double z) {
  const double a = 2.0 / (9.0 * dof);
  return dof * std::pow(1.0 - a + z * std::sqrt(a), 3);
}

/// Each instant's foot NEES averaged over the seeds.
std::vector<double> AverageFootNees(Scenario scenario, Strategy strategy) {
  scenario.grid.resolution_deg = 3.0;
  std::vector<double> average;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const RunResult run = Simulate(scenario, strategy, static_cast<std::uint64_t>(seed));
    average.resize(run.instants.size(), 0.0);
    for (std::size_t k = 0; k < run.instants.size(); ++k) {
      average[k] += run.instants[k].foot_nees / kSeeds;
    }
  }
  return average;
}

struct Scene {
  std::string name;
  Scenario scenario;
};
std::vector<Scene> MatchedScenes(InitialError initial_error) {
  Scenario moving = PaperDynamicScenario();
  moving.filter.object_motion.kind = ObjectMotionModel::Kind::kConstantVelocity;
  std::vector<Scene> scenes = {{"paper_static", PaperStaticScenario()},
                               {"paper_dynamic, constant velocity", moving}};
  for (Scene& scene : scenes) scene.scenario.filter.initial_error = initial_error;
  return scenes;
}

const double kLower = ChiSquareQuantile(2.0 * kSeeds, -1.959964) / kSeeds;  // 1.48
const double kUpper = ChiSquareQuantile(2.0 * kSeeds, 1.959964) / kSeeds;   // 2.59

// Started at a draw of their priors, S1-S3's robot filters pass the test. Asserted: at least
// 90 % of the instants inside the interval (95 % is the expectation; the instants of one run
// are correlated, so the fraction varies more than independent draws would; measured on the
// 1° grid: 94-100 %).
TEST(Consistency, SampledInitialErrorsTheFootNeesPassesTheAverageNeesTest) {
  for (const Scene& scene : MatchedScenes(InitialError::kSampled)) {
    for (const Strategy strategy : {Strategy::kS1, Strategy::kS2, Strategy::kS3}) {
      const std::vector<double> average = AverageFootNees(scene.scenario, strategy);
      int inside = 0;
      for (const double nees : average) inside += nees >= kLower && nees <= kUpper;
      EXPECT_GE(inside, 0.9 * static_cast<double>(average.size()))
          << scene.name << ", " << StrategyName(strategy) << ": " << inside << " of "
          << average.size() << " instants within [" << kLower << ", " << kUpper << "]";
    }
  }
}

// Started at the truth (the paper's figures, and every table of docs/results.md but the
// consistency one), the same filters are conservative: their average NEES stays below the
// interval, since the initial error the prior allows for is not there.
TEST(Consistency, ZeroInitialErrorsTheFiltersAreConservative) {
  for (const Scene& scene : MatchedScenes(InitialError::kZero)) {
    for (const Strategy strategy : {Strategy::kS1, Strategy::kS2, Strategy::kS3}) {
      const std::vector<double> average = AverageFootNees(scene.scenario, strategy);
      double mean = 0.0;
      for (const double nees : average) mean += nees / static_cast<double>(average.size());
      EXPECT_LT(mean, kLower) << scene.name << ", " << StrategyName(strategy);
    }
  }
}

}  // namespace
}  // namespace viewplan::core
