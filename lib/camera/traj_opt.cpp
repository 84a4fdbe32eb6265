#include "camera/traj_opt.h"

#include <octomap/OcTree.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "camera/rmf.h"
#include "camera/workspace.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/geometry2d.h"
#include "core/log.h"
#include "core/parse.h"
#include "io/octomap_io.h"
#include "io/path_events_json.h"
#include "io/tum_trajectory.h"
#include "sim/scan_sim.h"

namespace ts {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
// Pattern positions tried per wanted candidate before a sample gives up
// on finding C free ones (it keeps those it found; none is an error).
constexpr int kPatternOversample = 8;
// A step between output poses may exceed a limit by this relative amount
// (rounding) before it counts as a violation.
constexpr double kLimitSlack = 1e-9;
// Rounds of halving the blend weights of the continuous stage; after the
// last one the weight is 0 (the straight / geodesic fallback).
constexpr int kBlendRounds = 6;

// `n` angles covering [lo, hi]: the centres of n equal bins (n = 1: the
// middle; never the extremes, where half of the view leaves the range),
// listed by increasing distance from `preferred` (stable: the lower
// first), so that best_view, which keeps the first of equal qualities,
// prefers the ready pose's angles.
std::vector<double> angle_samples(double lo, double hi, int n,
                                  double preferred) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(lo + (hi - lo) * (i + 0.5) / n);
  std::stable_sort(v.begin(), v.end(), [&](double a, double b) {
    return std::abs(a - preferred) < std::abs(b - preferred);
  });
  return v;
}

void check_robot_path(const std::vector<StampedPose>& path) {
  const std::string src = "robot path";
  if (path.empty()) throw Error(src, "the robot path has no poses");
  if (path.size() < 2)
    throw Error(src,
                "the robot path has one pose; a camera trajectory needs at "
                "least two (its start and end times)");
  for (std::size_t k = 0; k < path.size(); ++k) {
    const Pose3D& p = path[k].pose;
    const Eigen::Vector3d z = p.rotation * Eigen::Vector3d::UnitZ();
    if (std::abs(p.translation.z()) > 1e-3 || z.z() < 1.0 - 1e-6)
      throw Error(src, "pose " + std::to_string(k + 1) +
                           " is not a floor pose (a robot path has z = 0 "
                           "and turns about +z only)");
  }
  if (!(path.back().time > path.front().time))
    throw Error(src, "the robot path's times do not increase");
}

// The selection's view at sample s as the report lists it.
TrajOptReportSample report_sample(double time, const Pose2D& base,
                                  const std::vector<CandidateView>& cands,
                                  int excluded, int chosen, bool look_at) {
  TrajOptReportSample r;
  r.time = time;
  r.base = base;
  r.candidates = static_cast<int>(cands.size());
  r.excluded = excluded;
  r.chosen = chosen;
  const CandidateView& v = cands[static_cast<std::size_t>(chosen)];
  r.position = v.position;
  r.yaw = v.yaw;
  r.pitch = v.pitch;
  r.quality = v.quality;
  for (const CandidateView& c : cands)
    r.best_quality = std::max(r.best_quality, c.quality);
  r.look_at = look_at;
  return r;
}

void fill_parameters(const TrajOptOptions& o, const SelectionParams& sp,
                     TrajOptReport* r) {
  r->parameters = {{"samples", o.samples},
                   {"candidates", o.candidates},
                   {"omega_v", sp.omega_v},
                   {"omega_l_per_m2", sp.omega_l},
                   {"omega_a_per_rad2", sp.omega_a},
                   {"v_m_mps", o.max_speed},
                   {"a_m_dps", o.max_angular_speed_deg},
                   {"rate_hz", o.rate},
                   {"yaw_samples", o.yaw_samples},
                   {"pitch_samples", o.pitch_samples},
                   {"look_radius_m", o.look_radius}};
}

}  // namespace

