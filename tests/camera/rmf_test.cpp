// Hermite segments and rotation-minimising frames (camera/rmf.h): analytic
// cases (planar arcs have zero twist, a helix twists against its Frenet
// frame at minus its torsion) and the boundary conditions of the camera
// orientations.

#include "camera/rmf.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ts {
namespace {

TEST(Hermite, EndsAndVelocities) {
  HermiteSegment h;
  h.p0 = {1, 2, 3};
  h.p1 = {2, 0, 3.5};
  h.m0 = {0.3, 0.1, 0};
  h.m1 = {-0.2, 0.4, 0.1};
  h.duration = 2.0;
  EXPECT_LT((h.position(0) - h.p0).norm(), 1e-15);
  EXPECT_LT((h.position(1) - h.p1).norm(), 1e-15);
  EXPECT_LT((h.velocity(0) - h.m0).norm(), 1e-15);
  EXPECT_LT((h.velocity(1) - h.m1).norm(), 1e-15);
  // velocity() is the time derivative of position() (central differences).
  for (double tau : {0.2, 0.5, 0.9}) {
    const double e = 1e-6;
    const Eigen::Vector3d fd =
        (h.position(tau + e) - h.position(tau - e)) / (2 * e * h.duration);
    EXPECT_LT((fd - h.velocity(tau)).norm(), 1e-7);
  }
  // Tangents equal to the chord velocity: a straight line at constant speed.
  h.m0 = h.m1 = (h.p1 - h.p0) / h.duration;
  for (double tau : {0.1, 0.37, 0.8})
    EXPECT_LT((h.position(tau) - (h.p0 + tau * (h.p1 - h.p0))).norm(), 1e-14);
}

// Points and unit tangents of a circle of radius r in the plane spanned by
// the orthonormal u, v, from angle 0 to `arc`.
void circle(double r, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
            double arc, int n, std::vector<Eigen::Vector3d>* x,
            std::vector<Eigen::Vector3d>* t) {
  for (int i = 0; i <= n; ++i) {
    const double a = arc * i / n;
    x->push_back(r * (std::cos(a) * u + std::sin(a) * v));
    t->push_back(-std::sin(a) * u + std::cos(a) * v);
  }
}

TEST(Rmf, PlanarArcHasNoTwist) {
  // A tilted plane; the start reference is 35 degrees off the plane normal.
  const Eigen::Vector3d u = Eigen::Vector3d(1, 0, 0.5).normalized();
  const Eigen::Vector3d v = Eigen::Vector3d(-0.2, 1, 0.4).normalized();
  const Eigen::Vector3d vv = (v - v.dot(u) * u).normalized();
  const Eigen::Vector3d normal = u.cross(vv);
  std::vector<Eigen::Vector3d> x, t;
  circle(1.5, u, vv, 2.5, 200, &x, &t);
  const double off = 35.0 * M_PI / 180.0;
  const Eigen::Vector3d r0 =
      std::cos(off) * normal + std::sin(off) * (-u);  // normal to t[0] = vv
  const std::vector<Eigen::Vector3d> r = rotation_minimising_frames(x, t, r0);
  ASSERT_EQ(r.size(), x.size());
  double twist = 0.0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    EXPECT_NEAR(r[i].norm(), 1.0, 1e-12);
    EXPECT_NEAR(r[i].dot(t[i]), 0.0, 1e-12);
    // The angle to the plane normal stays 35 degrees.
    EXPECT_NEAR(std::acos(std::clamp(r[i].dot(normal), -1.0, 1.0)), off, 1e-9);
    if (i == 0) continue;
    // The rotation from frame i-1 to frame i, about the tangent.
    Eigen::Matrix3d a, b;
    a << t[i - 1], r[i - 1], t[i - 1].cross(r[i - 1]);
    b << t[i], r[i], t[i].cross(r[i]);
    const Eigen::AngleAxisd step(b * a.transpose());
    const Eigen::Vector3d mid = (t[i - 1] + t[i]).normalized();
    twist += step.angle() * step.axis().dot(mid);
  }
  EXPECT_NEAR(twist, 0.0, 1e-9);
}

