#pragma once
// JSON summaries of artifacts (the info tool; map-project prints the floor
// map summary). Every summary is one JSON object, pretty-printed, whose first
// keys are "path" (as given) and "format" (format_name of format_table.h);
// docs/formats.md "JSON summaries" lists the keys of each format.
// Units: metres, square metres, cubic metres, seconds.

#include <string>
#include <vector>

#include "core/camera.h"
#include "core/mesh.h"
#include "core/pose.h"
#include "core/tensor_field.h"
#include "core/vector_field.h"
#include "io/depth_image.h"
#include "io/floor_map.h"
#include "io/point_cloud.h"
#include "io/scan_log.h"

namespace octomap {
class OcTree;
}

namespace ts {

// Floor map: size, resolution, origin, free / occupied / unknown / known cell
// counts and their areas (count * resolution^2), provenance.
std::string floor_map_info(const FloorMap& map, const std::string& path);

// OctoMap: leaves (and occupied leaves), resolution, depth, metric bounding
// box of the known space, known volume (sum of the leaf volumes, pruned
// leaves counted at their full size), occupied volume, provenance.
std::string octree_info(const octomap::OcTree& tree,
                        const std::string& provenance, bool binary,
                        const std::string& path);

// Tensor field: grid, frame count and times, min / max of t11, t12 and of
// the anisotropy |T| = sqrt(t11^2 + t12^2) over all frames, provenance.
std::string tensor_field_info(const TensorField& field,
                              const std::string& path);

// Vector field (.vfield): grid, time, min / max of vx, vy and |v|, the
// cells where the field is exactly zero, provenance.
std::string vector_field_info(const VectorField& field,
                              const std::string& path);

// TUM trajectory: poses, first / last time, duration (last - first), path
// length (sum of the distances between successive positions), bounding box.
std::string trajectory_info(const std::vector<StampedPose>& poses,
                            const std::string& path);

// Camera intrinsics: every field, plus the horizontal / vertical field of
// view in degrees.
std::string intrinsics_info(const CameraIntrinsics& camera,
                            const std::string& path);

// Point cloud: points and their bounding box (null when empty).
std::string point_cloud_info(const PointList& points, const std::string& path);

// 16-bit depth image: size, valid (non-zero) pixels, min / max raw value.
std::string depth_image_info(const DepthImage& image, const std::string& path);

// Scan folder: layout, frames, frames with a pose, time range, intrinsics.
std::string scan_log_info(const ScanLog& log, const std::string& path);

// Triangle mesh (floor frame: +z up assumed): vertices, triangles, bounding
// box, surface area, and three guesses:
//  - closed: every edge (its two end points, compared by position, so that
//    files with unshared corners such as STL count) is used by exactly two
//    triangles; boundary_edges (used once) and non_manifold_edges (3 or
//    more) are counted;
//  - units: by the largest bounding-box extent E of an indoor scene of 3 to
//    300 m: "metres" for E <= 300, "centimetres" for E <= 3000, else
//    "millimetres";
//  - floor_z: the triangles facing up (unit normal z >= cos 10 deg) are
//    binned by their centroid height in 1 cm bins; the floor is the lowest
//    bin holding at least half the area of the fullest bin (so a table top
//    above a larger floor is passed over); floor_z is the bin's mean
//    height (area-weighted), floor_area_m2 its area; null when nothing
//    faces up.
std::string mesh_info(const TriangleMesh& mesh, const std::string& path);

// Reads `path` with the reader its format_for_path selects and returns its
// summary. Throws ts::Error(path, ...) on a file it cannot read or whose
// format it does not know.
std::string artifact_info(const std::string& path);

// One path: the object of artifact_info; several: a JSON array of those
// objects in argument order. Throws on the first unreadable file.
std::string artifacts_info(const std::vector<std::string>& paths);

}  // namespace ts
