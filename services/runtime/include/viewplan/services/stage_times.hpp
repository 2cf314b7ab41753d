// The compute time of a stage (planning, estimation, measurement) over a run, as a run's
// .json reports it: median, 90th percentile, maximum, count.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace viewplan::services {

/// Compute time of one stage over a run [s].
struct StageTime {
  double median = 0.0;
  double p90 = 0.0;
  double max = 0.0;
  int samples = 0;
};
StageTime Describe(std::vector<double> seconds);

/// A stage's times in bounded memory: every sample up to kKept of them, then a uniform
/// sample of kKept (reservoir sampling with a fixed seed, so a run keeps the same ones
/// whatever the machine). Below kKept samples its description is Describe's of all of
/// them; above, the median and p90 are the sample's, the maximum and count all samples'.
class StageSamples {
 public:
  static constexpr std::size_t kKept = std::size_t{1} << 16;  // 512 KiB of doubles
  void Add(double seconds);
  StageTime Describe() const;

 private:
  std::vector<double> kept_;
  std::uint64_t count_ = 0;
  double max_ = 0.0;
  std::mt19937_64 rng_{0x5eed};
};

}  // namespace viewplan::services