void TrajOptOptions::validate() const {
  auto finite_pos = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (samples < 2 || samples > 1000)
    throw Error("--samples", "must be between 2 and 1000 (S)");
  if (candidates < 1 || candidates > 100)
    throw Error("--candidates", "must be between 1 and 100 (C)");
  for (const auto& [name, v] :
       {std::pair<const char*, double>{"--omega-v", omega_v},
        {"--omega-l", omega_l},
        {"--omega-a", omega_a}})
    if (!std::isfinite(v) || v < 0.0)
      throw Error(name, "must be finite and >= 0");
  if (!finite_pos(max_speed)) throw Error("--max-speed", "must be > 0 (m/s)");
  if (!finite_pos(max_angular_speed_deg))
    throw Error("--max-angular-speed", "must be > 0 (degrees/s)");
  if (!finite_pos(rate) || rate > 1000.0)
    throw Error("--rate", "must be in (0, 1000] poses per second");
  if (yaw_samples < 1 || yaw_samples > 360)
    throw Error("--yaw-samples", "must be between 1 and 360");
  if (pitch_samples < 1 || pitch_samples > 180)
    throw Error("--pitch-samples", "must be between 1 and 180");
  if (!std::isfinite(look_radius) || look_radius < 0.0)
    throw Error("--look-radius", "must be finite and >= 0 (m)");
  if (tangents != "paper" && tangents != "central")
    throw Error("--tangents", "must be 'paper' or 'central'");
}

SelectionParams TrajOptOptions::selection(double dt) const {
  SelectionParams p;
  p.omega_v = omega_v;
  p.omega_l = no_smoothing ? 0.0 : omega_l;
  p.omega_a = no_smoothing ? 0.0 : omega_a;
  p.max_speed = max_speed;
  p.max_angular_speed = max_angular_speed_deg * kDegToRad;
  p.dt = dt;
  return p;
}

void measure_speeds(const std::vector<StampedPose>& poses, double* max_speed,
                    double* max_angular_speed) {
  double v = 0.0, w = 0.0;
  for (std::size_t k = 0; k + 1 < poses.size(); ++k) {
    const double dt = poses[k + 1].time - poses[k].time;
    if (!(dt > 0.0)) continue;
    v = std::max(
        v, (poses[k + 1].pose.translation - poses[k].pose.translation).norm() /
               dt);
    w = std::max(
        w, poses[k].pose.rotation.angularDistance(poses[k + 1].pose.rotation) /
               dt);
  }
  *max_speed = v;
  *max_angular_speed = w;
}

std::vector<StampedPose> fixed_camera_trajectory(
    const std::vector<StampedPose>& robot_path, const CameraMount& mount,
    double rate) {
  check_robot_path(robot_path);
  std::vector<StampedPose> out = frame_poses(robot_path, rate, "robot path");
  for (StampedPose& f : out)
    f.pose = camera_to_world(base_pose_2d(f.pose), mount);
  return out;
}

std::vector<Eigen::Vector3d> knot_tangents(const std::vector<double>& t,
                                           const std::vector<CandidateView>& v,
                                           const std::string& rule) {
  const std::size_t n = v.size();
  std::vector<Eigen::Vector3d> m(n, Eigen::Vector3d::Zero());
  if (n < 2) return m;
  for (std::size_t s = 0; s < n; ++s) {
    const std::size_t a = s == 0 ? 0 : s - 1, b = s + 1 == n ? s : s + 1;
    const Eigen::Vector3d d = (v[b].position - v[a].position) / (t[b] - t[a]);
    if (rule == "central") {
      m[s] = d;
      continue;
    }
    const Eigen::Vector3d look = v[s].rotation * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d side = look.cross(Eigen::Vector3d::UnitZ());
    const double speed = d.norm();
    if (side.norm() < 1e-6 || speed < 1e-12) {
      m[s] = d;  // a vertical optical axis leaves no direction; at rest
      continue;
    }
    // The paper's direction u (signed along the motion), weighted by how
    // much of the motion it carries, c = |cos(d, u)|; the rest the motion's
    // own direction. Length: the central-difference speed.
    const Eigen::Vector3d u = side.normalized();
    const double along = d.dot(u) / speed;  // cos(d, u)
    const double c = std::abs(along);
    const Eigen::Vector3d dir =
        (std::copysign(c, along) * u + (1.0 - c) * (d / speed)).normalized();
    m[s] = speed * dir;
  }
  return m;
}

