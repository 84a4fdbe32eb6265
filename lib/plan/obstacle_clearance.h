#pragma once
// Exact clearance of points and straight segments from the occupied cells
// of a floor map (each occupied cell is its closed square). Shared by path
// advection (rule 8 of path_advect.h) and the transit path (transit.h), so
// that both keep the robot disc off the walls by the same test. Positions
// and distances in metres, floor frame.

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>

#include "core/geometry2d.h"
#include "core/grid2d.h"
#include "topo/free_space.h"

namespace ts {

// Distance from p to the axis-aligned box [lo, hi]; `nearest` (optional)
// receives the box point closest to p.
inline double point_box_distance(const Eigen::Vector2d& p,
                                 const Eigen::Vector2d& lo,
                                 const Eigen::Vector2d& hi,
                                 Eigen::Vector2d* nearest = nullptr) {
  const Eigen::Vector2d c = p.cwiseMax(lo).cwiseMin(hi);
  if (nearest) *nearest = c;
  return (p - c).norm();
}

// True when the segment [a, b] meets the closed box [lo, hi] (slab clip).
inline bool segment_meets_box(const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b,
                              const Eigen::Vector2d& lo,
                              const Eigen::Vector2d& hi) {
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector2d d = b - a;
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (a[k] < lo[k] || a[k] > hi[k]) return false;
      continue;
    }
    double u = (lo[k] - a[k]) / d[k], v = (hi[k] - a[k]) / d[k];
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
    if (t0 > t1) return false;
  }
  return true;
}

// Distance between the segment [a, b] and the box [lo, hi]: 0 when they
// meet, else attained at an end point of the segment or a corner of the box
// (two disjoint convex polygons are closest at a vertex of one of them).
inline double segment_box_distance(const Eigen::Vector2d& a,
                                   const Eigen::Vector2d& b,
                                   const Eigen::Vector2d& lo,
                                   const Eigen::Vector2d& hi) {
  if (segment_meets_box(a, b, lo, hi)) return 0.0;
  double d =
      std::min(point_box_distance(a, lo, hi), point_box_distance(b, lo, hi));
  const Eigen::Vector2d corners[4] = {
      lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
  for (const Eigen::Vector2d& c : corners)
    d = std::min(d, point_segment_distance(c, a, b));
  return d;
}

// The cells of one class of the floor map (occupied by default; unknown
// for the known-space rule of path_advect.h) as squares, queried in local
// windows (no whole-map transform: a call costs the cells within reach
// only). Keeps a reference to the classes of `space`, which must outlive
// it.
class Obstacles {
 public:
  explicit Obstacles(const FreeSpace& space,
                     SpaceClass which = SpaceClass::kOccupied)
      : classes_(space.classes()), which_(static_cast<std::uint8_t>(which)) {}

  // Cells whose square comes nearer than `radius` metres to `center` are
  // not obstacles (the robot's own footprint: it stands there, so that
  // space is free whatever the map says; or the start zone of
  // plan_types.h). Each call adds a disc (two at most: the footprint and
  // the start zone; a third replaces the second); radius <= 0: the call
  // excludes nothing.
  void exclude_disc(const Eigen::Vector2d& center, double radius) {
    if (radius <= 0.0) return;
    const int n = excluded_ < 2 ? excluded_++ : 1;
    exclude_center_[n] = center;
    exclude_radius_[n] = radius;
  }

  // Distance (metres) from the segment [a, b] (a point when a == b) to the
  // nearest cell square of the class (not excluded) within `reach` metres
  // of it; +infinity when there is none that near. `nearest`: for a point,
  // the closest such point.
  double clearance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                   double reach, Eigen::Vector2d* nearest = nullptr) const {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const GridGeometry& g = classes_.geometry();
    const Eigen::Vector2d lo = a.cwiseMin(b).array() - reach;
    const Eigen::Vector2d hi = a.cwiseMax(b).array() + reach;
    const Eigen::Vector2i c0 = g.world_to_cell(lo), c1 = g.world_to_cell(hi);
    const int i0 = std::max(0, c0.x()), j0 = std::max(0, c0.y());
    const int i1 = std::min(g.width - 1, c1.x());
    const int j1 = std::min(g.height - 1, c1.y());
    const bool point = a == b;
    double best = kInf;
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        if (classes_.at(i, j) != which_) continue;
        const Eigen::Vector2d blo =
            g.origin + Eigen::Vector2d(i, j) * g.resolution;
        const Eigen::Vector2d bhi =
            blo + Eigen::Vector2d::Constant(g.resolution);
        if (excluded(blo, bhi)) continue;
        Eigen::Vector2d q;
        const double d = point ? point_box_distance(a, blo, bhi, &q)
                               : segment_box_distance(a, b, blo, bhi);
        if (d < best) {
          best = d;
          if (nearest && point) *nearest = q;
        }
      }
    return best <= reach ? best : kInf;
  }

 private:
  bool excluded(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) const {
    for (int n = 0; n < excluded_; ++n)
      if (point_box_distance(exclude_center_[n], lo, hi) < exclude_radius_[n])
        return true;
    return false;
  }

  const Grid2D<std::uint8_t>& classes_;
  std::uint8_t which_;
  int excluded_ = 0;
  Eigen::Vector2d exclude_center_[2] = {Eigen::Vector2d::Zero(),
                                        Eigen::Vector2d::Zero()};
  double exclude_radius_[2] = {0.0, 0.0};
};

}  // namespace ts
