#include "viewplan/core/evaluation.hpp"

#include <cmath>
#include <stdexcept>

namespace viewplan::core {

double StudentT975(int dof) {
  static const double kTable[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306,
                                  2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
                                  2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
                                  2.060,  2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof < 1) throw std::invalid_argument("StudentT975: dof must be at least 1");
  if (dof <= 30) return kTable[dof - 1];
  // Cornish-Fisher expansion around the normal quantile; within 1e-4 beyond 30.
  const double z = 1.959963984540054;
  const double v = dof;
  return z + (z * z * z + z) / (4 * v) +
         (5 * std::pow(z, 5) + 16 * z * z * z + 3 * z) / (96 * v * v);
}

Statistic Summarize(const std::vector<double>& values) {
  Statistic statistic;
  statistic.count = static_cast<int>(values.size());
  if (values.empty()) return statistic;
  for (double value : values) statistic.mean += value;
  statistic.mean /= statistic.count;
  if (statistic.count < 2) return statistic;
  double squares = 0.0;
  for (double value : values) squares += (value - statistic.mean) * (value - statistic.mean);
  const double standard_error = std::sqrt(squares / (statistic.count - 1) / statistic.count);
  statistic.ci95 = StudentT975(statistic.count - 1) * standard_error;
  return statistic;
}

}  // namespace viewplan::core
