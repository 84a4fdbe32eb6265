#pragma once
// Reconstruction uncertainty and the quality of a camera view (§4.2 "the
// information gain of a view", §5 V(q, a); design.md §5 info-gain). Used by
// info-gain (gain of topology edges), traj-opt (candidate views) and
// path-advect / explore.
//
// Uncertainty: every voxel of the OctoMap's bounding volume (plus a margin)
// has entropy H(p) = -p log2 p - (1 - p) log2 (1 - p) of its occupancy
// probability p; a voxel never observed has p = 0.5, H = 1. Voxels whose
// centre lies above floor_z + robot_height are treated as known (H = 0), as
// the paper does with ceilings; so are voxels below the floor.
//
// Known space. An OctoMap never reaches p = 0 or 1: its log-odds are
// clamped (by default at p = 0.1192 and 0.971), where H is still 0.53 and
// 0.19 bits. A voxel at the clamping threshold is as certain as the map can
// make it, so the entropy used here is rescaled per side of p = 0.5:
//   H'(p) = max(0, (H(p) - H(p_c)) / (1 - H(p_c))),
// p_c = the tree's lower clamping threshold for p < 0.5 and the upper one
// for p > 0.5; H'(0.5) = 1, H'(p_c) = 0, monotone in |p - 0.5|. "Entropy"
// below always means H'.
//
// Frames: world = floor frame of the map (+z up, floor at floor_z), metres.
// Camera poses are camera-to-world, optical frame x right, y down, z forward
// (core/camera.h).

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/camera.h"
#include "core/pose.h"

namespace octomap {
class OcTree;
}

namespace ts {

struct ViewQualityOptions {
  double floor_z = 0.0;       // metres: the floor in the map's frame
  double robot_height = 1.5;  // metres above floor_z; higher voxels known
  double margin = 2.0;        // metres of unknown space around the map's
                              // bounding box that views can see into
  int ray_columns = 32;       // reduced ray grid per view (columns, rows)
  int ray_rows = 24;
  // Unmapped space only: a voxel the tree holds (observed at least once)
  // has entropy 0 whatever its probability, a voxel it does not hold 1;
  // V is then the distance-weighted share of the view's volume that is
  // unmapped and visible (the unmapped-voxel gain of the nbv baseline,
  // baseline/nbv_planner.h). false: the rescaled entropy H' above.
  bool unknown_only = false;
  // Throws ts::Error("--<option>", ...) for non-finite or out-of-range
  // values (robot_height > 0, margin >= 0, 2 <= ray grid <= 640x480).
  void validate() const;
};

// The binary entropy H(p) in bits (0 for p <= 0 or p >= 1).
double binary_entropy(double p);
// H'(p) of the header comment for clamping thresholds p_min < 0.5 < p_max
// (probabilities). Bits in [0, 1].
double rescaled_entropy(double p, double clamp_min, double clamp_max);

// A dense voxel copy of an OctoMap with per-voxel entropy and occupancy,
// built once per map, then queried by many views in parallel (thread-safe,
// read-only after construction).
//
// Extent: the voxel lattice of the tree (voxel k spans [k res, (k+1) res)
// on each axis, as OctoMap's keys do); in x and y the tree's bounding box
// of leaves grown by `margin` (rounded up to whole voxels, then the size up
// to whole blocks of 4 voxels, which rays skip in one step when uniform:
// see the .cpp); in z the voxels
// whose centres lie in [floor_z, floor_z + robot_height] (the height band;
// its continuous extent is band_min_z() .. band_max_z()). Everything outside
// the band is known (entropy 0) and never blocks a ray: a ray that leaves
// the band never re-enters it, so it has nothing more to see. Outside the
// grid in x or y, space is unknown (entropy 1) and free. A voxel is
// occupied when the tree says so (OcTree::isNodeOccupied).
class EntropyVolume {
 public:
  EntropyVolume(const octomap::OcTree& tree, const ViewQualityOptions& options);
  ~EntropyVolume();
  EntropyVolume(EntropyVolume&&) noexcept;
  EntropyVolume& operator=(EntropyVolume&&) noexcept;
  // A copy of `other` (the same map) that casts `options`' ray grid: the
  // grid only sets how views sample the volume, so a copy is what the
  // tree would give and costs a memory copy instead of a walk over the
  // leaves. Throws ts::Error("", ...) when `options` differ from other's
  // in anything but ray_columns and ray_rows.
  EntropyVolume(const EntropyVolume& other, const ViewQualityOptions& options);

  double resolution() const;  // metres (the OctoMap's)
  const ViewQualityOptions& options() const;
  // Grid size in voxels (x, y, z) and the minimum corner (world, metres).
  Eigen::Vector3i size() const;
  Eigen::Vector3d origin() const;
  // The height band's continuous extent (metres, world z): the bottom face
  // of its lowest voxel layer and the top face of its highest.
  double band_min_z() const;
  double band_max_z() const;

