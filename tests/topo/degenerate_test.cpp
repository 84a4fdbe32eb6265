// Degenerate point detection (topo/degenerate.h) on analytic fields: the
// linear wedge and trisector at off-grid points (one point, right type,
// located within 0.01 cell, separatrices at the analytic angles), two
// opposite zeros inside one dual square, the symbolic perturbation on exact
// zero lines and zeros exactly on samples, noise below the zero tolerance,
// the index sum against an independent boundary winding, higher-order
// points, region and mask restriction, and bad input.

#include "topo/degenerate.h"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <complex>
#include <functional>
#include <random>

#include "core/error.h"

namespace ts {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

const GridGeometry kGrid{40, 30, 0.05, {-1.0, -0.75}};

// (t11, t12) = f(x, y) sampled at the cell centres of g (float32, as stored).
TensorFrame sample(const GridGeometry& g,
                   const std::function<Eigen::Vector2d(double, double)>& f) {
  TensorFrame frame;
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      const Eigen::Vector2d p = g.cell_center(i, j);
      const Eigen::Vector2d t = f(p.x(), p.y());
      frame.t11.push_back(static_cast<float>(t.x()));
      frame.t12.push_back(static_cast<float>(t.y()));
    }
  return frame;
}

// Smallest angular distance between two angles (radians).
double angle_gap(double a, double b) {
  const double d = std::remainder(a - b, 2.0 * kPi);
  return std::abs(d);
}

void expect_angles(const std::vector<double>& got,
                   const std::vector<double>& want, double tol) {
  ASSERT_EQ(got.size(), want.size());
  for (double w : want) {
    double best = 1e9;
    for (double g : got) best = std::min(best, angle_gap(g, w));
    EXPECT_LT(best, tol) << "no separatrix near " << w / kDeg << " deg";
  }
}

const Eigen::Vector2d kP0(0.1234, -0.0567);  // off-grid in both coordinates

TEST(Degenerate, LinearWedgeOffGrid) {
  const TensorFrame f = sample(kGrid, [](double x, double y) {
    return Eigen::Vector2d(x - kP0.x(), y - kP0.y());
  });
  const std::vector<DegeneratePoint> p = detect_degenerate_points(f, kGrid);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].id, 0);
  EXPECT_EQ(p[0].type, DegenerateType::kWedge);
  EXPECT_EQ(p[0].winding, 1);
  EXPECT_LT((p[0].position - kP0).norm(), 0.01 * kGrid.resolution);
  EXPECT_NEAR(p[0].delta, 1.0, 1e-5);  // det J of the identity
  // A = 1, B = 0: Im(e^{-i theta}) = 0 with positive real part -> theta = 0.
  expect_angles(p[0].separatrix_angles, {0.0}, 1.0 * kDeg);
  EXPECT_EQ(p[0].lfs, -1.0);
  // Found as an isolated root, rays from the Jacobian, nothing merged.
  EXPECT_EQ(p[0].location, DegeneratePoint::Location::kBilinearRoot);
  EXPECT_EQ(p[0].rays, DegeneratePoint::RaySource::kJacobian);
  EXPECT_EQ(p[0].merged, 1);
}

TEST(Degenerate, LinearTrisectorOffGridAndItsThreeSeparatrices) {
  const TensorFrame f = sample(kGrid, [](double x, double y) {
    return Eigen::Vector2d(x - kP0.x(), -(y - kP0.y()));
  });
  const std::vector<DegeneratePoint> p = detect_degenerate_points(f, kGrid);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].type, DegenerateType::kTrisector);
  EXPECT_EQ(p[0].winding, -1);
  EXPECT_LT((p[0].position - kP0).norm(), 0.01 * kGrid.resolution);
  EXPECT_NEAR(p[0].delta, -1.0, 1e-5);
  // A = 0, B = 1: -sin 3 theta = 0, cos 3 theta > 0 -> 0, 120, 240 degrees.
  expect_angles(p[0].separatrix_angles, {0.0, 120 * kDeg, 240 * kDeg},
                1.0 * kDeg);
}

