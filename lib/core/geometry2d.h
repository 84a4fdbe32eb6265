#pragma once
// Small 2D geometry shared by the modules. Points in metres (any frame, as
// long as all arguments share it).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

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

// An angle (radians) wrapped to (-pi, pi].
inline double wrap_angle_pi(double a) {
  constexpr double kTwoPi = 6.283185307179586476925;
  a = std::fmod(a, kTwoPi);
  if (a <= -0.5 * kTwoPi) a += kTwoPi;
  if (a > 0.5 * kTwoPi) a -= kTwoPi;
  return a;
}

// An angle (radians) wrapped to [0, 2 pi).
inline double wrap_angle_2pi(double a) {
  constexpr double kTwoPi = 6.283185307179586476925;
  a = std::fmod(a, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  if (a >= kTwoPi) a -= kTwoPi;
  return a;
}

// Length of a polyline (metres): the sum of its segment lengths.
inline double polyline_length(const std::vector<Eigen::Vector2d>& line) {
  double l = 0.0;
  for (std::size_t k = 1; k < line.size(); ++k)
    l += (line[k] - line[k - 1]).norm();
  return l;
}

}  // namespace ts
