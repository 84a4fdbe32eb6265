#include "plan/turn_rate.h"

#include <algorithm>
#include <cmath>

#include "core/geometry2d.h"

namespace ts {
namespace {

// In-place turns are written as poses at most this far apart in time (s),
// so that a camera interpolated between them follows the turn.
constexpr double kTurnPoseSpacing = 0.1;

double yaw(const StampedPose& p) { return p.pose.to_2d().yaw; }

// Maps t through the piecewise-linear map old[k] -> now[k] (rule 3).
double remap(double t, const std::vector<double>& old,
             const std::vector<double>& now) {
  if (old.empty()) return t;
  if (t <= old.front()) return now.front() + (t - old.front());
  if (t >= old.back()) return now.back() + (t - old.back());
  const std::size_t k = static_cast<std::size_t>(
      std::upper_bound(old.begin(), old.end(), t) - old.begin());
  const double span = old[k] - old[k - 1];
  const double u = span > 0.0 ? (t - old[k - 1]) / span : 1.0;
  return now[k - 1] + u * (now[k] - now[k - 1]);
}

}  // namespace

void limit_turn_rate(AdvectedPath* path, double start_yaw, double angular_speed,
                     double sub_step) {
  if (!(angular_speed > 0.0) || !std::isfinite(angular_speed) ||
      path->poses.empty())
    return;
  std::vector<StampedPose>& poses = path->poses;
  const double t0 = poses.front().time;
  std::vector<double> old_times, new_times;
  old_times.reserve(poses.size());
  for (const StampedPose& p : poses) old_times.push_back(p.time);

  // Rule 2 on the original poses, then rule 1 in front of them.
  std::vector<StampedPose> out;
  const double d0 =
      poses.size() > 1 ? wrap_angle_pi(yaw(poses.front()) - start_yaw) : 0;
  const double turn = std::abs(d0) / angular_speed;
  if (turn > 0.0) {
    const int n = std::max(
        1, static_cast<int>(std::ceil(turn / kTurnPoseSpacing - 1e-9)));
    Pose2D base = poses.front().pose.to_2d();
    for (int j = 0; j < n; ++j) {
      base.yaw = wrap_angle_pi(start_yaw + d0 * j / n);
      out.push_back({t0 + turn * j / n, Pose3D::from_2d(base)});
    }
  }
  double t = t0 + turn;
  new_times.push_back(t);
  out.push_back(poses.front());
  out.back().time = t;
  for (std::size_t k = 1; k < poses.size(); ++k) {
    const double nominal = old_times[k] - old_times[k - 1];
    const double need =
        std::abs(wrap_angle_pi(yaw(poses[k]) - yaw(poses[k - 1]))) /
        angular_speed;
    t += std::max(nominal, need);
    new_times.push_back(t);
    out.push_back(poses[k]);
    out.back().time = t;
  }
  // Rule 3. Events at the start keep the start time (the turn is part of
  // what follows them).
  for (PathEvent& e : path->events.events)
    e.time = e.time <= t0 ? e.time : remap(e.time, old_times, new_times);

  // Rule 4.
  const double t_exec = t0 + sub_step;
  path->sub_step_end = out.size() - 1;
  for (std::size_t k = 0; k + 1 < out.size(); ++k) {
    if (out[k].time == t_exec && k > 0) {
      path->sub_step_end = k;
      break;
    }
    if (!(out[k].time < t_exec && t_exec < out[k + 1].time)) continue;
    const double u = (t_exec - out[k].time) / (out[k + 1].time - out[k].time);
    const Pose2D a = out[k].pose.to_2d(), b = out[k + 1].pose.to_2d();
    const Pose2D q{a.x + u * (b.x - a.x), a.y + u * (b.y - a.y),
                   wrap_angle_pi(a.yaw + u * wrap_angle_pi(b.yaw - a.yaw))};
    out.insert(out.begin() + static_cast<std::ptrdiff_t>(k + 1),
               StampedPose{t_exec, Pose3D::from_2d(q)});
    path->sub_step_end = k + 1;
    break;
  }
  poses = std::move(out);
  path->duration = poses.back().time - poses.front().time;
}

StandingTime standing_time(const std::vector<StampedPose>& poses) {
  StandingTime s;
  for (std::size_t k = 1; k < poses.size(); ++k) {
    const double dt = poses[k].time - poses[k - 1].time;
    if (!(dt > 0.0)) continue;
    const double moved =
        (poses[k].pose.translation - poses[k - 1].pose.translation).norm();
    if (moved >= 1e-6) continue;
    const double turned =
        std::abs(wrap_angle_pi(yaw(poses[k]) - yaw(poses[k - 1])));
    (turned > 1e-9 ? s.turning_s : s.waiting_s) += dt;
  }
  return s;
}

}  // namespace ts
