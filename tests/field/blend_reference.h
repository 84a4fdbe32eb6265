#pragma once
// The normalised Gaussian blend of lib/field/key_frame.h evaluated the
// direct way, for tests and benchmarks: at point p, over ALL constraints in
// index order (no spatial index), with the same cut-off rule (cutoff <= 0:
// none), in double. Cost O(constraints) per point.

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <vector>

#include "field/key_frame.h"

namespace ts::testing {

inline Eigen::Vector2d blend_at(const std::vector<KeyFrameConstraint>& cs,
                                const Eigen::Vector2d& p, double sigma,
                                double cutoff) {
  auto d2 = [&](const KeyFrameConstraint& c) {
    const double dx = c.position.x() - p.x(), dy = c.position.y() - p.y();
    return dx * dx + dy * dy;
  };
  double dmin2 = std::numeric_limits<double>::infinity();
  for (const auto& c : cs) dmin2 = std::min(dmin2, d2(c));
  double t11 = 0, t12 = 0, w = 0;
  for (const auto& c : cs) {
    const double excess = d2(c) - dmin2;
    if (cutoff > 0 && excess > cutoff * (sigma * sigma)) continue;
    const double wi = std::exp(-excess * (1.0 / (sigma * sigma)));
    t11 += wi * c.doubled.x();
    t12 += wi * c.doubled.y();
    w += wi;
  }
  return {t11 / w, t12 / w};
}

}  // namespace ts::testing
