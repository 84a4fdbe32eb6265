#pragma once
// Floor maps of corridors for the path-advection tests and benchmark
// (rasterised by field/synthetic_floor.h: free 0, occupied 100, unknown -1
// per cell centre), their key frames (field-build's build_key_frame) and
// sub-step sequences, and brute-force checks of a path against a map.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/geometry2d.h"
#include "core/pose.h"
#include "field/key_frame.h"
#include "field/space_time.h"
#include "field/synthetic_floor.h"
#include "io/floor_map.h"

namespace ts::testing {

constexpr double kCorridorRes = 0.05;
constexpr double kCorridorWall = 0.1;

// A union of axis-aligned free rectangles [x0, x1] x [y0, y1] (metres) on
// a grid covering [lo, hi] (plus 0.3 m): free inside a rectangle, occupied
// within kCorridorWall of one, unknown elsewhere.
struct Rect {
  double x0, y0, x1, y1;
};
inline FloorMap corridor_map(const std::vector<Rect>& free,
                             const Eigen::Vector2d& lo,
                             const Eigen::Vector2d& hi) {
  GridGeometry g;
  g.resolution = kCorridorRes;
  const Eigen::Vector2d a = lo.array() - 0.3, b = hi.array() + 0.3;
  const long i0 = std::lround(std::floor(a.x() / kCorridorRes));
  const long j0 = std::lround(std::floor(a.y() / kCorridorRes));
  const long i1 = std::lround(std::ceil(b.x() / kCorridorRes));
  const long j1 = std::lround(std::ceil(b.y() / kCorridorRes));
  g = GridGeometry::from_lattice(i0, j0, i1, j1, kCorridorRes);
  auto in = [&](const Eigen::Vector2d& p, double grow) {
    for (const Rect& r : free)
      if (p.x() > r.x0 - grow && p.x() < r.x1 + grow && p.y() > r.y0 - grow &&
          p.y() < r.y1 + grow)
        return true;
    return false;
  };
  return rasterise(g, [&](const Eigen::Vector2d& p) {
    if (in(p, 0.0)) return kCellFree;
    if (in(p, kCorridorWall)) return kCellOccupied;
    return kCellUnknown;
  });
}

// A straight corridor along x: free |y| < 0.6 for x in [-5, 5], walls on
// both sides and closed ends.
inline FloorMap straight_corridor() {
  return corridor_map({{-5.0, -0.6, 5.0, 0.6}}, {-5.1, -0.7}, {5.1, 0.7});
}
// An L: the leg |y| < 0.6 for x in [-4, 0.6] and the leg |x| < 0.6 for y in
// [-0.6, 4], turning left at the origin.
inline FloorMap l_corridor() {
  return corridor_map({{-4.0, -0.6, 0.6, 0.6}, {-0.6, -0.6, 0.6, 4.0}},
                      {-4.1, -0.7}, {0.7, 4.1});
}
// A dead end: free |y| < 0.6 for x in [-5, 0], closed at x = 0.
inline FloorMap dead_end_corridor() {
  return corridor_map({{-5.0, -0.6, 0.0, 0.6}}, {-5.1, -0.7}, {0.1, 0.7});
}
// A T: the bar |y| < 0.6 for x in [-4, 4] and the stem |x| < 0.6 for y in
// [0, 4] (upwards from the bar's middle).
inline FloorMap t_junction() {
  return corridor_map({{-4.0, -0.6, 4.0, 0.6}, {-0.6, 0.0, 0.6, 4.0}},
                      {-4.1, -0.7}, {4.1, 4.1});
}

// The key frame of `map` with field-build's defaults.
inline TensorField key_frame_of(const FloorMap& map, double time = 0.0) {
  KeyFrameOptions o;
  o.time = time;
  return build_key_frame(map, o).field;
}

// K + 1 copies of a one-frame field at times k * dt: a time-constant
// sequence.
inline TensorField constant_sequence(const TensorField& key, int K = 10,
                                     double dt = 0.4) {
  TensorField s;
  s.grid = key.grid;
  for (int k = 0; k <= K; ++k) {
    s.times.push_back(k * dt);
    s.frames.push_back(key.frames.front());
  }
  return s;
}

// The smallest distance from the polyline of `poses`, sampled every 1 mm
// along each segment, to a cell square of `map` holding `cell` (occupied
// by default; brute force over those cells within 1 m of the path's
// bounding box; +infinity when there is none). Sampling can only
// overestimate the exact distance, by at most 0.5 mm.
inline double brute_clearance(const std::vector<StampedPose>& poses,
                              const FloorMap& map,
                              std::int8_t cell = kCellOccupied) {
  const GridGeometry& g = map.cells.geometry();
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector2d box_lo = poses.front().pose.translation.head<2>();
  Eigen::Vector2d box_hi = box_lo;
  for (const StampedPose& p : poses) {
    box_lo = box_lo.cwiseMin(p.pose.translation.head<2>());
    box_hi = box_hi.cwiseMax(p.pose.translation.head<2>());
  }
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      if (map.cells.at(i, j) != cell) continue;
      const Eigen::Vector2d lo =
          g.origin + Eigen::Vector2d(i, j) * g.resolution;
      const Eigen::Vector2d hi = lo + Eigen::Vector2d::Constant(g.resolution);
      if ((lo.array() > box_hi.array() + 1.0).any() ||
          (hi.array() < box_lo.array() - 1.0).any())
        continue;
      // Sampled densely: 1 mm along every segment.
      for (std::size_t k = 0; k < poses.size(); ++k) {
        const Eigen::Vector2d a = poses[k].pose.translation.head<2>();
        const Eigen::Vector2d b =
            poses[std::min(k + 1, poses.size() - 1)].pose.translation.head<2>();
        const int n = std::max(1, static_cast<int>((b - a).norm() / 1e-3));
        for (int s = 0; s <= n; ++s) {
          const Eigen::Vector2d p = a + (b - a) * (double(s) / n);
          const Eigen::Vector2d c = p.cwiseMax(lo).cwiseMin(hi);
          best = std::min(best, (p - c).norm());
        }
      }
    }
  return best;
}

// Yaw of a pose (rotation about +z).
inline double yaw_of(const StampedPose& p) {
  const Eigen::Vector3d x = p.pose.rotation * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

inline double wrap_pi(double a) { return std::atan2(std::sin(a), std::cos(a)); }

// Mean absolute angular acceleration (rad/s^2) of a timed path: the
// heading of each segment, its rate between segment midpoints, then the
// rate of that rate (eval's path smoothness, computed here independently).
inline double mean_angular_acceleration(const std::vector<StampedPose>& p) {
  std::vector<double> heading, tm;
  for (std::size_t k = 0; k + 1 < p.size(); ++k) {
    const Eigen::Vector2d d =
        (p[k + 1].pose.translation - p[k].pose.translation).head<2>();
    if (d.norm() < 1e-9) continue;
    heading.push_back(std::atan2(d.y(), d.x()));
    tm.push_back(0.5 * (p[k].time + p[k + 1].time));
  }
  std::vector<double> rate, rt;
  for (std::size_t k = 0; k + 1 < heading.size(); ++k) {
    rate.push_back(wrap_pi(heading[k + 1] - heading[k]) / (tm[k + 1] - tm[k]));
    rt.push_back(0.5 * (tm[k] + tm[k + 1]));
  }
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k + 1 < rate.size(); ++k, ++n)
    sum += std::abs(rate[k + 1] - rate[k]) / (rt[k + 1] - rt[k]);
  return n ? sum / n : 0.0;
}

}  // namespace ts::testing
