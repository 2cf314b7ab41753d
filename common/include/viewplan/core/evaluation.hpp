// Statistics over runs: means with 95 % confidence intervals.
#pragma once

#include <vector>

namespace viewplan::core {

struct Statistic {
  double mean = 0.0;
  /// Half-width of the 95 % confidence interval of the mean (Student t, n - 1 degrees of
  /// freedom); 0 for fewer than two values.
  double ci95 = 0.0;
  int count = 0;
};

Statistic Summarize(const std::vector<double>& values);

/// The 0.975 quantile of Student's t with `dof` degrees of freedom (dof >= 1).
double StudentT975(int dof);

}  // namespace viewplan::core
