#pragma once
// Building an OctoMap from logged scans (the map-build tool).
//
// Each depth frame is back-projected with the camera intrinsics, transformed
// camera -> world (the logged pose) -> floor (the world-to-floor transform),
// and inserted into the OcTree by OctoMap's ray casting (computeRayKeys,
// cast on all cores by insert_scan, scan_insertion.h, with the update rule of
// OcTree::insertPointCloud): voxels along each ray are updated as misses,
// the end voxel as a hit; rays longer than max_range only clear free space.
// Every voxel gets at most one update per frame (OctoMap merges the rays of
// one cloud into key sets first), so the result does not depend on the order
// in which OctoMap's OpenMP threads trace the rays: the same scans and
// options give a bit-identical tree.

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "core/pose.h"
#include "io/scan_log.h"

namespace octomap {
class OcTree;
}

namespace ts {

// Sensor model and insertion parameters (OctoMap's defaults where it has one).
struct OctreeParams {
  double resolution = 0.05;   // metres, leaf size
  double prob_hit = 0.7;      // P(occupied | hit)
  double prob_miss = 0.4;     // P(occupied | miss)
  double clamp_min = 0.1192;  // clamping thresholds (probabilities)
  double clamp_max = 0.971;
  // Metres. < 0: the camera's max_range (unlimited when the camera has none
  // or there are no intrinsics); 0: unlimited; > 0: rays are cut there.
  double max_range = -1.0;
};

struct MapBuildOptions {
  std::string scans;  // scan folder
  // Optional camera, overriding <scans>/intrinsics.json: a built-in camera
  // profile name (tum-fr2, icl-nuim, kinect-v1, ...) or a profile or
  // intrinsics JSON file (load_camera_intrinsics).
  std::string intrinsics;
  std::string map_in;  // optional previous map (.ot/.bt)
  std::string output;  // .ot or .bt
  OctreeParams octree;
  int stride = 1;                       // depth pixel stride in u and v
  double association_tolerance = 0.02;  // seconds
  // Frames with from <= time < until are inserted (half-open, so successive
  // time steps chain without inserting a frame twice).
  double from = -1e300;
  double until = 1e300;
  // World -> floor: either an up axis ("+z", "-z", "+y", "-y", "+x", "-x";
  // the rotation taking it to +z) or an explicit transform.
  std::string up_axis = "+z";
  bool has_world_to_floor = false;
  Pose3D world_to_floor;  // used when has_world_to_floor
  // --level: estimate the floor plane from the scans' points (every
  // level_stride-th pixel of every used frame, moved into the floor frame
  // above, averaged per voxel) and level the map: the floor frame is turned by
  // the smallest rotation taking the floor's normal to +z and shifted so that
  // the floor lies at z = 0 (build_map only; see MapBuildSummary::level).
  bool level = false;
  int level_stride = 2;
  std::string provenance;  // written into the output header

  // Throws ts::Error(<option>, ...) unless: resolution > 0; 0 < prob_miss <
  // 0.5 < prob_hit < 1; 0 < clamp_min < 0.5 < clamp_max < 1; stride >= 1;
  // association tolerance > 0; from < until; up_axis is one of the six axes
  // and is left at "+z" when a world-to-floor transform is given; the output
  // ends in .ot or .bt. (Whether files exist is checked by build_map.)
  void validate() const;
};

struct SkippedFrame {
  double time = 0.0;
  std::string file;
  std::string reason;
};

struct MapBuildSummary {
  std::string output;  // the written map (build_map)
  std::size_t frames_used = 0;
  std::size_t frames_out_of_window = 0;  // outside [from, until)
  std::vector<SkippedFrame> skipped;     // frames without a pose
  std::size_t points_inserted = 0;       // measured points handed to OctoMap
  std::size_t leaves = 0;                // leaf nodes of the pruned tree
  std::size_t occupied_leaves = 0;       // of which occupied
  double resolution = 0.0;               // metres
  // Bounding box of the occupied leaves (their cubes), floor frame, metres;
  // zero when no leaf is occupied.
  Eigen::Vector3d bbox_min = Eigen::Vector3d::Zero();
  Eigen::Vector3d bbox_max = Eigen::Vector3d::Zero();
  double seconds = 0.0;  // wall-clock time of the insertion

