// Where the filters start (filter.initial_error, prior_means.hpp): at the truth, or at a
// draw of their priors about it, the same for every filter and seeded by the run.
#include <gtest/gtest.h>

#include <cmath>

#include "viewplan/core/estimator.hpp"
#include "viewplan/core/prior_means.hpp"
#include "viewplan/core/world.hpp"

namespace viewplan::core {
namespace {

Scenario Sampled(Scenario scenario) {
  scenario.filter.initial_error = InitialError::kSampled;
  return scenario;
}

TEST(PriorMeans, ZeroStartsEveryMeanAtTheTruth) {
  const Scenario scenario = PaperDynamicScenario();
  const PriorMeans priors = PriorMeansOf(scenario, 5);
  EXPECT_EQ(priors.start_foot.AsVector(), scenario.walk.start_foot.AsVector());
  ASSERT_EQ(priors.features.size(), scenario.features.size());
  for (std::size_t i = 0; i < scenario.features.size(); ++i) {
    EXPECT_EQ(priors.features[i], scenario.features[i].position);
  }
}

// A draw of each prior about the truth: the run's seed decides it, and over many seeds the
// errors have the priors' means (zero) and standard deviations.
TEST(PriorMeans, SampledIsADrawOfEachPriorThatTheRunsSeedDecides) {
  const Scenario scenario = Sampled(PaperStaticScenario());
  EXPECT_EQ(PriorMeansOf(scenario, 3).features, PriorMeansOf(scenario, 3).features);
  EXPECT_NE(PriorMeansOf(scenario, 3).features, PriorMeansOf(scenario, 4).features);
  constexpr int kSeeds = 4000;
  double sum = 0.0, squares = 0.0, robot_squares = 0.0;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const PriorMeans priors = PriorMeansOf(scenario, seed);
    const double error = priors.features[0].x() - scenario.features[0].position.x();
    sum += error;
    squares += error * error;
    robot_squares += std::pow(priors.start_foot.y - scenario.walk.start_foot.y, 2);
    // The paper's start heading is known (robot_heading_sigma 0): no error drawn there.
    EXPECT_EQ(priors.start_foot.theta, scenario.walk.start_foot.theta);
  }
  const double sigma = scenario.filter.landmark_sigma;
  EXPECT_NEAR(sum / kSeeds, 0.0, 4.0 * sigma / std::sqrt(kSeeds));
  // The sample variance of 4 000 draws is within 5 % of sigma^2 at about 3 standard errors.
  EXPECT_NEAR(squares / kSeeds / (sigma * sigma), 1.0, 0.07);
  EXPECT_NEAR(robot_squares / kSeeds / std::pow(scenario.filter.robot_position_sigma, 2), 1.0,
              0.07);
}

// Every filter that holds a feature starts it at the same draw (S3's static object is in its
// localization filter and its tracker; S4's moving object in its own tracker), and the world
// is the same whatever the filters start from.
TEST(PriorMeans, EveryFilterStartsAtTheSameDrawAndTheWorldIsUnchanged) {
  for (const bool still : {true, false}) {
    SCOPED_TRACE(still ? "static object" : "moving object");
    const Scenario scenario = Sampled(still ? PaperStaticScenario() : PaperDynamicScenario());
    const PriorMeans priors = PriorMeansOf(scenario, 9);
    const Estimator s3(scenario, Strategy::kS3, 9);
    const Estimator s4(scenario, Strategy::kS4, 9);
    EXPECT_EQ(s3.localization().robot().AsVector(), priors.start_foot.AsVector());
    std::vector<const FilterState*> filters = {&s3.localization(), s3.tracker(),
                                               &s4.localization()};
    for (const FilterState& tracker : s4.object_trackers()) filters.push_back(&tracker);
    std::size_t held = 0;  // feature slots over all filters
    for (std::size_t i = 0; i < scenario.features.size(); ++i) {
      for (const FilterState* state : filters) {
        const FeatureSlot* slot = state->Find(scenario.features[i].id);
        if (slot == nullptr) continue;
        ++held;
        EXPECT_EQ(state->position(*slot), priors.features[i]) << scenario.features[i].id;
      }
    }
    // Every feature twice (the landmarks in S3's and S4's localization; the object in S3's
    // tracker and, static, in S4's localization or, moving, in its S4 tracker), and the
    // static object once more, in S3's localization.
    EXPECT_EQ(held, 2 * scenario.features.size() + (still ? 1 : 0));
    World zero(still ? PaperStaticScenario() : PaperDynamicScenario(), 9), sampled(scenario, 9);
    for (int k = 0; k < 30; ++k) {
      zero.Advance();
      sampled.Advance();
    }
    EXPECT_EQ(zero.truth().X_WF.AsVector(), sampled.truth().X_WF.AsVector());
  }
}

}  // namespace
}  // namespace viewplan::core
