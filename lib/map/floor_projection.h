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

// The map-project tool in one call: reads the octree at `input` (.ot/.bt),
// projects it, writes `output` (a .yaml; the .pgm is written beside it, both
// atomically) with `provenance` as its provenance comment, and returns the
// JSON summary of the written map (floor_map_info of io/artifact_info.h).
// Throws ts::Error on unreadable input, an output that would overwrite the
// input, or an output name not ending in .yaml/.yml.
std::string project_floor_file(const std::string& input,
                               const std::string& output,
                               const ProjectionOptions& options,
                               const std::string& provenance);

}  // namespace ts
