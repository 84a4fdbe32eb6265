#include "topo/degenerate.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <numeric>

#include "core/error.h"
#include "core/field_sampler.h"
#include "core/geometry2d.h"
#include "core/union_find.h"

namespace ts {
namespace {

constexpr double kTwoPi = 6.283185307179586476925;
// |det J| <= kSingular |J|_F^2: a root too degenerate to be told from
// rounding (an isolated zero of a linear field has 1/2 here at most).
constexpr double kSingular = 1e-4;

// One sample of the frame with its symbolic perturbation: the perturbed
// value is (t11, t12)' = (a + eps g + eps^8, b + eps h + eps^4), 0 < eps
// infinitesimal (see degenerate.h). All four are float32 values held in
// doubles, so every product of two of them is exact.
struct Sample {
  double a, b;  // t11, t12 (zero-snapped)
  double g, h;  // the geometric perturbation -(d tau / dz)^2 (zero-snapped)
};

// The sign (+1 / -1) of the first non-zero of x, y, then +1.
inline int lex_sign(double x, double y) {
  if (x != 0.0) return x > 0.0 ? 1 : -1;
  if (y != 0.0) return y > 0.0 ? 1 : -1;
  return 1;
}

// Exact sign of x0 y0 + x1 y1 - x2 y2 - x3 y3 for float32 values: the
// products are exact doubles, their sum is accumulated as a non-overlapping
// expansion (error-free two-sum), whose largest component has the sign of
// the exact sum.
int exact_sign_of_products(const double x[4], const double y[4]) {
  double e[8];
  int n = 0;
  for (int k = 0; k < 4; ++k) {
    double q = (k < 2 ? 1.0 : -1.0) * x[k] * y[k];
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const double s = q + e[i];
      const double bv = s - q;
      const double err = (q - (s - bv)) + (e[i] - bv);
      if (err != 0.0) e[m++] = err;
      q = s;
    }
    e[m++] = q;
    n = m;
  }
  for (int i = n - 1; i >= 0; --i)
    if (e[i] != 0.0) return e[i] > 0.0 ? 1 : -1;
  return 0;
}

inline int sign_of(double v) { return v > 0.0 ? 1 : (v < 0.0 ? -1 : 0); }

// Contribution of the side p -> q to the winding of the perturbed values:
// +1 for a counter-clockwise crossing of the ray {t12' = 0, t11' > 0}, -1
// for a clockwise one. The crossing lies on the positive ray iff the
// perturbed determinant D' = a'_p b'_q - a'_q b'_p has the sign of the
// crossing direction;
//   D' = c0 + eps c1 + eps^2 c2 + eps^4 (a_p - a_q) + eps^5 (g_p - g_q)
//        + eps^8 (b_q - b_p) + eps^9 (h_q - h_p),
//   c0 = a_p b_q - a_q b_p, c1 = a_p h_q + g_p b_q - a_q h_p - g_q b_p,
//   c2 = g_p h_q - g_q h_p,
// and a crossing side has (b_p, h_p) != (b_q, h_q), so D' is never zero.
//
// A determinant |c0| <= kappa |tau_p| |tau_q| counts as zero: the two values
// are collinear with the origin to within the rounding of float32 (a side
// across a zero line of a field that only scales one tensor, tau = f c, as
// two perpendicular walls give at any angle), and rounding must not decide
// on which side of the origin the side passes. Such a side lies close to
// the origin (two nearly equal directions cannot straddle t12 = 0 with
// both |t12| above the zero tolerance), so only the degenerate crossings
// are handed to the perturbation.
inline int side_crossing(const Sample& p, const Sample& q, double kappa) {
  const int sp = lex_sign(p.b, p.h), sq = lex_sign(q.b, q.h);
  if (sp == sq) return 0;
  const double d = p.a * q.b - q.a * p.b;  // difference of exact products
  const double mags = (p.a * p.a + p.b * p.b) * (q.a * q.a + q.b * q.b);
  int s = d * d <= kappa * kappa * mags ? 0 : sign_of(d);
  if (s == 0) {
    const double x[4] = {p.a, p.g, q.a, q.g};
    const double y[4] = {q.h, q.b, p.h, p.b};
    s = exact_sign_of_products(x, y);
  }
  if (s == 0) s = sign_of(p.g * q.h - q.g * p.h);
  if (s == 0) s = sign_of(p.a - q.a);
  if (s == 0) s = sign_of(p.g - q.g);
  if (s == 0) s = sign_of(q.b - p.b);
  if (s == 0) s = sign_of(q.h - p.h);
  if (sq > 0) return s > 0 ? 1 : 0;  // t12' goes from negative to positive
  return s < 0 ? -1 : 0;             // positive to negative
}

int winding_of(const Sample c[4], double kappa) {
  int w = 0;
  for (int k = 0; k < 4; ++k) w += side_crossing(c[k], c[(k + 1) & 3], kappa);
  return w;
}

// The bilinear interpolant of one square in cell coordinates (u, v) in
// [0, 1]^2: f = c0 + c1 u + c2 v + c3 u v for t11 (c) and t12 (d).
struct Bilinear {
  double c[4];
  double d[4];

