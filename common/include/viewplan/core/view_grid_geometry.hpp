// The planner's grid of view directions as geometry: each direction's camera orientation
// in the body frame, and for any rectangle of directions a cone that holds every
// direction the rectangle's cameras can see (the planner's bound, planner.cpp).
#pragma once

#include <vector>

#include "viewplan/core/planner.hpp"

namespace viewplan::core {

/// The grid's directions (pan-major: cell = pan_index * tilts + tilt_index), computed
/// once per grid.
struct GridGeometry {
  int pans = 0;
  int tilts = 0;
  int generation = 0;  ///< a new number for every grid built (the cone cache's key)
  std::vector<ViewDirection> directions;
  std::vector<Matrix3d> R_CB;  ///< body frame to the camera's optical frame, per cell

  int Cell(int pan_index, int tilt_index) const { return pan_index * tilts + tilt_index; }
};

/// The geometry of `grid`, cached per thread for the last 8 grids asked for.
const GridGeometry& GeometryFor(const ViewGrid& grid);

/// A rectangle of grid cells, inclusive.
struct CellRange {
  int pan_first = 0, pan_last = -1, tilt_first = 0, tilt_last = -1;
  int Cells() const { return (pan_last - pan_first + 1) * (tilt_last - tilt_first + 1); }
};

/// A cone in the body frame, from the head: every point that a camera looking in any
/// direction of a CellRange can see at least `margin_px` inside its images lies in it.
struct VisibilityCone {
  Vector3d axis;              ///< unit
  double cos_half_angle = 1;  ///< a point p is inside when axis . p >= cos_half_angle |p|

  bool MayContain(const Vector3d& p_BF) const {
    return axis.dot(p_BF) >= cos_half_angle * p_BF.norm();
  }
};
VisibilityCone ConeOf(const GridGeometry& geometry, const CellRange& range,
                      const StereoIntrinsics& camera, double margin_px);
/// ConeOf, remembered per thread: the planner asks for the same rectangles every instant.
VisibilityCone CachedConeOf(const GridGeometry& geometry, const CellRange& range,
                            const StereoIntrinsics& camera, double margin_px);

}  // namespace viewplan::core
