#include "camera/workspace.h"

#include <algorithm>
#include <cmath>

namespace ts {
namespace {

// The radical inverse of `index` in `base`: the Halton coordinate, [0, 1).
double radical_inverse(int index, int base) {
  double result = 0.0, f = 1.0 / base;
  for (int i = index; i > 0; i /= base) {
    result += f * (i % base);
    f /= base;
  }
  return result;
}

}  // namespace

std::vector<Eigen::Vector3d> workspace_pattern(const ArmWorkspace& w,
                                               const Eigen::Vector3d& ready,
                                               int count) {
  std::vector<Eigen::Vector3d> out;
  if (count <= 0) return out;
  out.push_back(ready);
  const double r0 = w.min_radius * w.min_radius,
               r1 = w.max_radius * w.max_radius;
  for (int i = 1; static_cast<int>(out.size()) < count; ++i) {
    const double r = std::sqrt(r0 + radical_inverse(i, 2) * (r1 - r0));
    const double b =
        w.min_bearing + radical_inverse(i, 3) * (w.max_bearing - w.min_bearing);
    const double z =
        w.min_height + radical_inverse(i, 5) * (w.max_height - w.min_height);
    out.emplace_back(r * std::cos(b), r * std::sin(b), z);
  }
  return out;
}

bool workspace_contains_position(const ArmWorkspace& w,
                                 const Eigen::Vector3d& p, double tol) {
  const double r = std::hypot(p.x(), p.y());
  const double b = r > 0.0 ? std::atan2(p.y(), p.x()) : 0.0;
  const bool bearing_ok =
      r <= tol || (b >= w.min_bearing - tol && b <= w.max_bearing + tol);
  return r >= w.min_radius - tol && r <= w.max_radius + tol && bearing_ok &&
         p.z() >= w.min_height - tol && p.z() <= w.max_height + tol;
}

Eigen::Vector3d project_into_workspace(const ArmWorkspace& w,
                                       const Eigen::Vector3d& p) {
  const double r0 = std::hypot(p.x(), p.y());
  const double b0 = r0 > 0.0 ? std::atan2(p.y(), p.x()) : 0.0;
  const double r = std::clamp(r0, w.min_radius, w.max_radius);
  const double b = std::clamp(b0, w.min_bearing, w.max_bearing);
  const double z = std::clamp(p.z(), w.min_height, w.max_height);
  if (r == r0 && b == b0) return {p.x(), p.y(), z};  // keep the exact bits
  return {r * std::cos(b), r * std::sin(b), z};
}

Pose2D base_pose_2d(const Pose3D& base) {
  const Eigen::Vector3d x = base.rotation * Eigen::Vector3d::UnitX();
  Pose2D p;
  p.x = base.translation.x();
  p.y = base.translation.y();
  p.yaw = std::atan2(x.y(), x.x());
  return p;
}

Eigen::Vector3d base_to_world(const Pose2D& base, const Eigen::Vector3d& p) {
  const double c = std::cos(base.yaw), s = std::sin(base.yaw);
  return {base.x + c * p.x() - s * p.y(), base.y + s * p.x() + c * p.y(),
          p.z()};
}

Eigen::Vector3d world_to_base(const Pose2D& base, const Eigen::Vector3d& p) {
  const double c = std::cos(base.yaw), s = std::sin(base.yaw);
  const double dx = p.x() - base.x, dy = p.y() - base.y;
  return {c * dx + s * dy, -s * dx + c * dy, p.z()};
}

}  // namespace ts