  // Entropy (bits, [0, 1]) of the voxel containing p (world, metres): 1 for
  // points outside the volume below robot height, 0 above it.
  double entropy(const Eigen::Vector3d& p) const;
  bool occupied(const Eigen::Vector3d& p) const;
  // Sum of voxel entropies (bits) below the robot height: the total
  // reconstruction entropy of the map (explore's timeline). Over the whole
  // grid (bounding box + margin).
  double total_entropy() const;
  // The same over the voxel columns whose centres lie in the xy box
  // [min, max] (world, metres), a fixed region (e.g. the scene's bounding
  // box) so that values of maps of different extent compare; columns
  // outside the grid count as unknown (band height in voxels x 1 bit).
  double total_entropy(const Eigen::Vector2d& min,
                       const Eigen::Vector2d& max) const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// The scanning-distance weight of the view quality at range r (metres,
// Euclidean distance from the optical centre) for a camera whose valid
// range is [min_range, max_range]: a parabola that is 1 at the middle of
// the range and 1/2 at both ends,
//   w_d(r) = 1 - 0.5 ((r - c) / h)^2,  c = (min + max) / 2, h = (max - min) /
//   2,
// and 0 outside the range. Rationale: too close a view sees little and too
// far a view sees noisy depth (the Kinect's sigma grows with z^2), so the
// middle of the range scans best.
double distance_weight(double r, double min_range, double max_range);
// Its integral over [r0, r1] (metres; the part inside the range).
double distance_weight_integral(double r0, double r1, double min_range,
                                double max_range);

// The quality V in [0, 1] of one view. `camera` carries the intrinsics and
// the valid range [min_range, max_range] (metres, applied here to the
// Euclidean ray length, not the z-depth); max_range must be > min_range.
// Rays of the reduced grid (ray_columns x ray_rows pixels, evenly spread:
// u = (i + 0.5) width / columns - 0.5, likewise v) are marched through the
// voxels (Amanatides-Woo) from the optical centre until the first occupied
// voxel, the end of the band or max_range. A ray's score is
//   S = w_s * ( sum over the free/unknown voxels it crosses of
//               H' x integral of w_d over the ray's segment in the voxel
//             + H'(hit) x w_d(r_hit) x resolution  for the occupied voxel
//               it stops at ),
// counting only the parts within [min_range, max_range]. w_s is the slope
// weight |cos| of the angle between the ray and the surface normal at the
// occupied voxel it stops at (1 when it hits nothing): the normal is the
// negated sum of the offsets of the occupied voxels among its 26
// neighbours (the band's top and bottom layers repeat at its edges), or
// the normal of the voxel face the ray entered through when that sum is
// zero (a one-voxel-thin surface). V = sum of S / sum of R, where R is the
// score of the same ray in a fully unknown world with nothing to hit (the
// integral of w_d over its part within range and band, in closed form), so
// an all-unknown view gives 1 and an all-known one 0; V = 0 when no ray
// has anything in range inside the band. Throws ts::Error("camera", ...)
// for invalid intrinsics or range. Thread-safe.
double view_quality(const EntropyVolume& volume, const CameraIntrinsics& camera,
                    const Pose3D& camera_to_world);

// view_quality for many views, in parallel (OpenMP over views); the result
// is identical to calling view_quality on each, in the order of `views`.
std::vector<double> view_qualities(const EntropyVolume& volume,
                                   const CameraIntrinsics& camera,
                                   const std::vector<Pose3D>& camera_to_world);

// The best quality of each group of `group` consecutive views (views.size()
// must be a multiple of it): max over the group of view_quality, the same
// value bit for bit, found faster by branch and bound: the views of a
// group are scored in order and a view is abandoned once the score of its
// rays so far plus the unknown-world score of its remaining rays cannot
// beat the best so far (and a group stops at quality 1). OpenMP over
// groups; deterministic. Throws like view_quality, and ts::Error("", ...)
// for a bad group size.
std::vector<double> best_view_qualities(const EntropyVolume& volume,
                                        const CameraIntrinsics& camera,
                                        const std::vector<Pose3D>& views,
                                        std::size_t group);

// The best view at one camera position: the maximum of view_quality over
// the yaw samples (radians, world frame, counter-clockwise from +x) and
// pitch samples (radians, + = looking down).
struct BestView {
  double quality = 0.0;
  double yaw = 0.0;
  double pitch = 0.0;
};
// The camera at `position` (world, metres) looks along each (yaw, pitch)
// (optical_pose of io/robot_profile.h: never rolled). Ties go to the first
// yaw, then the first pitch. Serial, with the bound of best_view_qualities
// (callers parallelise over positions, as traj-opt does): the same result
// as the maximum of view_qualities. Throws ts::Error("", ...) when yaws or
// pitches is empty, and like view_quality.
BestView best_view(const EntropyVolume& volume, const CameraIntrinsics& camera,
                   const Eigen::Vector3d& position,
                   const std::vector<double>& yaws,
                   const std::vector<double>& pitches);

}  // namespace ts
