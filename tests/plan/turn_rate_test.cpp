// Turn-rate limited timing (plan/turn_rate.h): analytic paths whose turn
// times are known. A straight path that leaves at 90 degrees to the robot's
// heading starts with a turn of (pi/2) / omega seconds; a path with a kink
// of 60 degrees spends 60 deg / omega on that segment; events keep their
// place on the path; the executed sub-step ends at t0 + dt exactly; the
// yaw rate between any two poses never exceeds omega; standing_time splits
// turning from waiting.

#include <gtest/gtest.h>

#include <cmath>

#include "plan/turn_rate.h"

namespace ts {
namespace {

constexpr double kPi = 3.14159265358979323846;

double wrap(double a) { return std::remainder(a, 2.0 * kPi); }

// Poses every `step` metres along the polyline `corners` at `speed`, yaw
// from the segment leaving each pose (the last: the one reaching it).
AdvectedPath polyline_path(const std::vector<Eigen::Vector2d>& corners,
                           double step, double speed, double t0) {
  AdvectedPath p;
  double t = t0;
  for (std::size_t c = 0; c + 1 < corners.size(); ++c) {
    const Eigen::Vector2d d = corners[c + 1] - corners[c];
    const int n = static_cast<int>(std::lround(d.norm() / step));
    const double yaw = std::atan2(d.y(), d.x());
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d q = corners[c] + d * (double(k) / n);
      p.poses.push_back({t, Pose3D::from_2d({q.x(), q.y(), yaw})});
      t += d.norm() / n / speed;
    }
  }
  const Eigen::Vector2d d = corners.back() - corners[corners.size() - 2];
  p.poses.push_back({t, Pose3D::from_2d({corners.back().x(),
                                         corners.back().y(),
                                         std::atan2(d.y(), d.x())})});
  p.start_time = t0;
  p.duration = t - t0;
  return p;
}

double max_yaw_rate(const std::vector<StampedPose>& poses) {
  double r = 0.0;
  for (std::size_t k = 1; k < poses.size(); ++k) {
    const double dt = poses[k].time - poses[k - 1].time;
    const double dy =
        std::abs(wrap(poses[k].pose.to_2d().yaw - poses[k - 1].pose.to_2d().yaw));
    if (dt > 0) r = std::max(r, dy / dt);
  }
  return r;
}

TEST(TurnRate, LeadingTurnTakesAngleOverOmega) {
  const double omega = 40.0 * kPi / 180.0;
  AdvectedPath p = polyline_path({{0, 0}, {0, 1}}, 0.05, 0.3, 2.0);  // +y
  const double before_duration = p.duration;
  ASSERT_NEAR(before_duration, 1.0 / 0.3, 1e-9);
  limit_turn_rate(&p, 0.0, omega, 0.4);  // facing +x: a 90-degree turn
  const double turn = (kPi / 2) / omega;   // 2.25 s
  EXPECT_NEAR(turn, 2.25, 1e-12);
  // The turn poses stand at the start, every <= 0.1 s.
  EXPECT_NEAR(p.poses.front().time, 2.0, 1e-12);
  EXPECT_NEAR(p.poses.front().pose.to_2d().yaw, 0.0, 1e-12);
  std::size_t k = 0;
  while (p.poses[k + 1].pose.translation.norm() < 1e-12 &&
         p.poses[k + 1].time < 2.0 + turn - 1e-9)
    ++k;
  EXPECT_GE(k, 22u);  // ceil(2.25 / 0.1) = 23 turn poses, indices 0..22
  EXPECT_NEAR(p.duration, turn + before_duration, 1e-9);
  EXPECT_LE(max_yaw_rate(p.poses), omega * (1 + 1e-9));
  // The sub-step (0.4 s) ends inside the turn: at 16 degrees, still at the
  // start.
  const StampedPose& end = p.poses[p.sub_step_end];
  EXPECT_NEAR(end.time, 2.4, 1e-12);
  EXPECT_LT(end.pose.translation.norm(), 1e-12);
  EXPECT_NEAR(end.pose.to_2d().yaw, 0.4 * omega, 1e-9);
  // The whole path: 2.25 s turning, nothing waiting.
  const StandingTime st = standing_time(p.poses);
  EXPECT_NEAR(st.turning_s, turn, 1e-9);
  EXPECT_NEAR(st.waiting_s, 0.0, 1e-12);
}

TEST(TurnRate, ShorterWayRoundAndNoTurnWhenAligned) {
  const double omega = 1.0;
  AdvectedPath p = polyline_path({{0, 0}, {-1, 0}}, 0.1, 0.5, 0.0);  // -x
  limit_turn_rate(&p, kPi - 0.3, omega, 0.4);  // 0.3 rad short of -x
  EXPECT_NEAR(p.duration, 0.3 + 2.0, 1e-9);
  AdvectedPath q = polyline_path({{0, 0}, {1, 0}}, 0.1, 0.5, 0.0);
  const std::size_t n = q.poses.size();
  limit_turn_rate(&q, 0.0, omega, 0.5);
  EXPECT_NEAR(q.duration, 2.0, 1e-9);
  EXPECT_EQ(q.poses.size(), n + 1);  // only the sub-step end pose inserted
  EXPECT_NEAR(q.poses[q.sub_step_end].time, 0.5, 1e-12);
  EXPECT_NEAR(q.poses[q.sub_step_end].pose.translation.x(), 0.25, 1e-9);
}

TEST(TurnRate, KinkSlowsTheSegmentAndEventsFollowThePath) {
  const double omega = 0.5;  // rad/s
  // Along +x for 1 m, then 60 degrees left for 1 m, at 1 m/s, 0.1 m poses.
  const Eigen::Vector2d kink(1, 0);
  const Eigen::Vector2d end =
      kink + Eigen::Vector2d(std::cos(kPi / 3), std::sin(kPi / 3));
  AdvectedPath p = polyline_path({{0, 0}, kink, end}, 0.1, 1.0, 0.0);
  PathEvent e;
  e.type = PathEventType::kEnd;
  e.time = 1.5;  // half-way along the second leg
  p.events.events.push_back(e);
  limit_turn_rate(&p, 0.0, omega, 0.4);
  // The pose at the kink carries the new yaw: the segment into it turns by
  // 60 degrees and lasts (pi/3) / omega instead of 0.1 s.
  const double slow = (kPi / 3) / omega;
  EXPECT_NEAR(p.duration, 2.0 - 0.1 + slow, 1e-9);
  EXPECT_LE(max_yaw_rate(p.poses), omega * (1 + 1e-9));
  // The event: 0.5 s of the second leg after the kink pose, which now
  // comes at 0.9 + slow.
  EXPECT_NEAR(p.events.events[0].time, 0.9 + slow + 0.5, 1e-9);
}

TEST(TurnRate, OffAndOnePose) {
  AdvectedPath p = polyline_path({{0, 0}, {0, 1}}, 0.05, 0.3, 1.0);
  const AdvectedPath before = p;
  limit_turn_rate(&p, 0.0, 0.0, 0.4);
  ASSERT_EQ(p.poses.size(), before.poses.size());
  for (std::size_t k = 0; k < p.poses.size(); ++k)
    EXPECT_EQ(p.poses[k].time, before.poses[k].time);
  AdvectedPath one;
  one.poses.push_back({3.0, Pose3D::from_2d({1, 2, 0.7})});
  limit_turn_rate(&one, 0.0, 1.0, 0.4);
  ASSERT_EQ(one.poses.size(), 1u);
  EXPECT_NEAR(one.poses[0].pose.to_2d().yaw, 0.7, 1e-12);
}

TEST(TurnRate, StandingTimeSplitsTurningFromWaiting) {
  std::vector<StampedPose> poses = {
      {0.0, Pose3D::from_2d({0, 0, 0})},
      {1.0, Pose3D::from_2d({0, 0, 0.5})},  // turns 1 s
      {3.0, Pose3D::from_2d({0, 0, 0.5})},  // waits 2 s
      {4.0, Pose3D::from_2d({1, 0, 0.5})},  // drives
  };
  const StandingTime st = standing_time(poses);
  EXPECT_NEAR(st.turning_s, 1.0, 1e-12);
  EXPECT_NEAR(st.waiting_s, 2.0, 1e-12);
}

}  // namespace
}  // namespace ts