  Bilinear(const double a[4], const double b[4]) {
    // Corner order: 0 (0,0), 1 (1,0), 2 (1,1), 3 (0,1).
    c[0] = a[0];
    c[1] = a[1] - a[0];
    c[2] = a[3] - a[0];
    c[3] = a[0] - a[1] - a[3] + a[2];
    d[0] = b[0];
    d[1] = b[1] - b[0];
    d[2] = b[3] - b[0];
    d[3] = b[0] - b[1] - b[3] + b[2];
  }
  Eigen::Vector2d value(double u, double v) const {
    return {c[0] + c[1] * u + c[2] * v + c[3] * u * v,
            d[0] + d[1] * u + d[2] * v + d[3] * u * v};
  }
  // d(t11, t12) / d(u, v).
  Eigen::Matrix2d jacobian(double u, double v) const {
    Eigen::Matrix2d j;
    j << c[1] + c[3] * v, c[2] + c[3] * u, d[1] + d[3] * v, d[2] + d[3] * u;
    return j;
  }
};

struct Root {
  double u = 0.0, v = 0.0;
  int sign = 0;  // sign of the Jacobian determinant: +1 wedge, -1 trisector
};

// Zeros of the bilinear interpolant on the closed square (with a margin of
// 1e-9). Returns false when they are not isolated or cannot be decided (the
// quadratic vanishes identically, a root with a singular Jacobian, ...).
bool bilinear_roots(const Bilinear& f, std::vector<Root>& roots) {
  roots.clear();
  const double* c = f.c;
  const double* d = f.d;
  const double q2 = c[1] * d[3] - d[1] * c[3];
  const double q1 = c[0] * d[3] + c[1] * d[2] - d[0] * c[3] - d[1] * c[2];
  const double q0 = c[0] * d[2] - d[0] * c[2];
  const double qs = std::max({std::abs(q2), std::abs(q1), std::abs(q0)});
  if (qs == 0.0) return false;
  double us[2];
  int nu = 0;
  if (std::abs(q2) <= 1e-12 * qs) {
    if (std::abs(q1) <= 1e-12 * qs) return true;  // q0 != 0: no root
    us[nu++] = -q0 / q1;
  } else {
    const double disc = q1 * q1 - 4.0 * q2 * q0;
    if (disc < 0.0) return true;
    const double t = -0.5 * (q1 + std::copysign(std::sqrt(disc), q1));
    us[nu++] = t / q2;
    if (t != 0.0) us[nu++] = q0 / t;
  }
  constexpr double kMargin = 1e-9;
  const double fs = std::max({std::abs(c[1]), std::abs(c[2]), std::abs(c[3]),
                              std::abs(d[1]), std::abs(d[2]), std::abs(d[3])});
  for (int k = 0; k < nu; ++k) {
    double u = us[k];
    if (!(u >= -kMargin && u <= 1.0 + kMargin)) continue;
    const double da = c[2] + c[3] * u, db = d[2] + d[3] * u;
    if (std::max(std::abs(da), std::abs(db)) <= 1e-12 * fs) return false;
    double v = std::abs(da) >= std::abs(db) ? -(c[0] + c[1] * u) / da
                                            : -(d[0] + d[1] * u) / db;
    if (!(v >= -kMargin && v <= 1.0 + kMargin)) continue;
    // Newton polish on the interpolant itself.
    for (int it = 0; it < 3; ++it) {
      const Eigen::Matrix2d j = f.jacobian(u, v);
      const double det = j.determinant();
      if (det == 0.0) break;
      const Eigen::Vector2d step = j.inverse() * f.value(u, v);
      if (!step.allFinite()) break;
      u -= step.x();
      v -= step.y();
    }
    // A nearly singular Jacobian (relative to its size) makes the root a
    // matter of rounding: the zero sets of the two channels nearly coincide
    // (a zero line of tau = f c); such roots are not isolated.
    const Eigen::Matrix2d jr = f.jacobian(u, v);
    const double det = jr.determinant();
    if (!std::isfinite(det) || std::abs(det) <= kSingular * jr.squaredNorm())
      return false;
    // A double root of the quadratic shows twice; keep one.
    bool dup = false;
    for (const Root& r : roots)
      dup = dup || (std::abs(r.u - u) < 1e-9 && std::abs(r.v - v) < 1e-9);
    if (dup) return false;  // a tangency: not isolated with a clear sign
    roots.push_back({u, v, det > 0.0 ? 1 : -1});
  }
  std::sort(roots.begin(), roots.end(), [](const Root& a, const Root& b) {
    return a.u != b.u ? a.u < b.u : a.v < b.v;
  });
  return true;
}

bool strictly_inside(const Root& r) {
  return r.u > 0.0 && r.u < 1.0 && r.v > 0.0 && r.v < 1.0;
}

// The minimiser of |f|^2 on the square: damped Gauss-Newton from the centre,
// clamped to [0, 1]^2 (used where the zeros are not isolated).
Eigen::Vector2d minimise_norm(const Bilinear& f) {
  Eigen::Vector2d x(0.5, 0.5);
  double lambda = 1e-6;
  double e = f.value(x.x(), x.y()).squaredNorm();
  for (int it = 0; it < 40 && e > 0.0; ++it) {
    const Eigen::Matrix2d j = f.jacobian(x.x(), x.y());
    const Eigen::Vector2d r = f.value(x.x(), x.y());
    const Eigen::Matrix2d h = j.transpose() * j;
    const Eigen::Vector2d g = j.transpose() * r;
    const double scale = std::max(h.trace(), 1e-300);
    const Eigen::Matrix2d damped =
        h + lambda * scale * Eigen::Matrix2d::Identity();
    Eigen::Vector2d y = x - damped.inverse() * g;
    y = y.cwiseMax(0.0).cwiseMin(1.0);
    const double ey = f.value(y.x(), y.y()).squaredNorm();
    if (ey < e) {
      x = y;
      e = ey;
      lambda = std::max(1e-9, lambda * 0.3);
    } else {
      lambda *= 10.0;
      if (lambda > 1e6) break;
    }
  }
  return x;
}

// Scan resolution of the ray searches, and a table of cos / sin of k theta
// (k = 1, 2, 3) at the scan angles 2 pi m / kScan.
constexpr int kScan = 360;
struct ScanTable {
  double c[3][kScan], s[3][kScan];
  ScanTable() {
    for (int m = 0; m < kScan; ++m)
      for (int k = 0; k < 3; ++k) {
        c[k][m] = std::cos((k + 1) * kTwoPi * m / kScan);
        s[k][m] = std::sin((k + 1) * kTwoPi * m / kScan);
      }
  }
};
const ScanTable& scan_table() {
  static const ScanTable table;
  return table;
}

// Roots in [0, 2 pi) of a periodic function g from its values `scan` at
// the kScan angles 2 pi m / kScan: each sign change refined by bisection on
// g, kept where keep(theta) holds.
template <typename G, typename K>
std::vector<double> periodic_roots(const double* scan, const G& g,
                                   const K& keep) {
  std::vector<double> out;
  for (int k = 0; k < kScan; ++k) {
    const double g0 = scan[k], g1 = scan[(k + 1) % kScan];
    if ((g0 >= 0.0) == (g1 >= 0.0)) continue;
    double lo = kTwoPi * k / kScan, hi = kTwoPi * (k + 1) / kScan, glo = g0;
    for (int it = 0; it < 32; ++it) {  // 1 degree / 2^32
      const double mid = 0.5 * (lo + hi);
      const double gm = g(mid);
      if ((gm >= 0.0) == (glo >= 0.0)) {
        lo = mid;
        glo = gm;
      } else {
        hi = mid;
      }
    }
    const double theta = wrap_angle_2pi(0.5 * (lo + hi));
    if (keep(theta)) out.push_back(theta);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Checks that the classification agrees with the index of the point.
bool consistent(int winding, const LinearClassification& c) {
  if (winding == 1) {
    return c.delta > 0.0 &&
           (c.separatrix_angles.size() == 1 || c.separatrix_angles.size() == 3);
  }
  if (winding == -1) return c.delta < 0.0 && c.separatrix_angles.size() == 3;
  return false;
}

DegenerateType type_of(int winding) {
  if (winding == 1) return DegenerateType::kWedge;
  if (winding == -1) return DegenerateType::kTrisector;
  return DegenerateType::kHigherOrder;
}

// A one-frame field holding a copy of `frame`, for FieldSampler.
TensorField single_frame(const TensorFrame& frame, const GridGeometry& grid) {
  TensorField one;
  one.grid = grid;
  one.times = {0.0};
  one.frames = {frame};
  return one;
}

// Rays where the sampled field is radial on the circle of `radius` metres.
std::vector<double> circle_angles(const FieldSampler& sampler,
                                  const Eigen::Vector2d& centre,
                                  double radius) {
  auto value = [&](double c, double s, double c2, double s2) {
    const Eigen::Vector2d t =
        sampler.tensor_in_frame(centre + radius * Eigen::Vector2d(c, s), 0);
    return std::complex<double>(t.x(), t.y()) * std::complex<double>(c2, -s2);
  };
  auto at = [&](double theta) {
    return value(std::cos(theta), std::sin(theta), std::cos(2 * theta),
                 std::sin(2 * theta));
  };
  const ScanTable& tab = scan_table();
  double scan[kScan];
  // A sign change of Im where the circle crosses a zero (line) of the field
  // is no ray: a ray needs the field there, radial, |tau| = Re.
  double largest = 0.0;
  for (int m = 0; m < kScan; ++m) {
    const std::complex<double> v =
        value(tab.c[0][m], tab.s[0][m], tab.c[1][m], tab.s[1][m]);
    scan[m] = v.imag();
    largest = std::max(largest, std::abs(v));
  }
  return periodic_roots(
      scan, [&](double t) { return at(t).imag(); },
      [&](double t) { return at(t).real() > 1e-3 * largest; });
}

struct Found {
  Eigen::Vector2d position;  // metres
  int winding;
  double delta;
  Eigen::Matrix2d jacobian;  // per metre
  DegeneratePoint::Location location;
};

}  // namespace

void DetectionOptions::validate() const {
  if (!(zero_tolerance >= 0.0 && zero_tolerance < 1.0))
    throw Error("--zero-tolerance", "must be in [0, 1)");
  if (!(merge_radius >= 0.0 && merge_radius <= 10.0))
    throw Error("--merge-radius", "must be in [0, 10] cells");
  if (!(separatrix_check_radius >= 0.0 && separatrix_check_radius <= 10.0))
    throw Error("--separatrix-check-radius", "must be in [0, 10] cells");
}

int square_winding(const double t11[4], const double t12[4],
                   const double g11[4], const double g12[4], double kappa) {
  Sample c[4];
  for (int k = 0; k < 4; ++k)
    c[k] = {t11[k], t12[k], g11 ? g11[k] : 0.0, g12 ? g12[k] : 0.0};
  return winding_of(c, kappa);
}

LinearClassification classify_jacobian(const Eigen::Matrix2d& j) {
  const std::complex<double> a(0.5 * (j(0, 0) + j(1, 1)),
                               0.5 * (j(1, 0) - j(0, 1)));
  const std::complex<double> b(0.5 * (j(0, 0) - j(1, 1)),
                               0.5 * (j(1, 0) + j(0, 1)));
  LinearClassification out;
  out.delta = j.determinant();
  auto value = [&](double theta) {
    return a * std::polar(1.0, -theta) + b * std::polar(1.0, -3.0 * theta);
  };
  // Im(A e^{-i t} + B e^{-3 i t}) = A_i cos t - A_r sin t + B_i cos 3t -
  // B_r sin 3t on the scan angles.
  const ScanTable& tab = scan_table();
  double scan[kScan];
  for (int m = 0; m < kScan; ++m)
    scan[m] = a.imag() * tab.c[0][m] - a.real() * tab.s[0][m] +
              b.imag() * tab.c[2][m] - b.real() * tab.s[2][m];
  out.separatrix_angles = periodic_roots(
      scan, [&](double t) { return value(t).imag(); },
      [&](double t) { return value(t).real() > 0.0; });
  return out;
}

std::vector<double> separatrix_angles_on_circle(const TensorFrame& frame,
                                                const GridGeometry& grid,
                                                const Eigen::Vector2d& centre,
                                                double radius) {
  const TensorField one = single_frame(frame, grid);
  return circle_angles(FieldSampler(one), centre, radius);
}

namespace {

// Stage 1: checks the inputs; returns max |T|^2 over the frame.
double checked_scale2(const TensorFrame& frame, const GridGeometry& grid,
                      const DetectionOptions& options) {
  options.validate();
  const std::size_t n = grid.size();
  if (grid.width < 1 || grid.height < 1 || !(grid.resolution > 0.0))
    throw Error("", "cannot detect degenerate points on an empty grid");
  if (frame.t11.size() != n || frame.t12.size() != n)
    throw Error("", "the frame has " + std::to_string(frame.t11.size()) +
                        " / " + std::to_string(frame.t12.size()) +
                        " values per channel, the grid " + std::to_string(n));
  if (options.mask && !options.mask->geometry().same_as(grid))
    throw Error("", "the detection mask's grid differs from the field's");
  double scale2 = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double a = frame.t11[k], b = frame.t12[k];
    if (!std::isfinite(a) || !std::isfinite(b))
      throw Error("", "the field has a non-finite value at cell " +
                          std::to_string(k % grid.width) + ", " +
                          std::to_string(k / grid.width));
    scale2 = std::max(scale2, a * a + b * b);
  }
  return scale2;
}

// Stage 2: the samples with their geometric perturbation g + i h =
// -(d tau / dz)^2, d/dz = (d/dx - i d/dy) / 2, from central differences in
// cell units (one-sided at the grid border) of the zero-snapped values,
// rounded to float32 and zero-snapped; computed when a square first needs
// them (a value depends only on the frame, so every square sees the same).
class PerturbedSamples {
 public:
  // Values below tol are zeros; so are derivatives below tol per cell, and
  // the perturbation (a square of derivatives) below tol^2.
  PerturbedSamples(const TensorFrame& frame, const GridGeometry& grid,
                   double tol)
      : frame_(frame),
        grid_(grid),
        tol_(tol),
        g_tol_(tol * tol),
        cache_(new Sample[grid.size()]),
        cached_(grid.size(), 0) {}

  const Sample& at(int i, int j) {
    const std::size_t k = grid_.index(i, j);
    Sample& x = cache_[k];
    if (cached_[k]) return x;
    cached_[k] = 1;
    x.a = raw(i, j, false);
    x.b = raw(i, j, true);
    // d tau / dz = (P + i Q) / 2 with P = a_x + b_y, Q = b_x - a_y.
    const double p =
        derivative(i, j, false, true) + derivative(i, j, true, false);
    const double q =
        derivative(i, j, true, true) - derivative(i, j, false, false);
    x.g = snap(static_cast<float>(-(p * p - q * q) / 4.0), g_tol_);
    x.h = snap(static_cast<float>(-(p * q) / 2.0), g_tol_);
    return x;
  }

 private:
  static double snap(double v, double t) { return std::abs(v) <= t ? 0.0 : v; }
  double raw(int i, int j, bool second) const {
    const std::size_t k = grid_.index(i, j);
    return snap(second ? frame_.t12[k] : frame_.t11[k], tol_);
  }
  double derivative(int i, int j, bool second, bool along_x) const {
    const int lo_i = along_x ? std::max(0, i - 1) : i;
    const int hi_i = along_x ? std::min(grid_.width - 1, i + 1) : i;
    const int lo_j = along_x ? j : std::max(0, j - 1);
    const int hi_j = along_x ? j : std::min(grid_.height - 1, j + 1);
    const int span = along_x ? hi_i - lo_i : hi_j - lo_j;
    if (span == 0) return 0.0;
    return (raw(hi_i, hi_j, second) - raw(lo_i, lo_j, second)) / span;
  }

  const TensorFrame& frame_;
  const GridGeometry& grid_;
  const double tol_, g_tol_;
  std::unique_ptr<Sample[]> cache_;
  std::vector<std::uint8_t> cached_;
};

// Stage 3: the points of every dual square (i0..i1-1) x (j0..j1-1), in
// square order: index by winding, location by the bilinear solve or its
// fallbacks (degenerate.h).
std::vector<Found> find_in_squares(const TensorFrame& frame,
                                   const GridGeometry& grid,
                                   const DetectionOptions& options, double tol,
                                   PerturbedSamples& samples, int i0, int j0,
                                   int i1, int j1) {
  const double res = grid.resolution;
  std::vector<Found> found;
  const float* t11 = frame.t11.data();
  const float* t12 = frame.t12.data();
  const float ftol = static_cast<float>(tol);
  auto one_sign = [ftol](float v0, float v1, float v2, float v3) {
    return (v0 > ftol && v1 > ftol && v2 > ftol && v3 > ftol) ||
           (v0 < -ftol && v1 < -ftol && v2 < -ftol && v3 < -ftol);
  };
  std::vector<Root> roots;
  for (int j = j0; j < j1; ++j) {
    for (int i = i0; i < i1; ++i) {
      const std::size_t k[4] = {grid.index(i, j), grid.index(i + 1, j),
                                grid.index(i + 1, j + 1), grid.index(i, j + 1)};
      // Fast rejection: a channel clearly of one sign at all four corners.
      if (one_sign(t11[k[0]], t11[k[1]], t11[k[2]], t11[k[3]]) ||
          one_sign(t12[k[0]], t12[k[1]], t12[k[2]], t12[k[3]]))
        continue;
      if (options.mask) {
        const auto& m = options.mask->data();
        if (!m[k[0]] || !m[k[1]] || !m[k[2]] || !m[k[3]]) continue;
      }
      const Sample c[4] = {samples.at(i, j), samples.at(i + 1, j),
                           samples.at(i + 1, j + 1), samples.at(i, j + 1)};
      // A perturbed channel of one sign on all four corners can neither
      // wind nor (see below) hold an isolated zero of the unperturbed one.
      int sa = 0, sb = 0;
      for (int q = 0; q < 4; ++q) {
        sa += lex_sign(c[q].a, c[q].g);
        sb += lex_sign(c[q].b, c[q].h);
      }
      if (std::abs(sa) == 4 || std::abs(sb) == 4) continue;
      const int w = winding_of(c, options.zero_tolerance);
      const double a[4] = {c[0].a, c[1].a, c[2].a, c[3].a};
      const double b[4] = {c[0].b, c[1].b, c[2].b, c[3].b};
      const Bilinear f(a, b);
      const bool isolated = bilinear_roots(f, roots);
      int interior_sum = 0;
      for (const Root& r : roots)
        if (strictly_inside(r)) interior_sum += r.sign;
      const Eigen::Vector2d corner = grid.cell_center(i, j);
      using Location = DegeneratePoint::Location;
      auto emit = [&](double u, double v, int winding, Location how) {
        const Eigen::Matrix2d jac = f.jacobian(u, v) / res;
        found.push_back({corner + Eigen::Vector2d(u, v) * res, winding,
                         jac.determinant(), jac, how});
      };
      if (isolated && interior_sum == w) {
        for (const Root& r : roots)
          if (strictly_inside(r))
            emit(r.u, r.v, r.sign, Location::kBilinearRoot);
        continue;
      }
      if (w == 0) continue;
      // The index is decided by the perturbation: one point of sign w, at
      // the limit of the perturbed zero. A channel that vanishes on the
      // whole square is replaced by its perturbation (the zero of
      // (a, eps h) as eps -> 0 is the zero of (a, h)); then a root of the
      // right sign on the closed square, else the minimiser of |T|.
      const bool a_zero = a[0] == 0 && a[1] == 0 && a[2] == 0 && a[3] == 0;
      const bool b_zero = b[0] == 0 && b[1] == 0 && b[2] == 0 && b[3] == 0;
      const double ea[4] = {c[0].g, c[1].g, c[2].g, c[3].g};
      const double eb[4] = {c[0].h, c[1].h, c[2].h, c[3].h};
      const Bilinear fe(a_zero ? ea : a, b_zero ? eb : b);
      const bool isolated_e =
          (a_zero || b_zero) ? bilinear_roots(fe, roots) : isolated;
      const Root* best = nullptr;
      if (isolated_e)
        for (const Root& r : roots)
          if (r.sign == w && !best) best = &r;
      if (best) {
        emit(std::clamp(best->u, 0.0, 1.0), std::clamp(best->v, 0.0, 1.0), w,
             Location::kOutlineRoot);
      } else {
        const Eigen::Vector2d x = minimise_norm(a_zero || b_zero ? fe : f);
        emit(x.x(), x.y(), w, Location::kMinimumNorm);
      }
    }
  }

  return found;
}

// Stage 4: clusters of same-sign points closer than `merge` metres, in
// the order of their first (smallest-index) member; an empty entry for
// every index that is not a cluster's first.
std::vector<std::vector<std::size_t>> merge_clusters(
    const std::vector<Found>& found, double merge) {
  // Same-sign points closer than `merge` metres: union-find over the pairs
  // found by a sweep over the points sorted by y.
  const std::size_t m = found.size();
  UnionFind sets(m);
  if (merge > 0.0 && m > 1) {
    // Points are in square order: sorting indices by cell row then column
    // allows a sweep over a window of rows.
    std::vector<std::size_t> order(m);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
      return found[x].position.y() < found[y].position.y() ||
             (found[x].position.y() == found[y].position.y() && x < y);
    });
    for (std::size_t s = 0; s < m; ++s) {
      const Found& p = found[order[s]];
      for (std::size_t t = s + 1; t < m; ++t) {
        const Found& q = found[order[t]];
        if (q.position.y() - p.position.y() >= merge) break;
        if ((p.winding > 0) != (q.winding > 0)) continue;
        if ((p.position - q.position).norm() < merge)
          sets.unite(order[s], order[t]);
      }
    }
  }

