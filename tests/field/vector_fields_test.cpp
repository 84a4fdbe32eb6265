// The comparison's vector fields (field/vector_fields.h) against answers
// known in closed form: the 5-point Laplace solve on harmonic data, the
// gradient field's direction in a corridor and its zero in a closed room,
// and the potential field's wall normals and critical points in a
// rectangular room.

#include "field/vector_fields.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "field/synthetic_floor.h"
#include "topo/vector_topology.h"

namespace ts {
namespace {

using testing::rasterise;

constexpr double kPi = 3.14159265358979323846;

GridGeometry grid(int w, int h, double res, const Eigen::Vector2d& origin) {
  GridGeometry g;
  g.width = w;
  g.height = h;
  g.resolution = res;
  g.origin = origin;
  return g;
}

TEST(LaplaceSolve, StripBetweenObstacleAndUnknownIsLinear) {
  // A corridor row j = 1 of free cells i = 1 .. 18 between an obstacle
  // column (i = 0, phi = 1) and an unknown column (i = 19, phi = 0). Its two
  // sides (rows 0 and 2) carry the linear profile as Dirichlet values, so
  // that the strip is one-dimensional: the 5-point Laplacian of a linear
  // function is 0, and the solve must return phi_i = 1 - i / 19 exactly (up
  // to the factorisation's rounding).
  const GridGeometry g = grid(20, 3, 0.05, {0.0, 0.0});
  std::vector<std::uint8_t> domain(g.size(), 0);
  std::vector<double> value(g.size(), 0.0);
  auto linear = [](int i) { return 1.0 - i / 19.0; };
  for (int i = 0; i < 20; ++i) {
    value[g.index(i, 0)] = value[g.index(i, 2)] = linear(i);
    if (i == 0) value[g.index(i, 1)] = 1.0;
    if (i > 0 && i < 19) domain[g.index(i, 1)] = 1;
  }
  const std::vector<double> phi =
      solve_laplace_dirichlet(g, domain, value, 0.0, "strip");
  ASSERT_EQ(phi.size(), g.size());
  for (int i = 0; i < 20; ++i) EXPECT_NEAR(phi[g.index(i, 1)], linear(i), 1e-9);
  // Dirichlet cells keep their values exactly.
  EXPECT_EQ(phi[g.index(0, 1)], 1.0);
  EXPECT_EQ(phi[g.index(19, 1)], 0.0);
  EXPECT_EQ(phi[g.index(7, 0)], linear(7));
}

TEST(LaplaceSolve, DiscreteHarmonicQuadraticIsReproduced) {
  // x^2 - y^2 (cell units) has a 5-point Laplacian of exactly 0: with its
  // values on the border ring and beyond-grid value 0 never used (the
  // domain does not touch the grid border), the interior is x^2 - y^2.
  const GridGeometry g = grid(13, 9, 1.0, {0.0, 0.0});
  std::vector<std::uint8_t> domain(g.size(), 0);
  std::vector<double> value(g.size(), 0.0);
  auto f = [](int i, int j) {
    return (i - 5.3) * (i - 5.3) - (j - 3.1) * (j - 3.1);
  };
  for (int j = 0; j < 9; ++j)
    for (int i = 0; i < 13; ++i) {
      const bool ring = i == 0 || j == 0 || i == 12 || j == 8;
      if (ring)
        value[g.index(i, j)] = f(i, j);
      else
        domain[g.index(i, j)] = 1;
    }
  const std::vector<double> phi =
      solve_laplace_dirichlet(g, domain, value, 0.0, "quadratic");
  for (int j = 0; j < 9; ++j)
    for (int i = 0; i < 13; ++i)
      EXPECT_NEAR(phi[g.index(i, j)], f(i, j), 1e-9) << i << "," << j;
}

TEST(LaplaceSolve, SizeMismatchIsAnError) {
  const GridGeometry g = grid(4, 4, 1.0, {0.0, 0.0});
  try {
    solve_laplace_dirichlet(g, std::vector<std::uint8_t>(15, 1),
                            std::vector<double>(16, 0.0), 0.0, "here");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "here");
  }
}

// A corridor 2 m x 0.5 m (map resolution 0.05 m): an occupied end wall at
// x < 0, occupied side walls, open (unknown) beyond x = 2, unknown outside.
FloorMap corridor_map() {
  const GridGeometry g = grid(60, 40, 0.05, {-0.5, -0.5});
  return rasterise(g, [](const Eigen::Vector2d& p) {
    const bool in_y = p.y() > 0.0 && p.y() < 0.5;
    const bool wall_y = p.y() > -0.1 && p.y() < 0.6;
    if (p.x() > 0.0 && p.x() < 2.0 && in_y) return kCellFree;
    if (p.x() > -0.1 && p.x() < 2.0 && wall_y) return kCellOccupied;
    return kCellUnknown;
  });
}

TEST(GradientField, CorridorFlowsFromTheObstacleToTheUnknown) {
  const FloorMap map = corridor_map();
  std::vector<double> phi;
  GradientFieldReport rep;
  const VectorField f = build_gradient_field(map, KeyFrameOptions{}, "test",
                                             "corridor", &phi, &rep);
  const GridGeometry& g = f.grid;
  EXPECT_EQ(rep.free_cells, 40u * 10u);
  EXPECT_EQ(rep.frontier_cells, 10u);  // the open end's column
  EXPECT_EQ(rep.closed_cells, 0u);
  std::size_t checked = 0;
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      const Eigen::Vector2d c = g.cell_center(i, j);
      const std::size_t k = g.index(i, j);
      const bool free =
          c.x() > 0.0 && c.x() < 2.0 && c.y() > 0.0 && c.y() < 0.5;
      if (!free) {
        EXPECT_EQ(f.vx[k], 0.0f);  // zero off the domain
        EXPECT_EQ(f.vy[k], 0.0f);
        continue;
      }
      ++checked;
      // From the obstacle side (x = 0) to the unknown side (x = 2), and
      // away from the side walls towards the corridor's centre line.
      EXPECT_GT(f.vx[k], 0.0f) << c.transpose();
      EXPECT_GT(phi[k], 0.0);
      EXPECT_LT(phi[k], 1.0);
      EXPECT_LT(phi[g.index(i + 1, j)], phi[k]);  // falls along the strip
      // The central difference of phi (1/m).
      const double h = g.resolution;
      EXPECT_NEAR(f.vx[k],
                  -(phi[g.index(i + 1, j)] - phi[g.index(i - 1, j)]) / (2 * h),
                  1e-5);
      // Mirror symmetry about y = 0.25: vy changes sign, vx does not.
      const Eigen::Vector2i m = g.world_to_cell({c.x(), 0.5 - c.y()});
      const std::size_t km = g.index(m.x(), m.y());
      EXPECT_NEAR(f.vx[km], f.vx[k], 1e-5);
      EXPECT_NEAR(f.vy[km], -f.vy[k], 1e-5);
      if (c.y() < 0.25) EXPECT_GT(f.vy[k], 0.0f);
    }
  EXPECT_EQ(checked, 400u);
}

