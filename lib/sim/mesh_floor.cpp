#include "sim/mesh_floor.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_set>
#include <vector>

#include "core/error.h"
#include "core/parse.h"
#include "io/camera_profile.h"
#include "map/floor_estimate.h"
#include "sim/depth_sim.h"
#include "sim/scene_build.h"
#include "sim/scene_geometry.h"

namespace ts {

void MeshFloorOptions::validate() const {
  if (!(std::isfinite(resolution) && resolution >= 0.01 && resolution <= 0.5))
    throw Error("--resolution", "must lie in [0.01, 0.5] m");
  if (!(std::isfinite(robot_height) && robot_height > 0 && robot_height <= 10))
    throw Error("--robot-height", "must lie in (0, 10] m");
  if (!(std::isfinite(epsilon) && epsilon > 0 && epsilon < robot_height))
    throw Error("--epsilon", "must lie in (0, robot height) m");
  if (!(std::isfinite(robot_radius) && robot_radius > 0 && robot_radius <= 2))
    throw Error("--robot-radius", "must lie in (0, 2] m");
  if (!(std::isfinite(max_tilt_deg) && max_tilt_deg >= 0 && max_tilt_deg <= 45))
    throw Error("--max-tilt", "must lie in [0, 45] degrees");
}

namespace {

// Rule 1's samples: a barycentric lattice of spacing <= step on every
// triangle, one (the first) per voxel of `voxel` metres, exact heights.
std::vector<Eigen::Vector3d> surface_samples(const TriangleMesh& mesh,
                                             double step, double voxel) {
  std::vector<Eigen::Vector3d> out;
  std::unordered_set<std::uint64_t> seen;
  auto key = [voxel](const Eigen::Vector3d& p) {
    // 21 bits per axis: +-1 km at 1 mm voxels, far beyond any scene.
    const auto axis = [voxel](double v) {
      return static_cast<std::uint64_t>(
                 static_cast<std::int64_t>(std::floor(v / voxel)) +
                 (1 << 20)) &
             0x1fffff;
    };
    return axis(p.x()) | (axis(p.y()) << 21) | (axis(p.z()) << 42);
  };
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
    const Eigen::Vector3d b = mesh.vertices[t[1]].cast<double>();
    const Eigen::Vector3d c = mesh.vertices[t[2]].cast<double>();
    const double edge = std::max({(b - a).norm(), (c - a).norm(),
                                  (c - b).norm()});
    const int n = std::max(1, static_cast<int>(std::ceil(edge / step)));
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const Eigen::Vector3d p =
            a + (static_cast<double>(i) / n) * (b - a) +
            (static_cast<double>(j) / n) * (c - a);
        if (seen.insert(key(p)).second) out.push_back(p);
      }
  }
  return out;
}

// The counter-clockwise normal (not normalised) of triangle `k`.
Eigen::Vector3d face_normal(const TriangleMesh& mesh, std::size_t k) {
  const Eigen::Vector3i& f = mesh.triangles[k];
  const Eigen::Vector3d a = mesh.vertices[f[0]].cast<double>();
  const Eigen::Vector3d b = mesh.vertices[f[1]].cast<double>();
  const Eigen::Vector3d c = mesh.vertices[f[2]].cast<double>();
  return (b - a).cross(c - a);
}

}  // namespace

