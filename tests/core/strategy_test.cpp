// The strategies' table (strategy.hpp): one row per strategy, found by its value and its
// name, and the facts the rest of the code asks of it.
#include <gtest/gtest.h>

#include <stdexcept>

#include "viewplan/core/strategy.hpp"

namespace viewplan::core {
namespace {

TEST(Strategy, EveryRowIsFoundByItsValueAndItsName) {
  for (const StrategyTraits& row : kStrategies) {
    EXPECT_EQ(&TraitsOf(row.strategy), &row);
    EXPECT_EQ(ParseStrategy(row.name), row.strategy);
    EXPECT_STREQ(StrategyName(row.strategy), row.name);
  }
  EXPECT_THROW(ParseStrategy("S5"), std::invalid_argument);
  EXPECT_THROW(ParseStrategy("s3"), std::invalid_argument);
}

TEST(Strategy, ThePapersThreeAndS4AreWhatTheirDescriptionsSay) {
  EXPECT_TRUE(TraitsOf(Strategy::kS1).rigid_cameras);
  EXPECT_FALSE(TraitsOf(Strategy::kS2).rigid_cameras);
  for (const Strategy coupled : {Strategy::kS1, Strategy::kS2}) {
    EXPECT_FALSE(TraitsOf(coupled).decoupled());
    EXPECT_EQ(TraitsOf(coupled).planning, Planning::kCoupled);
  }
  EXPECT_EQ(TraitsOf(Strategy::kS3).object_filters, ObjectFilters::kOneTracker);
  EXPECT_EQ(TraitsOf(Strategy::kS3).planning, Planning::kPerCamera);
  EXPECT_EQ(TraitsOf(Strategy::kS4).object_filters, ObjectFilters::kOnePerObject);
  EXPECT_EQ(TraitsOf(Strategy::kS4).planning, Planning::kAssigned);
  // Only S4 takes other than the paper's two cameras, and only it is lockstep-only.
  for (const StrategyTraits& row : kStrategies) {
    EXPECT_EQ(row.any_camera_count, row.strategy == Strategy::kS4) << row.name;
  }
}

}  // namespace
}  // namespace viewplan::core
