#pragma once
// One test of whether two grids share a cell lattice: the same resolution
// (to 1e-9 relative) and origins a whole number of cells apart (to 1e-6
// cell). Used wherever a map and a field, or two fields, must line up cell
// for cell (topo-simplify's map, field-interp's two key frames).

#include <Eigen/Core>
#include <cmath>

#include "core/grid2d.h"

namespace ts {

inline bool same_resolution(const GridGeometry& a, const GridGeometry& b) {
  return std::abs(a.resolution - b.resolution) <= 1e-9 * b.resolution;
}

// The offset of a's origin from b's in cells of b (whole numbers when the
// grids share a lattice).
inline Eigen::Vector2d lattice_offset(const GridGeometry& a,
                                      const GridGeometry& b) {
  return (a.origin - b.origin) / b.resolution;
}

// Same resolution and a whole-cell origin offset.
inline bool on_common_lattice(const GridGeometry& a, const GridGeometry& b) {
  if (!same_resolution(a, b)) return false;
  const Eigen::Vector2d o = lattice_offset(a, b);
  return (o - o.array().round().matrix()).cwiseAbs().maxCoeff() <= 1e-6;
}

}  // namespace ts