  // With --level: the floor found in the unlevelled floor frame and the
  // world -> floor transform actually used (pass it as --world-to-floor to
  // continue the map in the same frame).
  bool levelled = false;
  double level_tilt_deg = 0.0;
  Eigen::Vector3d level_normal = Eigen::Vector3d::UnitZ();
  double level_floor_z = 0.0;  // plane height at its centroid, before
  double level_spread = 0.0;   // of the floor points, metres
  Pose3D world_to_floor;       // the levelled transform

  // One JSON object. The wall-clock time is left out so that the summary of
  // a re-run is identical; build_map logs it on stderr instead.
  std::string to_json() const;
};

// The rotation taking `axis` ("+y", ...) to +z. Throws ts::Error otherwise.
// "+y" is the rotation by +90 degrees about x (y -> z, z -> -y); "+x" is
// -90 degrees about y; "-z" is 180 degrees about x.
Eigen::Matrix3d up_axis_rotation(const std::string& axis);

// The world -> floor transform of `options` (up axis or explicit).
Eigen::Isometry3d world_to_floor_transform(const MapBuildOptions& options);

// Sets the sensor model of `params` (hit / miss probabilities, clamping) on
// `tree`.
void set_sensor_model(octomap::OcTree& tree, const OctreeParams& params);

// The range handed to OctoMap (metres; -1 = unlimited) for `params` and a
// camera whose max_range is `camera_max_range` (metres, 0 = none): see
// OctreeParams::max_range.
double octomap_max_range(const OctreeParams& params, double camera_max_range);

// Inserts one frame: `points` in the camera frame (metres, e.g. from
// ScanLog::load_points or depth_points), moved by `camera_to_floor` into
// the tree's floor frame, cast from the camera centre with OctoMap's lazy
// update (call tree.updateInnerOccupancy() and tree.prune() after the last
// frame, as insert_scans does). `max_range` as octomap_max_range returns.
// insert_scans and explore share it, so that a map explore builds frame by
// frame equals the one map-build builds from the logged scans.
void insert_frame(octomap::OcTree& tree,
                  const std::vector<Eigen::Vector3f>& points,
                  const Eigen::Isometry3d& camera_to_floor, double max_range);

// Inserts every pose-carrying frame of `log` within [from, until) into
// `tree`, in timestamp order, with the sensor model of options.octree (set
// on `tree`; its resolution must equal options.octree.resolution), the pixel
// stride and the world-to-floor transform of `options`. Afterwards the inner
// nodes are updated and the tree is pruned, so it is canonical. Returns what
// was done (leaves and bbox are filled from `tree`). Throws ts::Error on an
// unreadable frame (naming the file).
MapBuildSummary insert_scans(const ScanLog& log, const MapBuildOptions& options,
                             octomap::OcTree& tree);

// The levelled world -> floor transform of the frames of `log` that
// insert_scans would use (pose, time window), with `summary`'s level fields
// filled: the floor plane (map/floor_estimate.h on the frames' points, every
// options.level_stride-th pixel, voxel size options.octree.resolution) is
// turned to z = 0 by the smallest rotation taking its normal to +z, then
// shifted down by its height. Throws ts::Error(scans, ...) when no floor is
// found.
Eigen::Isometry3d level_world_to_floor(const ScanLog& log,
                                       const MapBuildOptions& options,
                                       MapBuildSummary& summary);

// The whole tool: validate, open the scans, level (--level), load --map-in
// or start empty, insert, write the output atomically (.ot or .bt by
// extension, with the provenance in its header). Returns the summary.
MapBuildSummary build_map(const MapBuildOptions& options);

}  // namespace ts
