#include "viewplan/core/planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "viewplan/core/block_posterior.hpp"
#include "viewplan/core/view_grid_geometry.hpp"

namespace viewplan::core {

namespace {

double Radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

int GridCount(double min, double max, double resolution) {
  return static_cast<int>(std::floor((max - min) / resolution + 1e-9)) + 1;
}

/// The planning margin in `camera`'s pixels for a feature `range` from the head: the
/// angular margin, plus the feature's own extent (0 for a point) as it would appear there.
double MarginPx(const StereoIntrinsics& camera, double margin_deg, double range) {
  const double extent_px = range > 0.0 ? camera.focal_px * camera.feature_extent / range : 0.0;
  return camera.focal_px * std::tan(Radians(margin_deg)) + extent_px;
}

/// What a view of the problem could observe: each usable feature by each of its cameras
/// (the first camera's items, then the coupled camera's), with the feature's offset from
/// that camera's centre in the body frame (heading removed).
struct PlanItems {
  std::vector<SeenFeature> seen;
  std::vector<Vector3d> p_BF;
  std::vector<double> margin_px;
};

PlanItems ItemsOf(const PlanningProblem& problem, double margin_deg) {
  const FilterState& state = *problem.predicted;
  const Pose2 X_WF = state.has_robot ? state.robot() : problem.consider->X_WF;
  const Foot support = state.has_robot ? state.support : problem.consider->support;
  const Vector3d p_WH = HeadInWorld(*problem.walk, X_WF, support);
  const Matrix3d R_BW = RotationZ(X_WF.theta).transpose();
  PlanItems items;
  for (const StereoIntrinsics* camera : {problem.camera, problem.coupled_camera}) {
    if (camera == nullptr) continue;
    for (std::size_t i = 0; i < state.features.size(); ++i) {
      const FeatureSlot& feature = state.features[i];
      if (problem.usable && !problem.usable(feature)) continue;
      const Vector3d p_BF = R_BW * (state.position(feature) - p_WH) - camera->mount_offset;
      // Beyond the camera's range in every direction (InFieldOfView would refuse it in each).
      if (p_BF.squaredNorm() > camera->max_range * camera->max_range) continue;
      items.seen.push_back({static_cast<int>(i), camera});
      items.p_BF.push_back(p_BF);
      items.margin_px.push_back(MarginPx(*camera, margin_deg, p_BF.norm()));
    }
  }
  return items;
}

/// Every item's index: the candidates before any cone narrows them.
std::vector<int> AllItems(const PlanItems& items) {
  std::vector<int> all(items.seen.size());
  std::iota(all.begin(), all.end(), 0);
  return all;
}

/// Which of `candidates` (item indices) the cameras of `cell` see: the filter's own
/// visibility test, the same in every mode.
std::vector<int> VisibleAt(const PlanItems& items, const GridGeometry& geometry, int cell,
                           const std::vector<int>& candidates) {
  std::vector<int> visible;
  const Matrix3d& R_CB = geometry.R_CB[static_cast<std::size_t>(cell)];
  for (const int item : candidates) {
    const auto at = static_cast<std::size_t>(item);
    if (InFieldOfView(*items.seen[at].camera, R_CB * items.p_BF[at], items.margin_px[at])) {
      visible.push_back(item);
    }
  }
  return visible;
}

/// The predicted measure after observing a set of items, computed once per set.
class MeasureAfterSet {
 public:
  MeasureAfterSet(const PlanningProblem& problem, const PlanItems& items)
      : posterior_(*problem.predicted, *problem.walk, problem.consider, problem.measured_offset,
                   items.seen),
        measure_(problem.measure),
        before_(measure_(posterior_.Before())) {}

  double before() const { return before_; }
  int updates() const { return updates_; }

  double operator()(const std::vector<int>& chosen) {
    if (chosen.empty()) return before_;
    key_.assign((static_cast<std::size_t>(posterior_.items()) + 7) / 8, '\0');
    for (const int item : chosen)
      key_[static_cast<std::size_t>(item / 8)] |= static_cast<char>(1 << (item % 8));
    auto found = after_by_set_.find(key_);
    if (found == after_by_set_.end()) {
      ++updates_;
      found = after_by_set_.emplace(key_, measure_(posterior_.After(chosen))).first;
    }
    return found->second;
  }

