// What `viewplan sweep` runs: the --set values, their cross product, and each point's
// scenario, checked strictly before anything runs (cli/sweep_plan.hpp).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sweep_plan.hpp"
#include "viewplan/core/scenario_yaml.hpp"

namespace viewplan::cli {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr char kBase[] =
    "name: base\n"
    "walk: {steps: 4}\n"
    "landmarks:\n"
    "  - {id: 1, position: [1.0, 4.0, 0.5]}\n"
    "filter:\n"
    "  random_walk_sigma: 0.01\n";

std::string ErrorOf(const std::vector<SweepAxis>& axes, const SweepPoint& point) {
  try {
    PointScenario(core::ParseScenario(kBase, "base.yaml"), "base.yaml", axes, point);
  } catch (const core::ScenarioError& error) {
    return error.what();
  }
  return "";
}

TEST(SweepPlan, SetsAreParsedWithBracketsKeptTogether) {
  const SweepAxis axis = ParseSweepAxis("filter.random_walk_sigma=0, 0.001,0.01");
  EXPECT_EQ(axis.key, "filter.random_walk_sigma");
  EXPECT_THAT(axis.values, ElementsAre("0", "0.001", "0.01"));
  EXPECT_THAT(ParseSweepAxis("walk.start_foot=[0, 0.9, 0],[0, 1.2, 0]").values,
              ElementsAre("[0, 0.9, 0]", "[0, 1.2, 0]"));
  EXPECT_THROW(ParseSweepAxis("filter.random_walk_sigma"), std::invalid_argument);
  EXPECT_THROW(ParseSweepAxis("=1,2"), std::invalid_argument);
  EXPECT_THROW(ParseSweepAxis("walk.steps=3,,4"), std::invalid_argument);
}

TEST(SweepPlan, TheCrossProductHasEveryCombinationFirstAxisSlowest) {
  const std::vector<SweepAxis> axes = {{"a", {"1", "2"}}, {"b", {"x", "y", "z"}}};
  const std::vector<SweepPoint> points = CrossProduct(axes);
  ASSERT_EQ(points.size(), 6u);
  EXPECT_THAT(points[0], ElementsAre("1", "x"));
  EXPECT_THAT(points[2], ElementsAre("1", "z"));
  EXPECT_THAT(points[3], ElementsAre("2", "x"));
  EXPECT_THAT(points[5], ElementsAre("2", "z"));
  EXPECT_EQ(Describe(axes, points[4]), "a=2, b=y");
  EXPECT_THROW(CrossProduct({{"a", {"1"}}, {"a", {"2"}}}), std::invalid_argument);
}

TEST(SweepPlan, APointSetsItsValuesAndKeepsTheRest) {
  const std::vector<SweepAxis> axes = {{"filter.random_walk_sigma", {"0.003"}},
                                       {"walk.measurements_per_step", {"6"}},
                                       {"cameras.wide.pixel_sigma", {"0.8"}}};
  const core::Scenario scenario =
      core::ParseScenario(PointScenario(core::ParseScenario(kBase, "base.yaml"), "base.yaml", axes,
                                        {"0.003", "6", "0.8"}),
                          "p");
  EXPECT_DOUBLE_EQ(scenario.filter.object_motion.random_walk_sigma, 0.003);
  EXPECT_EQ(scenario.walk.measurements_per_step, 6);  // set
  EXPECT_EQ(scenario.walk.steps, 4);                  // kept, in the same map
  EXPECT_DOUBLE_EQ(scenario.cameras[core::kWideCamera].pixel_sigma,
                   0.8);  // a map that was not in the file
  ASSERT_EQ(scenario.features.size(), 1u);
  EXPECT_EQ(scenario.name, "base");
}

TEST(SweepPlan, AnUnknownKeyOrAValueOfTheWrongTypeIsAnErrorNamingIt) {
  EXPECT_THAT(ErrorOf({{"filter.random_walk_sigmaa", {"0"}}}, {"0"}),
              HasSubstr("filter.random_walk_sigmaa"));
  EXPECT_THAT(ErrorOf({{"filter.random_walk_sigmaa", {"0"}}}, {"0"}), HasSubstr("unknown key"));
  const std::string wrong_type = ErrorOf({{"filter.random_walk_sigma", {"much"}}}, {"much"});
  EXPECT_THAT(wrong_type, HasSubstr("filter.random_walk_sigma"));
  EXPECT_THAT(wrong_type, HasSubstr("'much'"));
  EXPECT_THAT(ErrorOf({{"walk.steps.count", {"3"}}}, {"3"}),
              HasSubstr("walk.steps is not a mapping"));
  EXPECT_THAT(ErrorOf({{"filter..x", {"3"}}}, {"3"}), HasSubstr("not a dotted key"));
  EXPECT_THAT(ErrorOf({{"walk.measurements_per_step", {"-2"}}}, {"-2"}),
              HasSubstr("walk.measurements_per_step"));
}

}  // namespace
}  // namespace viewplan::cli