TEST(Degenerate, RotatedTrisectorSeparatricesAtGenericAngles) {
  // tau = e^{i beta} conj(z): rays at beta / 3 + k 120 degrees.
  const double beta = 1.0;
  const std::complex<double> rot = std::polar(1.0, beta);
  const TensorFrame f = sample(kGrid, [&](double x, double y) {
    const std::complex<double> t =
        rot * std::conj(std::complex<double>(x - kP0.x(), y - kP0.y()));
    return Eigen::Vector2d(t.real(), t.imag());
  });
  const std::vector<DegeneratePoint> p = detect_degenerate_points(f, kGrid);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].type, DegenerateType::kTrisector);
  EXPECT_LT((p[0].position - kP0).norm(), 0.01 * kGrid.resolution);
  expect_angles(p[0].separatrix_angles,
                {beta / 3, beta / 3 + 120 * kDeg, beta / 3 + 240 * kDeg},
                1.0 * kDeg);
}

TEST(Degenerate, ClassifyJacobianMatchesADenseScan) {
  // For random Jacobians, every returned ray satisfies the separatrix
  // condition and the count equals the sign changes of a dense scan.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n < 100; ++n) {
    Eigen::Matrix2d j;
    j << u(rng), u(rng), u(rng), u(rng);
    const LinearClassification c = classify_jacobian(j);
    EXPECT_DOUBLE_EQ(c.delta, j.determinant());
    const std::complex<double> a(0.5 * (j(0, 0) + j(1, 1)),
                                 0.5 * (j(1, 0) - j(0, 1)));
    const std::complex<double> b(0.5 * (j(0, 0) - j(1, 1)),
                                 0.5 * (j(1, 0) + j(0, 1)));
    auto value = [&](double t) {
      return a * std::polar(1.0, -t) + b * std::polar(1.0, -3.0 * t);
    };
    int count = 0;
    const int m = 36000;
    for (int k = 0; k < m; ++k) {
      const double t0 = 2 * kPi * k / m, t1 = 2 * kPi * (k + 1) / m;
      if ((value(t0).imag() >= 0) != (value(t1).imag() >= 0) &&
          value(0.5 * (t0 + t1)).real() > 0)
        ++count;
    }
    EXPECT_EQ(static_cast<int>(c.separatrix_angles.size()), count);
    for (double t : c.separatrix_angles) {
      EXPECT_LT(std::abs(value(t).imag()), 1e-9 * std::abs(value(t)));
      EXPECT_GT(value(t).real(), 0.0);
      EXPECT_GE(t, 0.0);
      EXPECT_LT(t, 2 * kPi);
    }
    if (c.delta < 0) {
      EXPECT_EQ(c.separatrix_angles.size(), 3u);
    }
  }
}

TEST(Degenerate, TwoOppositeZerosInOneSquareAreBothFound) {
  // In cell coordinates (X, Y) relative to sample (i0, j0): t11 = XY - 0.2,
  // t12 = X + Y - 1 (bilinear, so interpolated exactly). Zeros: X + Y = 1,
  // XY = 0.2, i.e. X = (1 -+ sqrt(0.2)) / 2: both inside square (i0, j0);
  // det J = Y - X is + at the first (wedge), - at the second (trisector).
  const int i0 = 17, j0 = 11;
  const GridGeometry& g = kGrid;
  const Eigen::Vector2d c0 = g.cell_center(i0, j0);
  const TensorFrame f = sample(g, [&](double x, double y) {
    const double X = (x - c0.x()) / g.resolution,
                 Y = (y - c0.y()) / g.resolution;
    return Eigen::Vector2d(X * Y - 0.2, X + Y - 1.0);
  });
  const std::vector<DegeneratePoint> p = detect_degenerate_points(f, g);
  ASSERT_EQ(p.size(), 2u);
  const double r = std::sqrt(0.2);
  const Eigen::Vector2d w =
      c0 + g.resolution * Eigen::Vector2d((1 - r) / 2, (1 + r) / 2);
  const Eigen::Vector2d t =
      c0 + g.resolution * Eigen::Vector2d((1 + r) / 2, (1 - r) / 2);
  // Ordered by the first cell coordinate within the square.
  EXPECT_EQ(p[0].type, DegenerateType::kWedge);
  EXPECT_EQ(p[1].type, DegenerateType::kTrisector);
  EXPECT_LT((p[0].position - w).norm(), 1e-4 * g.resolution);
  EXPECT_LT((p[1].position - t).norm(), 1e-4 * g.resolution);
  // The square's index is 0, so the winding alone would find nothing.
  double a[4], b[4];
  const int ci[4] = {0, 1, 1, 0}, cj[4] = {0, 0, 1, 1};
  for (int k = 0; k < 4; ++k) {
    const std::size_t idx = g.index(i0 + ci[k], j0 + cj[k]);
    a[k] = f.t11[idx];
    b[k] = f.t12[idx];
  }
  EXPECT_EQ(square_winding(a, b), 0);
}