 private:
  BlockPosterior posterior_;
  std::function<double(const Matrix3d&)> measure_;
  double before_;
  std::unordered_map<std::string, double> after_by_set_;
  std::string key_;
  int updates_ = 0;
};

/// Directions and what each would leave of the task's measure: every searched cell, and
/// rectangles in which nothing can be seen (the measure stays as it is).
struct Scores {
  std::vector<std::pair<int, double>> cells;  ///< (cell, measure after)
  std::vector<CellRange> unseeing;
};

/// The cells within the slew limit of `current` (all of them without a limit).
CellRange SlewRange(const GridGeometry& geometry, const ViewGrid& grid,
                    const ViewDirection& current) {
  CellRange range{0, geometry.pans - 1, 0, geometry.tilts - 1};
  if (!grid.max_slew_deg) return range;
  const double limit = Radians(*grid.max_slew_deg) + 1e-12;
  const auto within = [limit](double angle, double from) {
    return std::abs(angle - from) <= limit;
  };
  range = {geometry.pans, -1, geometry.tilts, -1};
  for (int i = 0; i < geometry.pans; ++i) {
    if (!within(geometry.directions[static_cast<std::size_t>(geometry.Cell(i, 0))].pan,
                current.pan))
      continue;
    range.pan_first = std::min(range.pan_first, i);
    range.pan_last = std::max(range.pan_last, i);
  }
  for (int j = 0; j < geometry.tilts; ++j) {
    if (!within(geometry.directions[static_cast<std::size_t>(j)].tilt, current.tilt)) continue;
    range.tilt_first = std::min(range.tilt_first, j);
    range.tilt_last = std::max(range.tilt_last, j);
  }
  return range;
}

template <class Visit>
void ForEachCell(const GridGeometry& geometry, const CellRange& range, Visit visit) {
  for (int i = range.pan_first; i <= range.pan_last; ++i) {
    for (int j = range.tilt_first; j <= range.tilt_last; ++j) visit(geometry.Cell(i, j));
  }
}

/// The reference: the whole covariance updated for every direction (Joseph form, in the
/// camera frame, as the filter does it).
Scores NaivePerCell(const PlanningProblem& problem, const PlanItems& items,
                    const GridGeometry& geometry, const CellRange& range) {
  const std::vector<int> all = AllItems(items);
  Scores scores;
  ForEachCell(geometry, range, [&](int cell) {
    const ViewDirection& direction = geometry.directions[static_cast<std::size_t>(cell)];
    std::vector<ViewedFeatures> parts;
    for (const int item : VisibleAt(items, geometry, cell, all)) {
      const SeenFeature& seen = items.seen[static_cast<std::size_t>(item)];
      if (parts.empty() || parts.back().view.camera != seen.camera) {
        parts.push_back({{seen.camera, direction.pan, direction.tilt}, {}});
      }
      parts.back().feature_indices.push_back(seen.feature_index);
    }
    const StackedMeasurement stacked =
        StackMeasurement(*problem.predicted, *problem.walk, parts, problem.consider);
    const Eigen::MatrixXd after =
        PosteriorCovariance(problem.predicted->covariance, stacked.H, stacked.noise);
    const int o = problem.measured_offset;
    scores.cells.emplace_back(cell, problem.measure(after.block<3, 3>(o, o)));
  });
  return scores;
}

/// Every direction's visible set, one block update per distinct set.
Scores EveryVisibleSet(const PlanItems& items, const GridGeometry& geometry, const CellRange& range,
                       MeasureAfterSet& after) {
  const std::vector<int> all = AllItems(items);
  Scores scores;
  ForEachCell(geometry, range, [&](int cell) {
    scores.cells.emplace_back(cell, after(VisibleAt(items, geometry, cell, all)));
  });
  return scores;
}

}  // namespace

// Branch and bound. A rectangle's cameras see only features inside its visibility cone
// (ConeOf), so each of its directions sees a subset of the cone's set C. More features
// never lower the gain: observing V then W leaves P(V u W) = P(V) - X^T S^-1 X <= P(V) in
// the Loewner order; a principal block keeps that order, and so does J P J^T; by
// Courant-Fischer every eigenvalue of the smaller matrix is no larger, and both measures
// (eqs. 1 and 3) are sums of square roots of eigenvalues. So gain(V) <= gain(C) for every
// direction of the rectangle: a rectangle whose bound is below the tie threshold of the
// best direction found so far holds no direction that could win or tie, and is dropped.
// Rectangles are searched best bound first and halved until they are small enough to
// score cell by cell; every direction that can tie is scored exactly, so the tie rule
// sees the same candidates as in the other modes.

namespace {

// The search's shape, not its result: any sizes give the same direction and gain (every
// direction that could tie is scored either way). Rectangles of up to 64 cells scored cell
// by cell (the distinct visible sets of neighbouring cells are few, and a bound costs an
// update of the cone's larger set) took the S3 planners 1.03-2.2x less time than 4 over the
// paper's scenes, plaza_4_people, floor_1000 and corridor_256 (docs/benchmarks.md, issue 38).
constexpr int kRootSide = 16;     // cells per side of the first rectangles
constexpr int kScoredCells = 64;  // rectangles this small are scored cell by cell

/// Below this bound no direction can be within the tie tolerance of `best` (with room for
/// the rounding of two different computations of nearly equal gains).
double PruneBelow(double best) {
  if (!std::isfinite(best)) return -std::numeric_limits<double>::infinity();
  return best - (1e-9 + 1e-12) * std::abs(best) - 2e-15;
}

struct SearchRectangle {
  CellRange range;
  std::vector<int> items;  ///< inside the rectangle's visibility cone
  double bound = 0.0;      ///< the gain of seeing all of them
  bool operator<(const SearchRectangle& other) const { return bound < other.bound; }
};

class BranchAndBound {
 public:
  BranchAndBound(const PlanItems& items, const GridGeometry& geometry, MeasureAfterSet& after,
                 const ViewDirection& current)
      : items_(items), geometry_(geometry), after_(after), current_(current) {
    // One cone per camera holds every item of that camera only if it is made with the
    // smallest of their margins (the image model's differ with each feature's range).
    for (std::size_t at = 0; at < items_.seen.size(); ++at) {
      double& margin = cone_margin_px_[CameraIndex(at)];
      margin = std::min(margin, items_.margin_px[at]);
    }
  }

