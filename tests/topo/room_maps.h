#pragma once
// Generated floor maps of single empty rooms for the topology tests: a
// rectangle or an L-shape (the rectangle minus its upper-right quarter),
// rotated about the map centre, with walls of a given thickness (occupied)
// around the free interior and unknown space outside. Optionally only the part
// x_room < cut of the room was "scanned": beyond it everything is unknown (a
// partial scan with one side open).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "field/synthetic_floor.h"
#include "io/floor_map.h"

namespace ts::testing {

enum class RoomShape { kRectangle, kLShape };

struct RoomSpec {
  RoomShape shape = RoomShape::kRectangle;
  double width = 4.0;         // interior, metres (room frame x)
  double height = 3.0;        // interior, metres (room frame y)
  double rotation_deg = 0.0;  // counter-clockwise, about the map centre
  double resolution = 0.05;   // metres per cell
  int wall_cells = 2;         // wall thickness
  // Room-frame x beyond which nothing was observed (unknown); +inf: none.
  double scanned_up_to = std::numeric_limits<double>::infinity();
};

// The interior outline in the room frame (counter-clockwise), centred on 0.
inline std::vector<Eigen::Vector2d> room_outline(const RoomSpec& r) {
  const double a = r.width / 2, b = r.height / 2;
  if (r.shape == RoomShape::kRectangle)
    return {{-a, -b}, {a, -b}, {a, b}, {-a, b}};
  return {{-a, -b}, {a, -b}, {a, 0}, {0, 0}, {0, b}, {-a, b}};
}

// Room frame -> map frame.
inline Eigen::Vector2d room_to_map(const RoomSpec& r,
                                   const Eigen::Vector2d& q) {
  const double t = r.rotation_deg * M_PI / 180.0;
  return {std::cos(t) * q.x() - std::sin(t) * q.y(),
          std::sin(t) * q.x() + std::cos(t) * q.y()};
}
inline Eigen::Vector2d map_to_room(const RoomSpec& r,
                                   const Eigen::Vector2d& p) {
  const double t = -r.rotation_deg * M_PI / 180.0;
  return {std::cos(t) * p.x() - std::sin(t) * p.y(),
          std::sin(t) * p.x() + std::cos(t) * p.y()};
}

inline bool inside_polygon(const std::vector<Eigen::Vector2d>& poly,
                           const Eigen::Vector2d& q) {
  bool in = false;
  for (std::size_t k = 0, l = poly.size() - 1; k < poly.size(); l = k++) {
    const Eigen::Vector2d &p0 = poly[l], &p1 = poly[k];
    if ((p0.y() > q.y()) != (p1.y() > q.y()) &&
        q.x() <
            p0.x() + (q.y() - p0.y()) * (p1.x() - p0.x()) / (p1.y() - p0.y()))
      in = !in;
  }
  return in;
}

inline double segment_distance(const Eigen::Vector2d& p,
                               const Eigen::Vector2d& a,
                               const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

inline double polygon_distance(const std::vector<Eigen::Vector2d>& poly,
                               const Eigen::Vector2d& q) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0, l = poly.size() - 1; k < poly.size(); l = k++)
    d = std::min(d, segment_distance(q, poly[l], poly[k]));
  return d;
}

// The map (rasterised by field/synthetic_floor.h): a square grid centred on
// the origin holding the room and its walls with a margin of 0.5 m.
inline FloorMap room_map(const RoomSpec& r) {
  const std::vector<Eigen::Vector2d> poly = room_outline(r);
  const double wall = r.wall_cells * r.resolution;
  const double half = std::hypot(r.width, r.height) / 2 + wall + 0.5;
  return rasterise(centred_grid(half, r.resolution),
                   [&](const Eigen::Vector2d& p) {
                     const Eigen::Vector2d q = map_to_room(r, p);
                     if (q.x() >= r.scanned_up_to) return kCellUnknown;
                     if (inside_polygon(poly, q)) return kCellFree;
                     if (polygon_distance(poly, q) < wall) return kCellOccupied;
                     return kCellUnknown;
                   });
}

}  // namespace ts::testing
