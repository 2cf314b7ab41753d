#include "viewplan/core/planner.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace viewplan::core {

namespace {

double Radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

int GridCount(double min, double max, double resolution) {
  return static_cast<int>(std::floor((max - min) / resolution + 1e-9)) + 1;
}

/// The grid's directions and their camera orientations in the body frame (heading
/// removed), computed once per grid: R_BC = R_z(pan) R_y(-tilt) R_BO.
struct GridGeometry {
  std::vector<ViewDirection> directions;
  std::vector<Matrix3d> R_CB;  // transposed, to map body-frame offsets into the camera
};

const GridGeometry& GeometryFor(const ViewGrid& grid) {
  thread_local ViewGrid cached_grid{};
  thread_local std::optional<GridGeometry> cached;
  const auto same = [](const ViewGrid& a, const ViewGrid& b) {
    return a.pan_min_deg == b.pan_min_deg && a.pan_max_deg == b.pan_max_deg &&
           a.tilt_min_deg == b.tilt_min_deg && a.tilt_max_deg == b.tilt_max_deg &&
           a.resolution_deg == b.resolution_deg;
  };
  if (!cached || !same(cached_grid, grid)) {
    GridGeometry geometry;
    geometry.directions = GridDirections(grid);
    geometry.R_CB.reserve(geometry.directions.size());
    for (const ViewDirection& direction : geometry.directions) {
      geometry.R_CB.push_back(
          CameraPoseInWorld(Vector3d::Zero(), 0.0, direction.pan, direction.tilt).R_WC.transpose());
    }
    cached = std::move(geometry);
    cached_grid = grid;
  }
  return *cached;
}

/// The usable features' offsets from the head, in the body frame (heading removed).
struct BodyFrameFeatures {
  std::vector<int> indices;  // into predicted.features
  std::vector<Vector3d> p_BF;
};

BodyFrameFeatures FeaturesInBody(const PlanningProblem& problem) {
  const FilterState& state = *problem.predicted;
  const Pose2 X_WF = state.has_robot ? state.robot() : problem.consider->X_WF;
  const Foot support = state.has_robot ? state.support : problem.consider->support;
  const Vector3d p_WH = HeadInWorld(*problem.walk, X_WF, support);
  const Matrix3d R_BW = RotationZ(X_WF.theta).transpose();
  BodyFrameFeatures body;
  for (std::size_t i = 0; i < state.features.size(); ++i) {
    const FeatureSlot& feature = state.features[i];
    if (problem.usable && !problem.usable(feature)) continue;
    body.indices.push_back(static_cast<int>(i));
    body.p_BF.push_back(R_BW * (state.position(feature) - p_WH));
  }
  return body;
}

/// The planning margin in `camera`'s pixels.
double MarginPx(const StereoIntrinsics& camera, double margin_deg) {
  return camera.focal_px * std::tan(Radians(margin_deg));
}

/// Appends to `key` one bit per usable feature: is it in `camera`'s field of view, at
/// least `margin_px` inside the border?
void AppendVisibility(const StereoIntrinsics& camera, double margin_px, const Matrix3d& R_CB,
                      const BodyFrameFeatures& body, std::string& key) {
  char bits = 0;
  for (std::size_t i = 0; i < body.p_BF.size(); ++i) {
    if (InFieldOfView(camera, R_CB * body.p_BF[i], margin_px)) {
      bits = static_cast<char>(bits | (1 << (i % 8)));
    }
    if (i % 8 == 7 || i + 1 == body.p_BF.size()) {
      key.push_back(bits);
      bits = 0;
    }
  }
}

/// The feature indices whose bits are set in `key`, starting at byte `from`.
std::vector<int> FromKey(const std::string& key, std::size_t from, const BodyFrameFeatures& body) {
  std::vector<int> visible;
  for (std::size_t i = 0; i < body.indices.size(); ++i) {
    if ((key[from + i / 8] >> (i % 8)) & 1) visible.push_back(body.indices[i]);
  }
  return visible;
}

/// Indices (into predicted.features) of the usable features `camera` would see.
std::vector<int> VisibleFeatures(const PlanningProblem& problem, const StereoIntrinsics& camera,
                                 const ViewDirection& direction, double margin_deg) {
  const BodyFrameFeatures body = FeaturesInBody(problem);
  const Matrix3d R_CB =
      CameraPoseInWorld(Vector3d::Zero(), 0.0, direction.pan, direction.tilt).R_WC.transpose();
  std::string key;
  AppendVisibility(camera, MarginPx(camera, margin_deg), R_CB, body, key);
  return FromKey(key, 0, body);
}

double MeasureAfter(const PlanningProblem& problem, const ViewDirection& direction,
                    const std::vector<int>& first, const std::vector<int>& coupled) {
  std::vector<ViewedFeatures> parts{{{problem.camera, direction.pan, direction.tilt}, first}};
  if (problem.coupled_camera != nullptr) {
    parts.push_back({{problem.coupled_camera, direction.pan, direction.tilt}, coupled});
  }
  const StackedMeasurement stacked =
      StackMeasurement(*problem.predicted, *problem.walk, parts, problem.consider);
  return problem.measure(
      PosteriorCovariance(problem.predicted->covariance, stacked.H, stacked.noise));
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
  std::vector<ViewedFeatures> parts;
  for (const CameraView& view : views) {
    parts.push_back(
        {{view.camera, view.direction.pan, view.direction.tilt},
         VisibleFeatures(problem, *view.camera, view.direction, visibility_margin_deg)});
  }
  const StackedMeasurement stacked =
      StackMeasurement(*problem.predicted, *problem.walk, parts, problem.consider);
  return problem.measure(
      PosteriorCovariance(problem.predicted->covariance, stacked.H, stacked.noise));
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
  PlanResult result;
  result.information_before = problem.measure(problem.predicted->covariance);
  const GridGeometry& geometry = GeometryFor(grid);
  const BodyFrameFeatures body = FeaturesInBody(problem);
  const std::size_t bytes = (body.indices.size() + 7) / 8;
  std::unordered_map<std::string, double> after_by_visible_set;
  const double margin_first = MarginPx(*problem.camera, grid.visibility_margin_deg);
  const double margin_coupled =
      problem.coupled_camera ? MarginPx(*problem.coupled_camera, grid.visibility_margin_deg) : 0.0;
  std::string key;  // the visible sets of this direction: first camera, then coupled one
  bool have_best = false;
  double best_motion = 0.0;

  for (std::size_t cell = 0; cell < geometry.directions.size(); ++cell) {
    const ViewDirection& direction = geometry.directions[cell];
    const double pan_change = std::abs(direction.pan - current.pan);
    const double tilt_change = std::abs(direction.tilt - current.tilt);
    if (grid.max_slew_deg) {
      const double limit = Radians(*grid.max_slew_deg) + 1e-12;
      if (pan_change > limit || tilt_change > limit) continue;
    }
    ++result.candidates;
    key.clear();
    AppendVisibility(*problem.camera, margin_first, geometry.R_CB[cell], body, key);
    if (problem.coupled_camera != nullptr) {
      AppendVisibility(*problem.coupled_camera, margin_coupled, geometry.R_CB[cell], body, key);
    }
    const auto compute = [&] {
      return MeasureAfter(problem, direction, FromKey(key, 0, body),
                          problem.coupled_camera ? FromKey(key, bytes, body) : std::vector<int>{});
    };
    double after = 0.0;
    if (mode == PlannerMode::kNaivePerCell) {
      after = compute();
    } else {
      auto found = after_by_visible_set.find(key);
      if (found == after_by_visible_set.end())
        found = after_by_visible_set.emplace(key, compute()).first;
      after = found->second;
    }
    const double gain = result.information_before - after;
    const double motion = std::hypot(pan_change, tilt_change);
    const double tolerance = 1e-9 * std::max(std::abs(result.gain), std::abs(gain)) + 1e-15;
    const bool better = !have_best || gain > result.gain + tolerance;
    const bool tie = have_best && std::abs(gain - result.gain) <= tolerance;
    // Directions come pan-major in increasing order, so among equal motions the first one
    // seen has the smaller pan, then the smaller tilt.
    if (better || (tie && motion < best_motion - 1e-12)) {
      result.direction = direction;
      result.gain = gain;
      result.information_after = after;
      best_motion = motion;
      have_best = true;
    }
  }
  result.distinct_visible_sets = mode == PlannerMode::kNaivePerCell
                                     ? result.candidates
                                     : static_cast<int>(after_by_visible_set.size());
  return result;
}

}  // namespace viewplan::core