  Scores Search(const CellRange& range) {
    const std::vector<int> all = AllItems(items_);
    for (int i = range.pan_first; i <= range.pan_last; i += kRootSide) {
      for (int j = range.tilt_first; j <= range.tilt_last; j += kRootSide) {
        Consider({i, std::min(i + kRootSide - 1, range.pan_last), j,
                  std::min(j + kRootSide - 1, range.tilt_last)},
                 all);
      }
    }
    while (!queue_.empty() && queue_.top().bound >= PruneBelow(best_)) {
      const SearchRectangle rectangle = queue_.top();
      queue_.pop();
      if (OnlyFartherTies(rectangle.bound, MinMotion(rectangle.range))) continue;
      if (rectangle.range.Cells() <= kScoredCells) {
        ScoreCells(rectangle);
      } else {
        for (const CellRange& half : Halves(rectangle.range)) Consider(half, rectangle.items);
      }
    }
    return std::move(scores_);
  }

 private:
  /// Narrows `parent_items` to the rectangle's cone and queues it, unless it cannot win.
  void Consider(const CellRange& range, const std::vector<int>& parent_items) {
    SearchRectangle rectangle{range, {}, 0.0};
    const VisibilityCone* cone[2] = {nullptr, nullptr};
    VisibilityCone cones[2];
    for (const int item : parent_items) {
      const auto at = static_cast<std::size_t>(item);
      const int c = CameraIndex(at);
      if (cone[c] == nullptr) {
        cones[c] = CachedConeOf(geometry_, range, *items_.seen[at].camera, cone_margin_px_[c]);
        cone[c] = &cones[c];
      }
      if (cone[c]->MayContain(items_.p_BF[at])) rectangle.items.push_back(item);
    }
    if (rectangle.items.empty()) {  // nothing to see: every direction gains exactly 0
      scores_.unseeing.push_back(range);
      best_ = std::max(best_, 0.0);
      return;
    }
    rectangle.bound = after_.before() - after_(rectangle.items);
    if (rectangle.bound >= PruneBelow(best_)) queue_.push(std::move(rectangle));
  }

