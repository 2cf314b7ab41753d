#include "viewplan/services/stage_times.hpp"

#include <algorithm>

namespace viewplan::services {

StageTime Describe(std::vector<double> seconds) {
  StageTime time;
  time.samples = static_cast<int>(seconds.size());
  if (seconds.empty()) return time;
  std::sort(seconds.begin(), seconds.end());
  const auto at = [&seconds](double q) {
    return seconds[static_cast<std::size_t>(q * static_cast<double>(seconds.size() - 1) + 0.5)];
  };
  time.median = at(0.5);
  time.p90 = at(0.9);
  time.max = seconds.back();
  return time;
}

void StageSamples::Add(double seconds) {
  max_ = count_ == 0 ? seconds : std::max(max_, seconds);
  ++count_;
  if (kept_.size() < kKept) {
    kept_.push_back(seconds);
    return;
  }
  // Algorithm R: the n-th sample replaces a kept one with probability kKept / n.
  const std::uint64_t slot = std::uniform_int_distribution<std::uint64_t>(0, count_ - 1)(rng_);
  if (slot < kKept) kept_[slot] = seconds;
}

StageTime StageSamples::Describe() const {
  StageTime time = services::Describe(kept_);
  time.max = max_;
  time.samples = static_cast<int>(count_);
  return time;
}

}  // namespace viewplan::services