TEST(GradientField, ClosedRoomHasNoGradient) {
  // Two rooms 1.5 x 1 m, side by side: the left one walled all round, the
  // right one with a 0.4 m gap in its right wall to unknown space.
  const GridGeometry mg = grid(100, 50, 0.05, {-0.5, -0.5});
  const FloorMap map = rasterise(mg, [](const Eigen::Vector2d& p) {
    const bool in_y = p.y() > 0.0 && p.y() < 1.0;
    const bool left =
        p.x() > 0.0 && p.x()<1.5, right = p.x()> 1.6 && p.x() < 3.1;
    if (in_y && (left || right)) return kCellFree;
    const bool gap = p.x() >= 3.1 && p.x() < 3.2 && p.y() > 0.3 && p.y() < 0.7;
    if (gap) return kCellFree;
    if (p.x() > -0.1 && p.x() < 3.2 && p.y() > -0.1 && p.y() < 1.1)
      return kCellOccupied;
    return kCellUnknown;
  });
  std::vector<double> phi;
  GradientFieldReport rep;
  const VectorField f =
      build_gradient_field(map, KeyFrameOptions{}, "test", "rooms", &phi, &rep);
  const GridGeometry& g = f.grid;
  EXPECT_EQ(rep.closed_cells, 30u * 20u);  // the whole left room
  std::size_t left = 0, right = 0, right_moving = 0;
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      const Eigen::Vector2d c = g.cell_center(i, j);
      const std::size_t k = g.index(i, j);
      if (c.y() < 0.0 || c.y() > 1.0) continue;
      if (c.x() > 0.0 && c.x() < 1.5) {
        ++left;
        EXPECT_EQ(f.vx[k], 0.0f);  // exactly, as documented
        EXPECT_EQ(f.vy[k], 0.0f);
        EXPECT_NEAR(phi[k], 1.0, 1e-9);
      } else if (c.x() > 1.6 && c.x() < 3.1) {
        ++right;
        right_moving += std::hypot(f.vx[k], f.vy[k]) > 1e-6;
        EXPECT_LT(phi[k], 1.0);
      }
    }
  EXPECT_EQ(left, 600u);
  EXPECT_EQ(right, 600u);
  EXPECT_EQ(right_moving, right);
}

