#pragma once
// The robot disc against a ground-truth floor map, for the end-to-end
// explore tests: the distance from a point to the nearest occupied cell
// square (the whole square), and the smallest such distance along a
// path. Metres, floor frame.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/pose.h"
#include "io/floor_map.h"

namespace ts {
namespace testing {

// Smallest distance (m) from p to an occupied cell square of `map` within
// `reach` metres (reach when there is none).
inline double occupied_clearance(const FloorMap& map, const Eigen::Vector2d& p,
                                 double reach) {
  const Grid2D<std::int8_t>& c = map.cells;
  const double h = 0.5 * c.resolution();
  const Eigen::Vector2i q = c.world_to_cell(p);
  const int n = static_cast<int>(std::ceil(reach / c.resolution())) + 1;
  double best = reach;
  for (int j = q.y() - n; j <= q.y() + n; ++j)
    for (int i = q.x() - n; i <= q.x() + n; ++i) {
      if (!c.inside(i, j) || c.at(i, j) != kCellOccupied) continue;
      const Eigen::Vector2d d =
          ((c.cell_center(i, j) - p).cwiseAbs().array() - h).max(0.0);
      best = std::min(best, d.norm());
    }
  return best;
}

struct PathClearance {
  double metres = 0.0;    // the smallest clearance (<= reach)
  std::size_t pose = 0;   // the pose whose segment attains it
};

// The smallest occupied_clearance along `path`: at every pose and every
// 1 cm between consecutive poses.
inline PathClearance path_clearance(const FloorMap& map,
                                    const std::vector<StampedPose>& path,
                                    double reach = 1.0) {
  PathClearance worst{reach, 0};
  for (std::size_t k = 0; k < path.size(); ++k) {
    const Eigen::Vector2d a = path[k].pose.translation.head<2>();
    const Eigen::Vector2d b =
        path[k + 1 < path.size() ? k + 1 : k].pose.translation.head<2>();
    const int n =
        std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.01)));
    for (int i = 0; i < n; ++i) {
      const double d =
          occupied_clearance(map, a + (b - a) * (double(i) / n), reach);
      if (d < worst.metres) worst = {d, k};
    }
  }
  return worst;
}

}  // namespace testing
}  // namespace ts
