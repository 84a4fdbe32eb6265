#include "eval/observable.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "plan/route_plan.h"
#include "sim/depth_sim.h"

namespace ts {

void ObservableOptions::validate() const {
  if (!(base_spacing > 0.0) || !std::isfinite(base_spacing))
    throw Error("", "the observability base spacing must be > 0 m");
  if (heights < 1) throw Error("", "the observability needs >= 1 height");
  if (directions < 1)
    throw Error("", "the observability needs >= 1 reach direction");
}

namespace {

// Rule 1: the base positions on the world lattice of `spacing`.
std::vector<Eigen::Vector2d> base_positions(const FloorMap& floor,
                                            double radius,
                                            const Eigen::Vector2d& start,
                                            double spacing) {
  const ContactTest contact(floor, radius);
  if (contact.touches(start))
    throw Error("", "the robot disc cannot stand at the start");
  return ReachableSpace(floor, contact, start).lattice_points(spacing);
}

}  // namespace

Observability observable_voxels(const TriangleMesh& mesh,
                                const GroundTruthSurface& truth,
                                const FloorMap& floor, const RobotProfile& robot,
                                const CameraProfile& camera,
                                const Eigen::Vector2d& start,
                                const ObservableOptions& o) {
  o.validate();
  const DepthSimulator rays(mesh, camera);
  const CameraIntrinsics& in = camera.intrinsics;
  const double max_range = in.max_range > 0.0
                               ? in.max_range
                               : std::numeric_limits<double>::infinity();
  const double half_vfov = std::atan(0.5 * in.height / std::abs(in.fy));
  Observability out;
  const std::vector<Eigen::Vector2d> bases =
      base_positions(floor, robot.base_radius, start, o.base_spacing);
  out.base_positions = bases.size();

  // Rule 2: the camera centres and the elevation window (radians, + = up).
  std::vector<Eigen::Vector3d> centres;
  double low = 0.0, high = 0.0;
  if (robot.mounting == CameraMounting::kEyeInHand && robot.workspace) {
    const ArmWorkspace& w = *robot.workspace;
    low = -(w.max_pitch + half_vfov);
    high = -w.min_pitch + half_vfov;
    for (const Eigen::Vector2d& b : bases)
      for (int h = 0; h < o.heights; ++h) {
        const double z =
            o.heights == 1
                ? 0.5 * (w.min_height + w.max_height)
                : w.min_height + (w.max_height - w.min_height) * h /
                                     (o.heights - 1);
        const Eigen::Vector3d above(b.x(), b.y(), z);
        centres.push_back(above);
        if (!(w.max_radius > 0.0)) continue;
        for (int d = 0; d < o.directions; ++d) {
          const double a = 2.0 * M_PI * d / o.directions;
          const Eigen::Vector3d dir(std::cos(a), std::sin(a), 0.0);
          if (std::isfinite(rays.first_hit(above, dir, w.max_radius)))
            continue;  // the arm would reach through a surface
          centres.push_back(above + w.max_radius * dir);
        }
      }
  } else {
    low = -(robot.mount.pitch + half_vfov);
    high = -robot.mount.pitch + half_vfov;
    for (const Eigen::Vector2d& b : bases)
      centres.emplace_back(b.x(), b.y(), robot.mount.position.z());
  }
  out.camera_centres = centres.size();

  // Buckets of centres on a 2D grid of max_range cells (or one bucket).
  Eigen::Vector2d lo(std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const Eigen::Vector3d& c : centres) {
    lo = lo.cwiseMin(c.head<2>());
    hi = hi.cwiseMax(c.head<2>());
  }
  const double bucket = std::isfinite(max_range) ? max_range : 1e9;

  const double r = truth.resolution;
  const std::size_t n = truth.voxels.size();
  out.observable.assign(n, 0);
  if (centres.empty()) return out;
  const int bw = static_cast<int>(std::floor((hi.x() - lo.x()) / bucket)) + 1;
  const int bh = static_cast<int>(std::floor((hi.y() - lo.y()) / bucket)) + 1;
  std::vector<std::vector<int>> buckets(static_cast<std::size_t>(bw) * bh);
  for (std::size_t q = 0; q < centres.size(); ++q) {
    const int i = static_cast<int>((centres[q].x() - lo.x()) / bucket);
    const int j = static_cast<int>((centres[q].y() - lo.y()) / bucket);
    buckets[static_cast<std::size_t>(j) * bw + i].push_back(
        static_cast<int>(q));
  }

#pragma omp parallel for schedule(dynamic, 64)
  for (std::ptrdiff_t v = 0; v < static_cast<std::ptrdiff_t>(n); ++v) {
    const Eigen::Vector3d vmin = truth.voxels[v].cast<double>() * r;
    const Eigen::Vector3d p = vmin + Eigen::Vector3d::Constant(0.5 * r);
    const Eigen::Vector3d box_lo = vmin - Eigen::Vector3d::Constant(1e-4);
    const Eigen::Vector3d box_hi =
        vmin + Eigen::Vector3d::Constant(r + 1e-4);
    // Rule 3 for the voxel's centre and, where that ray sees nothing of
    // the voxel, for the 8 points halfway from it to the corners (a face at
    // the voxel's edge that the centre's ray passes by).
    std::vector<Eigen::Vector3d> targets = {p};
    for (int c = 0; c < 8; ++c)
      targets.push_back(p + 0.25 * r *
                                Eigen::Vector3d(c & 1 ? 1 : -1, c & 2 ? 1 : -1,
                                                c & 4 ? 1 : -1));
    const int ci = static_cast<int>(std::floor((p.x() - lo.x()) / bucket));
    const int cj = static_cast<int>(std::floor((p.y() - lo.y()) / bucket));
    for (const Eigen::Vector3d& target : targets) {
      // The candidate centres in range and in the elevation window.
      std::vector<std::pair<double, int>> near;
      for (int j = std::max(0, cj - 1); j <= std::min(bh - 1, cj + 1); ++j)
        for (int i = std::max(0, ci - 1); i <= std::min(bw - 1, ci + 1); ++i)
          for (int q : buckets[static_cast<std::size_t>(j) * bw + i]) {
            const Eigen::Vector3d to = target - centres[q];
            const double d = to.norm();
            if (d < in.min_range || d > max_range) continue;
            const double elevation =
                std::asin(std::clamp(to.z() / d, -1.0, 1.0));
            if (elevation < low || elevation > high) continue;
            near.push_back({d, q});
          }
      // The 32 nearest in order (most observable voxels are seen from one
      // of them), then the rest in bucket order: a full sort per voxel
      // would cost more than the rays.
      const std::size_t head = std::min<std::size_t>(32, near.size());
      std::partial_sort(near.begin(), near.begin() + head, near.end());
      for (const auto& [d, q] : near) {
        const Eigen::Vector3d dir = (target - centres[q]) / d;
        const double t = rays.first_hit(centres[q], dir, d + r);
        if (!std::isfinite(t)) continue;  // passes the voxel without a hit
        const Eigen::Vector3d hit = centres[q] + t * dir;
        if ((hit.array() >= box_lo.array()).all() &&
            (hit.array() <= box_hi.array()).all()) {
          out.observable[v] = 1;
          break;
        }
      }
      if (out.observable[v]) break;
    }
  }
  for (std::uint8_t b : out.observable) out.observable_voxels += b;
  return out;
}

CoverageCount observable_coverage(const std::vector<VoxelState>& states,
                                  const Observability& observability) {
  CoverageCount c;
  const std::size_t n = std::min(states.size(), observability.observable.size());
  for (std::size_t q = 0; q < n; ++q) {
    if (!observability.observable[q]) continue;
    ++c.total;
    c.observed += states[q] == VoxelState::kStrict;
  }
  return c;
}

}  // namespace ts
