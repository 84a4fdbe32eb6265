#pragma once
// Projecting an OctoMap onto the floor (the map-project tool, design.md §5).
//
// A cell of the 2D map is occupied if any occupied voxel overlaps the height
// band (floor_z + epsilon, floor_z + robot_height]; free if the column has an
// observed free voxel in that band and no occupied one; unknown otherwise.
// Voxels above the robot height are ignored (they do not affect the robot).
//
// Exact rules (all in the floor frame, metres):
//  - a leaf (of any size: pruned leaves cover 2^k voxels) takes part when its
//    z extent overlaps the band with positive length, i.e. z_top > floor_z +
//    epsilon and z_bottom < floor_z + robot_height; a leaf that only touches a
//    band edge does not count;
//  - a leaf marks every 2D cell whose centre lies inside its xy footprint
//    [x_min, x_max) x [y_min, y_max); a leaf smaller than a cell that holds no
//    cell centre marks the one cell containing its own centre, so that thin
//    walls survive a coarse 2D resolution;
//  - occupied (OcTree::isNodeOccupied, the tree's occupancy threshold) wins
//    over free; cells no leaf marks stay unknown.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "io/floor_map.h"
#include "map/floor_estimate.h"

namespace octomap {
class OcTree;
}

namespace ts {

struct ProjectionOptions {
  double floor_z = 0.0;   // metres, height of the floor (floor frame)
  double epsilon = 0.05;  // metres above the floor that still count as floor
  double robot_height = 1.5;  // metres above floor_z, top of the band
  double resolution = 0.05;   // metres per 2D cell
  // Optional bounds [min_x, min_y, max_x, max_y] in metres; default: the
  // octree's known bounding box. The grid origin is snapped to a multiple of
  // the resolution so that maps of successive time steps share one lattice.
  std::optional<Eigen::Vector4d> bounds;
  double margin = 0.0;  // metres added around the default bounds

  // --floor auto (project_floor_file only): floor_z is replaced by the
  // estimated floor's (floor_estimate.h), and, unless epsilon_given,
  // epsilon by max(epsilon, the floor's spread + one voxel).
  bool floor_auto = false;
  bool epsilon_given = false;
  FloorEstimateOptions floor_estimate;
  // A given floor (not auto) is suspicious when more than
  // low_warning_fraction of the occupied cells hold obstacles no higher than
  // low_height above it: the floor itself, or a floor set too low, then
  // shows as obstacles everywhere.
  double low_height = 0.15;           // metres above floor_z
  double low_warning_fraction = 0.3;  // of the occupied cells

  // Throws ts::Error("", ...) unless resolution > 0, epsilon >= 0, margin >=
  // 0, robot_height > epsilon, every value is finite and the
  // bounds (if given) have min < max on both axes.
  void validate() const;
};

// The grid map-project would use for `tree`: the bounds (given, or the
// tree's metric bounding box in xy grown by the margin), with the lower-left
// corner snapped DOWN and the upper-right corner snapped UP to multiples of
// the resolution. Throws ts::Error(source, ...) when the tree is empty and no
// bounds are given, or the grid would exceed 10^8 cells.
GridGeometry projection_grid(const octomap::OcTree& tree,
                             const ProjectionOptions& options,
                             const std::string& source = "");

// Projects `tree` (floor frame) onto projection_grid(tree, options). The map
// has the default trinary thresholds and no provenance. Throws ts::Error as
// projection_grid does, and on invalid options.
FloorMap project_floor(const octomap::OcTree& tree,
                       const ProjectionOptions& options);

// Share of the occupied cells of `map` (projected from `tree` with
// `options`) whose highest occupied voxel in the band ends no higher than
// options.low_height above options.floor_z; 0 when no cell is occupied.
double low_occupied_fraction(const octomap::OcTree& tree,
                             const ProjectionOptions& options,
                             const FloorMap& map);

// The map-project tool in one call: reads the octree at `input` (.ot/.bt),
// projects it, writes `output` (a .yaml; the .pgm is written beside it, both
// atomically) with `provenance` as its provenance comment, and returns the
// JSON summary of the written map (floor_map_info of info/artifact_info.h)
// with a "floor" object added: how the floor was chosen ("given" or
// "auto"), floor_z and epsilon used, low_occupied_fraction, and for auto
// the estimate (tilt_deg, normal, plane_z, spread, residual_rms, inliers,
// points, planes). With a given floor, a low_occupied_fraction above
// options.low_warning_fraction is logged as a warning. Throws ts::Error
// also when --floor auto finds no floor.
// Throws ts::Error on unreadable input, an output that would overwrite the
// input, or an output name not ending in .yaml/.yml.
std::string project_floor_file(const std::string& input,
                               const std::string& output,
                               const ProjectionOptions& options,
                               const std::string& provenance);

}  // namespace ts
