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
// Normal axis (our definition). Each ground-truth voxel carries the unit
// axis n of the surface through it: the principal eigenvector of the
// area-weighted scatter sum_i a_i n_i n_i^T of the unit normals n_i of the
// triangles owning its mesh samples (a_i the samples' areas). It is the
// area-weighted mean normal direction, blind to the normals' signs, so the
// two faces of a thin object sharing a voxel agree instead of cancelling.
// Sign: its largest-magnitude component is made positive (ties: x before
// y before z). Its lattice step d is the one of the 13 lattice directions
// up to sign (3 faces, 6 edges, 4 corners of the 26-neighbourhood) at the
// smallest angle to the line of n: largest |n . d| / |d|, ties to the first
// in that order (faces, then edges, then corners). A wall along a lattice
// plane has d = its axis; a wall at 45 degrees in x-y the diagonal.
//
// Observed (two rates, both always computed, surface_coverage):
//  - strict: the voxel itself is an occupied leaf of the map (log-odds
//    above the tree's occupancy threshold). The headline rate: metrics.json
//    "coverage", timeline.csv "coverage".
//  - normal tolerance: the voxel v, or v + d, or v - d is an occupied leaf.
//    One voxel of slack along the surface normal only, for the hits a
//    surface on a voxel boundary (scene-gen walls sit on the centimetre
//    lattice) or the sensor noise puts into the voxel in front of or
//    behind it; a hit beside the voxel along the surface (another voxel of
//    the same surface, or beyond its edge) never counts. metrics.json
//    "coverage_normal_tolerance".
// There is no 3D (Chebyshev) dilation: it counts a voxel observed when
// the scan of a neighbouring patch of the surface reached one voxel beside
// it, which overstates coverage along every observed boundary.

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
  std::vector<Eigen::Vector3i> voxels;  // sorted (i, j, k) lattice indices
  // Per voxel (same order): the unit normal axis n (floor frame) and its
  // lattice step d (components in {-1, 0, 1}, not all 0); rules above.
  std::vector<Eigen::Vector3f> normals;
  std::vector<Eigen::Vector3i> normal_steps;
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

struct CoverageRates {
  CoverageCount strict;  // the voxel itself occupied (the headline rate)
  CoverageCount normal;  // it or a neighbour along its normal step occupied
  // The voxels neither rate counts, split by what the map says of the voxel
  // itself: free (a ray passed through it: the lattice, the sensor noise or
  // a later grazing ray cleared it) or unknown (no ray reached it: a view
  // the run never took). missed_free + missed_unknown = normal.total -
  // normal.observed.
  std::size_t missed_free = 0;
  std::size_t missed_unknown = 0;
};

// What the map says of one ground-truth voxel, in the order of the rules
// above: strict (occupied itself), normal only (a neighbour along its
// normal step occupied), missed free (a leaf that is not occupied, nor
// either normal neighbour), missed unknown (no leaf, neither neighbour).
enum class VoxelState : unsigned char {
  kStrict,
  kNormalOnly,
  kMissedFree,
  kMissedUnknown
};

// The state of every voxel of `truth` (same order) in `map`. Throws as
// surface_coverage does.
std::vector<VoxelState> coverage_states(const octomap::OcTree& map,
                                        const GroundTruthSurface& truth);

// The rates of a state vector (coverage_states).
CoverageRates count_coverage(const std::vector<VoxelState>& states);

// Both coverage counts of `map` against `truth` (rules above; one pass, the
// same answer on any number of threads). normal.observed >= strict.observed,
// equal totals. Throws ts::Error("", ...) when the map's resolution differs
// from the ground truth's by more than 1e-9 m or `truth` lacks its normals.
CoverageRates surface_coverage(const octomap::OcTree& map,
                               const GroundTruthSurface& truth);

// The lattice step of a unit axis (rule above): one of the 13 directions
// (1,0,0), (0,1,0), (0,0,1), (1,1,0), (1,-1,0), (1,0,1), (1,0,-1), (0,1,1),
// (0,1,-1), (1,1,1), (1,1,-1), (1,-1,1), (1,-1,-1).
Eigen::Vector3i normal_lattice_step(const Eigen::Vector3d& axis);

}  // namespace ts
