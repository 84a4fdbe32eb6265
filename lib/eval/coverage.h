#pragma once
// Coverage rate (§7.1): the fraction of the scene's ground-truth surface
// voxels below the robot height that the reconstructed occupancy map has
// observed as occupied. explore evaluates it every time step (the ground
// truth is computed once per scene), eval once for the final map.
//
// Ground-truth surface voxels (our definition). The voxel lattice is
// OctoMap's: voxel (i, j, k) covers [i r, (i+1) r) x [j r, (j+1) r) x
// [k r, (k+1) r) in the floor frame (r = the map resolution; OctoMap key =
// index + 32768). A voxel is a ground-truth surface voxel when
//  1. it holds a sample of the scene mesh (surface_samples.h at r / 3
//     spacing): the mesh passes through it;
//  2. its centre height lies in the band (epsilon, robot_height] of the
//     floor maps (map-project, scene-gen), so the floor itself (z = 0) and
//     everything above the robot are not counted, as in §7.1's "below robot
//     height";
//  3. it is 6-adjacent to a free voxel reachable from the robot's start: the
//     voxels of the band without mesh samples, flood-filled (6-connected,
//     inside the mesh's bounding box plus one voxel) from the start position.
//     This drops surfaces no sensor in the building can see: the outer faces
//     of outer walls, the insides of walls, the floor under a wardrobe.
// Observed: a ground-truth voxel counts as observed when an occupied leaf of
// the map (log-odds above the tree's occupancy threshold) lies within
// `tolerance` voxels of it (Chebyshev distance; default 1). One voxel of
// slack absorbs the lattice ambiguity of faces lying on voxel boundaries
// (scene-gen walls sit on the centimetre lattice) and the sensor noise,
// which put a surface's hits into either of two neighbouring voxels.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "core/mesh.h"

namespace octomap {
class OcTree;
}

namespace ts {

struct SurfaceVoxelOptions {
  double resolution = 0.05;   // voxel edge r, metres (the map's)
  double epsilon = 0.05;      // band bottom above the floor, metres
  double robot_height = 1.5;  // band top, metres
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  // flood seed (x, y), m

  // Throws ts::Error("", ...) unless 0 < resolution, 0 <= epsilon <
  // robot_height (finite) and the band holds at least one voxel centre.
  void validate() const;
};

struct GroundTruthSurface {
  double resolution = 0.05;
  std::vector<Eigen::Vector3i> voxels;     // sorted (i, j, k) lattice indices
  std::size_t surface_voxels_in_band = 0;  // before the free-space rule 3
  std::size_t free_voxels_reached = 0;     // size of the flood fill
};

// The ground-truth surface voxels of `mesh` (floor frame, metres). Throws
// ts::Error("", ...) on invalid options, an empty mesh, or a start outside
// the mesh's bounding box or with no free voxel in its column of the band.
GroundTruthSurface ground_truth_surface(const TriangleMesh& mesh,
                                        const SurfaceVoxelOptions& options);

struct CoverageCount {
  std::size_t observed = 0;
  std::size_t total = 0;
  double rate() const { return total ? double(observed) / total : 0.0; }
};

// The ground-truth voxels observed occupied in `map` (rules above). Throws
// ts::Error("", ...) when the map's resolution differs from the ground
// truth's by more than 1e-9 m or tolerance is negative.
CoverageCount surface_coverage(const octomap::OcTree& map,
                               const GroundTruthSurface& truth,
                               int tolerance = 1);

}  // namespace ts
