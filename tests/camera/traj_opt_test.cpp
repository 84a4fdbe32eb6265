// optimise_camera_trajectory (camera/traj_opt.h) on synthetic OctoMaps:
// speed limits at the output rate, the arm workspace, turning towards
// unknown space, look first (also for events after the path's end), the
// Hermite tangent rule and a forward-looking camera that does not stall,
// the fixed camera, determinism, bad input.

#include "camera/traj_opt.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "camera/synthetic_map.h"
#include "camera/workspace.h"
#include "core/error.h"
#include "sim/scan_sim.h"

namespace ts {
namespace {

using testing::half_known_room;
using testing::straight_path;

struct Fixture {
  std::unique_ptr<octomap::OcTree> tree = half_known_room();
  RobotProfile fetch = load_robot_profile("fetch");
  CameraProfile kinect = load_camera_profile("kinect-v1");
  EntropyVolume volume{*tree, quality_options()};

  ViewQualityOptions quality_options() const {
    ViewQualityOptions q;
    q.robot_height = 1.5;
    q.ray_columns = 16;  // coarse rays keep the tests fast
    q.ray_rows = 12;
    return q;
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

double relative_yaw(const Pose3D& camera, const Pose2D& base) {
  const Eigen::Vector3d f = camera.rotation * Eigen::Vector3d::UnitZ();
  return std::remainder(std::atan2(f.y(), f.x()) - base.yaw, 2 * M_PI);
}

// How far (radians) sample s's yaw is from looking at `target` from its
// camera position, the relative yaw clamped to the workspace's range.
double look_yaw_error(const Fixture& fx, const TrajOptReportSample& s,
                      const Eigen::Vector2d& target) {
  const Eigen::Vector2d to = target - s.position.head<2>();
  const double want = std::clamp(
      std::remainder(std::atan2(to.y(), to.x()) - s.base.yaw, 2 * M_PI),
      fx.fetch.workspace->min_yaw, fx.fetch.workspace->max_yaw);
  return std::remainder(s.yaw - s.base.yaw - want, 2 * M_PI);
}

TEST(TrajOpt, RespectsSpeedLimitsAndWorkspaceAtTheOutputRate) {
  Fixture& fx = fixture();
  // 0.3 m/s along +x, 1.2 m from the known side.
  const auto path = straight_path(0.0, 1.5, 1.2, 5.0);
  TrajOptOptions o;
  o.rate = 10.0;
  const CameraTrajectory t =
      optimise_camera_trajectory(path, fx.volume, fx.fetch, fx.kinect, {}, o);
  const TrajOptReport& r = t.report;
  EXPECT_EQ(r.mode, "optimised");
  EXPECT_FALSE(r.relaxed);
  ASSERT_EQ(t.poses.size(), 51u);  // 0..5 s at 10 Hz
  EXPECT_EQ(r.samples.size(), 10u);
  EXPECT_NEAR(r.sample_dt, 5.0 / 9.0, 1e-12);
  const double vm = 0.5, am = 40.0 * M_PI / 180.0;
  for (std::size_t k = 0; k + 1 < t.poses.size(); ++k) {
    const double dt = t.poses[k + 1].time - t.poses[k].time;
    EXPECT_NEAR(dt, 0.1, 1e-6);
    const double v =
        (t.poses[k + 1].pose.translation - t.poses[k].pose.translation).norm() /
        dt;
    const double w =
        t.poses[k].pose.rotation.angularDistance(t.poses[k + 1].pose.rotation) /
        dt;
    EXPECT_LE(v, vm * (1 + 1e-6)) << "step " << k;
    EXPECT_LE(w, am * (1 + 1e-6)) << "step " << k;
  }
  EXPECT_EQ(r.speed_violations, 0);
  EXPECT_LE(r.measured_max_speed, vm * (1 + 1e-6));
  // Every camera position lies in Psi of the base pose at its time.
  for (const StampedPose& p : t.poses) {
    const Pose2D base = base_pose_2d(interpolate_pose(path, p.time));
    EXPECT_TRUE(workspace_contains_position(
        *fx.fetch.workspace, world_to_base(base, p.pose.translation), 1e-6))
        << "t = " << p.time;
  }
  // The selected views are the trajectory at the sample times.
  for (const TrajOptReportSample& s : r.samples) {
    const Pose3D at = interpolate_pose(t.poses, s.time);
    EXPECT_LT((at.translation - s.position).norm(), 0.05);
    EXPECT_GE(s.candidates, 1);
    EXPECT_LE(s.candidates, 10);
  }
  // The report's energy is eq. 8 of its terms.
  EXPECT_NEAR(r.energy, -r.quality_sum + 10.0 * r.linear + r.angular, 1e-9);
}

TEST(TrajOpt, TurningPathKeepsLimitsAndWorkspaceWithBothTangentRules) {
  // A quarter circle of radius 1.5 m in the known part at 0.3 m/s: the base
  // turns at 11.5 deg/s, so candidates far out in Psi sweep faster.
  Fixture& fx = fixture();
  const auto path =
      testing::arc_path({1.5, 2.5}, 1.5, -M_PI / 2, 0.0, 1.5 * M_PI / 2 / 0.3);
  for (const char* rule : {"paper", "central"}) {
    TrajOptOptions o;
    o.tangents = rule;
    const CameraTrajectory t =
        optimise_camera_trajectory(path, fx.volume, fx.fetch, fx.kinect, {}, o);
    // The limits in force: v_m and a_m, or both scaled by the minimal
    // relaxation when the discrete candidates leave no feasible chain.
    const double vm = t.report.max_speed, am = t.report.max_angular_speed;
    EXPECT_NEAR(vm, 0.5 * t.report.relaxation, 1e-12);
    EXPECT_NEAR(am, 40.0 * M_PI / 180.0 * t.report.relaxation, 1e-12);
    std::printf("%s: relaxed %d by %.4f\n", rule, t.report.relaxed,
                t.report.relaxation);
    EXPECT_EQ(t.report.speed_violations, 0) << rule;
    for (std::size_t k = 0; k + 1 < t.poses.size(); ++k) {
      const double dt = t.poses[k + 1].time - t.poses[k].time;
      EXPECT_LE((t.poses[k + 1].pose.translation - t.poses[k].pose.translation)
                        .norm() /
                    dt,
                vm * (1 + 1e-6))
          << rule << " step " << k;
      EXPECT_LE(t.poses[k].pose.rotation.angularDistance(
                    t.poses[k + 1].pose.rotation) /
                    dt,
                am * (1 + 1e-6))
          << rule << " step " << k;
    }
    for (const StampedPose& p : t.poses) {
      const Pose2D base = base_pose_2d(interpolate_pose(path, p.time));
      EXPECT_TRUE(workspace_contains_position(
          *fx.fetch.workspace, world_to_base(base, p.pose.translation), 1e-6))
          << rule << " t = " << p.time;
    }
  }
}

TEST(TrajOpt, TurnsTowardsUnknownSpace) {
  // Known free space and a wall on the left (+y) of the path, never
  // observed space on its right: the camera looks right.
  Fixture& fx = fixture();
  const auto path = straight_path(0.0, 1.5, 1.2, 5.0);
  const CameraTrajectory t = optimise_camera_trajectory(
      path, fx.volume, fx.fetch, fx.kinect, {}, TrajOptOptions());
  double mean = 0.0;
  for (const StampedPose& p : t.poses)
    mean += relative_yaw(p.pose, base_pose_2d(interpolate_pose(path, p.time)));
  mean /= t.poses.size();
  EXPECT_LT(mean, -30.0 * M_PI / 180.0);
  for (const TrajOptReportSample& s : t.report.samples) {
    EXPECT_LT(std::remainder(s.yaw - s.base.yaw, 2 * M_PI), 0.0);
    EXPECT_GT(s.quality, 0.2);
  }
  // Mirrored: unknown space on the left when travelling along -x.
  const auto back = straight_path(1.5, 0.0, 1.2, 5.0);
  std::vector<StampedPose> reversed = back;
  for (StampedPose& p : reversed)
    p.pose = Pose3D::from_2d({p.pose.translation.x(), 1.2, M_PI});
  const CameraTrajectory u = optimise_camera_trajectory(
      reversed, fx.volume, fx.fetch, fx.kinect, {}, TrajOptOptions());
  for (const TrajOptReportSample& s : u.report.samples)
    EXPECT_GT(std::remainder(s.yaw - s.base.yaw, 2 * M_PI), 0.0);
}

TEST(TrajOpt, LooksFirstWhereThePathEntersUnknownSpace) {
  // An enters_unknown event on the known (left) side: samples within 2 m
  // of it look there instead of at the better views on the right.
  Fixture& fx = fixture();
  const auto path = straight_path(0.0, 1.5, 1.2, 5.0);
  PathEvent e;
  e.type = PathEventType::kEntersUnknown;
  e.time = 13.0;
  e.position = {1.0, 1.2};
  e.target = {1.5, 2.9};
  PathEvent other = e;
  other.type = PathEventType::kWedgeStop;  // ignored by traj-opt
  other.target = {0.0, -2.0};
  const CameraTrajectory t = optimise_camera_trajectory(
      path, fx.volume, fx.fetch, fx.kinect, {other, e}, TrajOptOptions());
  EXPECT_EQ(t.report.look_at_events, 1);
  int looking = 0;
  for (const TrajOptReportSample& s : t.report.samples) {
    const double d = (s.base.position() - e.target).norm();
    EXPECT_EQ(s.look_at, d < 2.0) << "t = " << s.time;
    if (!s.look_at) continue;
    ++looking;
    // Towards the target, clamped to the workspace's yaw range.
    EXPECT_NEAR(look_yaw_error(fx, s, e.target), 0.0, 1e-9);
    EXPECT_GT(std::remainder(s.yaw - s.base.yaw, 2 * M_PI), 0.0);  // left
  }
  EXPECT_GE(looking, 3);
  EXPECT_LT(looking, 10);
}

TEST(TrajOpt, LooksFirstAtEventsWhateverTheirTime) {
  // Events the path reaches only after this path's end (path-advect's
  // look-ahead probe beyond the executed part, t = 40 s for a path ending
  // at 15 s) or that lie before its start trigger look-first exactly like
  // one inside it: the rule is by distance alone.
  Fixture& fx = fixture();
  const auto path = straight_path(0.0, 1.5, 1.2, 5.0);  // t in [10, 15] s
  PathEvent late;
  late.type = PathEventType::kEntersUnknown;
  late.time = 40.0;  // after the path's end
  late.position = {2.6, 1.2};
  late.target = {2.6, 2.2};  // beyond the path's end, on the known side
  PathEvent early = late;
  early.time = 0.0;  // before its start
  early.target = {-0.8, 2.0};
  const CameraTrajectory t = optimise_camera_trajectory(
      path, fx.volume, fx.fetch, fx.kinect, {late, early}, TrajOptOptions());
  EXPECT_EQ(t.report.look_at_events, 2);
  int at_late = 0, at_early = 0;
  for (const TrajOptReportSample& s : t.report.samples) {
    const double dl = (s.base.position() - late.target).norm();
    const double de = (s.base.position() - early.target).norm();
    EXPECT_EQ(s.look_at, std::min(dl, de) < 2.0) << "t = " << s.time;
    if (!s.look_at) continue;
    // Towards the nearer target (both lie on the left, +y, of the path).
    const Eigen::Vector2d target = dl < de ? late.target : early.target;
    (dl < de ? at_late : at_early) += 1;
    EXPECT_NEAR(look_yaw_error(fx, s, target), 0.0, 1e-9);
  }
  // Samples every 5/9 s at 0.3 m/s: x = 0, 0.167, ..., 1.5. Within 2 m of
  // (2.6, 2.2): x > 0.868 (4 samples); of (-0.8, 2.0): x < 1.032 (7).
  // The one in both (x = 1) looks at the nearer, (2.6, 2.2).
  EXPECT_EQ(at_late + at_early, 10);
  EXPECT_EQ(at_late, 4);
  EXPECT_EQ(at_early, 6);
}

// Views at knots t = 0, 1, 2, 3 s moving at 0.5 m/s along +x, all looking
// along world yaw `yaw`, pitch `pitch`.
std::vector<CandidateView> moving_views(double yaw, double pitch) {
  std::vector<CandidateView> v;
  for (int k = 0; k < 4; ++k)
    v.push_back(make_candidate({0.5 * k, 1.0, 1.0}, yaw, pitch, 0.5));
  return v;
}

TEST(TrajOpt, HermiteTangentsFollowThePaperSidewaysAndTheMotionForwards) {
  const std::vector<double> t = {0.0, 1.0, 2.0, 3.0};
  const Eigen::Vector3d d(0.5, 0.0, 0.0);  // the motion, m/s
  // Looking sideways (right, -y): the paper's direction u = look x up is
  // the motion's; the tangent is the paper's (d . u) u, i.e. d itself.
  const std::vector<CandidateView> side = moving_views(-M_PI / 2, 0.0);
  for (const Eigen::Vector3d& m : knot_tangents(t, side, "paper")) {
    const Eigen::Vector3d u = (side[0].rotation * Eigen::Vector3d::UnitZ())
                                  .cross(Eigen::Vector3d::UnitZ());
    EXPECT_LT((m - d.dot(u) * u).norm(), 1e-12);
    EXPECT_LT((m - d).norm(), 1e-12);
  }
  // Looking forwards: u lies across the motion, (d . u) u = 0 would stall
  // the camera at every knot; the tangent is the velocity.
  const std::vector<CandidateView> ahead = moving_views(0.0, 0.2);
  for (const Eigen::Vector3d& m : knot_tangents(t, ahead, "paper"))
    EXPECT_LT((m - d).norm(), 1e-12);
  // 45 degrees to the right: c = cos 45; the direction c u' + (1 - c) x
  // normalised, u' = (cos 45, sin 45, 0) (u signed along the motion);
  // 32.2 degrees left of the motion, at its speed.
  const double c = std::sqrt(0.5);
  const Eigen::Vector3d want =
      0.5 * Eigen::Vector3d(c * c + 1.0 - c, c * c, 0.0).normalized();
  for (const Eigen::Vector3d& m :
       knot_tangents(t, moving_views(-M_PI / 4, 0.0), "paper")) {
    EXPECT_LT((m - want).norm(), 1e-12);
    EXPECT_NEAR(std::atan2(m.y(), m.x()) * 180.0 / M_PI, 32.24, 0.01);
  }
  // Any orientation: |m| = |d|, never against the motion. Uneven knots,
  // a turning path: the ends one-sided, the inner knots central.
  const std::vector<double> tu = {0.0, 0.4, 1.5, 2.0, 3.2};
  std::vector<CandidateView> v;
  for (std::size_t k = 0; k < tu.size(); ++k)
    v.push_back(make_candidate(
        {std::cos(0.7 * tu[k]), std::sin(0.7 * tu[k]), 1.0 + 0.1 * tu[k]},
        -1.3 + 0.9 * k, 0.3 - 0.15 * k, 0.5));
  const std::vector<Eigen::Vector3d> m = knot_tangents(tu, v, "paper");
  const std::vector<Eigen::Vector3d> central = knot_tangents(tu, v, "central");
  ASSERT_EQ(m.size(), tu.size());
  for (std::size_t k = 0; k < tu.size(); ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1,
                      b = k + 1 == tu.size() ? k : k + 1;
    const Eigen::Vector3d dk =
        (v[b].position - v[a].position) / (tu[b] - tu[a]);
    EXPECT_LT((central[k] - dk).norm(), 1e-12) << k;
    EXPECT_NEAR(m[k].norm(), dk.norm(), 1e-12) << k;
    EXPECT_GT(m[k].dot(dk), 0.0) << k;
  }
  // A vertical optical axis leaves no direction: the velocity. At rest: 0.
  for (const Eigen::Vector3d& mk :
       knot_tangents(t, moving_views(0.3, M_PI / 2), "paper"))
    EXPECT_LT((mk - d).norm(), 1e-9);
  std::vector<CandidateView> still(3, make_candidate({1, 1, 1}, 0.4, 0, 0.5));
  for (const Eigen::Vector3d& mk : knot_tangents({0, 1, 2}, still, "paper"))
    EXPECT_EQ(mk, Eigen::Vector3d::Zero());
}

TEST(TrajOpt, ForwardLookingCameraDoesNotStall) {
  // Fetch along +x at 0.3 m/s, every sample looking at unknown space the
  // path will enter ahead of it (an event beyond the path's end): the
  // camera looks forwards, along its motion. Its speed over the output
  // frames varies by at most 25 % (coefficient of variation), and it
  // never nearly stops between two frames.
  Fixture& fx = fixture();
  const auto path = straight_path(0.0, 1.5, 2.0, 5.0);
  PathEvent e;
  e.type = PathEventType::kEntersUnknown;
  e.time = 25.0;
  e.position = {4.5, 2.0};
  e.target = {5.0, 2.0};  // 3.5 m to 5 m ahead
  TrajOptOptions o;
  o.look_radius = 5.5;  // every sample (x <= 1.5) looks
  o.rate = 10.0;
  const CameraTrajectory tr =
      optimise_camera_trajectory(path, fx.volume, fx.fetch, fx.kinect, {e}, o);
  for (const TrajOptReportSample& s : tr.report.samples) {
    ASSERT_TRUE(s.look_at);
    EXPECT_NEAR(look_yaw_error(fx, s, e.target), 0.0, 1e-9);
    EXPECT_LT(std::abs(std::remainder(s.yaw - s.base.yaw, 2 * M_PI)),
              15.0 * M_PI / 180.0);
  }
  std::vector<double> speed;
  for (std::size_t k = 0; k + 1 < tr.poses.size(); ++k)
    speed.push_back(
        (tr.poses[k + 1].pose.translation - tr.poses[k].pose.translation)
            .norm() /
        (tr.poses[k + 1].time - tr.poses[k].time));
  ASSERT_EQ(speed.size(), 50u);
  double mean = 0.0, var = 0.0;
  for (double v : speed) mean += v / speed.size();
  for (double v : speed) var += (v - mean) * (v - mean) / speed.size();
  const double cv = std::sqrt(var) / mean;
  std::printf("forward camera: mean speed %.4f m/s, cv %.4f, min %.4f\n", mean,
              cv, *std::min_element(speed.begin(), speed.end()));
  EXPECT_NEAR(mean, 0.3, 0.06);
  EXPECT_LE(cv, 0.25);
  EXPECT_GT(*std::min_element(speed.begin(), speed.end()), 0.5 * mean);
}

TEST(TrajOpt, FixedCameraIsTheBasePoseComposedWithTheMount) {
  Fixture& fx = fixture();
  const RobotProfile turtle = load_robot_profile("turtlebot");
  const auto path = straight_path(0.0, 1.0, 1.2, 2.0);
  TrajOptOptions o;
  o.rate = 5.0;
  const CameraTrajectory t =
      optimise_camera_trajectory(path, fx.volume, turtle, fx.kinect, {}, o);
  EXPECT_EQ(t.report.mode, "fixed");
  ASSERT_EQ(t.poses.size(), 11u);
  for (const StampedPose& p : t.poses) {
    const Pose3D want = camera_to_world(
        base_pose_2d(interpolate_pose(path, p.time)), turtle.mount);
    EXPECT_LT((p.pose.translation - want.translation).norm(), 1e-12);
    EXPECT_LT(p.pose.rotation.angularDistance(want.rotation), 1e-9);
  }
  // --fixed-camera on fetch: its ready pose, no optimisation.
  o.fixed_camera = true;
  const CameraTrajectory f =
      optimise_camera_trajectory(path, fx.volume, fx.fetch, fx.kinect, {}, o);
  EXPECT_EQ(f.report.mode, "fixed");
  const Pose3D want =
      camera_to_world(base_pose_2d(path[0].pose), fx.fetch.mount);
  EXPECT_LT((f.poses[0].pose.translation - want.translation).norm(), 1e-12);
}

TEST(TrajOpt, NoSmoothingTakesTheBestCandidateAndIsNotSmoother) {
  Fixture& fx = fixture();
  const auto path = straight_path(0.0, 1.5, 1.2, 5.0);
  TrajOptOptions o;
  o.max_speed = 100.0;  // no active limit: the weights alone decide
  o.max_angular_speed_deg = 1e4;
  const CameraTrajectory smooth =
      optimise_camera_trajectory(path, fx.volume, fx.fetch, fx.kinect, {}, o);
  o.no_smoothing = true;
  const CameraTrajectory rough =
      optimise_camera_trajectory(path, fx.volume, fx.fetch, fx.kinect, {}, o);
  for (const TrajOptReportSample& s : rough.report.samples)
    EXPECT_EQ(s.quality, s.best_quality);
  EXPECT_GE(rough.report.quality_sum, smooth.report.quality_sum);
  EXPECT_GE(rough.report.linear + rough.report.angular,
            smooth.report.linear + smooth.report.angular);
}

TEST(TrajOpt, RelaxesTheLimitsMinimallyWhenNoChainIsFeasible) {
  // A fast turn on the spot: the base spins 180 degrees in 2 s (90 deg/s),
  // every camera must turn faster than a_m = 40 deg/s.
  Fixture& fx = fixture();
  std::vector<StampedPose> path;
  for (int i = 0; i <= 20; ++i)
    path.push_back({0.1 * i, Pose3D::from_2d({1.0, 1.2, M_PI * i / 20})});
  TrajOptOptions o;
  const CameraTrajectory t =
      optimise_camera_trajectory(path, fx.volume, fx.fetch, fx.kinect, {}, o);
  EXPECT_TRUE(t.report.relaxed);
  // The chain of ready poses turns with the base at 90 deg/s, and no
  // chain turns slower: the minimal factor is 90 / 40.
  EXPECT_NEAR(t.report.relaxation, 90.0 / 40.0, 1e-6);
  EXPECT_NEAR(t.report.max_angular_speed,
              t.report.relaxation * 40.0 * M_PI / 180.0, 1e-12);
  EXPECT_LE(t.report.measured_max_angular_speed,
            t.report.max_angular_speed * (1 + 1e-6));
}

TEST(TrajOpt, IsDeterministic) {
  Fixture& fx = fixture();
  const auto path = straight_path(0.0, 1.5, 1.2, 5.0);
  const CameraTrajectory a = optimise_camera_trajectory(
      path, fx.volume, fx.fetch, fx.kinect, {}, TrajOptOptions());
  const CameraTrajectory b = optimise_camera_trajectory(
      path, fx.volume, fx.fetch, fx.kinect, {}, TrajOptOptions());
  ASSERT_EQ(a.poses.size(), b.poses.size());
  for (std::size_t k = 0; k < a.poses.size(); ++k) {
    EXPECT_EQ(a.poses[k].pose.translation, b.poses[k].pose.translation);
    EXPECT_EQ(a.poses[k].pose.rotation.coeffs(),
              b.poses[k].pose.rotation.coeffs());
  }
}

TEST(TrajOpt, BadInput) {
  Fixture& fx = fixture();
  const TrajOptOptions o;
  EXPECT_THROW(
      optimise_camera_trajectory({}, fx.volume, fx.fetch, fx.kinect, {}, o),
      Error);
  const auto one = std::vector<StampedPose>{straight_path(0, 1, 1.2, 1.0)[0]};
  EXPECT_THROW(
      optimise_camera_trajectory(one, fx.volume, fx.fetch, fx.kinect, {}, o),
      Error);
  std::vector<StampedPose> lifted = straight_path(0, 1, 1.2, 1.0);
  lifted[3].pose.translation.z() = 0.5;
  EXPECT_THROW(
      optimise_camera_trajectory(lifted, fx.volume, fx.fetch, fx.kinect, {}, o),
      Error);
  // Every position of the workspace pattern inside occupied voxels.
  octomap::OcTree solid(0.1);
  testing::fill_box(solid, {-1.5, -1.5, 0}, {2.5, 2.5, 1.6}, true);
  const EntropyVolume blocked(solid, fx.quality_options());
  try {
    optimise_camera_trajectory(straight_path(0, 1, 0.5, 2.0), blocked, fx.fetch,
                               fx.kinect, {}, o);
    ADD_FAILURE() << "no error for a workspace without free candidates";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "map");
    EXPECT_NE(std::string(e.what()).find("no free candidate"),
              std::string::npos);
  }
  TrajOptOptions bad;
  bad.samples = 1;
  EXPECT_THROW(bad.validate(), Error);
  bad = TrajOptOptions();
  bad.tangents = "spline";
  EXPECT_THROW(bad.validate(), Error);
}

}  // namespace
}  // namespace ts
