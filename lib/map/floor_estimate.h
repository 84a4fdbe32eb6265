#pragma once
// Estimating the floor of a map (map-project --floor auto, docs/design.md
// §5): the lowest large near-horizontal plane among the occupied voxel
// centres.
//
// Method (all in the floor frame, z up, metres):
//  1. the centres of the occupied leaves, pruned leaves expanded to the
//     finest voxels, are the candidate points;
//  2. RANSAC (PCL, a plane whose normal is within max_tilt_deg of +z, inlier
//     band +-distance_threshold, a fixed seed and one thread, so the result
//     is deterministic) finds the best horizontal plane; its inliers are
//     removed and the search repeats, up to max_planes planes or until a
//     plane would hold fewer than min_inliers points;
//  3. a plane is a surface when its inliers cover at least min_area_m2 of
//     distinct xy cells (one voxel square each), filling at least min_fill
//     of the bounding box of those cells, whose shorter side is at least
//     min_side metres: a horizontal slice through the walls (a thin outline
//     of a room) is not a surface;
//  4. of the surfaces covering at least large_fraction of the largest one's
//     area, the lowest (by the height at its inliers' centroid) is the
//     floor: the ceiling and table tops are large horizontal planes too, but
//     nothing large lies below the floor;
//  5. the floor plane is refitted by least squares (the normal is the
//     smallest principal axis) on its open-floor inliers: those in columns
//     where nothing rises within 0.3 m above the band (the feet of walls and
//     furniture are obstacles standing on the floor, not floor, and would
//     pull the plane towards the walls); the inliers are re-selected within
//     the band and the plane refitted once more.
// Reported (from the open-floor inliers): the tilt (angle of the normal
// from +z), the plane's height at their centroid, their RMS distance to the
// plane, and
// the band of heights the floor voxels occupy (their 2nd to 98th
// percentile), which is what a horizontal projection band must cover:
//  - floor_z = the bottom of the lowest floor voxels (2nd percentile of the
//    centres minus half a voxel), the floor height map-project uses;
//  - spread = 98th minus 2nd percentile of the centres' heights (noise,
//    unevenness and tilt together), so floor_z + spread + one voxel is the
//    top of the highest floor voxels: suggested_epsilon(default) = max(
//    default, spread + resolution).

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

namespace octomap {
class OcTree;
}

namespace ts {

struct FloorEstimateOptions {
  double max_tilt_deg = 10.0;  // planes steeper than this are not floors
  // Half-width of the RANSAC inlier band (metres); 0: two voxels of the
  // tree (one voxel for point lists without a resolution: 0.1 m).
  double distance_threshold = 0.0;
  int max_planes = 6;            // horizontal planes examined
  int max_iterations = 2000;     // RANSAC iterations per plane
  std::size_t min_inliers = 50;  // smaller planes end the search
  double min_area_m2 = 0.5;      // surface test (step 3)
  double min_fill = 0.1;
  double min_side = 0.5;         // metres
  double large_fraction = 0.25;  // of the largest surface's area

  // Throws ts::Error("--floor...", ...) on values outside their ranges.
  void validate() const;
};

struct FloorEstimate {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   // unit, z > 0
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // of the inliers, m
  double tilt_deg = 0.0;      // angle between the normal and +z
  double plane_z = 0.0;       // plane height at the centroid (= centroid z)
  double floor_z = 0.0;       // bottom of the floor voxels (see above), m
  double spread = 0.0;        // 98th - 2nd percentile of inlier heights, m
  double residual_rms = 0.0;  // RMS distance of the inliers to the plane, m
  std::size_t inliers = 0;    // points on the floor plane
  double area_m2 = 0.0;       // xy cells the floor's RANSAC inliers cover
  std::size_t points = 0;     // candidate points (occupied voxel centres)
  int planes = 0;             // horizontal surfaces found (floor included)
  double resolution = 0.0;    // voxel size the points came from, m

  // max(default_epsilon, spread + resolution): the floor tolerance that
  // keeps every floor voxel out of the obstacle band.
  double suggested_epsilon(double default_epsilon) const;
};

// Estimates the floor from points (metres, floor frame) that came from
// voxels of size `resolution` (metres, > 0). Throws ts::Error(source, ...)
// when no horizontal surface exists ("no floor found").
FloorEstimate estimate_floor(const std::vector<Eigen::Vector3d>& points,
                             double resolution,
                             const FloorEstimateOptions& options = {},
                             const std::string& source = "");

// The same on the centres of the occupied voxels of `tree`.
FloorEstimate estimate_floor(const octomap::OcTree& tree,
                             const FloorEstimateOptions& options = {},
                             const std::string& source = "");

// The occupied voxel centres of `tree` (pruned leaves expanded to the
// finest voxels), in key order.
std::vector<Eigen::Vector3d> occupied_voxel_centres(
    const octomap::OcTree& tree);

}  // namespace ts
