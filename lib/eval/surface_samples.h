#pragma once
// Area-uniform point samples of a triangle mesh, the common ground of the
// reconstruction metrics: ground-truth surface voxels (coverage.h) and mesh
// accuracy / completeness (mesh_metrics.h).
//
// Each triangle (a, b, c) with longest edge L is cut into n^2 congruent
// sub-triangles, n = ceil(L / spacing), by the lines parallel to its edges;
// every sub-triangle contributes its centroid, weighted by its area
// (area(abc) / n^2). The samples are therefore exactly area-uniform within a
// triangle, no sample is farther than 2/3 spacing from any point of its
// sub-triangle, and the same mesh always gives the same samples in the same
// order (triangle by triangle). Degenerate triangles (zero area) give none.

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "core/mesh.h"

namespace ts {

struct SurfaceSamples {
  std::vector<Eigen::Vector3d> points;  // mesh frame, metres
  std::vector<int> triangle;            // index of the owning triangle
  std::vector<double> area;             // m^2 each point stands for
  std::size_t size() const { return points.size(); }
};

// Samples at `spacing` metres (> 0). `keep_triangle`, when given, selects
// the triangles to sample (e.g. those reaching a height band). Throws
// ts::Error("", ...) for a non-positive spacing or a triangle index out of
// range.
SurfaceSamples sample_surface(
    const TriangleMesh& mesh, double spacing,
    const std::function<bool(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             const Eigen::Vector3d& c)>& keep_triangle = {});

// The same samples, handed one by one to `visit(point, triangle, area)`
// instead of being stored (for callers that only bin them).
void for_each_surface_sample(
    const TriangleMesh& mesh, double spacing,
    const std::function<bool(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             const Eigen::Vector3d& c)>& keep_triangle,
    const std::function<void(const Eigen::Vector3d& point, int triangle,
                             double area)>& visit);

// The point of triangle (a, b, c) closest to p (exact; degenerate triangles
// fall back to their edges).
Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p,
                                          const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c);

}  // namespace ts