std::vector<StampedPose> interpolate_views(
    const std::vector<double>& kt, const std::vector<CandidateView>& views,
    const std::vector<StampedPose>& base_frames, const ArmWorkspace* workspace,
    double max_speed, double max_angular_speed, const std::string& tangents,
    TrajOptReport* report) {
  const std::size_t n = views.size();
  if (n < 2 || kt.size() != n)
    throw Error("", "interpolation needs two or more views with their times");
  const std::size_t nseg = n - 1, nf = base_frames.size();
  const std::vector<Eigen::Vector3d> m = knot_tangents(kt, views, tangents);

  // The segment and its parameter of every output frame.
  std::vector<std::size_t> seg(nf);
  std::vector<double> tau(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    const double t = base_frames[f].time;
    std::size_t k = static_cast<std::size_t>(
        std::upper_bound(kt.begin(), kt.end(), t) - kt.begin());
    k = k == 0 ? 0 : std::min(k - 1, nseg - 1);
    seg[f] = k;
    tau[f] = std::clamp((t - kt[k]) / (kt[k + 1] - kt[k]), 0.0, 1.0);
  }
  auto segment = [&](std::size_t k, double lambda) {
    HermiteSegment h;
    h.p0 = views[k].position;
    h.p1 = views[k + 1].position;
    h.duration = kt[k + 1] - kt[k];
    const Eigen::Vector3d chord = (h.p1 - h.p0) / h.duration;
    h.m0 = lambda * m[k] + (1.0 - lambda) * chord;
    h.m1 = lambda * m[k + 1] + (1.0 - lambda) * chord;
    return h;
  };
  auto halve = [](double& w) { w = w > 1.0 / 16.0 ? 0.5 * w : 0.0; };

  // Positions: Hermite, projected into Psi, blended until within v_m.
  std::vector<double> lambda(nseg, 1.0);
  std::vector<Eigen::Vector3d> pos(nf);
  std::vector<Pose2D> base(nf);
  for (std::size_t f = 0; f < nf; ++f)
    base[f] = base_pose_2d(base_frames[f].pose);
  int projected = 0;
  double max_projection = 0.0;
  for (int round = 0;; ++round) {
    projected = 0;
    max_projection = 0.0;
    for (std::size_t f = 0; f < nf; ++f) {
      Eigen::Vector3d q = segment(seg[f], lambda[seg[f]]).position(tau[f]);
      if (workspace) {
        const Eigen::Vector3d b = world_to_base(base[f], q);
        if (!workspace_contains_position(*workspace, b, 0.0)) {
          const Eigen::Vector3d w =
              base_to_world(base[f], project_into_workspace(*workspace, b));
          ++projected;
          max_projection = std::max(max_projection, (w - q).norm());
          q = w;
        }
      }
      pos[f] = q;
    }
    std::vector<char> bad(nseg, 0);
    bool any = false;
    for (std::size_t f = 0; f + 1 < nf; ++f) {
      const double dt = base_frames[f + 1].time - base_frames[f].time;
      if ((pos[f + 1] - pos[f]).norm() > max_speed * dt * (1.0 + kLimitSlack)) {
        bad[seg[f]] = bad[seg[f + 1]] = 1;
        any = true;
      }
    }
    if (!any || round == kBlendRounds) break;
    bool changed = false;
    for (std::size_t k = 0; k < nseg; ++k)
      if (bad[k] && lambda[k] > 0.0) {
        halve(lambda[k]);
        changed = true;
      }
    if (!changed) break;
  }

  // Orientations: RMF along each segment, blended towards the geodesic.
  std::vector<std::vector<std::size_t>> frames_of(nseg);
  for (std::size_t f = 0; f < nf; ++f) frames_of[seg[f]].push_back(f);
  std::vector<std::vector<Eigen::Quaterniond>> rmf(nseg);
  for (std::size_t k = 0; k < nseg; ++k) {
    std::vector<double> taus;
    for (std::size_t f : frames_of[k]) taus.push_back(tau[f]);
    rmf[k] = rmf_orientations(views[k].rotation, views[k + 1].rotation, taus);
  }
  std::vector<double> mu(nseg, 1.0);
  std::vector<Eigen::Quaterniond> rot(nf);
  for (int round = 0;; ++round) {
    for (std::size_t k = 0; k < nseg; ++k)
      for (std::size_t i = 0; i < frames_of[k].size(); ++i) {
        const std::size_t f = frames_of[k][i];
        const Eigen::Quaterniond geo =
            views[k].rotation.slerp(tau[f], views[k + 1].rotation);
        rot[f] = geo.slerp(mu[k], rmf[k][i]).normalized();
      }
    std::vector<char> bad(nseg, 0);
    bool any = false;
    for (std::size_t f = 0; f + 1 < nf; ++f) {
      const double dt = base_frames[f + 1].time - base_frames[f].time;
      if (rot[f].angularDistance(rot[f + 1]) >
          max_angular_speed * dt * (1.0 + kLimitSlack)) {
        bad[seg[f]] = bad[seg[f + 1]] = 1;
        any = true;
      }
    }
    if (!any || round == kBlendRounds) break;
    bool changed = false;
    for (std::size_t k = 0; k < nseg; ++k)
      if (bad[k] && mu[k] > 0.0) {
        halve(mu[k]);
        changed = true;
      }
    if (!changed) break;
  }

  std::vector<StampedPose> out(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    out[f].time = base_frames[f].time;
    out[f].pose.translation = pos[f];
    out[f].pose.rotation = rot[f];
  }
  if (report) {
    report->reduced_position_segments = static_cast<int>(std::count_if(
        lambda.begin(), lambda.end(), [](double l) { return l < 1.0; }));
    report->reduced_orientation_segments = static_cast<int>(
        std::count_if(mu.begin(), mu.end(), [](double l) { return l < 1.0; }));
    report->projected_frames = projected;
    report->max_projection = max_projection;
    int violations = 0;
    for (std::size_t f = 0; f + 1 < nf; ++f) {
      const double dt = out[f + 1].time - out[f].time;
      if ((pos[f + 1] - pos[f]).norm() > max_speed * dt * (1.0 + kLimitSlack) ||
          rot[f].angularDistance(rot[f + 1]) >
              max_angular_speed * dt * (1.0 + kLimitSlack))
        ++violations;
    }
    report->speed_violations = violations;
  }
  return out;
}

