// Path metrics (eval/path_metrics.h) on synthetic paths with known answers:
// a straight line and a circle at constant speed have no angular
// acceleration, a sinusoid driven at constant dx/dt has 2 A k^3 v^2 / pi
// (derived in the header), a robot that stops keeps its heading; travel and
// time are exact; bad paths are refused.

#include "eval/path_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace ts {
namespace {

StampedPose at(double t, double x, double y) {
  StampedPose p;
  p.time = t;
  p.pose.translation = Eigen::Vector3d(x, y, 0.0);
  return p;
}

TEST(PathMetrics, StraightLineHasNoAngularAcceleration) {
  std::vector<StampedPose> path;
  // 0.3 m/s along a diagonal, one pose every 0.1 s for 20 s.
  for (int i = 0; i <= 200; ++i)
    path.push_back(
        at(0.1 * i, 1.0 + 0.3 * 0.1 * i * 0.6, -2.0 + 0.3 * 0.1 * i * 0.8));
  const PathMetrics m = path_metrics(path, 0.4, "line");
  EXPECT_NEAR(m.travel_m, 6.0, 1e-9);
  EXPECT_NEAR(m.duration_s, 20.0, 1e-12);
  EXPECT_NEAR(m.mean_speed, 0.3, 1e-9);
  EXPECT_EQ(m.angular_samples, 50u - 3u);  // N = 50 intervals
  EXPECT_NEAR(m.mean_abs_angular_acceleration, 0.0, 1e-9);
}

TEST(PathMetrics, CircleAtConstantSpeedHasNoAngularAcceleration) {
  // Radius 2 m at 0.3 m/s: heading turns at a constant 0.15 rad/s, through
  // more than a full turn (the unwrapping across +-pi is exercised).
  const double r = 2.0, v = 0.3, w = v / r;
  std::vector<StampedPose> path;
  for (int i = 0; i <= 1000; ++i) {
    const double t = 0.1 * i;
    path.push_back(at(t, r * std::cos(w * t), r * std::sin(w * t)));
  }
  const PathMetrics m = path_metrics(path, 0.4, "circle");
  EXPECT_NEAR(m.travel_m, v * 100.0, 1e-3);  // chords: 1 - 1e-5 relative
  EXPECT_GT(m.angular_samples, 200u);
  EXPECT_NEAR(m.mean_abs_angular_acceleration, 0.0, 1e-9);
}

// y = A sin(k x), x = v t: mean |theta''| = 2 A k^3 v^2 / pi.
double sinusoid_metric(double a, double k, double v, double dt,
                       double sample_dt, int periods) {
  const double period = 2.0 * M_PI / (k * v);
  const int n = static_cast<int>(std::lround(periods * period / sample_dt));
  std::vector<StampedPose> path;
  for (int i = 0; i <= n; ++i) {
    const double t = i * periods * period / n;
    path.push_back(at(t, v * t, a * std::sin(k * v * t)));
  }
  return path_metrics(path, dt, "sine").mean_abs_angular_acceleration;
}

TEST(PathMetrics, SinusoidMatchesTheAnalyticValue) {
  const double a = 0.5, k = 2.0 * M_PI / 4.0, v = 0.3;         // 4 m wavelength
  const double expected = 2.0 * a * k * k * k * v * v / M_PI;  // 0.1110
  EXPECT_NEAR(expected, 0.11103, 1e-4);
  // Fine resampling of a densely written path converges to the value.
  EXPECT_NEAR(sinusoid_metric(a, k, v, 0.05, 0.01, 6), expected,
              0.005 * expected);
  // The default step (0.4 s, 33 samples a period) is within 2 %.
  EXPECT_NEAR(sinusoid_metric(a, k, v, 0.4, 0.1, 6), expected, 0.02 * expected);
  // A flatter and a steeper wave (a k = 0.39 and 3.1): the same formula.
  EXPECT_NEAR(sinusoid_metric(0.25, k, v, 0.05, 0.01, 6), expected / 2.0,
              0.005 * expected);
  const double k2 = 2.0 * M_PI / 1.0;
  EXPECT_NEAR(sinusoid_metric(a, k2, 0.1, 0.02, 0.005, 4),
              2.0 * a * k2 * k2 * k2 * 0.01 / M_PI,
              0.01 * 2.0 * a * k2 * k2 * k2 * 0.01 / M_PI);
}

TEST(PathMetrics, StandingStillKeepsTheHeading) {
  // East for 10 s, stop for 5 s, then east again: no turn at all.
  std::vector<StampedPose> path;
  for (int i = 0; i <= 250; ++i) {
    const double t = 0.1 * i;
    const double x = t < 10 ? 0.3 * t : t < 15 ? 3.0 : 3.0 + 0.3 * (t - 15);
    path.push_back(at(t, x, 1.0));
  }
  const PathMetrics m = path_metrics(path, 0.4, "stop");
  EXPECT_NEAR(m.travel_m, 6.0, 1e-9);
  EXPECT_NEAR(m.mean_abs_angular_acceleration, 0.0, 1e-12);
  // A right-angle corner on a sample: the central-difference headings go
  // 0, pi/4, pi/2, so their first differences are 0, pi/4, pi/4, 0 and the
  // second differences +pi/4, 0, -pi/4: sum |alpha| dt^2 = pi/2.
  std::vector<StampedPose> corner;
  for (int i = 0; i <= 100; ++i) {
    const double t = 0.4 * i, s = 0.3 * t;
    corner.push_back(at(t, std::min(s, 6.0), std::max(0.0, s - 6.0)));
  }
  const PathMetrics c = path_metrics(corner, 0.4, "corner");
  EXPECT_NEAR(c.mean_abs_angular_acceleration * c.angular_samples * 0.16,
              M_PI / 2, 1e-9);
}

TEST(PathMetrics, RejectsBadPaths) {
  std::vector<StampedPose> path = {at(0, 0, 0), at(1, 1, 0), at(0.5, 2, 0)};
  try {
    path_metrics(path, 0.4, "p.tum");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "p.tum");
    EXPECT_NE(std::string(e.what()).find("pose 2"), std::string::npos);
  }
  path[2].time = 2;
  EXPECT_THROW(path_metrics(path, 0.0, "p"), Error);
  // A repeated time (a step's first pose repeating the last one) is
  // accepted: its travel counts, the resampling uses the first pose.
  const PathMetrics r = path_metrics(
      {at(0, 0, 0), at(1, 0.3, 0), at(1, 0.3, 0), at(2, 0.6, 0)}, 0.1, "p");
  EXPECT_NEAR(r.travel_m, 0.6, 1e-12);
  EXPECT_NEAR(r.mean_abs_angular_acceleration, 0.0, 1e-12);
  // Too short for any second difference: zero samples, no failure.
  const PathMetrics m = path_metrics({at(0, 0, 0), at(1, 1, 0)}, 0.4, "p");
  EXPECT_EQ(m.angular_samples, 0u);
  EXPECT_DOUBLE_EQ(m.travel_m, 1.0);
}

}  // namespace
}  // namespace ts
