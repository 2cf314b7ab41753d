#include "viewplan/core/view_grid_geometry.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <list>
#include <numbers>
#include <optional>
#include <tuple>
#include <unordered_map>

namespace viewplan::core {

namespace {

/// The optical axis of a camera looking at (pan, tilt), in the body frame.
Vector3d AxisOf(double pan, double tilt) {
  return {std::cos(tilt) * std::cos(pan), std::cos(tilt) * std::sin(pan), std::sin(tilt)};
}

}  // namespace

const GridGeometry& GeometryFor(const ViewGrid& grid) {
  // The last few grids asked for: each camera of a scenario may have its own limits, and
  // S4's bids plan every camera in turn. A list, so that an entry stays where it is.
  constexpr std::size_t kGridsKept = 8;
  thread_local std::list<std::pair<ViewGrid, GridGeometry>> cached;
  const auto same = [](const ViewGrid& a, const ViewGrid& b) {
    return a.pan_min_deg == b.pan_min_deg && a.pan_max_deg == b.pan_max_deg &&
           a.tilt_min_deg == b.tilt_min_deg && a.tilt_max_deg == b.tilt_max_deg &&
           a.resolution_deg == b.resolution_deg;
  };
  for (const auto& [kept_grid, geometry] : cached) {
    if (same(kept_grid, grid)) return geometry;
  }
  // Shared by every thread (the services of an in-process run plan on their own threads):
  // a lost increment could give one thread the same number for two grids, and its cone
  // cache would then answer for the wrong one. Found by the TSan tree.
  static std::atomic<int> generations{0};
  GridGeometry geometry;
  geometry.generation = ++generations;
  geometry.directions = GridDirections(grid);
  geometry.tilts = static_cast<int>(
      std::floor((grid.tilt_max_deg - grid.tilt_min_deg) / grid.resolution_deg + 1e-9) + 1);
  geometry.pans = static_cast<int>(geometry.directions.size()) / geometry.tilts;
  geometry.R_CB.reserve(geometry.directions.size());
  for (const ViewDirection& direction : geometry.directions) {
    geometry.R_CB.push_back(
        CameraPoseInWorld(Vector3d::Zero(), 0.0, direction.pan, direction.tilt).R_WC.transpose());
  }
  if (cached.size() == kGridsKept) cached.pop_back();
  cached.emplace_front(grid, std::move(geometry));
  return cached.front().second;
}

VisibilityCone ConeOf(const GridGeometry& geometry, const CellRange& range,
                      const StereoIntrinsics& camera, double margin_px) {
  // Seen in both images at least margin_px inside: |(x ± b/2)/z| <= t and |y/z| <= t with
  // t = (size/2 - margin)/f, so |x/z| <= t too, and the point is within atan(sqrt(2) t)
  // of the optical axis.
  const double t = (camera.image_size / 2.0 - margin_px) / camera.focal_px;
  if (t < 0.0) return {Vector3d::UnitX(), 2.0};  // nothing is ever seen
  const double camera_half_angle = std::atan(std::numbers::sqrt2 * t);
  // The range's cameras are within `spread` of the centre direction: over a pan/tilt
  // rectangle (tilts within ±90°, pans within 180° of the centre) the angle to the centre
  // is largest at a corner.
  const ViewDirection& first =
      geometry
          .directions[static_cast<std::size_t>(geometry.Cell(range.pan_first, range.tilt_first))];
  const ViewDirection& last =
      geometry.directions[static_cast<std::size_t>(geometry.Cell(range.pan_last, range.tilt_last))];
  const Vector3d axis = AxisOf(0.5 * (first.pan + last.pan), 0.5 * (first.tilt + last.tilt));
  double spread = 0.0;
  for (const double pan : {first.pan, last.pan}) {
    for (const double tilt : {first.tilt, last.tilt}) {
      spread = std::max(spread, std::acos(std::clamp(axis.dot(AxisOf(pan, tilt)), -1.0, 1.0)));
    }
  }
  const double half_angle = camera_half_angle + spread + 1e-9;
  return {axis, half_angle >= std::numbers::pi ? -2.0 : std::cos(half_angle)};
}

VisibilityCone CachedConeOf(const GridGeometry& geometry, const CellRange& range,
                            const StereoIntrinsics& camera, double margin_px) {
  using Key = std::tuple<int, int, int, int, int, double, double>;
  struct KeyHash {
    std::size_t operator()(const Key& key) const {
      const auto& [generation, pan_first, pan_last, tilt_first, tilt_last, size, focal] = key;
      std::size_t hash = std::hash<double>{}(size) ^ (std::hash<double>{}(focal) << 1);
      for (const int part : {generation, pan_first, pan_last, tilt_first, tilt_last}) {
        hash = hash * 1000003u ^ static_cast<std::size_t>(part);
      }
      return hash;
    }
  };
  thread_local std::unordered_map<Key, VisibilityCone, KeyHash> cache;
  if (cache.size() > 200000) cache.clear();  // slew-limited ranges start anywhere
  const Key key{geometry.generation, range.pan_first, range.pan_last,
                range.tilt_first,    range.tilt_last, camera.image_size / 2.0 - margin_px,
                camera.focal_px};
  const auto found = cache.find(key);
  if (found != cache.end()) return found->second;
  return cache.emplace(key, ConeOf(geometry, range, camera, margin_px)).first->second;
}

}  // namespace viewplan::core
