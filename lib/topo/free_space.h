#pragma once
// The floor map as the topology stages see it (topo-extract, topo-simplify):
// which points are free, occupied or unknown, the distance to the nearest
// obstacle (the local feature size lfs of §4.3), shortest paths through the
// known free space (the repair of §6) and the medial axis of the free space
// (the reference of the topology-conformity metric, Fig. 7(d)).
// Positions in metres, floor frame; the map's own grid (not the field's).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/cell_class.h"
#include "core/grid2d.h"
#include "core/topology.h"
#include "io/floor_map.h"

namespace ts {

class FreeSpace {
 public:
  // No map: every point is free, nothing is occupied (analytic fields).
  FreeSpace() = default;
  // Classes the cells of `map` with its own thresholds by
  // classify_occupancy (core/cell_class.h), as field-build does.
  explicit FreeSpace(const FloorMap& map);

  bool has_map() const { return has_map_; }
  // The class of the map cell containing p; points outside the map are
  // unknown (never observed). Without a map: free.
  SpaceClass classify(const Eigen::Vector2d& p) const {
    if (!has_map_) return SpaceClass::kFree;
    const Eigen::Vector2i c = classes_.world_to_cell(p);
    if (!classes_.inside(c.x(), c.y())) return SpaceClass::kUnknown;
    return static_cast<SpaceClass>(classes_.at(c.x(), c.y()));
  }
  // Per map cell, a SpaceClass value (empty grid without a map).
  const Grid2D<std::uint8_t>& classes() const { return classes_; }
  std::size_t occupied_cells() const { return occupied_; }

 private:
  bool has_map_ = false;
  Grid2D<std::uint8_t> classes_;
  std::size_t occupied_ = 0;
};

// Per map cell, the Euclidean distance in CELLS from its centre to the
// centre of the nearest occupied cell (exact: OpenCV's precise distance
// transform); 0 on occupied cells, +infinity everywhere when the map has no
// occupied cell. Empty without a map.
Grid2D<float> obstacle_distance(const FreeSpace& space);

// Local feature size at p (metres): the distance from p to the centre of
// the nearest occupied cell (exact; a search in square rings around p).
// Unknown cells do not count as boundary, on purpose: they are the
// frontier the robot is to explore, not walls, and the same distance
// (obstacle_distance) is the robot's clearance in route planning; a node
// next to the frontier is thus judged by the walls seen so far (eq. 6 may
// cancel a pair there that more scanning would show to be significant:
// the next key frame detects it again).
// -1 without a map, without occupied cells, or for p outside the map.
double local_feature_size(const FreeSpace& space, const Eigen::Vector2d& p);
// The same value, searched within the bound that the distance transform
// `distance` of obstacle_distance(space) gives (faster far from obstacles
// when the transform is at hand anyway).
double local_feature_size(const FreeSpace& space, const Grid2D<float>& distance,
                          const Eigen::Vector2d& p);

// Multi-source shortest paths through the known free cells (8-connected;
// a diagonal step only when both cells it cuts past are free too, so paths
// never squeeze between two obstacles touching at a corner), with the 5-7
// chamfer metric: a side step costs res, a diagonal one 1.4 res (0.1% short
// of sqrt 2 res), which lets an exact bucket queue (Dial's algorithm) run in
// time linear in the cells. Sources are points in metres; a source whose
// cell is not free is ignored; its distance starts at its offset from its
// cell centre (rounded to res / 5). Per map cell: the path length in metres
// to the nearest source, that source's index (-1 where no source is
// reachable) and the previous cell on the path (-1 at a source's cell).
// Ties go to the lower source index, so the result is deterministic.
struct GeodesicVoronoi {
  GridGeometry grid;
  std::vector<double> distance;  // metres; +infinity where unreached
  std::vector<int> source;       // index into the sources, or -1
  std::vector<int> parent;       // cell index, or -1
};
GeodesicVoronoi geodesic_voronoi(const FreeSpace& space,
                                 const std::vector<Eigen::Vector2d>& sources);

// The cell centres from `cell` back to its source's cell (cell first),
// following GeodesicVoronoi::parent.
std::vector<Eigen::Vector2d> path_to_source(const GeodesicVoronoi& voronoi,
                                            int cell);

// For every pair of sources whose geodesic Voronoi regions touch, the
// shortest free path between them through their common border: length
// (metres) and the polyline source a -> source b (a < b), sorted by length
// (then a, b). These pairs contain the geodesic minimum spanning forest of
// the sources, as the Delaunay graph contains the Euclidean one.
struct SourcePair {
  int a = -1, b = -1;
  double length = 0.0;
  std::vector<Eigen::Vector2d> polyline;
};
std::vector<SourcePair> adjacent_source_pairs(
    const GeodesicVoronoi& voronoi, const FreeSpace& space,
    const std::vector<Eigen::Vector2d>& sources);

// The medial axis of the known free space: the one-cell-wide skeleton of
// the free cells (Zhang-Suen thinning, OpenCV ximgproc), each skeleton cell
// with its radius = distance to the nearest occupied cell centre (metres;
// +infinity written as -1 when the map has no occupied cell). Row-major
// order from the lowest row. Empty without a map.
std::vector<MedialAxisPoint> medial_axis(const FreeSpace& space,
                                         const Grid2D<float>& distance);

}  // namespace ts