  void ScoreCells(const SearchRectangle& rectangle) {
    ForEachCell(geometry_, rectangle.range, [&](int cell) {
      const double motion = Motion(cell);
      if (OnlyFartherTies(rectangle.bound, motion)) return;
      const double after = after_(VisibleAt(items_, geometry_, cell, rectangle.items));
      scores_.cells.emplace_back(cell, after);
      const double gain = after_.before() - after;
      if (gain > best_) nearest_best_ = motion;
      if (gain >= best_) nearest_best_ = std::min(nearest_best_, motion);
      best_ = std::max(best_, gain);
    });
  }

  /// 0 for the problem's camera, 1 for its coupled camera.
  int CameraIndex(std::size_t at) const {
    return items_.seen[at].camera == items_.seen.front().camera ? 0 : 1;
  }

  // Directions that can at best tie, farther than a direction already scored. A scored
  // cell c gains best_ and lies nearest_best_ from the head; a direction x gaining no more
  // than best_ is in the final tie set only if c is too, and then c, nearer by more than the
  // tie rule's 1e-12, is chosen before x: x can be left out, and it cannot raise the best.
  bool OnlyFartherTies(double bound, double min_motion) const {
    return bound <= best_ && min_motion > nearest_best_ + 1e-12;
  }

  double Motion(int cell) const {
    const ViewDirection& direction = geometry_.directions[static_cast<std::size_t>(cell)];
    return std::hypot(direction.pan - current_.pan, direction.tilt - current_.tilt);
  }

  /// The smallest head motion to any direction of `range` (pan and tilt apart).
  double MinMotion(const CellRange& range) const {
    double pan = std::numeric_limits<double>::infinity();
    double tilt = pan;
    for (int i = range.pan_first; i <= range.pan_last; ++i) {
      const auto cell = static_cast<std::size_t>(geometry_.Cell(i, range.tilt_first));
      pan = std::min(pan, std::abs(geometry_.directions[cell].pan - current_.pan));
    }
    for (int j = range.tilt_first; j <= range.tilt_last; ++j) {
      const auto cell = static_cast<std::size_t>(geometry_.Cell(range.pan_first, j));
      tilt = std::min(tilt, std::abs(geometry_.directions[cell].tilt - current_.tilt));
    }
    return std::hypot(pan, tilt);
  }

  static std::vector<CellRange> Halves(const CellRange& range) {
    CellRange first = range, second = range;
    if (range.pan_last - range.pan_first >= range.tilt_last - range.tilt_first) {
      first.pan_last = (range.pan_first + range.pan_last) / 2;
      second.pan_first = first.pan_last + 1;
    } else {
      first.tilt_last = (range.tilt_first + range.tilt_last) / 2;
      second.tilt_first = first.tilt_last + 1;
    }
    return {first, second};
  }