CameraTrajectory optimise_camera_trajectory(
    const std::vector<StampedPose>& robot_path, const EntropyVolume& volume,
    const RobotProfile& robot, const CameraProfile& camera,
    const std::vector<PathEvent>& events, const TrajOptOptions& o) {
  o.validate();
  check_robot_path(robot_path);
  CameraTrajectory result;
  TrajOptReport& rep = result.report;
  rep.robot = robot.name;
  rep.camera = camera.name;
  rep.rate = o.rate;
  const std::vector<StampedPose> frames =
      frame_poses(robot_path, o.rate, "robot path");

  const int S = o.samples;
  const double t0 = robot_path.front().time, t1 = robot_path.back().time;
  const double dt = (t1 - t0) / (S - 1);
  rep.sample_dt = dt;
  SelectionParams sp = o.selection(dt);
  fill_parameters(o, sp, &rep);
  std::vector<double> times(S);
  std::vector<Pose2D> bases(S);
  for (int s = 0; s < S; ++s) {
    times[s] = s + 1 == S ? t1 : t0 + s * dt;
    bases[s] = base_pose_2d(interpolate_pose(robot_path, times[s]));
  }
  for (const PathEvent& e : events)
    if (e.type == PathEventType::kEntersUnknown) ++rep.look_at_events;

  const bool fixed = o.fixed_camera ||
                     robot.mounting == CameraMounting::kFixed ||
                     !robot.workspace;
  if (fixed) {
    rep.mode = "fixed";
    rep.reason = o.fixed_camera
                     ? "--fixed-camera: the camera keeps its mount on the base"
                     : "robot profile " + robot.name + " has a fixed camera";
    result.poses = fixed_camera_trajectory(robot_path, robot.mount, o.rate);
    // The fixed camera's views at the path samples, for comparison.
    for (int s = 0; s < S; ++s) {
      const Pose3D p = camera_to_world(bases[s], robot.mount);
      const Eigen::Vector3d look = p.rotation * Eigen::Vector3d::UnitZ();
      const CandidateView v =
          make_candidate(p.translation, std::atan2(look.y(), look.x()),
                         std::asin(std::clamp(-look.z(), -1.0, 1.0)),
                         view_quality(volume, camera.intrinsics, p));
      rep.samples.push_back(
          report_sample(times[s], bases[s], {v}, 0, 0, false));
      rep.quality_sum += v.quality;
    }
    rep.energy = -sp.omega_v * rep.quality_sum;
    rep.max_speed = sp.max_speed;
    rep.max_angular_speed = sp.max_angular_speed;
  } else {
    rep.mode = "optimised";
    rep.reason = "eye-in-hand robot " + robot.name +
                 ": views selected by eq. 8 inside the arm workspace";
    const ArmWorkspace& ws = *robot.workspace;
    const std::vector<Eigen::Vector3d> pattern = workspace_pattern(
        ws, robot.mount.position, o.candidates * kPatternOversample);
    const std::vector<double> yaws =
        angle_samples(ws.min_yaw, ws.max_yaw, o.yaw_samples, robot.mount.yaw);
    const std::vector<double> pitches = angle_samples(
        ws.min_pitch, ws.max_pitch, o.pitch_samples, robot.mount.pitch);

    // Free candidate positions per sample (serial: cheap lookups).
    CandidateSets cands(S);
    std::vector<int> excluded(S, 0);
    std::vector<int> look_target(S, -1);
    std::vector<char> ready_free(S, 0);  // candidate 0 is the ready pose
    for (int s = 0; s < S; ++s) {
      for (const Eigen::Vector3d& b : pattern) {
        if (static_cast<int>(cands[s].size()) == o.candidates) break;
        const Eigen::Vector3d q = base_to_world(bases[s], b);
        if (volume.occupied(q)) {
          ++excluded[s];
          continue;
        }
        if (&b == &pattern.front()) ready_free[s] = 1;
        CandidateView v;
        v.position = q;
        cands[s].push_back(v);
      }
      if (cands[s].empty())
        throw Error("map",
                    "no free candidate camera position in the arm "
                    "workspace at path sample " +
                        std::to_string(s) + " (t = " + format_double(times[s]) +
                        " s): all " + std::to_string(pattern.size()) +
                        " pattern positions lie in occupied voxels");
      double nearest = o.look_radius;
      for (std::size_t e = 0; e < events.size(); ++e) {
        if (events[e].type != PathEventType::kEntersUnknown) continue;
        const double d = (bases[s].position() - events[e].target).norm();
        if (d < nearest) {
          nearest = d;
          look_target[s] = static_cast<int>(e);
        }
      }
    }
    // Viewing angles, in parallel over all (sample, candidate) items; each
    // item writes its own slot, so the result does not depend on threads.
    std::vector<std::pair<int, int>> items;
    for (int s = 0; s < S; ++s)
      for (int c = 0; c < static_cast<int>(cands[s].size()); ++c)
        items.emplace_back(s, c);
#pragma omp parallel for schedule(dynamic)
    for (std::size_t i = 0; i < items.size(); ++i) {
      const auto [s, c] = items[i];
      CandidateView& v = cands[s][c];
      const Pose2D& b = bases[s];
      double yaw = 0.0, pitch = 0.0, quality = 0.0;
      if (look_target[s] >= 0) {
        const Eigen::Vector2d u = events[look_target[s]].target;
        const double rel =
            std::clamp(wrap_angle_pi(std::atan2(u.y() - v.position.y(),
                                                u.x() - v.position.x()) -
                                     b.yaw),
                       ws.min_yaw, ws.max_yaw);
        const double d = (u - v.position.head<2>()).norm();
        pitch = std::clamp(std::atan2(v.position.z() - 0.5 * robot.height, d),
                           ws.min_pitch, ws.max_pitch);
        yaw = b.yaw + rel;
        quality = view_quality(volume, camera.intrinsics,
                               optical_pose(v.position, yaw, pitch));
      } else if (c == 0 && ready_free[s]) {
        // The ready pose keeps its orientation: a chain of ready poses
        // moves with the base, so it stays feasible whenever the base's
        // own motion is within the limits.
        yaw = b.yaw + robot.mount.yaw;
        pitch = robot.mount.pitch;
        quality = view_quality(volume, camera.intrinsics,
                               optical_pose(v.position, yaw, pitch));
      } else {
        std::vector<double> wy;
        wy.reserve(yaws.size());
        for (double y : yaws) wy.push_back(b.yaw + y);
        const BestView best =
            best_view(volume, camera.intrinsics, v.position, wy, pitches);
        yaw = best.yaw;
        pitch = best.pitch;
        quality = best.quality;
      }
      v = make_candidate(v.position, wrap_angle_pi(yaw), pitch, quality);
    }

    Selection sel = select_views(cands, sp);
    rep.relaxation = 1.0;
    if (!sel.feasible) {
      // The smallest common factor on (v_m, a_m) leaving a feasible chain,
      // enlarged by a few ulps so rounding in the ratio cannot undo it.
      const double k = minimal_speed_relaxation(cands, sp) * (1.0 + 1e-12);
      rep.relaxed = true;
      rep.relaxation = k;
      sp.max_speed *= k;
      sp.max_angular_speed *= k;
      sel = select_views(cands, sp);
      if (!sel.feasible)
        throw Error("", "internal: the relaxed view selection is infeasible");
      log_warning(
          "no camera trajectory meets v_m = " + format_double(o.max_speed) +
          " m/s and a_m = " + format_double(o.max_angular_speed_deg) +
          " deg/s; both relaxed by a factor " + format_double(k));
    }
    rep.max_speed = sp.max_speed;
    rep.max_angular_speed = sp.max_angular_speed;
    rep.quality_sum = sel.terms.quality;
    rep.linear = sel.terms.linear;
    rep.angular = sel.terms.angular;
    rep.energy = sel.terms.energy;
    std::vector<CandidateView> chosen;
    for (int s = 0; s < S; ++s) {
      chosen.push_back(cands[s][sel.chosen[s]]);
      rep.samples.push_back(report_sample(times[s], bases[s], cands[s],
                                          excluded[s], sel.chosen[s],
                                          look_target[s] >= 0));
    }
    result.poses = interpolate_views(times, chosen, frames, &ws, sp.max_speed,
                                     sp.max_angular_speed, o.tangents, &rep);
  }
  rep.frames = static_cast<int>(result.poses.size());
  measure_speeds(result.poses, &rep.measured_max_speed,
                 &rep.measured_max_angular_speed);
  if (fixed) {
    int violations = 0;
    for (std::size_t f = 0; f + 1 < result.poses.size(); ++f) {
      const double d = result.poses[f + 1].time - result.poses[f].time;
      const Pose3D& a = result.poses[f].pose;
      const Pose3D& b = result.poses[f + 1].pose;
      if ((b.translation - a.translation).norm() >
              rep.max_speed * d * (1.0 + kLimitSlack) ||
          a.rotation.angularDistance(b.rotation) >
              rep.max_angular_speed * d * (1.0 + kLimitSlack))
        ++violations;
    }
    rep.speed_violations = violations;
  }
  return result;
}

