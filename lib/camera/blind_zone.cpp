#include "camera/blind_zone.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ts {

double floor_blind_radius(const CameraMount& mount,
                          const CameraIntrinsics& intrinsics) {
  constexpr double kHalfPi = 1.57079632679489661923;
  const double z = mount.position.z();  // camera height above the floor
  // Down-angles (below the horizon) of the optical axis and of the lowest
  // ray of the central column.
  const double axis = mount.pitch;
  const double fy = std::abs(intrinsics.fy);
  const double lowest =
      axis + std::atan((intrinsics.height - 0.5 - intrinsics.cy) / fy);
  if (!(lowest > 0.0)) return std::numeric_limits<double>::infinity();
  // The ray at down-angle b meets the floor at horizontal distance
  // z / tan(b), at z-depth z cos(b - axis) / sin(b); both fall as b grows,
  // so the nearest visible floor is at the largest b <= lowest (and < 90
  // degrees: past the vertical the column looks back under the camera)
  // whose depth is still >= min_range.
  const double top = std::min(lowest, kHalfPi);
  auto depth = [&](double b) { return z * std::cos(b - axis) / std::sin(b); };
  double b = top;
  if (depth(top) < intrinsics.min_range) {
    // depth(b) falls with b: bisect for depth(b) = min_range on
    // (lo, top], where lo is the horizon side.
    double lo = std::max(1e-9, std::min(axis, top)), hi = top;
    if (depth(lo) < intrinsics.min_range)
      return std::numeric_limits<double>::infinity();
    for (int k = 0; k < 100; ++k) {
      const double mid = 0.5 * (lo + hi);
      (depth(mid) >= intrinsics.min_range ? lo : hi) = mid;
    }
    b = lo;
  }
  const double reach = z / std::tan(b);  // from below the camera, ahead
  const double x = mount.position.x() + reach * std::cos(mount.yaw);
  const double y = mount.position.y() + reach * std::sin(mount.yaw);
  return std::hypot(x, y);
}

}  // namespace ts