  const PlanItems& items_;
  const GridGeometry& geometry_;
  MeasureAfterSet& after_;
  ViewDirection current_;
  std::priority_queue<SearchRectangle> queue_;
  Scores scores_;
  double best_ = -std::numeric_limits<double>::infinity();
  double nearest_best_ = std::numeric_limits<double>::infinity();  ///< see OnlyFartherTies
  double cone_margin_px_[2] = {std::numeric_limits<double>::infinity(),
                               std::numeric_limits<double>::infinity()};
};

/// The tie rule (planner.hpp): among the directions within 1e-9 of the best gain, the
/// smallest head motion, then the smallest pan, then the smallest tilt.
void Choose(const Scores& scores, const GridGeometry& geometry, const ViewDirection& current,
            PlanResult& result) {
  double best_gain = -std::numeric_limits<double>::infinity();
  for (const auto& [cell, after] : scores.cells)
    best_gain = std::max(best_gain, result.information_before - after);
  if (!scores.unseeing.empty()) best_gain = std::max(best_gain, 0.0);
  if (!std::isfinite(best_gain)) return;  // no candidate direction
  const double tie_from = best_gain - 1e-9 * std::abs(best_gain) - 1e-15;
  int chosen = -1;
  double chosen_motion = 0.0, chosen_after = 0.0;
  const auto offer = [&](int cell, double after) {
    if (result.information_before - after < tie_from) return;
    const ViewDirection& direction = geometry.directions[static_cast<std::size_t>(cell)];
    const double motion = std::hypot(direction.pan - current.pan, direction.tilt - current.tilt);
    // Cells are numbered pan-major, so the smaller cell has the smaller pan, then tilt.
    const bool nearer = motion < chosen_motion - 1e-12;
    const bool as_near = std::abs(motion - chosen_motion) <= 1e-12;
    if (chosen < 0 || nearer || (as_near && cell < chosen)) {
      chosen = cell;
      chosen_motion = motion;
      chosen_after = after;
    }
  };
  for (const auto& [cell, after] : scores.cells) offer(cell, after);
  for (const CellRange& range : scores.unseeing) {
    ForEachCell(geometry, range, [&](int cell) { offer(cell, result.information_before); });
  }
  result.direction = geometry.directions[static_cast<std::size_t>(chosen)];
  result.information_after = chosen_after;
  result.gain = result.information_before - chosen_after;
}

}  // namespace

std::vector<ViewDirection> GridDirections(const ViewGrid& grid) {
  if (!(grid.resolution_deg > 0.0) || grid.pan_max_deg < grid.pan_min_deg ||
      grid.tilt_max_deg < grid.tilt_min_deg) {
    throw std::invalid_argument("view grid: empty or non-positive resolution");
  }
  const int pans = GridCount(grid.pan_min_deg, grid.pan_max_deg, grid.resolution_deg);
  const int tilts = GridCount(grid.tilt_min_deg, grid.tilt_max_deg, grid.resolution_deg);
  std::vector<ViewDirection> directions;
  directions.reserve(static_cast<std::size_t>(pans * tilts));
  for (int i = 0; i < pans; ++i) {
    for (int j = 0; j < tilts; ++j) {
      directions.push_back({Radians(grid.pan_min_deg + i * grid.resolution_deg),
                            Radians(grid.tilt_min_deg + j * grid.resolution_deg)});
    }
  }
  return directions;
}

double MeasureAfterViews(const PlanningProblem& problem, const std::vector<CameraView>& views,
                         double visibility_margin_deg) {
  PlanningProblem each = problem;
  each.coupled_camera = nullptr;
  PlanItems items;
  std::vector<int> visible;
  for (const CameraView& view : views) {
    each.camera = view.camera;
    const PlanItems seen = ItemsOf(each, visibility_margin_deg);
    const Matrix3d R_CB =
        CameraPoseInWorld(Vector3d::Zero(), 0.0, view.direction.pan, view.direction.tilt)
            .R_WC.transpose();
    for (std::size_t k = 0; k < seen.seen.size(); ++k) {
      if (!InFieldOfView(*view.camera, R_CB * seen.p_BF[k], seen.margin_px[k])) continue;
      visible.push_back(static_cast<int>(items.seen.size()));
      items.seen.push_back(seen.seen[k]);
      items.p_BF.push_back(seen.p_BF[k]);
      items.margin_px.push_back(seen.margin_px[k]);
    }
  }
  MeasureAfterSet after(problem, items);
  return after(visible);
}

PlanResult PlanView(const PlanningProblem& problem, const ViewGrid& grid,
                    const ViewDirection& current, PlannerMode mode) {
  if (problem.predicted == nullptr || problem.walk == nullptr || problem.camera == nullptr ||
      !problem.measure) {
    throw std::invalid_argument("PlanView: incomplete problem");
  }
  if (!problem.predicted->has_robot && !problem.consider) {
    throw std::invalid_argument("PlanView: a state without the robot needs `consider`");
  }
  const GridGeometry& geometry = GeometryFor(grid);
  const PlanItems items = ItemsOf(problem, grid.visibility_margin_deg);
  MeasureAfterSet after(problem, items);
  const CellRange range = SlewRange(geometry, grid, current);
  PlanResult result;
  result.information_before = after.before();
  result.candidates =
      range.pan_last < range.pan_first || range.tilt_last < range.tilt_first ? 0 : range.Cells();
  if (result.candidates == 0) return result;
  Scores scores;
  switch (mode) {
    case PlannerMode::kNaivePerCell:
      scores = NaivePerCell(problem, items, geometry, range);
      break;
    case PlannerMode::kGroupByVisibleSet:
      scores = EveryVisibleSet(items, geometry, range, after);
      break;
    case PlannerMode::kBranchAndBound:
      scores = BranchAndBound(items, geometry, after, current).Search(range);
      break;
  }
  Choose(scores, geometry, current, result);
  result.covariance_updates =
      mode == PlannerMode::kNaivePerCell ? result.candidates : after.updates();
  return result;
}

}  // namespace viewplan::core
