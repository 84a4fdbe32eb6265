#pragma once
// Small 2D geometry shared by the modules. Points in metres (any frame, as
// long as all arguments share it).

#include <Eigen/Core>
#include <algorithm>

namespace ts {

// Euclidean distance from p to the segment [a, b] (to a when a == b).
inline double point_segment_distance(const Eigen::Vector2d& p,
                                     const Eigen::Vector2d& a,
                                     const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

}  // namespace ts
