#pragma once
// Floor maps rasterised from simple geometry for the key-frame tests and
// benchmarks: every cell takes the value of its centre (free 0, occupied
// 100, unknown -1), as a map-project output would look for that scene.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <functional>

#include "io/floor_map.h"

namespace ts::testing {

// The map on `grid` whose cell (i, j) is value(centre of (i, j)).
inline FloorMap rasterise(
    const GridGeometry& grid,
    const std::function<std::int8_t(const Eigen::Vector2d&)>& value) {
  FloorMap map = make_floor_map(grid, kCellUnknown);
  for (int j = 0; j < grid.height; ++j)
    for (int i = 0; i < grid.width; ++i)
      map.cells.at(i, j) = value(grid.cell_center(i, j));
  return map;
}

// A square grid of `half` metres either side of the origin (a whole number
// of cells at `resolution`), origin on the lattice.
inline GridGeometry centred_grid(double half, double resolution) {
  const int n = static_cast<int>(std::ceil(half / resolution - 1e-9));
  GridGeometry g;
  g.width = g.height = 2 * n;
  g.resolution = resolution;
  g.origin = Eigen::Vector2d(-n * resolution, -n * resolution);
  return g;
}

// Coordinates of p in a frame rotated by `angle` (radians) about `centre`.
inline Eigen::Vector2d to_rotated(
    const Eigen::Vector2d& p, double angle,
    const Eigen::Vector2d& centre = Eigen::Vector2d::Zero()) {
  const Eigen::Vector2d d = p - centre;
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

// A rectangular room of inner size `width` x `height` metres centred at the
// origin and rotated by `angle`: free inside, walls `wall` metres thick
// occupied, unknown outside.
inline FloorMap room_map(double width, double height, double angle, double wall,
                         double resolution) {
  const double half = 0.5 * std::hypot(width, height) + wall + 0.3;
  return rasterise(centred_grid(half, resolution),
                   [&](const Eigen::Vector2d& p) {
                     const Eigen::Vector2d u = to_rotated(p, angle);
                     const double ax = std::abs(u.x()), ay = std::abs(u.y());
                     if (ax < 0.5 * width && ay < 0.5 * height)
                       return kCellFree;
                     if (ax < 0.5 * width + wall && ay < 0.5 * height + wall)
                       return kCellOccupied;
                     return kCellUnknown;
                   });
}

// One straight wall through the origin at `angle`, `wall` metres thick,
// free on both sides, across a square map of `half` metres either side.
inline FloorMap wall_map(double angle, double wall, double half,
                         double resolution) {
  return rasterise(
      centred_grid(half, resolution), [&](const Eigen::Vector2d& p) {
        return std::abs(to_rotated(p, angle).y()) < 0.5 * wall ? kCellOccupied
                                                               : kCellFree;
      });
}

// Two walls meeting at 90 degrees at the origin: in the frame rotated by
// `angle`, the quadrant u > 0, v > 0 is free, the bands -wall < u < 0 and
// -wall < v < 0 bounding it are occupied, the rest is unknown.
inline FloorMap corner_map(double angle, double wall, double half,
                           double resolution) {
  return rasterise(centred_grid(half, resolution),
                   [&](const Eigen::Vector2d& p) {
                     const Eigen::Vector2d u = to_rotated(p, angle);
                     if (u.x() > 0 && u.y() > 0) return kCellFree;
                     if (u.x() > -wall && u.y() > -wall) return kCellOccupied;
                     return kCellUnknown;
                   });
}

// A round room of inner radius `radius` at the origin: free inside, a ring
// wall `wall` thick occupied, unknown outside.
inline FloorMap round_room_map(double radius, double wall, double resolution) {
  return rasterise(centred_grid(radius + wall + 0.3, resolution),
                   [&](const Eigen::Vector2d& p) {
                     const double r = p.norm();
                     if (r < radius) return kCellFree;
                     if (r < radius + wall) return kCellOccupied;
                     return kCellUnknown;
                   });
}

// An office floor of nx x ny rooms, each room_w x room_h metres inside,
// 0.1 m walls with a 0.9 m door in the middle of each inner wall, a
// 1.2 x 0.6 m table (occupied) in each room; outside the building unknown.
// Lower-left inner corner of the building at the origin.
inline FloorMap office_floor(int nx, int ny, double room_w, double room_h,
                             double resolution) {
  constexpr double kWall = 0.1, kDoor = 0.9;
  const double pitch_x = room_w + kWall, pitch_y = room_h + kWall;
  const double size_x = nx * pitch_x + kWall, size_y = ny * pitch_y + kWall;
  GridGeometry g;
  g.resolution = resolution;
  const int pad = static_cast<int>(std::ceil(0.3 / resolution));
  g.origin = Eigen::Vector2d(-(pad * resolution), -(pad * resolution));
  g.width = static_cast<int>(std::ceil(size_x / resolution)) + 2 * pad;
  g.height = static_cast<int>(std::ceil(size_y / resolution)) + 2 * pad;
  return rasterise(g, [&](const Eigen::Vector2d& p) {
    if (p.x() < 0 || p.y() < 0 || p.x() >= size_x || p.y() >= size_y)
      return kCellUnknown;
    const double fx = std::fmod(p.x(), pitch_x), fy = std::fmod(p.y(), pitch_y);
    const int rx = static_cast<int>(p.x() / pitch_x);
    const int ry = static_cast<int>(p.y() / pitch_y);
    const bool wall_x = fx < kWall;  // a wall running along y
    const bool wall_y = fy < kWall;  // a wall running along x
    if (wall_x || wall_y) {
      // Doors in the inner walls, centred on the room side.
      const bool inner_x = wall_x && rx > 0 && rx < nx;
      const bool inner_y = wall_y && ry > 0 && ry < ny;
      if (inner_x && !wall_y && std::abs(fy - 0.5 * pitch_y) < 0.5 * kDoor)
        return kCellFree;
      if (inner_y && !wall_x && std::abs(fx - 0.5 * pitch_x) < 0.5 * kDoor)
        return kCellFree;
      return kCellOccupied;
    }
    // A table in the room, off-centre.
    const double tx = fx - 0.35 * pitch_x, ty = fy - 0.6 * pitch_y;
    if (std::abs(tx) < 0.6 && std::abs(ty) < 0.3) return kCellOccupied;
    return kCellFree;
  });
}

}  // namespace ts::testing
