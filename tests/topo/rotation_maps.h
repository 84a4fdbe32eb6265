#pragma once
// Generated floor maps for the rotation-equivariance tests of field-build
// and topology (issue 12): five interiors given as polygons in a room frame
// (a 6 x 4 m room, a 10 x 2 m corridor, an L-shaped room, a T-junction of
// corridors, two rooms joined by a door), rotated about the origin and
// rasterised at cell centres onto a lattice shifted by a sub-cell offset:
// free inside, occupied within the wall thickness of the outline, unknown
// beyond (a map_server map as map-project would write it).

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "field/synthetic_floor.h"
#include "io/floor_map.h"
#include "topo/room_maps.h"

namespace ts::testing {

struct PolygonScene {
  std::string name;
  std::vector<Eigen::Vector2d> outline;  // room frame, counter-clockwise, m
  double wall = 0.1;                     // wall thickness, metres
};

// The five scenes (interior outlines, metres).
inline std::vector<PolygonScene> rotation_scenes() {
  std::vector<PolygonScene> s;
  s.push_back({"room 6x4", {{-3, -2}, {3, -2}, {3, 2}, {-3, 2}}});
  s.push_back({"corridor 10x2", {{-5, -1}, {5, -1}, {5, 1}, {-5, 1}}});
  // L: a 5 x 5 square minus its upper-right 3 x 3 quarter (arms 2 m wide).
  s.push_back({"L-shape",
               {{-2.5, -2.5}, {2.5, -2.5}, {2.5, -0.5}, {-0.5, -0.5},
                {-0.5, 2.5}, {-2.5, 2.5}}});
  // T: a 9 x 1.6 m corridor with a 1.6 m wide branch 3.5 m long from its
  // middle.
  s.push_back({"T-junction",
               {{-4.5, -0.8}, {4.5, -0.8}, {4.5, 0.8}, {0.8, 0.8}, {0.8, 4.3},
                {-0.8, 4.3}, {-0.8, 0.8}, {-4.5, 0.8}}});
  // Two 4 x 3 m rooms side by side, their shared 0.1 m wall pierced by a
  // 0.9 m door in its middle.
  s.push_back({"two rooms + door",
               {{-4.05, -1.5}, {-0.05, -1.5}, {-0.05, -0.45}, {0.05, -0.45},
                {0.05, -1.5}, {4.05, -1.5}, {4.05, 1.5}, {0.05, 1.5},
                {0.05, 0.45}, {-0.05, 0.45}, {-0.05, 1.5}, {-4.05, 1.5}}});
  return s;
}

inline Eigen::Vector2d rotate_deg(const Eigen::Vector2d& q, double deg) {
  const double t = deg * M_PI / 180.0;
  return {std::cos(t) * q.x() - std::sin(t) * q.y(),
          std::sin(t) * q.x() + std::cos(t) * q.y()};
}

// `scene` turned by `rotation_deg` about the origin on a lattice of
// `resolution` whose origin is shifted by `offset` cells from a multiple
// of the resolution; walls `wall` metres thick.
inline FloorMap polygon_scene_map(const PolygonScene& scene,
                                  double rotation_deg,
                                  const Eigen::Vector2d& offset,
                                  double resolution = 0.05) {
  const double wall = scene.wall;
  double reach = 0.0;
  for (const Eigen::Vector2d& q : scene.outline)
    reach = std::max(reach, q.norm());
  GridGeometry g = centred_grid(reach + wall + 0.3, resolution);
  g.origin += offset * resolution;
  const std::vector<Eigen::Vector2d>& poly = scene.outline;
  return rasterise(g, [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d q = rotate_deg(p, -rotation_deg);
    if (inside_polygon(poly, q)) return kCellFree;
    if (polygon_distance(poly, q) < wall) return kCellOccupied;
    return kCellUnknown;
  });
}

}  // namespace ts::testing
