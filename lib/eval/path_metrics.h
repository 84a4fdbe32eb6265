#pragma once
// Metrics of a robot path (path.tum: the base on the floor, z = 0): travel
// distance, scanning (robot) time and smoothness as the mean absolute
// angular acceleration of §7.1 / Fig. 13.
//
// Angular acceleration (our exact definition):
//  1. the path's (t, x, y) is resampled uniformly in time, t_j = t_0 + j dt
//     (j = 0..N, t_N <= last time), positions linearly interpolated between
//     the poses around t_j;
//  2. heading from the path tangent by central differences,
//     theta_j = atan2(y_{j+1} - y_{j-1}, x_{j+1} - x_{j-1}) (j = 1..N-1),
//     unwrapped to a continuous angle; where the robot stands (the chord is
//     shorter than 1e-9 m) the heading is carried over from the previous
//     sample (the first defined heading backwards);
//  3. alpha_j = (theta_{j+1} - 2 theta_j + theta_{j-1}) / dt^2 (j = 2..N-2),
//     rad/s^2; the metric is the mean of |alpha_j|.
// A straight line or a circle at constant speed gives 0; the sinusoid
// y = A sin(k x) driven at constant dx/dt = v gives 2 A k^3 v^2 / pi over
// whole periods (theta' swings monotonically between +-A k^2 v twice a
// period 2 pi / (k v)). The default dt is the paper's sub-step (4 s / 10):
// finer than the pose spacing, a piecewise-linear path's corners would
// dominate.

#include <cstddef>
#include <vector>

#include "core/pose.h"

namespace ts {

struct PathMetrics {
  std::size_t poses = 0;
  double travel_m = 0.0;     // sum of the x-y segment lengths, metres
  double duration_s = 0.0;   // last time - first time, seconds
  double mean_speed = 0.0;   // travel / duration, m/s (0 when no duration)
  double resample_dt = 0.0;  // seconds
  std::size_t angular_samples = 0;             // alpha_j averaged
  double mean_abs_angular_acceleration = 0.0;  // rad/s^2
};

// Throws ts::Error(source, ...) when a time is before the previous pose's,
// or dt <= 0. A pose at the same time as the previous one counts for the
// travel but is left out of the resampling (the first of them is used). A path
// of fewer than 5 resampled points has no angular acceleration samples (0).
// `source` names the file in errors.
PathMetrics path_metrics(const std::vector<StampedPose>& path,
                         double resample_dt, const std::string& source);

// Sum of the 3D segment lengths (camera trajectories), metres.
double path_length_3d(const std::vector<StampedPose>& path);

}  // namespace ts
