#pragma once
// Building an OctoMap from logged scans (the map-build tool).
//
// Each depth frame is back-projected with the camera intrinsics, transformed
// camera -> world (the logged pose) -> floor (the world-to-floor transform),
// and inserted into the OcTree by OctoMap's own ray casting
// (OcTree::insertPointCloud): voxels along each ray are updated as misses,
// the end voxel as a hit; rays longer than max_range only clear free space.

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
  double max_range = -1.0;    // metres; < 0: the camera's max_range or none
};

struct MapBuildOptions {
  std::string scans;                 // scan folder
  std::string intrinsics;            // optional intrinsics.json override
  std::string map_in;                // optional previous map (.ot/.bt)
  std::string output;                // .ot or .bt
  OctreeParams octree;
  int stride = 1;                    // depth pixel stride in u and v
  double association_tolerance = 0.02;  // seconds
  // Frames with from <= time < until are inserted (half-open, so successive
  // time steps chain without inserting a frame twice).
  double from = -1e300;
  double until = 1e300;
  // World -> floor: either an up axis ("+z", "-z", "+y", "-y", "+x", "-x";
  // the rotation taking it to +z) or an explicit transform.
  std::string up_axis = "+z";
  bool has_world_to_floor = false;
  Pose3D world_to_floor;             // used when has_world_to_floor
  std::string provenance;            // written into the output header

  void validate() const;             // throws ts::Error on nonsense
};

struct SkippedFrame {
  double time = 0.0;
  std::string file;
  std::string reason;
};

struct MapBuildSummary {
  std::size_t frames_used = 0;
  std::size_t frames_out_of_window = 0;  // outside [from, until)
  std::vector<SkippedFrame> skipped;     // no pose, unreadable, ...
  std::size_t points_inserted = 0;
  std::size_t leaves = 0;
  double resolution = 0.0;
  Eigen::Vector3d bbox_min = Eigen::Vector3d::Zero();  // floor frame, metres
  Eigen::Vector3d bbox_max = Eigen::Vector3d::Zero();
  double seconds = 0.0;                  // wall-clock time of the insertion

  std::string to_json() const;           // one JSON object
};

// The rotation taking `axis` ("+y", ...) to +z. Throws ts::Error otherwise.
Eigen::Matrix3d up_axis_rotation(const std::string& axis);

// Inserts every pose-carrying frame of `log` within [from, until) into
// `tree`, in timestamp order. Returns what was done (leaves and bbox are
// filled from `tree`).
MapBuildSummary insert_scans(const ScanLog& log, const MapBuildOptions& options,
                             octomap::OcTree& tree);

// The whole tool: open the scans, load --map-in or start empty, insert,
// write the output atomically. Returns the summary.
MapBuildSummary build_map(const MapBuildOptions& options);

}  // namespace ts