// The 6 x 4 m room of the paper's comparison scale: free inside, walls of
// 0.1 m, unknown outside, map resolution 0.05 m, centred on the origin.
FloorMap room() { return testing::room_map(6.0, 4.0, 0.0, 0.1, 0.05); }

TEST(PotentialField, NearAWallItIsTheInwardNormal) {
  const FloorMap map = room();
  PotentialFieldReport rep;
  std::vector<KeyFrameConstraint> normals;
  const VectorField f = build_potential_field(map, KeyFrameOptions{}, "test",
                                              "room", &normals, &rep);
  EXPECT_EQ(rep.ambiguous, 0u);  // one free side for every sample
  EXPECT_EQ(rep.constraints, normals.size());
  EXPECT_GT(rep.constraints, 40u);
  const GridGeometry& g = f.grid;
  double worst = 0.0;
  std::size_t checked = 0;
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      const Eigen::Vector2d c = g.cell_center(i, j);
      if (std::abs(c.x()) > 3.0 || std::abs(c.y()) > 2.0) continue;
      // Distances to the four walls; near one (<= 0.3 m) and at least 1 m
      // from the two walls across it (their normals are then weighted by
      // less than exp(-(1 - 0.3^2) / sigma^2) ~ 2.6 % of its own).
      const double d[4] = {c.x() + 3.0, 3.0 - c.x(), c.y() + 2.0, 2.0 - c.y()};
      const Eigen::Vector2d n[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
      for (int w = 0; w < 4; ++w) {
        if (d[w] > 0.3) continue;
        bool clear = true;
        for (int o = 0; o < 4; ++o)
          if (o != w && d[o] < 1.0 && (o / 2 != w / 2)) clear = false;
        if (!clear) continue;
        const Eigen::Vector2d v(f.vx[g.index(i, j)], f.vy[g.index(i, j)]);
        const double angle =
            std::acos(std::clamp(v.normalized().dot(n[w]), -1.0, 1.0));
        worst = std::max(worst, angle);
        EXPECT_GT(v.norm(), 0.95) << c.transpose();
        ++checked;
      }
    }
  EXPECT_GT(checked, 1000u);
  EXPECT_LT(worst * 180.0 / kPi, 2.0);  // measured: 0.84 degrees
}

TEST(PotentialField, RoomHasOneSinkAtTheCentre) {
  // The medial axis of the 6 x 4 room: the segment y = 0, |x| <= 1, and four
  // branches from its junctions (+-1, 0) to the corners. Along the branches
  // two normals blend to the diagonal (no zero); on the segment the facing
  // long walls cancel and what is left of the short walls' normals (weights
  // ~exp(-((3 - |x|)^2 - 4) / sigma^2)) points to the middle: a single sink
  // at the room's centre, halfway between the junctions, and no saddle (so
  // no separatrix), not a critical point at either junction.
  const FloorMap map = room();
  const VectorField f =
      build_potential_field(map, KeyFrameOptions{}, "test", "room");
  const TopologyGraph t =
      extract_vector_topology(f, &map, TraceOptions{}, "room");
  ASSERT_EQ(t.points.size(), 1u);
  const DegeneratePoint& p = t.points[0];
  EXPECT_EQ(p.type, DegenerateType::kSink);
  EXPECT_EQ(p.winding, 1);
  EXPECT_NEAR(p.position.x(), 0.0, 1e-3);
  EXPECT_NEAR(p.position.y(), 0.0, 1e-3);
  for (const Eigen::Vector2d junction : {Eigen::Vector2d(-1, 0), {1, 0}})
    EXPECT_NEAR((p.position - junction).norm(), 1.0, 1e-3);
  // Steep across the corridor, nearly flat along it: det J > 0 but tiny.
  EXPECT_GT(p.delta, 0.0);
  EXPECT_LT(p.delta, 1e-3);
  EXPECT_NEAR(p.lfs, 2.0, 0.06);  // 2 m to the long walls' cell centres
  EXPECT_TRUE(t.edges.empty());
  EXPECT_EQ(t.excluded_occupied + t.excluded_unknown, 0);
}

}  // namespace
}  // namespace ts