std::string optimise_camera_trajectory_file(const TrajOptFiles& files,
                                            const TrajOptOptions& options,
                                            const ViewQualityOptions& quality,
                                            const std::string& provenance) {
  options.validate();
  quality.validate();
  check_not_input(files.output, {files.path, files.map, files.events});
  if (!files.report.empty()) {
    check_not_input(files.report, {files.path, files.map, files.events});
    if (files.report == files.output)
      throw Error(files.report, "the report and the trajectory are one file");
  }
  const auto start = std::chrono::steady_clock::now();
  const std::vector<StampedPose> path = read_tum(files.path);
  try {
    check_robot_path(path);
  } catch (const Error& e) {
    throw Error(files.path, e.what());
  }
  const RobotProfile robot = load_robot_profile(files.robot);
  const CameraProfile camera =
      load_camera_profile(files.camera.empty() ? robot.camera : files.camera);
  std::vector<PathEvent> events;
  if (!files.events.empty())
    events = read_path_events_json(files.events).events;
  const OctreeFile map = read_octree(files.map);
  ViewQualityOptions vq = quality;
  vq.robot_height = robot.height;
  const EntropyVolume volume(*map.tree, vq);
  const auto loaded = std::chrono::steady_clock::now();

  CameraTrajectory traj;
  try {
    traj = optimise_camera_trajectory(path, volume, robot, camera, events,
                                      options);
  } catch (const Error& e) {
    if (e.file() == "robot path") throw Error(files.path, e.what());
    if (e.file() == "map") throw Error(files.map, e.what());
    throw;
  }
  const auto done = std::chrono::steady_clock::now();
  TrajOptReport& rep = traj.report;
  rep.path = files.path;
  rep.map = files.map;
  rep.events = files.events;
  rep.output = files.output;
  rep.provenance = provenance;

  write_tum(files.output, traj.poses, {"provenance: " + provenance});
  if (!files.report.empty()) write_traj_opt_report(files.report, rep);
  auto ms = [](auto a, auto b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  log_info(rep.mode + " camera trajectory: " + std::to_string(rep.frames) +
           " poses; load " + format_double(std::round(ms(start, loaded))) +
           " ms, optimise " + format_double(std::round(ms(loaded, done))) +
           " ms");

  nlohmann::ordered_json j;
  j["output"] = files.output;
  j["report"] = files.report.empty() ? nlohmann::ordered_json()
                                     : nlohmann::ordered_json(files.report);
  j["mode"] = rep.mode;
  j["robot"] = rep.robot;
  j["frames"] = rep.frames;
  j["rate_hz"] = rep.rate;
  j["samples"] = rep.samples.size();
  j["energy"] = rep.energy;
  j["quality_sum"] = rep.quality_sum;
  j["relaxed"] = rep.relaxed;
  j["relaxation"] = rep.relaxation;
  j["look_at_samples"] =
      std::count_if(rep.samples.begin(), rep.samples.end(),
                    [](const TrajOptReportSample& s) { return s.look_at; });
  j["max_speed_mps"] = rep.measured_max_speed;
  j["max_angular_speed_dps"] = rep.measured_max_angular_speed / kDegToRad;
  j["speed_violations"] = rep.speed_violations;
  return j.dump(2);
}

}  // namespace ts
