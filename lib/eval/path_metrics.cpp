#include "eval/path_metrics.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/parse.h"

namespace ts {

PathMetrics path_metrics(const std::vector<StampedPose>& path,
                         double resample_dt, const std::string& source) {
  if (!(resample_dt > 0.0) || !std::isfinite(resample_dt))
    throw Error(source, "the resampling step must be > 0 s");
  PathMetrics m;
  m.poses = path.size();
  m.resample_dt = resample_dt;
  if (path.empty()) return m;
  // Poses with the time of the previous one (a step's first pose repeating
  // the last one, or times equal after the file's rounding) add their
  // travel but are not resampled.
  std::vector<StampedPose> timed{path.front()};
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (path[i].time < path[i - 1].time)
      throw Error(source, "pose " + std::to_string(i) + ": time " +
                              format_double(path[i].time) +
                              " is before the previous pose's " +
                              format_double(path[i - 1].time));
    m.travel_m += (path[i].pose.translation.head<2>() -
                   path[i - 1].pose.translation.head<2>())
                      .norm();
    if (path[i].time > timed.back().time) timed.push_back(path[i]);
  }
  m.duration_s = path.back().time - path.front().time;
  m.mean_speed = m.duration_s > 0.0 ? m.travel_m / m.duration_s : 0.0;

  // 1. Uniform resampling in time.
  const double t0 = path.front().time;
  const std::size_t n =
      static_cast<std::size_t>(std::floor(m.duration_s / resample_dt + 1e-9));
  std::vector<Eigen::Vector2d> p(n + 1);
  std::size_t seg = 0;
  for (std::size_t j = 0; j <= n; ++j) {
    const double t = t0 + j * resample_dt;
    while (seg + 2 < timed.size() && timed[seg + 1].time < t) ++seg;
    if (timed.size() == 1) {
      p[j] = timed[0].pose.translation.head<2>();
      continue;
    }
    const StampedPose& a = timed[seg];
    const StampedPose& b = timed[seg + 1];
    const double s = std::clamp((t - a.time) / (b.time - a.time), 0.0, 1.0);
    p[j] = (1.0 - s) * a.pose.translation.head<2>() +
           s * b.pose.translation.head<2>();
  }
  if (n + 1 < 5) return m;

  // 2. Headings by central differences, unwrapped; standing keeps heading.
  std::vector<double> theta(n + 1, 0.0);
  std::vector<char> defined(n + 1, 0);
  for (std::size_t j = 1; j < n; ++j) {
    const Eigen::Vector2d d = p[j + 1] - p[j - 1];
    if (d.norm() < 1e-9) continue;
    theta[j] = std::atan2(d.y(), d.x());
    defined[j] = 1;
  }
  std::size_t first = 1;
  while (first < n && !defined[first]) ++first;
  if (first >= n) return m;  // never moved: no heading, no acceleration
  for (std::size_t j = 1; j < first; ++j) theta[j] = theta[first];
  for (std::size_t j = first + 1; j < n; ++j) {
    if (!defined[j]) {
      theta[j] = theta[j - 1];
      continue;
    }
    double step = theta[j] - theta[j - 1];
    step = std::remainder(step, 2.0 * M_PI);  // into [-pi, pi]
    theta[j] = theta[j - 1] + step;
  }

  // 3. Second differences.
  double sum = 0.0;
  for (std::size_t j = 2; j + 2 <= n; ++j) {
    sum += std::abs(theta[j + 1] - 2.0 * theta[j] + theta[j - 1]);
    ++m.angular_samples;
  }
  if (m.angular_samples > 0)
    m.mean_abs_angular_acceleration =
        sum / (resample_dt * resample_dt) / m.angular_samples;
  return m;
}

double path_length_3d(const std::vector<StampedPose>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i)
    length += (path[i].pose.translation - path[i - 1].pose.translation).norm();
  return length;
}

}  // namespace ts
