#pragma once
// Synthetic OctoMaps and robot paths for the traj-opt tests: a half-known
// room (known free space with a wall on the left of the path, never
// observed space on its right) and straight or turning base paths.

#include <octomap/OcTree.h>

#include <cmath>
#include <memory>
#include <vector>

#include "core/pose.h"

namespace ts::testing {

// Voxels of `tree` whose centres lie in the box [lo, hi] set to the
// clamping threshold: free (known empty) or occupied.
inline void fill_box(octomap::OcTree& tree, const Eigen::Vector3d& lo,
                     const Eigen::Vector3d& hi, bool occupied) {
  const double r = tree.getResolution();
  const float value =
      occupied ? tree.getClampingThresMaxLog() : tree.getClampingThresMinLog();
  for (double x = lo.x() + r / 2; x < hi.x(); x += r)
    for (double y = lo.y() + r / 2; y < hi.y(); y += r)
      for (double z = lo.z() + r / 2; z < hi.z(); z += r)
        tree.setNodeValue(octomap::point3d(x, y, z), value, true);
}

// Known free space for y in [0, 5] (x in [-4, 8], z in [0, 1.5]) closed by
// an occupied wall at y in [5, 5.2]; everything at y < 0 was never
// observed. Resolution 0.1 m.
inline std::unique_ptr<octomap::OcTree> half_known_room() {
  auto tree = std::make_unique<octomap::OcTree>(0.1);
  fill_box(*tree, {-4, 0, 0}, {8, 5, 1.5}, false);
  fill_box(*tree, {-4, 5, 0}, {8, 5.2, 1.5}, true);
  return tree;
}

// A base path at constant speed along +x at height y, from x0 to x1 in
// `duration` s, one pose per 0.1 s.
inline std::vector<StampedPose> straight_path(double x0, double x1, double y,
                                              double duration) {
  std::vector<StampedPose> path;
  const int n = static_cast<int>(std::round(duration / 0.1));
  for (int i = 0; i <= n; ++i) {
    Pose2D p;
    p.x = x0 + (x1 - x0) * i / n;
    p.y = y;
    p.yaw = 0.0;
    path.push_back({10.0 + duration * i / n, Pose3D::from_2d(p)});
  }
  return path;
}

// A base path on a circle arc (centre c, radius r) from angle a0 to a1
// (radians, counter-clockwise) in `duration` s, heading along the arc.
inline std::vector<StampedPose> arc_path(const Eigen::Vector2d& c, double r,
                                         double a0, double a1,
                                         double duration) {
  std::vector<StampedPose> path;
  const int n = static_cast<int>(std::round(duration / 0.1));
  for (int i = 0; i <= n; ++i) {
    const double a = a0 + (a1 - a0) * i / n;
    Pose2D p;
    p.x = c.x() + r * std::cos(a);
    p.y = c.y() + r * std::sin(a);
    p.yaw = a + (a1 > a0 ? M_PI / 2 : -M_PI / 2);
    path.push_back({duration * i / n, Pose3D::from_2d(p)});
  }
  return path;
}

}  // namespace ts::testing