MeshFloor mesh_floor(const TriangleMesh& mesh, const MeshFloorOptions& o,
                     const std::string& source) {
  o.validate();
  if (mesh.triangles.empty()) throw Error(source, "the mesh has no triangles");
  MeshFloor out;

  // ----- 1. the floor -----
  const std::vector<Eigen::Vector3d> samples =
      surface_samples(mesh, 0.5 * o.resolution, o.resolution);
  FloorEstimate est;
  try {
    est = estimate_floor(samples, o.resolution, {}, source);
  } catch (const Error& e) {
    throw Error(source, e.what());
  }
  if (est.tilt_deg > o.max_tilt_deg)
    throw Error(source, "the floor plane is tilted " +
                            format_double(est.tilt_deg) +
                            " degrees, more than " +
                            format_double(o.max_tilt_deg) +
                            ": level the mesh first");
  // The plane's height is pulled by flat items on the floor (rugs) and by
  // the fit's tolerance: the floor is the median height of the samples
  // within 2 cm of the plane (a level floor is most of them).
  {
    std::vector<double> near;
    for (const Eigen::Vector3d& p : samples)
      if (std::abs(p.z() - est.plane_z) < 0.02) near.push_back(p.z());
    out.floor_z = est.plane_z;
    if (!near.empty()) {
      std::nth_element(near.begin(), near.begin() + near.size() / 2,
                       near.end());
      out.floor_z = near[near.size() / 2];
    }
  }
  out.tilt_deg = est.tilt_deg;
  out.floor_inliers = est.inliers;

  // ----- 2. the map -----
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(
      std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const Eigen::Vector3f& v : mesh.vertices) {
    lo = lo.cwiseMin(v.cast<double>());
    hi = hi.cwiseMax(v.cast<double>());
  }
  // The float vertices carry noise (-0.0800000012 for -0.08) that could
  // snap the grid out by a cell: the box is rounded to 10 micrometres.
  const auto tidy = [](const Eigen::Vector2d& v) {
    return Eigen::Vector2d((v * 1e5).array().round() / 1e5);
  };
  const GridGeometry g =
      scene_grid(tidy(lo.head<2>()), tidy(hi.head<2>()), o.resolution, 0.25);
  out.map = make_floor_map(g, kCellUnknown);
  const DepthSimulator rays(mesh, CameraProfile{});
  const double z0 = out.floor_z;
  const double band_lo = z0 + o.epsilon, band_hi = z0 + o.robot_height;
  const double z_top = hi.z() + 1.0;
  const double z_end = z0 - o.epsilon;
  const Eigen::Vector3d down(0.0, 0.0, -1.0);
  const double z_mid = z0 + 0.5 * (o.epsilon + o.robot_height);
  const double kFar = 1e4;
  static const Eigen::Vector3d kDirections[6] = {
      {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  // 1e-6 m past each hit, so the next cast does not find the same surface.
  constexpr double kPast = 1e-6;
#pragma omp parallel for schedule(dynamic, 4)
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      const Eigen::Vector2d c = g.cell_center(i, j);
      double z = z_top;
      bool crosses = false, floor = false;
      for (int n = 0; n < 10000 && z > z_end; ++n) {
        const double t = rays.first_hit({c.x(), c.y(), z}, down, z - z_end);
        if (!std::isfinite(t)) break;
        const double hit = z - t;
        if (hit <= band_hi && hit > band_lo)
          crosses = true;
        else if (hit <= band_lo && std::abs(hit - z0) <= o.epsilon)
          floor = true;
        z = hit - kPast;
      }
      // Inside a solid (a wall or cupboard taller than the band, whose
      // vertical sides no vertical ray meets): some ray from the band's
      // middle leaves through a face that points along it.
      bool inside = false;
      if (!crosses) {
        const Eigen::Vector3d m(c.x(), c.y(), z_mid);
        for (const Eigen::Vector3d& d : kDirections) {
          std::size_t tri = 0;
          if (!std::isfinite(rays.first_hit(m, d, kFar, &tri))) continue;
          if (face_normal(mesh, tri).dot(d) > 0.0) {
            inside = true;
            break;
          }
        }
      }
      std::int8_t& cell = out.map.cells.at(i, j);
      if (crosses || inside)
        cell = kCellOccupied;
      else if (floor)
        cell = kCellFree;
    }

  // ----- 3. the start -----
  Grid2D<std::int8_t> free_mask(g, 0);
  long free_cells = 0;
  for (std::size_t k = 0; k < g.size(); ++k)
    if (out.map.cells[k] == kCellFree) {
      free_mask[k] = 1;
      ++free_cells;
    }
  if (free_cells == 0)
    throw Error(source, "no free floor: no cell of the floor at z = " +
                            format_double(z0) + " m is clear up to " +
                            format_double(band_hi) + " m");
  const FreeStart fs = largest_free_start(free_mask);
  const double need = o.robot_radius + o.resolution;
  if (fs.clearance < need - 1e-9)
    throw Error(source, "no start pose: the largest free area has at most " +
                            format_double(fs.clearance) +
                            " m of clearance, the robot needs " +
                            format_double(need) + " m (radius + one cell)");
  const Eigen::Vector2d sp = g.cell_center(fs.i, fs.j);
  out.start = Pose2D{sp.x(), sp.y(), fs.yaw};
  out.start_clearance = fs.clearance;
  return out;
}

}  // namespace ts
