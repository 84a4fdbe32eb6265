#pragma once
// Which ground-truth surface voxels (coverage.h) the robot's camera can see
// at all: the denominator of an extra coverage figure, `coverage_observable`
// in metrics.json, printed beside the strict rate (which stays the headline
// and counts every ground-truth voxel). Rule 3 of coverage.h drops only the
// surfaces no free voxel touches; this drops those no camera pose of the
// robot can see: the underside of a table top lower than the lowest camera,
// the gap behind a television standing against a wall, the inside of a
// shelf seen only edge-on. A strict rate over all voxels then mixes what the
// explorer missed with what nobody could have seen; this figure separates
// them. Frames: floor frame, metres, radians.
//
// The rule, exactly:
//  1. Base positions: the cells of the ground-truth floor map the robot
//     disc can stand on (free, no occupied cell within base_radius: the
//     ContactTest of plan/route_plan.h), connected to the start cell
//     (ReachableSpace), taken on the world lattice of `base_spacing` (the
//     cells whose world indices are multiples of it).
//  2. Camera centres over each base position b:
//     - eye-in-hand: for each of `heights` heights evenly over the arm
//       workspace's [min_height, max_height] (both ends), the point above b
//       and the points at the workspace's max_radius from it in
//       `directions` directions (the arm can reach there in some heading),
//       the latter only when the segment from the point above b to them
//       hits no surface (the arm does not reach through a wall);
//     - fixed camera: the mount's height above b only (its horizontal
//       offset is neglected, as info-gain does).
//  3. A voxel is observable from a centre c when its centre p, or one of
//     the 8 points halfway from p to its corners, satisfies:
//     min_range <= |p - c| <= max_range of the camera profile (distance,
//     not z-depth: the camera can look straight at p); the elevation of
//     p - c lies within [-(max_pitch + vfov/2), -min_pitch + vfov/2] (the
//     workspace's pitch range, + = down, widened by half the vertical field
//     of view; fixed camera: the mount's pitch +- vfov/2); and the ray from
//     c towards p, continued to |p - c| + the voxel edge, first hits the
//     mesh inside the voxel's cube (widened by 1e-4 m): a ray that crosses
//     the voxel without a hit sees nothing there (the back of a face at
//     the voxel's edge). Yaw is free (the base turns).
//  4. Observable: observable from at least one centre (deterministic;
//     OpenMP over voxels, each voxel's answer depends on nothing else; the
//     order centres are tried in changes the time, not the answer).

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/mesh.h"
#include "eval/coverage.h"
#include "io/camera_profile.h"
#include "io/floor_map.h"
#include "io/robot_profile.h"

namespace ts {

struct ObservableOptions {
  double base_spacing = 0.25;  // m, lattice of base positions (rule 1)
  int heights = 4;             // eye-in-hand camera heights (rule 2)
  int directions = 8;          // eye-in-hand reach directions (rule 2)

  // Throws ts::Error("", ...) unless base_spacing > 0, heights >= 1,
  // directions >= 1.
  void validate() const;
};

struct Observability {
  std::vector<std::uint8_t> observable;  // per voxel of the truth: 0 / 1
  std::size_t observable_voxels = 0;
  std::size_t base_positions = 0;
  std::size_t camera_centres = 0;
};

// Rules above, for every voxel of `truth` (same order). `floor` is the
// scene's ground-truth floor map, `start` the robot's start (metres).
// Throws ts::Error("", ...) on invalid options, an empty mesh or a start
// the robot disc cannot stand on.
Observability observable_voxels(const TriangleMesh& mesh,
                                const GroundTruthSurface& truth,
                                const FloorMap& floor, const RobotProfile& robot,
                                const CameraProfile& camera,
                                const Eigen::Vector2d& start,
                                const ObservableOptions& options);

// The strict count over the observable voxels only: a voxel in state
// kStrict (coverage_states) that is observable.
CoverageCount observable_coverage(const std::vector<VoxelState>& states,
                                  const Observability& observability);

}  // namespace ts