  // Clusters in the order of their first (smallest-index) member.
  std::vector<std::vector<std::size_t>> clusters(m);
  for (std::size_t x = 0; x < m; ++x) clusters[sets.find(x)].push_back(x);
  return clusters;
}

// Stage 5: one point per cluster: position, winding and type, Jacobian
// classification and separatrix rays (linearisation or circle), location
// and merge count.
std::vector<DegeneratePoint> classify_clusters(
    const TensorFrame& frame, const GridGeometry& grid,
    const DetectionOptions& options, const std::vector<Found>& found,
    const std::vector<std::vector<std::size_t>>& clusters) {
  const std::size_t m = found.size();
  const double res = grid.resolution;
  std::vector<DegeneratePoint> points;
  if (m == 0) return points;
  const TensorField one = single_frame(frame, grid);
  const FieldSampler sampler(one);
  const double check_radius = options.separatrix_check_radius * res;
  for (std::size_t r = 0; r < m; ++r) {
    const std::vector<std::size_t>& members = clusters[r];
    if (members.empty()) continue;
    DegeneratePoint p;
    p.id = static_cast<int>(points.size());
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (std::size_t x : members) {
      sum += found[x].position;
      p.winding += found[x].winding;
      p.location = std::max(p.location, found[x].location);
    }
    p.merged = static_cast<int>(members.size());
    p.position = sum / static_cast<double>(members.size());
    p.type = type_of(p.winding);
    if (members.size() == 1) {
      const LinearClassification c = classify_jacobian(found[r].jacobian);
      p.delta = c.delta;
      // The linearisation's rays, unless the field a little farther out
      // (check radius) has a different number of them: then the Jacobian
      // describes sub-cell structure no trace could follow apart, and the
      // rays found on that circle are the separatrices.
      std::vector<double> around;
      if (check_radius > 0.0)
        around = circle_angles(sampler, p.position, check_radius);
      if (consistent(p.winding, c) &&
          (check_radius == 0.0 ||
           around.size() == c.separatrix_angles.size())) {
        p.separatrix_angles = c.separatrix_angles;
      } else {
        p.separatrix_angles = check_radius > 0.0
                                  ? around
                                  : circle_angles(sampler, p.position, res);
        p.rays = DegeneratePoint::RaySource::kCircle;
      }
    } else {
      double extent = 0.0;
      for (std::size_t x : members)
        extent = std::max(extent, (found[x].position - p.position).norm());
      double delta = 0.0;
      for (std::size_t x : members) delta += found[x].delta;
      p.delta = delta / static_cast<double>(members.size());
      p.separatrix_angles = circle_angles(sampler, p.position,
                                          extent + std::max(res, check_radius));
      p.rays = DegeneratePoint::RaySource::kCircle;
    }
    points.push_back(std::move(p));
  }
  return points;
}

}  // namespace

std::vector<DegeneratePoint> detect_degenerate_points(
    const TensorFrame& frame, const GridGeometry& grid,
    const DetectionOptions& options) {
  const double scale2 = checked_scale2(frame, grid, options);
  const double tol = options.zero_tolerance * std::sqrt(scale2);
  const int i0 = std::max(0, options.i_begin);
  const int j0 = std::max(0, options.j_begin);
  const int i1 = std::min(grid.width - 1, options.i_end);
  const int j1 = std::min(grid.height - 1, options.j_end);
  if (i0 >= i1 || j0 >= j1) return {};
  PerturbedSamples samples(frame, grid, tol);
  const std::vector<Found> found =
      find_in_squares(frame, grid, options, tol, samples, i0, j0, i1, j1);
  const std::vector<std::vector<std::size_t>> clusters =
      merge_clusters(found, options.merge_radius * grid.resolution);
  return classify_clusters(frame, grid, options, found, clusters);
}

}  // namespace ts
