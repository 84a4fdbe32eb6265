#pragma once
// Projecting an OctoMap onto the floor (the map-project tool, DESIGN.md §5).
//
// A cell of the 2D map is occupied if any occupied voxel overlaps the height
// band (floor_z + epsilon, robot_height]; free if the column has an observed
// free voxel in that band and no occupied one; unknown otherwise. Voxels
// above the robot height are ignored (they do not affect the robot).

#include <Eigen/Core>
#include <optional>
#include <string>

#include "io/floor_map.h"

namespace octomap {
class OcTree;
}

namespace ts {

struct ProjectionOptions {
  double floor_z = 0.0;        // metres, height of the floor (floor frame)
  double epsilon = 0.05;       // metres above the floor that still count as floor
  double robot_height = 1.5;   // metres, top of the band
  double resolution = 0.05;    // metres per 2D cell
  // Optional bounds [min_x, min_y, max_x, max_y] in metres; default: the
  // octree's known bounding box. The grid origin is snapped to a multiple of
  // the resolution so that maps of successive time steps share one lattice.
  std::optional<Eigen::Vector4d> bounds;
  double margin = 0.0;         // metres added around the default bounds

  void validate() const;       // throws ts::Error on nonsense
};

FloorMap project_floor(const octomap::OcTree& tree,
                       const ProjectionOptions& options);

}  // namespace ts
