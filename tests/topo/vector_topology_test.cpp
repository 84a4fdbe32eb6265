// The skeleton of a vector field (topo/vector_topology.h) on analytic fields
// sampled at the cell centres of a grid, without a floor map (every point
// free): each test knows its critical points, their types and, for the
// saddles, where the four separatrices go.

#include "topo/vector_topology.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace ts {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// A grid of `w` x `h` cells of 0.1 m with its lower-left corner at `origin`.
GridGeometry grid(int w, int h, const Eigen::Vector2d& origin) {
  GridGeometry g;
  g.width = w;
  g.height = h;
  g.resolution = 0.1;
  g.origin = origin;
  return g;
}

// v(cell centre) on `g`.
VectorField sample(
    const GridGeometry& g,
    const std::function<Eigen::Vector2d(const Eigen::Vector2d&)>& v) {
  VectorField f;
  f.grid = g;
  f.vx.resize(g.size());
  f.vy.resize(g.size());
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      const Eigen::Vector2d x = v(g.cell_center(i, j));
      f.vx[g.index(i, j)] = static_cast<float>(x.x());
      f.vy[g.index(i, j)] = static_cast<float>(x.y());
    }
  return f;
}

// The critical point off every cell centre and every dual-square edge.
const Eigen::Vector2d kC(0.237, -0.114);
const GridGeometry kGrid = grid(40, 40, {-2.0, -2.0});

TopologyGraph extract(const VectorField& f) {
  return extract_vector_topology(f, nullptr, TraceOptions{}, "analytic");
}

// Angle of `a` to `b` modulo 2 pi, in [0, pi].
double angle_between(double a, double b) {
  return std::abs(std::remainder(a - b, 2.0 * kPi));
}

TEST(VectorTopology, LinearSourceAtItsZero) {
  const TopologyGraph t =
      extract(sample(kGrid, [](const Eigen::Vector2d& p) { return p - kC; }));
  ASSERT_EQ(t.points.size(), 1u);
  const DegeneratePoint& p = t.points[0];
  EXPECT_EQ(p.type, DegenerateType::kSource);
  EXPECT_EQ(p.winding, 1);
  // The bilinear interpolant of a linear field is the field: its zero is
  // exact up to the float samples.
  EXPECT_NEAR(p.position.x(), kC.x(), 1e-5);
  EXPECT_NEAR(p.position.y(), kC.y(), 1e-5);
  EXPECT_NEAR(p.delta, 1.0, 1e-4);  // det J = det I
  EXPECT_TRUE(t.edges.empty());     // only saddles have separatrices
  EXPECT_TRUE(p.separatrix_angles.empty());
  EXPECT_EQ(t.excluded_occupied + t.excluded_unknown, 0);
}

TEST(VectorTopology, LinearSinkAtItsZero) {
  const TopologyGraph t =
      extract(sample(kGrid, [](const Eigen::Vector2d& p) { return kC - p; }));
  ASSERT_EQ(t.points.size(), 1u);
  EXPECT_EQ(t.points[0].type, DegenerateType::kSink);
  EXPECT_EQ(t.points[0].winding, 1);
  EXPECT_NEAR(t.points[0].position.x(), kC.x(), 1e-5);
  EXPECT_NEAR(t.points[0].position.y(), kC.y(), 1e-5);
  EXPECT_NEAR(t.points[0].delta, 1.0, 1e-4);  // det(-I) = 1
  EXPECT_TRUE(t.edges.empty());
}