TEST(Rmf, HelixTwistsAgainstFrenetByTorsion) {
  // Helix (a cos s, a sin s, b s): torsion b / (a^2 + b^2), arc length
  // sqrt(a^2 + b^2) per unit parameter. The RMF's reference vector turns
  // in the Frenet (N, B) plane at -torsion per metre.
  const double a = 1.0, b = 0.4, span = 4.0;
  const int n = 400;
  std::vector<Eigen::Vector3d> x, t, N, B;
  const double c = std::sqrt(a * a + b * b);
  for (int i = 0; i <= n; ++i) {
    const double s = span * i / n;
    x.emplace_back(a * std::cos(s), a * std::sin(s), b * s);
    t.push_back(Eigen::Vector3d(-a * std::sin(s), a * std::cos(s), b) / c);
    N.emplace_back(-std::cos(s), -std::sin(s), 0.0);
    B.push_back(t.back().cross(N.back()));
  }
  const std::vector<Eigen::Vector3d> r = rotation_minimising_frames(x, t, N[0]);
  const double torsion = b / (a * a + b * b), length = c * span;
  const double phi = std::atan2(r[n].dot(B[n]), r[n].dot(N[n]));
  EXPECT_NEAR(phi, -torsion * length, 1e-5);
}

TEST(Rmf, RepeatedPointsAndEqualTangentsKeepTheFrame) {
  const std::vector<Eigen::Vector3d> x = {{0, 0, 0}, {0, 0, 0}, {1, 0, 0}};
  const std::vector<Eigen::Vector3d> t(3, Eigen::Vector3d::UnitX());
  const auto r = rotation_minimising_frames(x, t, Eigen::Vector3d::UnitZ());
  for (const auto& v : r)
    EXPECT_LT((v - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
}

Eigen::Quaterniond view(double yaw, double pitch) {
  // Optical frame looking along yaw, pitched down by `pitch`, no roll.
  const Eigen::Vector3d f(std::cos(pitch) * std::cos(yaw),
                          std::cos(pitch) * std::sin(yaw), -std::sin(pitch));
  const Eigen::Vector3d right(std::sin(yaw), -std::cos(yaw), 0);
  Eigen::Matrix3d m;
  m << right, f.cross(right), f;
  return Eigen::Quaterniond(m);
}

TEST(Rmf, CameraOrientationsMeetBothViews) {
  const Eigen::Quaterniond s = view(0.3, 0.2), e = view(-0.5, -0.1);
  const auto q = rmf_orientations(s, e, {0.0, 0.25, 0.5, 1.0});
  EXPECT_LT(q[0].angularDistance(s), 1e-12);
  EXPECT_LT(q[3].angularDistance(e), 1e-12);
  // Equal views: a constant orientation.
  for (const auto& c : rmf_orientations(s, s, {0.1, 0.5, 0.9}))
    EXPECT_LT(c.angularDistance(s), 1e-12);
  // Opposite optical axes: the geodesic slerp.
  const Eigen::Quaterniond back = view(0.3 + M_PI, -0.2);
  const auto g = rmf_orientations(s, back, {0.5});
  EXPECT_LT(g[0].angularDistance(s.slerp(0.5, back)), 1e-12);
}

TEST(Rmf, LevelTurnRotatesAboutUpAtConstantRateWithoutRoll) {
  // Two level views 100 degrees apart: the optical axis sweeps the
  // horizon at a constant rate, the camera turns about +z only (its y axis
  // stays down, no roll), the rotation about the optical axis is zero, and
  // the total rotation equals the geodesic angle.
  const Eigen::Quaterniond s = view(0.0, 0.0), e = view(100 * M_PI / 180, 0.0);
  std::vector<double> taus;
  for (int i = 0; i <= 50; ++i) taus.push_back(i / 50.0);
  const auto q = rmf_orientations(s, e, taus);
  double total = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    EXPECT_NEAR((q[i] * Eigen::Vector3d::UnitY()).z(), -1.0, 1e-9);
    const Eigen::Vector3d f = q[i] * Eigen::Vector3d::UnitZ();
    EXPECT_NEAR(std::atan2(f.y(), f.x()), taus[i] * 100 * M_PI / 180, 1e-9);
    if (i == 0) continue;
    const Eigen::AngleAxisd step(q[i - 1].conjugate() * q[i]);
    // The step's rotation about the optical axis (camera z).
    EXPECT_NEAR(step.angle() * step.axis().z(), 0.0, 1e-9);
    total += step.angle();
  }
  EXPECT_NEAR(total, s.angularDistance(e), 1e-9);
}

TEST(Rmf, TwistLeftAtTheEndIsSpreadEvenly) {
  // The end view rolled by 0.3 rad about its optical axis (same axis as the
  // start): the frame only twists, at a constant rate of 0.3 rad per unit.
  const Eigen::Quaterniond s = view(0.4, 0.3);
  const Eigen::Quaterniond e =
      s * Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  const auto q = rmf_orientations(s, e, {0.25, 0.5, 0.75});
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(q[i].angularDistance(s), 0.3 * 0.25 * (i + 1), 1e-9);
}

}  // namespace
}  // namespace ts
