#include "camera/rmf.h"

#include <algorithm>
#include <cmath>

namespace ts {
namespace {

// Squared lengths below this count as zero (m^2, or unit-vector units).
constexpr double kTiny = 1e-24;

Eigen::Vector3d normal_to(const Eigen::Vector3d& t, const Eigen::Vector3d& r) {
  Eigen::Vector3d n = r - r.dot(t) * t;
  if (n.squaredNorm() < 1e-12) {
    // r is (nearly) along t: any normal will do, take the most orthogonal
    // coordinate axis.
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
    if (std::abs(t.x()) > 0.9) axis = Eigen::Vector3d::UnitY();
    n = axis - axis.dot(t) * t;
  }
  return n.normalized();
}

// One double-reflection step (Wang et al. 2008, Algorithm "double
// reflection"): the reference vector at x1 from (x0, t0, r0).
Eigen::Vector3d reflect_step(const Eigen::Vector3d& x0,
                             const Eigen::Vector3d& t0,
                             const Eigen::Vector3d& r0,
                             const Eigen::Vector3d& x1,
                             const Eigen::Vector3d& t1) {
  Eigen::Vector3d rl = r0, tl = t0;
  const Eigen::Vector3d v1 = x1 - x0;
  const double c1 = v1.squaredNorm();
  if (c1 > kTiny) {
    rl = r0 - (2.0 / c1) * v1.dot(r0) * v1;
    tl = t0 - (2.0 / c1) * v1.dot(t0) * v1;
  }
  const Eigen::Vector3d v2 = t1 - tl;
  const double c2 = v2.squaredNorm();
  Eigen::Vector3d r1 = rl;
  if (c2 > kTiny) r1 = rl - (2.0 / c2) * v2.dot(rl) * v2;
  return normal_to(t1, r1);  // re-orthonormalise against rounding
}

// The frame [t, r, t x r] as a rotation matrix (columns).
Eigen::Matrix3d frame(const Eigen::Vector3d& t, const Eigen::Vector3d& r) {
  Eigen::Matrix3d f;
  f.col(0) = t;
  f.col(1) = r;
  f.col(2) = t.cross(r);
  return f;
}

}  // namespace

Eigen::Vector3d HermiteSegment::position(double tau) const {
  const double t2 = tau * tau, t3 = t2 * tau;
  const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + tau;
  const double h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
  return h00 * p0 + h10 * duration * m0 + h01 * p1 + h11 * duration * m1;
}

Eigen::Vector3d HermiteSegment::velocity(double tau) const {
  const double t2 = tau * tau;
  const double d00 = 6 * t2 - 6 * tau, d10 = 3 * t2 - 4 * tau + 1;
  const double d01 = -6 * t2 + 6 * tau, d11 = 3 * t2 - 2 * tau;
  return (d00 * p0 + d01 * p1) / duration + d10 * m0 + d11 * m1;
}

std::vector<Eigen::Vector3d> rotation_minimising_frames(
    const std::vector<Eigen::Vector3d>& points,
    const std::vector<Eigen::Vector3d>& tangents,
    const Eigen::Vector3d& first_reference) {
  std::vector<Eigen::Vector3d> r;
  if (points.empty()) return r;
  r.reserve(points.size());
  r.push_back(normal_to(tangents[0], first_reference));
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
    r.push_back(reflect_step(points[i], tangents[i], r[i], points[i + 1],
                             tangents[i + 1]));
  return r;
}

std::vector<Eigen::Quaterniond> rmf_orientations(
    const Eigen::Quaterniond& start, const Eigen::Quaterniond& end,
    const std::vector<double>& taus, int steps) {
  steps = std::max(steps, 1);
  const Eigen::Quaterniond qs = start.normalized(), qe = end.normalized();
  std::vector<Eigen::Quaterniond> out;
  out.reserve(taus.size());
  const Eigen::Vector3d f0 = qs * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d f1 = qe * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d axis = f0.cross(f1);
  const double angle = std::atan2(axis.norm(), f0.dot(f1));
  if (angle > 3.14159265358979323846 - 1e-6) {  // opposite axes
    for (double tau : taus) out.push_back(qs.slerp(tau, qe).normalized());
    return out;
  }
  // The optical axis on the great circle at tau.
  const Eigen::Vector3d n = axis.norm() > 1e-15
                                ? Eigen::Vector3d(axis.normalized())
                                : Eigen::Vector3d::Zero();
  auto direction = [&](double tau) -> Eigen::Vector3d {
    if (n.isZero()) return f0;
    return Eigen::AngleAxisd(tau * angle, n) * f0;
  };
  // Dense frames: curve points by the trapezoid rule on x' = f.
  const double h = 1.0 / steps;
  std::vector<Eigen::Vector3d> x(steps + 1), f(steps + 1);
  f[0] = f0;
  x[0] = Eigen::Vector3d::Zero();
  for (int j = 1; j <= steps; ++j) {
    f[j] = j == steps ? f1 : direction(j * h);
    x[j] = x[j - 1] + 0.5 * h * (f[j - 1] + f[j]);
  }
  const std::vector<Eigen::Vector3d> r =
      rotation_minimising_frames(x, f, qs * Eigen::Vector3d::UnitY());
  const Eigen::Matrix3d f0t = frame(f[0], r[0]).transpose();
  auto carry = [&](double tau) -> Eigen::Quaterniond {
    tau = std::clamp(tau, 0.0, 1.0);
    const int j = std::min(static_cast<int>(std::floor(tau * steps)), steps);
    Eigen::Vector3d ft = f[j], rt = r[j];
    if (tau > j * h) {
      ft = direction(tau);
      const Eigen::Vector3d xt = x[j] + 0.5 * (tau - j * h) * (f[j] + ft);
      rt = reflect_step(x[j], f[j], r[j], xt, ft);
    }
    return Eigen::Quaterniond(frame(ft, rt) * f0t).normalized();
  };
  // The twist about the optical axis left at the end (camera frame).
  const Eigen::Quaterniond d = (carry(1.0) * qs).conjugate() * qe;
  const Eigen::Vector3d dv = d.vec() * (d.w() < 0 ? -1.0 : 1.0);
  const double phi = 2.0 * std::atan2(dv.z(), std::abs(d.w()));
  for (double tau : taus) {
    if (tau <= 0.0) {
      out.push_back(qs);
    } else if (tau >= 1.0) {
      out.push_back(qe);
    } else {
      const Eigen::Quaterniond twist(
          Eigen::AngleAxisd(tau * phi, Eigen::Vector3d::UnitZ()));
      out.push_back((carry(tau) * qs * twist).normalized());
    }
  }
  return out;
}

}  // namespace ts