// A saddle whose unstable axis is at `angle` (the field R diag(1, -1) R^T
// (p - c)): one point, four separatrices along the two axes, each a straight
// line from the point out of the grid.
void check_saddle(double angle) {
  SCOPED_TRACE("unstable axis at " + std::to_string(angle / kDeg) + " deg");
  const Eigen::Vector2d e1(std::cos(angle), std::sin(angle));
  const Eigen::Vector2d e2(-e1.y(), e1.x());
  const TopologyGraph t = extract(sample(kGrid, [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d d = p - kC;
    return (e1 * d.dot(e1) - e2 * d.dot(e2)).eval();
  }));
  ASSERT_EQ(t.points.size(), 1u);
  const DegeneratePoint& s = t.points[0];
  EXPECT_EQ(s.type, DegenerateType::kSaddle);
  EXPECT_EQ(s.winding, -1);
  EXPECT_NEAR(s.position.x(), kC.x(), 1e-5);
  EXPECT_NEAR(s.position.y(), kC.y(), 1e-5);
  EXPECT_NEAR(s.delta, -1.0, 1e-4);

  // Start directions: angle + k 90 degrees, ascending in [0, 2 pi).
  ASSERT_EQ(s.separatrix_angles.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    double best = kPi;
    for (double a : s.separatrix_angles)
      best = std::min(best, angle_between(a, angle + k * 0.5 * kPi));
    EXPECT_LT(best, 0.01 * kDeg) << "axis " << k;
  }
  for (std::size_t k = 1; k < 4; ++k)
    EXPECT_LT(s.separatrix_angles[k - 1], s.separatrix_angles[k]);

  ASSERT_EQ(t.edges.size(), 4u);
  const Eigen::Vector2d lo = kGrid.origin, hi = kGrid.max_corner();
  for (std::size_t k = 0; k < 4; ++k) {
    SCOPED_TRACE("edge " + std::to_string(k));
    const TopoEdge& e = t.edges[k];
    EXPECT_EQ(e.from, 0);
    EXPECT_EQ(e.to, -1);
    EXPECT_EQ(e.end, EdgeEnd::kBorder) << to_string(e.end);
    ASSERT_GE(e.polyline.size(), 2u);
    const Eigen::Vector2d d =
        (e.polyline.back() - e.polyline.front()).normalized();
    const double a = std::atan2(d.y(), d.x());
    EXPECT_LT(angle_between(a, s.separatrix_angles[k]), 1.0 * kDeg);
    // Every point on the axis line through c (direction d).
    const Eigen::Vector2d axis(std::cos(s.separatrix_angles[k]),
                               std::sin(s.separatrix_angles[k]));
    for (const Eigen::Vector2d& q : e.polyline) {
      const Eigen::Vector2d r = q - kC;
      EXPECT_LT(std::abs(r.x() * axis.y() - r.y() * axis.x()), 2e-3);
    }
    // The last point is beyond the grid by less than one step (0.1 m).
    const Eigen::Vector2d end = e.polyline.back();
    const double out = std::max({lo.x() - end.x(), end.x() - hi.x(),
                                 lo.y() - end.y(), end.y() - hi.y()});
    EXPECT_GE(out, 0.0);
    EXPECT_LT(out, 0.1 + 1e-9);
    EXPECT_NEAR(e.length, (end - e.polyline.front()).norm(), 1e-4);
  }
}

TEST(VectorTopology, SaddleHasFourSeparatricesAlongItsAxes) {
  check_saddle(0.0);          // (x, -y): the coordinate axes
  check_saddle(30.0 * kDeg);  // turned: no help from the grid
}

TEST(VectorTopology, CentreIsReportedAsSink) {
  // (-y, x): winding +1, trace J = 0 exactly (vx does not change along x nor
  // vy along y, sample for sample). The code reports a centre as a sink.
  const TopologyGraph t = extract(sample(kGrid, [](const Eigen::Vector2d& p) {
    const Eigen::Vector2d d = p - kC;
    return Eigen::Vector2d(-d.y(), d.x());
  }));
  ASSERT_EQ(t.points.size(), 1u);
  EXPECT_EQ(t.points[0].type, DegenerateType::kSink);
  EXPECT_EQ(t.points[0].winding, 1);
  EXPECT_NEAR(t.points[0].position.x(), kC.x(), 1e-5);
  EXPECT_NEAR(t.points[0].position.y(), kC.y(), 1e-5);
  EXPECT_NEAR(t.points[0].delta, 1.0, 1e-4);  // det [[0,-1],[1,0]]
  EXPECT_TRUE(t.edges.empty());
}

