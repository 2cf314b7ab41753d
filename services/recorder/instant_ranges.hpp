// A set of a run's instants kept as inclusive ranges [first, last], added in increasing
// order (as the recorder meets them): what a run's .json lists of the instants that were
// not fully measured, by cause, compact however long the run.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace viewplan::services {

class InstantRanges {
 public:
  using Range = std::pair<std::uint32_t, std::uint32_t>;  ///< first, last (inclusive)

  /// Adds the instants `first`..`last`, which come after every instant added before.
  void Add(std::uint32_t first, std::uint32_t last) {
    if (!ranges_.empty() && ranges_.back().second + 1 == first) {
      ranges_.back().second = last;
    } else {
      ranges_.emplace_back(first, last);
    }
    count_ += last - first + 1;
  }
  void Add(std::uint32_t instant) { Add(instant, instant); }

  bool Contains(std::uint32_t instant) const {
    for (const Range& range : ranges_) {
      if (range.first <= instant && instant <= range.second) return true;
    }
    return false;
  }
  const std::vector<Range>& ranges() const { return ranges_; }
  std::uint64_t count() const { return count_; }

 private:
  std::vector<Range> ranges_;
  std::uint64_t count_ = 0;
};

}  // namespace viewplan::services