TEST(Degenerate, ExactZeroLinesGiveNoSpuriousPoints) {
  // An axis-aligned wall makes t12 exactly 0; with t11 changing sign along
  // x = x0 (and exactly 0 on a whole sample column, and on the diagonal in
  // the second field) the zero set is a line, not a point. The perturbed
  // field has no zero at all there; unperturbed winding with wrapped angle
  // steps would see steps of exactly pi and decide them by rounding.
  const double x0 = kGrid.cell_center(13, 0).x();  // on a sample column
  const TensorFrame column = sample(
      kGrid, [&](double x, double) { return Eigen::Vector2d(x - x0, 0.0); });
  EXPECT_TRUE(detect_degenerate_points(column, kGrid).empty());
  const TensorFrame diagonal = sample(kGrid, [&](double x, double y) {
    return Eigen::Vector2d(0.0,
                           (x - kGrid.origin.x()) - (y - kGrid.origin.y()));
  });
  EXPECT_TRUE(detect_degenerate_points(diagonal, kGrid).empty());
  // Every square has a well-defined index: all zero here.
  EXPECT_TRUE(detect_degenerate_points(
                  column, kGrid, {nullptr, 0, 0, INT_MAX, INT_MAX, 0.0, 0.0})
                  .empty());
}

TEST(Degenerate, RotatedZeroLinesOfOneScaledTensorGiveNoPoints) {
  // tau = f(p) c with a fixed unit c: two perpendicular walls at any angle
  // give this across their bisector. The values are collinear with the
  // origin only up to float32 rounding, which must not decide anything:
  // without the collinearity tolerance, rounding makes chains of pairs.
  std::size_t spurious = 0;
  for (double gamma : {0.3, 1.1, 2.0}) {
    for (double line : {0.2, 0.9}) {
      const Eigen::Vector2d n(std::cos(line), std::sin(line));
      const TensorFrame f = sample(kGrid, [&](double x, double y) {
        const double v = n.dot(Eigen::Vector2d(x, y) - kP0);
        return Eigen::Vector2d(v * std::cos(gamma), v * std::sin(gamma));
      });
      EXPECT_TRUE(detect_degenerate_points(f, kGrid).empty())
          << "gamma " << gamma << ", line " << line;
      DetectionOptions exact;
      exact.zero_tolerance = 0.0;
      spurious += detect_degenerate_points(f, kGrid, exact).size();
    }
  }
  EXPECT_GT(spurious, 0u);  // what the tolerance prevents
}

TEST(Degenerate, ZeroExactlyOnASampleIsFoundOnce) {
  // A wedge sitting exactly on sample (20, 15): four squares share it, and
  // the whole row and column through it hold exact zeros of one channel.
  const Eigen::Vector2d s = kGrid.cell_center(20, 15);
  const TensorFrame f = sample(kGrid, [&](double x, double y) {
    return Eigen::Vector2d(x - s.x(), y - s.y());
  });
  const std::vector<DegeneratePoint> p = detect_degenerate_points(f, kGrid);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].type, DegenerateType::kWedge);
  EXPECT_LT((p[0].position - s).norm(), 0.01 * kGrid.resolution);
  // Not strictly inside any square: decided by the perturbation, located on
  // a square's outline (topo.json says so).
  EXPECT_EQ(p[0].location, DegeneratePoint::Location::kOutlineRoot);
  // The same with a trisector.
  const TensorFrame t = sample(kGrid, [&](double x, double y) {
    return Eigen::Vector2d(x - s.x(), s.y() - y);
  });
  const std::vector<DegeneratePoint> q = detect_degenerate_points(t, kGrid);
  ASSERT_EQ(q.size(), 1u);
  EXPECT_EQ(q[0].type, DegenerateType::kTrisector);
  EXPECT_LT((q[0].position - s).norm(), 0.01 * kGrid.resolution);
}