TEST(VectorTopology, TwoSourcesAndTheSaddleBetween) {
  // v = (X^3 - X, Y), X = x - cx, Y = y - cy: sources at X = +-1 (J =
  // diag(2, 1)), a saddle at X = 0 (J = diag(-1, 1)) whose stable
  // separatrices run along Y = 0 into the sources and whose unstable ones
  // along X = 0 out of the grid.
  const GridGeometry g = grid(50, 40, {-2.5, -2.0});
  const TopologyGraph t = extract(sample(g, [](const Eigen::Vector2d& p) {
    const Eigen::Vector2d d = p - kC;
    return Eigen::Vector2d(d.x() * d.x() * d.x() - d.x(), d.y());
  }));
  ASSERT_EQ(t.points.size(), 3u);
  int left = -1, right = -1, saddle = -1;
  for (const DegeneratePoint& p : t.points) {
    const double x = p.position.x() - kC.x();
    if (p.type == DegenerateType::kSaddle) saddle = p.id;
    if (p.type == DegenerateType::kSource) (x < 0 ? left : right) = p.id;
  }
  ASSERT_GE(left, 0);
  ASSERT_GE(right, 0);
  ASSERT_GE(saddle, 0);
  const double cell = g.resolution;
  const Eigen::Vector2d want[3] = {kC - Eigen::Vector2d(1, 0),
                                   kC + Eigen::Vector2d(1, 0), kC};
  const int id[3] = {left, right, saddle};
  for (int k = 0; k < 3; ++k) {
    SCOPED_TRACE("point " + std::to_string(k));
    const Eigen::Vector2d at = t.points[id[k]].position;
    // The bilinear interpolant's zero of a cubic: within a tenth of a cell.
    EXPECT_LT((at - want[k]).norm(), 0.1 * cell);
  }
  EXPECT_GT(t.points[left].delta, 0.0);
  EXPECT_LT(t.points[saddle].delta, 0.0);

  ASSERT_EQ(t.edges.size(), 4u);
  int to_left = 0, to_right = 0, border = 0;
  for (const TopoEdge& e : t.edges) {
    EXPECT_EQ(e.from, saddle);
    if (e.end == EdgeEnd::kDegeneratePoint) {
      to_left += e.to == left;
      to_right += e.to == right;
      // Along Y = 0, about 1 m long.
      EXPECT_NEAR(e.length, 1.0, 0.1);
      for (const Eigen::Vector2d& q : e.polyline)
        EXPECT_NEAR(q.y(), kC.y(), 1e-4);
    } else {
      EXPECT_EQ(e.end, EdgeEnd::kBorder) << to_string(e.end);
      ++border;
      for (const Eigen::Vector2d& q : e.polyline)
        EXPECT_NEAR(q.x(), kC.x(), 1e-4);
    }
  }
  EXPECT_EQ(to_left, 1);
  EXPECT_EQ(to_right, 1);
  EXPECT_EQ(border, 2);
}

TEST(VectorTopology, SquareOfZSplitsIntoTwoIndexOnePoints) {
  // v = z^2 (z = X + iY) has one zero of index +2 at c. Four samples per
  // dual square, each side's turn wrapped to (-pi, pi], cannot wind twice
  // (that needs every side to turn by pi exactly), so the sampled field
  // shows it as two winding +1 points in neighbouring squares: the total
  // index is kept, the higher-order type is not reached.
  const TopologyGraph t = extract(sample(kGrid, [](const Eigen::Vector2d& p) {
    const Eigen::Vector2d d = p - kC;
    return Eigen::Vector2d(d.x() * d.x() - d.y() * d.y(), 2 * d.x() * d.y());
  }));
  ASSERT_EQ(t.points.size(), 2u);
  for (const DegeneratePoint& p : t.points) {
    EXPECT_EQ(p.winding, 1);
    // J of z^2 is 2z as a matrix, trace 4 X: a sink left of c, a source
    // right of it.
    EXPECT_EQ(p.type, p.position.x() < kC.x() ? DegenerateType::kSink
                                              : DegenerateType::kSource);
    EXPECT_LT((p.position - kC).norm(), 0.1);  // within a cell of c
  }
  EXPECT_NE(t.points[0].type, t.points[1].type);
  EXPECT_LT((t.points[0].position - t.points[1].position).norm(), 0.15);
  EXPECT_TRUE(t.edges.empty());
}

TEST(VectorTopology, ZeroCornersAreSkipped) {
  // The gradient field is exactly 0 off its domain: a source whose left
  // half is zeroed has no detection in the squares touching the zeros.
  VectorField f =
      sample(kGrid, [](const Eigen::Vector2d& p) { return p - kC; });
  for (int j = 0; j < kGrid.height; ++j)
    for (int i = 0; i < kGrid.width; ++i)
      if (kGrid.cell_center(i, j).x() < kC.x() - 0.05)
        f.vx[kGrid.index(i, j)] = f.vy[kGrid.index(i, j)] = 0.0f;
  EXPECT_TRUE(extract(f).points.empty());
}

}  // namespace
}  // namespace ts
