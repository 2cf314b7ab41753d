// The paper's findings, statistically, over 50 seeds (docs/results.md explains each). A
// 3° planning grid keeps this to seconds; docs/results.md has the 1° numbers.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "viewplan/core/evaluation.hpp"
#include "viewplan/core/simulation.hpp"

namespace viewplan::core {
namespace {

constexpr int kSeeds = 50;

struct StrategyErrors {
  Statistic head;
  Statistic object;
};

StrategyErrors OverSeeds(Scenario scenario, Strategy strategy, double resolution_deg = 3.0) {
  scenario.grid.resolution_deg = resolution_deg;
  std::vector<double> head, object;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const RunResult run = Simulate(scenario, strategy, static_cast<std::uint64_t>(seed));
    head.push_back(run.means.head_error);
    object.push_back(run.means.object_error);
  }
  return {Summarize(head), Summarize(object)};
}

double Upper(const Statistic& s) { return s.mean + s.ci95; }
double Lower(const Statistic& s) { return s.mean - s.ci95; }

// The paper: no real difference when the object stands still (its S3 was slightly better
// there). Ours differs, by the decided design (DESIGN.md §7, 2026-12-18: option A of issue
// 14): S3's localization takes from the tele camera its static objects only, and S3 spends
// the tele camera on the object, while S1 and S2 spend both cameras on localization. So
// S3's robot error is about 1.5x S1's and S2's: a deviation from the paper that
// docs/results.md reports. Asserted: S1 and S2 within 1.5x of each other, as in the paper,
// and S3 within 1.6x of each, the decided design's bound; on the 1° grid of the paper's
// tables (where S3/S2 was 1.54x), since on the 3° grid S3's gap is wider.
TEST(Reproduction, StaticEnvironmentS3WithinTheDecidedBoundOfS1AndS2) {
  const Scenario scenario = PaperStaticScenario();
  const double s1 = OverSeeds(scenario, Strategy::kS1, 1.0).head.mean;
  const double s2 = OverSeeds(scenario, Strategy::kS2, 1.0).head.mean;
  const double s3 = OverSeeds(scenario, Strategy::kS3, 1.0).head.mean;
  const std::string errors =
      "S1 " + std::to_string(s1) + ", S2 " + std::to_string(s2) + ", S3 " + std::to_string(s3);
  EXPECT_LT(std::max(s1, s2) / std::min(s1, s2), 1.5) << errors;
  EXPECT_LT(s3 / s2, 1.6) << errors;
  EXPECT_LT(s3 / s1, 1.6) << errors;
  EXPECT_GT(s3, std::max(s1, s2)) << errors;  // the deviation is S3's, and the reason above
}

// What the still object as a landmark to S3's localization does (DESIGN.md §7): without it
// S3's robot error was 3.3x S1's in the static scenario (docs/results.md); with it, within 2x.
TEST(Reproduction, StaticEnvironmentTheStillObjectClosesMostOfS3sGap) {
  const Scenario scenario = PaperStaticScenario();
  const double s1 = OverSeeds(scenario, Strategy::kS1).head.mean;
  const double s3 = OverSeeds(scenario, Strategy::kS3).head.mean;
  EXPECT_LT(s3, 2.0 * s1) << "S1 " << s1 << ", S3 " << s3;
}

TEST(Reproduction, DynamicEnvironmentS3IsFarBetter) {
  // The paper's filter takes the object as static (DESIGN.md §7): it does not expect the
  // object to move.
  const Scenario scenario = PaperDynamicScenario();
  const StrategyErrors s1 = OverSeeds(scenario, Strategy::kS1);
  const StrategyErrors s2 = OverSeeds(scenario, Strategy::kS2);
  const StrategyErrors s3 = OverSeeds(scenario, Strategy::kS3);
  // At least 2x lower, confidence intervals included.
  EXPECT_LT(2.0 * Upper(s3.head), Lower(s1.head)) << s3.head.mean << " vs S1 " << s1.head.mean;
  EXPECT_LT(2.0 * Upper(s3.head), Lower(s2.head)) << s3.head.mean << " vs S2 " << s2.head.mean;
  EXPECT_LT(Upper(s3.object), Lower(s1.object));
  EXPECT_LT(Upper(s3.object), Lower(s2.object));
}

TEST(Reproduction, DynamicEnvironmentWithAMatchedObjectModelTheGapIsGone) {
  // A stronger baseline than the paper's filter (scenarios/dynamic_matched_model.yaml): a
  // random walk as wide as the object's true motion. The paper's gap of at least 2x does
  // not appear (docs/results.md).
  Scenario scenario = PaperDynamicScenario();
  scenario.filter.object_motion.random_walk_sigma = 0.01;
  const double s1 = OverSeeds(scenario, Strategy::kS1).head.mean;
  const double s2 = OverSeeds(scenario, Strategy::kS2).head.mean;
  const double s3 = OverSeeds(scenario, Strategy::kS3).head.mean;
  EXPECT_LT(s1 / s3, 2.0) << "S1 " << s1 << ", S3 " << s3;
  EXPECT_LT(s2 / s3, 2.0) << "S2 " << s2 << ", S3 " << s3;
}

}  // namespace
}  // namespace viewplan::core