TEST(Degenerate, NoiseBelowTheZeroToleranceNeverDecidesTheTopology) {
  // t12 should be 0 (an axis-aligned wall) but carries rounding noise of
  // 1e-9: with the tolerance it is an exact zero; without it the noise
  // makes wedge-trisector pairs along t11 = 0.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> noise(-1e-9, 1e-9);
  TensorFrame f = sample(kGrid, [&](double x, double) {
    return Eigen::Vector2d(x - kP0.x(), 0.0);
  });
  for (float& v : f.t12) v = static_cast<float>(noise(rng));
  EXPECT_TRUE(detect_degenerate_points(f, kGrid).empty());
  DetectionOptions exact;
  exact.zero_tolerance = 0.0;
  exact.merge_radius = 0.0;
  const std::vector<DegeneratePoint> noisy =
      detect_degenerate_points(f, kGrid, exact);
  EXPECT_GT(noisy.size(), 4u);
}

// Winding of the doubled angle along the outline of the sample rectangle,
// from wrapped atan2 steps (valid for a generic field: no zero, no step of
// pi on the outline).
int boundary_winding(const TensorFrame& f, const GridGeometry& g) {
  std::vector<std::size_t> ring;
  for (int i = 0; i < g.width - 1; ++i) ring.push_back(g.index(i, 0));
  for (int j = 0; j < g.height - 1; ++j)
    ring.push_back(g.index(g.width - 1, j));
  for (int i = g.width - 1; i > 0; --i)
    ring.push_back(g.index(i, g.height - 1));
  for (int j = g.height - 1; j > 0; --j) ring.push_back(g.index(0, j));
  double total = 0.0;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const std::size_t a = ring[k], b = ring[(k + 1) % ring.size()];
    const double d =
        std::atan2(f.t12[b], f.t11[b]) - std::atan2(f.t12[a], f.t11[a]);
    total += std::remainder(d, 2 * kPi);
  }
  return static_cast<int>(std::lround(total / (2 * kPi)));
}

TEST(Degenerate, IndexSumEqualsTheBoundaryWindingOnRandomFields) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 20; ++n) {
    // A sum of eight random Gaussian-weighted basis tensors (like eq. 3).
    std::vector<Eigen::Vector4d> c;  // x, y, cos 2 theta, sin 2 theta
    for (int k = 0; k < 8; ++k) {
      const double th = 2 * kPi * u(rng);
      c.emplace_back(-1.0 + 2.0 * u(rng), -0.75 + 1.5 * u(rng), std::cos(th),
                     std::sin(th));
    }
    const TensorFrame f = sample(kGrid, [&](double x, double y) {
      Eigen::Vector2d t = Eigen::Vector2d::Zero();
      for (const Eigen::Vector4d& q : c)
        t += std::exp(-(std::pow(x - q[0], 2) + std::pow(y - q[1], 2)) / 0.09) *
             Eigen::Vector2d(q[2], q[3]);
      return t;
    });
    DetectionOptions o;
    o.merge_radius = 0.0;
    int sum = 0;
    for (const DegeneratePoint& p : detect_degenerate_points(f, kGrid, o))
      sum += p.winding;
    EXPECT_EQ(sum, boundary_winding(f, kGrid)) << "field " << n;
  }
}

