// Statistics over seeds (evaluation.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "viewplan/core/evaluation.hpp"

namespace viewplan::core {
namespace {

TEST(Evaluation, MeanAndConfidenceInterval) {
  const Statistic one = Summarize({2.0});
  EXPECT_EQ(one.mean, 2.0);
  EXPECT_EQ(one.ci95, 0.0);
  // Values 1..5: mean 3, sample sd sqrt(2.5), t(4) = 2.776.
  const Statistic five = Summarize({1, 2, 3, 4, 5});
  EXPECT_DOUBLE_EQ(five.mean, 3.0);
  EXPECT_NEAR(five.ci95, 2.776 * std::sqrt(2.5 / 5), 1e-12);
  EXPECT_NEAR(StudentT975(49), 2.0096, 1e-3);
  EXPECT_NEAR(StudentT975(1000), 1.9623, 1e-3);
}

}  // namespace
}  // namespace viewplan::core
