#pragma once
// The floor of a bare mesh (a scene given as .obj/.ply/.stl without
// scene.json): its height, its ground-truth floor map and a start pose for
// the robot, so that `explore --scene mesh.ply` runs without --start.
// Metres; the mesh's own frame, z up.
//
// The rule:
//  1. Floor. The mesh's triangles are sampled every resolution / 2 (a
//     barycentric lattice per triangle); one sample per voxel of the
//     resolution (the first in triangle order) is kept, at its exact
//     height, and the floor plane is fitted to them by estimate_floor
//     (map/floor_estimate.h: RANSAC on the lowest large horizontal
//     surface). floor_z = the median height of the samples within 2 cm
//     of that plane (rugs and the fit's tolerance do not move it). A
//     floor tilted more than max_tilt_deg is refused.
//  2. Map. The grid is scene_grid of the mesh's xy bounding box (rounded
//     to 10 micrometres against float noise; 0.25 m
//     margin, cells of `resolution` snapped to its multiples, as scene-gen
//     and map-project). Per cell centre a vertical ray is cast down from
//     above the mesh through every surface (Embree, both faces count) to
//     floor_z - epsilon. The cell is occupied when a surface crosses the
//     band (floor_z + epsilon, floor_z + robot_height] there, or when the
//     band's middle lies inside a solid (a wall or cupboard taller than
//     the robot, whose vertical sides no vertical ray meets): one of six
//     axis rays from there first meets a face whose counter-clockwise
//     normal points along the ray (it leaves the solid). Faces must be
//     wound counter-clockwise seen from outside, as scene-gen writes
//     them; six rays, because two solids touching along a face hide which
//     of the two faces a ray meets first. Otherwise free
//     when a surface lies within epsilon of floor_z (the floor), else
//     unknown (outside the building). On scene-gen's closed meshes this is
//     the band rule of their ground-truth maps (docs/formats.md "Scenes").
//  3. Start. largest_free_start (sim/scene_build.h) on the free cells:
//     the centre of the most open cell of the largest free component,
//     facing its longest free axis run; its clearance must be at least
//     robot_radius plus one cell.

#include <string>

#include "core/mesh.h"
#include "core/pose.h"
#include "io/floor_map.h"

namespace ts {

struct MeshFloorOptions {
  double resolution = 0.05;    // m, cell size of the map (and the samples)
  double robot_height = 1.5;   // m above the floor, top of the band
  double epsilon = 0.05;       // m above the floor, bottom of the band
  double robot_radius = 0.28;  // m, the start needs this plus one cell
  double max_tilt_deg = 2.0;   // a floor tilted more is an error

  // Throws ts::Error("--<option>", ...) unless 0.01 <= resolution <= 0.5,
  // 0 < epsilon < robot_height <= 10, 0 < robot_radius <= 2 and
  // 0 <= max_tilt_deg <= 45.
  void validate() const;
};

struct MeshFloor {
  double floor_z = 0.0;   // m, mesh frame
  double tilt_deg = 0.0;  // the fitted plane's tilt
  std::size_t floor_inliers = 0;
  FloorMap map;           // ground truth in the band above floor_z
  Pose2D start;           // m, m, rad
  double start_clearance = 0.0;  // m, to the nearest non-free cell square
};

// Rules 1-3 on `mesh`. Throws ts::Error(source, ...) when the mesh has no
// triangles, no floor is found, the floor is tilted too much, no cell is
// free, or no start has the clearance.
MeshFloor mesh_floor(const TriangleMesh& mesh, const MeshFloorOptions& options,
                     const std::string& source);

}  // namespace ts