TEST(Degenerate, HigherOrderPointIsReportedAsSuch) {
  // tau = z^2 (winding +2: index +1) and conj(z)^2 (winding -2) at an
  // off-grid point: the sampled field splits them into two same-sign points
  // close together, merged into one higher-order point.
  for (int s : {1, -1}) {
    const TensorFrame f = sample(kGrid, [&](double x, double y) {
      std::complex<double> z(x - kP0.x(), s * (y - kP0.y()));
      z = z * z;
      return Eigen::Vector2d(z.real(), z.imag());
    });
    const std::vector<DegeneratePoint> p = detect_degenerate_points(f, kGrid);
    ASSERT_EQ(p.size(), 1u) << "sign " << s;
    EXPECT_EQ(p[0].type, DegenerateType::kHigherOrder);
    EXPECT_EQ(p[0].winding, 2 * s);
    EXPECT_LT((p[0].position - kP0).norm(), kGrid.resolution);
    EXPECT_EQ(p[0].merged, 2);  // two same-sign detections
    EXPECT_EQ(p[0].rays, DegeneratePoint::RaySource::kCircle);
    // z^2: the field is radial along theta where 2 theta = 2 theta... i.e.
    // everywhere on a circle for +2? No: tau e^{-2 i theta} = r^2 is real
    // positive for every theta, a "centre" with no isolated rays; conj(z)^2
    // has rays where e^{-4 i theta} is real positive: 0, 90, 180, 270 deg.
    if (s == -1) {
      expect_angles(p[0].separatrix_angles,
                    {0.0, 90 * kDeg, 180 * kDeg, 270 * kDeg}, 3.0 * kDeg);
    }
    DetectionOptions no_merge;
    no_merge.merge_radius = 0.0;
    const std::vector<DegeneratePoint> split =
        detect_degenerate_points(f, kGrid, no_merge);
    ASSERT_EQ(split.size(), 2u);
    EXPECT_EQ(split[0].winding + split[1].winding, 2 * s);
  }
}

TEST(Degenerate, RegionAndMaskRestrictTheSearch) {
  // Two wedges and a trisector from a product-like field.
  const Eigen::Vector2d a(-0.5, 0.1), b(0.4, -0.2);
  const TensorFrame f = sample(kGrid, [&](double x, double y) {
    const std::complex<double> z(x, y), za(a.x(), a.y()), zb(b.x(), b.y());
    const std::complex<double> t = (z - za) * std::conj(z - zb);
    return Eigen::Vector2d(t.real(), t.imag());
  });
  const std::vector<DegeneratePoint> all = detect_degenerate_points(f, kGrid);
  // The field is quadratic, so its bilinear interpolant locates the zeros
  // only to O(h^2): within 0.1 cell. Ordered by square: b (lower) first.
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].type, DegenerateType::kTrisector);
  EXPECT_EQ(all[1].type, DegenerateType::kWedge);
  EXPECT_LT((all[0].position - b).norm(), 0.1 * kGrid.resolution);
  EXPECT_LT((all[1].position - a).norm(), 0.1 * kGrid.resolution);
  // Only the squares left of x = 0 (columns < 20): the wedge alone, same
  // position and rays to the bit.
  DetectionOptions left;
  left.i_end = 20;
  const std::vector<DegeneratePoint> l =
      detect_degenerate_points(f, kGrid, left);
  ASSERT_EQ(l.size(), 1u);
  EXPECT_EQ(l[0].position, all[1].position);
  EXPECT_EQ(l[0].separatrix_angles, all[1].separatrix_angles);
  // A mask that excludes the trisector's cells.
  Grid2D<std::uint8_t> mask(kGrid, 1);
  const Eigen::Vector2i cb = kGrid.world_to_cell(b);
  for (int dj = -2; dj <= 2; ++dj)
    for (int di = -2; di <= 2; ++di) mask.at(cb.x() + di, cb.y() + dj) = 0;
  DetectionOptions masked;
  masked.mask = &mask;
  const std::vector<DegeneratePoint> m =
      detect_degenerate_points(f, kGrid, masked);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].type, DegenerateType::kWedge);
}

TEST(Degenerate, ZeroFieldHasNoPointsAndBadInputThrows) {
  TensorFrame zero;
  zero.t11.assign(kGrid.size(), 0.0f);
  zero.t12.assign(kGrid.size(), 0.0f);
  EXPECT_TRUE(detect_degenerate_points(zero, kGrid).empty());
  TensorFrame short_frame = zero;
  short_frame.t12.pop_back();
  EXPECT_THROW(detect_degenerate_points(short_frame, kGrid), Error);
  TensorFrame nan = zero;
  nan.t11[5] = std::nanf("");
  EXPECT_THROW(detect_degenerate_points(nan, kGrid), Error);
  DetectionOptions bad;
  bad.zero_tolerance = 1.5;
  EXPECT_THROW(detect_degenerate_points(zero, kGrid, bad), Error);
  Grid2D<std::uint8_t> other({10, 10, 0.05, {0, 0}}, 1);
  DetectionOptions wrong_mask;
  wrong_mask.mask = &other;
  EXPECT_THROW(detect_degenerate_points(zero, kGrid, wrong_mask), Error);
}

}  // namespace
}  // namespace ts
