// Key-frame tensor fields (lib/field/key_frame.h, §4.1): boundary cells,
// farthest-point sampling, tangents, the normalised Gaussian blend against a
// brute-force evaluation, the analytic cases (straight wall, right-angle
// corner, circle), the far field of a rotated 6 m x 6 m room (a direction
// everywhere but at its degenerate points), the non-generic axis-aligned
// room, grids, determinism and bad input.

#include "field/key_frame.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <set>
#include <sstream>

#include "core/error.h"
#include "field/blend_reference.h"
#include "field/synthetic_floor.h"
#include "io/tfield.h"

namespace ts {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Major-eigenvector angle of a tensor, radians in (-pi/2, pi/2].
double major_angle(double t11, double t12) {
  return 0.5 * std::atan2(t12, t11);
}
// |a - b| between two line directions (mod pi), degrees in [0, 90].
double line_angle_deg(double a, double b) {
  return std::abs(std::remainder(a - b, M_PI)) / kDeg;
}

std::string tfield_bytes(const TensorField& f) {
  std::ostringstream out;
  write_tfield(out, f);
  return out.str();
}

// Cells (i, j) of `grid` whose centre satisfies pred.
template <typename F>
std::vector<Eigen::Vector2i> cells_where(const GridGeometry& g, F pred) {
  std::vector<Eigen::Vector2i> out;
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i)
      if (pred(g.cell_center(i, j))) out.emplace_back(i, j);
  return out;
}

TEST(BoundaryCells, OccupiedCellsSharingAnEdgeWithFree) {
  // Row 0 is the lowest row. F free, # occupied, ? unknown.
  //   row 2:  ? # #
  //   row 1:  ? # #
  //   row 0:  F ? #
  GridGeometry g{3, 3, 0.1, Eigen::Vector2d::Zero()};
  FloorMap map = make_floor_map(g, kCellUnknown);
  map.cells.at(0, 0) = kCellFree;
  for (auto [i, j] : {std::pair{1, 1}, {2, 1}, {1, 2}, {2, 2}, {2, 0}})
    map.cells.at(i, j) = kCellOccupied;
  Grid2D<std::uint8_t> b = boundary_cells(map);
  // (1, 1) touches the free cell only at a corner; (2, 0) is next to
  // unknown only: neither is surface.
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) EXPECT_EQ(b.at(i, j), 0) << i << "," << j;
  map.cells.at(1, 0) = kCellFree;  // now (1, 1) and (2, 0) share an edge
  b = boundary_cells(map);
  EXPECT_EQ(b.at(1, 1), 1);
  EXPECT_EQ(b.at(2, 0), 1);
  EXPECT_EQ(b.at(2, 1), 0);
  EXPECT_EQ(b.at(1, 2), 0);
  std::size_t n = 0;
  for (auto v : b.data()) n += v;
  EXPECT_EQ(n, 2u);
}

// A horizontal line of 41 occupied cells with free cells above and below.
FloorMap line_map() {
  GridGeometry g{45, 3, 0.05, Eigen::Vector2d(1.0, 2.0)};
  FloorMap map = make_floor_map(g, kCellFree);
  for (int i = 2; i < 43; ++i) map.cells.at(i, 1) = kCellOccupied;
  return map;
}

TEST(FarthestPointSampling, ExactOrderOnALineWithLowestIndexTies) {
  const FloorMap map = line_map();
  KeyFrameOptions o;  // d_s = 0.2 m = 4 cells
  std::size_t samples = 0;
  const auto cs = sample_constraints(map, o, &samples);
  // Cells along the line (offset from its first cell, i = 2): first the
  // lowest index 0, then the farthest 40, the middle 20, the tie 10 / 30
  // (lower first), then 5, 15, 25, 35; then every cell is within 2 cells
  // (0.1 m < d_s) of a sample and sampling stops.
  const std::vector<int> expected = {0, 40, 20, 10, 30, 5, 15, 25, 35};
  ASSERT_EQ(samples, expected.size());
  ASSERT_EQ(cs.size(), expected.size());
  for (std::size_t k = 0; k < cs.size(); ++k) {
    const Eigen::Vector2d want = map.cells.cell_center(2 + expected[k], 1);
    EXPECT_EQ(cs[k].position, want) << k;
    // A line along x: exactly (cos 0, sin 0), t12 = 0 without rounding.
    EXPECT_EQ(cs[k].doubled, Eigen::Vector2d(1.0, 0.0)) << k;
    EXPECT_EQ(cs[k].theta(), 0.0);
  }
}

TEST(FarthestPointSampling, SpacingAndCoverageOnARotatedRoom) {
  const FloorMap map = testing::room_map(6, 6, 17 * kDeg, 0.075, 0.05);
  // The farthest-point samples themselves: no snap, so no resampling of
  // the walls (step 3c).
  KeyFrameOptions o;
  o.snap_tolerance_deg = 0.0;
  std::size_t samples = 0;
  const auto cs = sample_constraints(map, o, &samples);
  ASSERT_GT(cs.size(), 50u);
  EXPECT_EQ(cs.size(), samples);  // walls: every sample has a tangent
  for (std::size_t a = 0; a < cs.size(); ++a)
    for (std::size_t b = a + 1; b < cs.size(); ++b)
      ASSERT_GE((cs[a].position - cs[b].position).norm(), 0.2 - 1e-12);
  const Grid2D<std::uint8_t> boundary = boundary_cells(map);
  double worst = 0;
  std::size_t cells = 0;
  for (int j = 0; j < boundary.height(); ++j)
    for (int i = 0; i < boundary.width(); ++i) {
      if (!boundary.at(i, j)) continue;
      ++cells;
      double best = INFINITY;
      for (const auto& c : cs)
        best = std::min(best, (c.position - boundary.cell_center(i, j)).norm());
      worst = std::max(worst, best);
    }
  EXPECT_LT(worst, 0.2);
  // The perimeter is 24 m; the spacing lies in [d_s, 2 d_s).
  EXPECT_GE(cs.size(), static_cast<std::size_t>(24.0 / 0.4));
  EXPECT_LE(cs.size(), static_cast<std::size_t>(24.0 / 0.2) + 8);
  EXPECT_GT(cells, 400u);
}

TEST(WallRuns, EvenSamplesOnTheWallLinesAndOneChamferPerCorner) {
  // Step 3c on the turned room: four runs joined at four corners; every
  // boundary cell within d_s of a constraint; the wall samples at most d_s
  // apart along their line and on it (within half a cell of every sample
  // of the same run's line), the corner samples at the lines' crossings.
  const FloorMap map = testing::room_map(6, 6, 17 * kDeg, 0.075, 0.05);
  SamplingReport report;
  const auto cs = sample_constraints(map, KeyFrameOptions{}, nullptr, &report);
  EXPECT_EQ(report.walls, 4u);
  EXPECT_EQ(report.junctions, 4u);
  const Grid2D<std::uint8_t> boundary = boundary_cells(map);
  double worst = 0.0;
  for (int j = 0; j < boundary.height(); ++j)
    for (int i = 0; i < boundary.width(); ++i) {
      if (!boundary.at(i, j)) continue;
      double best = INFINITY;
      for (const auto& c : cs)
        best = std::min(best, (c.position - boundary.cell_center(i, j)).norm());
      worst = std::max(worst, best);
    }
  EXPECT_LT(worst, 0.2);
  // Nearest neighbour of each constraint: at most d_s away (even spacing
  // L / ceil(L / d_s)), and not much closer (a 6 m wall: 0.1935 m).
  std::size_t chamfers = 0;
  for (std::size_t a = 0; a < cs.size(); ++a) {
    double nearest = INFINITY;
    for (std::size_t b = 0; b < cs.size(); ++b)
      if (b != a)
        nearest = std::min(nearest, (cs[a].position - cs[b].position).norm());
    EXPECT_LE(nearest, 0.2 + 1e-9) << a;
    EXPECT_GE(nearest, 0.19) << a;
    // The chamfer of a right angle: 45 degrees off both walls.
    const double off = std::abs(
        std::remainder(cs[a].theta() - report.orientations.at(0), M_PI / 2));
    if (std::abs(off - M_PI / 4) < 1e-9) ++chamfers;
  }
  EXPECT_EQ(chamfers, 4u);
}

TEST(Tangent, FollowsARotatedWallNotTheGridAxis) {
  for (double deg : {17.0, 30.0, 45.0, 5.0, -62.0}) {
    const FloorMap map = testing::wall_map(deg * kDeg, 0.075, 3.0, 0.05);
    const auto cs = sample_constraints(map, KeyFrameOptions{});
    ASSERT_GT(cs.size(), 20u);
    double worst = 0;
    for (const auto& c : cs)
      if (c.position.norm() < 2.5)
        worst = std::max(worst, line_angle_deg(c.theta(), deg * kDeg));
    // The staircase of a rasterised wall bends the local fit a little.
    EXPECT_LT(worst, 2.5) << deg;
  }
}

TEST(Tangent, IsolatedCellsGiveNoConstraint) {
  // Two specks: single occupied cells in free space have no direction.
  GridGeometry g{20, 20, 0.05, Eigen::Vector2d::Zero()};
  FloorMap map = make_floor_map(g, kCellFree);
  map.cells.at(5, 5) = kCellOccupied;
  map.cells.at(15, 12) = kCellOccupied;
  const Grid2D<std::uint8_t> b = boundary_cells(map);
  EXPECT_EQ(boundary_tangent(b, 5, 5, 6.0).coherence, 0.0);
  std::size_t samples = 0;
  EXPECT_TRUE(sample_constraints(map, KeyFrameOptions{}, &samples).empty());
  EXPECT_EQ(samples, 2u);
  EXPECT_THROW(build_key_frame(map, KeyFrameOptions{}, "", "specks.yaml"),
               Error);
  // A 3-cell bar along y: coherence 1, direction exactly (cos 180, 0).
  map.cells.at(3, 14) = map.cells.at(3, 15) = map.cells.at(3, 16) =
      kCellOccupied;
  const BoundaryTangent t = boundary_tangent(boundary_cells(map), 3, 15, 6.0);
  EXPECT_EQ(t.coherence, 1.0);
  EXPECT_EQ(t.doubled, Eigen::Vector2d(-1.0, 0.0));
}

TEST(Blend, EqualsBruteForceSummation) {
  const FloorMap map = testing::office_floor(2, 1, 3.0, 2.5, 0.1);
  KeyFrameOptions o;
  o.margin = 1.0;
  const KeyFrame key = build_key_frame(map, o);
  ASSERT_GT(key.constraints.size(), 50u);
  const TensorFrame& f = key.field.frames[0];
  const GridGeometry& g = key.field.grid;
  double worst_same = 0, worst_none = 0;
  for (int j = 0; j < g.height; ++j) {
    for (int i = 0; i < g.width; ++i) {
      const std::size_t k = g.index(i, j);
      const Eigen::Vector2d p = g.cell_center(i, j);
      // Same cut-off: equal up to rounding (float32 storage; the blend's
      // separable weights carry a few double ulps).
      const Eigen::Vector2d same =
          testing::blend_at(key.constraints, p, 0.5, 30);
      worst_same =
          std::max(worst_same, std::max(std::abs(f.t11[k] - same.x()),
                                        std::abs(f.t12[k] - same.y())));
      // No cut-off at all: the skipped terms are below e^-30.
      const Eigen::Vector2d none =
          testing::blend_at(key.constraints, p, 0.5, 0);
      worst_none = std::max(worst_none, (same - none).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(worst_same, 1.2e-7);  // float32 rounding of values <= 1
  EXPECT_LT(worst_none, 1e-10);
}

TEST(Blend, NormalisedMagnitudeAndTheRawSum) {
  // Constraints along a line at 30 degrees, every 0.25 m: |T^| = 1 exactly
  // in direction and magnitude (all T_i equal), however far away, where the
  // raw sum of eq. 3 is zero even in double.
  std::vector<KeyFrameConstraint> cs;
  const Eigen::Vector2d dir(std::cos(30 * kDeg), std::sin(30 * kDeg));
  for (int k = -20; k <= 20; ++k) {
    KeyFrameConstraint c;
    c.position = 0.25 * k * dir;
    c.doubled = Eigen::Vector2d(std::cos(60 * kDeg), std::sin(60 * kDeg));
    cs.push_back(c);
  }
  GridGeometry g{8, 8, 1.0, Eigen::Vector2d(20.0, -40.0)};  // ~30-45 m away
  const TensorFrame f = blend_constraints(cs, g, 0.5, 30);
  for (std::size_t k = 0; k < g.size(); ++k) {
    EXPECT_NEAR(std::hypot(f.t11[k], f.t12[k]), 1.0, 1e-6);
    EXPECT_LT(line_angle_deg(major_angle(f.t11[k], f.t12[k]), 30 * kDeg), 1e-4);
  }
  EXPECT_EQ(std::exp(-(30.0 * 30.0) / 0.25), 0.0);  // the raw weight
}

TEST(Blend, StraightWallParallelWithinOneDegree) {
  for (double deg : {17.0, 0.0, 90.0, 38.0}) {
    const FloorMap map = testing::wall_map(deg * kDeg, 0.075, 4.0, 0.05);
    const KeyFrame key = build_key_frame(map, KeyFrameOptions{});
    const GridGeometry& g = key.field.grid;
    const TensorFrame& f = key.field.frames[0];
    double worst = 0;
    std::size_t n = 0;
    for (const Eigen::Vector2i& c :
         cells_where(g, [&](const Eigen::Vector2d& p) {
           const Eigen::Vector2d u = testing::to_rotated(p, deg * kDeg);
           return std::abs(u.y()) <= 3 * 0.5 && std::abs(u.x()) < 3.5 &&
                  p.cwiseAbs().maxCoeff() < 4.0;  // inside the map
         })) {
      const std::size_t k = g.index(c.x(), c.y());
      worst = std::max(
          worst, line_angle_deg(major_angle(f.t11[k], f.t12[k]), deg * kDeg));
      ++n;
    }
    EXPECT_GT(n, 5000u);
    EXPECT_LE(worst, 1.0) << deg << " degrees";
  }
}

TEST(Blend, RightAngleCornerFollowsEachWall) {
  const double angle = 17 * kDeg, sigma = 0.5;
  const FloorMap map = testing::corner_map(angle, 0.075, 4.0, 0.05);
  const KeyFrame key = build_key_frame(map, KeyFrameOptions{});
  const GridGeometry& g = key.field.grid;
  const TensorFrame& f = key.field.frames[0];
  double worst[2] = {0, 0};
  std::size_t n[2] = {0, 0};
  for (int j = 0; j < g.height; ++j) {
    for (int i = 0; i < g.width; ++i) {
      const Eigen::Vector2d p = g.cell_center(i, j);
      if (p.cwiseAbs().maxCoeff() > 3.9) continue;  // inside the map
      const Eigen::Vector2d u = testing::to_rotated(p, angle);
      if (u.x() <= 0 || u.y() <= 0) continue;  // the free quadrant
      // Wall A is v = 0 (direction `angle`), wall B is u = 0.
      const double a = u.y(), b = u.x();
      const std::size_t k = g.index(i, j);
      const double theta = major_angle(f.t11[k], f.t12[k]);
      // Near one wall (within 3 sigma), nearer to it than to the other by
      // sigma, 3 sigma away from the corner along it and 0.5 m short of
      // where the wall leaves the map (u or v = 4 m at the map's edge).
      if (a <= 3 * sigma && b >= a + sigma && b >= 3 * sigma && b <= 3.5) {
        worst[0] = std::max(worst[0], line_angle_deg(theta, angle));
        ++n[0];
      }
      if (b <= 3 * sigma && a >= b + sigma && a >= 3 * sigma && a <= 3.5) {
        worst[1] = std::max(worst[1], line_angle_deg(theta, angle + M_PI / 2));
        ++n[1];
      }
    }
  }
  EXPECT_GT(n[0], 1000u);
  EXPECT_GT(n[1], 1000u);
  EXPECT_LE(worst[0], 1.0);
  EXPECT_LE(worst[1], 1.0);
}

TEST(Blend, CircleOfConstraintsGivesTangents) {
  // Exact constraints: 100 points on a circle of radius 2 m with their
  // tangents.
  std::vector<KeyFrameConstraint> cs;
  for (int k = 0; k < 100; ++k) {
    const double phi = 2 * M_PI * k / 100;
    KeyFrameConstraint c;
    c.position = 2.0 * Eigen::Vector2d(std::cos(phi), std::sin(phi));
    const double tangent = phi + M_PI / 2;
    c.doubled = Eigen::Vector2d(std::cos(2 * tangent), std::sin(2 * tangent));
    cs.push_back(c);
  }
  const GridGeometry g = testing::centred_grid(3.5, 0.05);
  const TensorFrame f = blend_constraints(cs, g, 0.5, 30);
  double worst = 0;
  for (const Eigen::Vector2i& c : cells_where(g, [](const Eigen::Vector2d& p) {
         return std::abs(p.norm() - 2.0) <= 0.5;
       })) {
    const Eigen::Vector2d p = g.cell_center(c.x(), c.y());
    const std::size_t k = g.index(c.x(), c.y());
    worst =
        std::max(worst, line_angle_deg(major_angle(f.t11[k], f.t12[k]),
                                       std::atan2(p.y(), p.x()) + M_PI / 2));
  }
  EXPECT_LT(worst, 0.05);

  // The same through the whole pipeline on a rasterised round room, within
  // 2 sigma of the wall: the farthest-point samples are spaced unevenly
  // (d_s to 2 d_s) along the arc, which tips the Gaussian mean of the
  // tangents by up to 2.5 degrees.
  const FloorMap map = testing::round_room_map(2.0, 0.1, 0.05);
  const KeyFrame key = build_key_frame(map, KeyFrameOptions{});
  worst = 0;
  const GridGeometry& kg = key.field.grid;
  for (const Eigen::Vector2i& c : cells_where(kg, [](const Eigen::Vector2d& p) {
         return p.norm() >= 2.0 - 2 * 0.5 && p.norm() < 2.0;
       })) {
    const Eigen::Vector2d p = kg.cell_center(c.x(), c.y());
    const std::size_t k = kg.index(c.x(), c.y());
    const TensorFrame& kf = key.field.frames[0];
    worst =
        std::max(worst, line_angle_deg(major_angle(kf.t11[k], kf.t12[k]),
                                       std::atan2(p.y(), p.x()) + M_PI / 2));
  }
  EXPECT_LT(worst, 3.0);
}

// Doubled-angle winding around the dual cell with lower-left cell (i, j):
// +-2 pi (index +-1/2, a wedge or trisector) when a degenerate point lies
// inside, 0 otherwise.
double winding(const GridGeometry& g, const TensorFrame& f, int i, int j) {
  const int ci[4] = {i, i + 1, i + 1, i}, cj[4] = {j, j, j + 1, j + 1};
  double sum = 0;
  for (int k = 0; k < 4; ++k) {
    const std::size_t a = g.index(ci[k], cj[k]);
    const std::size_t b = g.index(ci[(k + 1) % 4], cj[(k + 1) % 4]);
    sum += std::remainder(
        std::atan2(f.t12[b], f.t11[b]) - std::atan2(f.t12[a], f.t11[a]),
        2 * M_PI);
  }
  return sum;
}

TEST(FarField, RotatedRoomHasADirectionEverywhereButAtDegeneratePoints) {
  const FloorMap map = testing::room_map(6, 6, 17 * kDeg, 0.075, 0.05);
  const KeyFrame key = build_key_frame(map, KeyFrameOptions{});
  const GridGeometry& g = key.field.grid;
  const TensorFrame& f = key.field.frames[0];
  Grid2D<std::uint8_t> near(g, 0);
  int wedges = 0, trisectors = 0;
  for (int j = 0; j + 1 < g.height; ++j) {
    for (int i = 0; i + 1 < g.width; ++i) {
      const double w = winding(g, f, i, j);
      if (std::abs(w) < M_PI) continue;
      (w > 0 ? wedges : trisectors)++;
      for (int dj = -1; dj <= 2; ++dj)  // within one cell of the dual cell
        for (int di = -1; di <= 2; ++di)
          if (g.inside(i + di, j + dj)) near.at(i + di, j + dj) = 1;
    }
  }
  // The room centre and the corner bisectors hold the degenerate points.
  EXPECT_GE(wedges + trisectors, 1);
  constexpr float kEpsilon = 1e-6f;  // |T^| is O(1) (<= 1) elsewhere
  float smallest = INFINITY;
  std::size_t checked = 0;
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      if (near.at(i, j)) continue;
      const std::size_t k = g.index(i, j);
      const float m = std::hypot(f.t11[k], f.t12[k]);
      ASSERT_TRUE(std::isfinite(m));
      smallest = std::min(smallest, m);
      ++checked;
    }
  EXPECT_GT(smallest, kEpsilon);
  EXPECT_GT(checked, g.size() * 99 / 100);
  // (No index sum is asserted: at each corner the field turns through
  // +90 or -90 degrees across the bisector, as the sampling happens to
  // tip it, so the room need not hold index +1.)
  std::cout << "rotated room: " << wedges << " wedges, " << trisectors
            << " trisectors, min |T| away from them " << smallest << "\n";
}

TEST(NonGeneric, AxisAlignedRoomHasZeroT12AndAFlipAcrossTheBisector) {
  const FloorMap map = testing::room_map(6, 6, 0.0, 0.075, 0.05);
  // With corner samples following their own wall, the fully non-generic
  // case (by default the corner tangents turn and break it near corners).
  KeyFrameOptions options;
  options.corner_own_wall = true;
  const KeyFrame key = build_key_frame(map, options);
  const GridGeometry& g = key.field.grid;
  const TensorFrame& f = key.field.frames[0];
  // Every constraint is exactly axis-aligned, (+-1, 0), also those next to
  // a corner (their fit follows their own wall), so t12 vanishes
  // identically: in every cell, exactly, without rounding noise.
  for (const auto& c : key.constraints) {
    EXPECT_EQ(c.doubled.y(), 0.0) << c.position.transpose();
    EXPECT_EQ(std::abs(c.doubled.x()), 1.0);
  }
  std::size_t nonzero = 0;
  for (float v : f.t12) nonzero += v != 0.0f;
  EXPECT_EQ(nonzero, 0u);
  // Across the corner bisectors y = +-x the field flips by 90 degrees: +1
  // (horizontal walls) where the nearest wall is horizontal (|y| > |x|), -1
  // (vertical walls) on the other side, 0.14 m away on either side.
  int flips = 0;
  for (double s = -2.5; s <= 2.5; s += 0.25) {
    if (std::abs(s) < 0.5) continue;  // the centre, where all four meet
    for (const Eigen::Vector2d& p :
         {Eigen::Vector2d(s + 0.1, s - 0.1), Eigen::Vector2d(s - 0.1, s + 0.1),
          Eigen::Vector2d(s + 0.1, -s + 0.1),
          Eigen::Vector2d(s - 0.1, -s - 0.1)}) {
      const Eigen::Vector2i c = g.world_to_cell(p);
      const float t11 = f.t11[g.index(c.x(), c.y())];
      if (std::abs(p.y()) > std::abs(p.x()))
        EXPECT_GT(t11, 0.0f) << p.transpose();
      else
        EXPECT_LT(t11, 0.0f) << p.transpose();
      ++flips;
    }
  }
  EXPECT_EQ(flips, 4 * 18);
  // The flip goes through zero: along each bisector, t11 changes sign
  // between neighbouring cells, and t12 is 0 there too - a whole line of
  // zeros (the non-generic case; topology perturbs it symbolically).
  int sign_changes = 0;
  for (int k = 0; k + 1 < g.width; ++k) {
    const Eigen::Vector2i a = g.world_to_cell(Eigen::Vector2d(-2.5, -2.5));
    const int i = a.x() + k, j = a.y() + k;  // the diagonal of cells y = x
    if (!g.inside(i + 1, j) || g.cell_center(i, j).x() > 2.5) break;
    const float left = f.t11[g.index(i, j + 1)],
                right = f.t11[g.index(i + 1, j)];
    sign_changes += (left > 0 && right < 0) || (left < 0 && right > 0);
  }
  EXPECT_GT(sign_changes, 80);
}

TEST(Grid, MarginAndResolution) {
  const FloorMap map = testing::room_map(3, 2, 0.0, 0.1, 0.05);
  const GridGeometry& m = map.cells.geometry();
  KeyFrameOptions o;  // margin 0.5 m = 10 cells
  GridGeometry g = key_frame_grid(m, o);
  EXPECT_EQ(g.width, m.width + 20);
  EXPECT_EQ(g.height, m.height + 20);
  EXPECT_EQ(g.resolution, m.resolution);
  EXPECT_EQ(g.origin, m.origin - Eigen::Vector2d(0.5, 0.5));
  EXPECT_DOUBLE_EQ((m.origin.x() - g.origin.x()) / m.resolution, 10.0);
  o.margin = 0.12;  // rounded up to 3 cells
  g = key_frame_grid(m, o);
  EXPECT_EQ(g.width, m.width + 6);
  // A coarser field grid over the same extent, evaluated there (not a
  // resampled copy of the fine one).
  o.margin = 0.5;
  o.resolution = 0.2;
  g = key_frame_grid(m, o);
  EXPECT_EQ(g.resolution, 0.2);
  EXPECT_EQ(g.width, static_cast<int>(std::ceil(m.width * 0.05 / 0.2)) + 6);
  const KeyFrame coarse = build_key_frame(map, o);
  EXPECT_TRUE(coarse.field.grid.same_as(g));
  const TensorFrame direct = blend_constraints(coarse.constraints, g, 0.5, 30);
  EXPECT_EQ(coarse.field.frames[0].t11, direct.t11);
  EXPECT_EQ(coarse.field.frames[0].t12, direct.t12);
  EXPECT_THROW(key_frame_grid(m,
                              [] {
                                KeyFrameOptions big;
                                big.resolution = 1e-5;
                                return big;
                              }()),
               Error);
}

TEST(KeyFrame, DeterministicAndThreadIndependent) {
  const FloorMap map = testing::office_floor(2, 1, 4.0, 3.0, 0.05);
  KeyFrameOptions o;
  o.time = 8.0;
  const KeyFrame a = build_key_frame(map, o, "field-build test");
  const KeyFrame b = build_key_frame(map, o, "field-build test");
  EXPECT_EQ(tfield_bytes(a.field), tfield_bytes(b.field));
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const KeyFrame c = build_key_frame(map, o, "field-build test");
  omp_set_num_threads(threads);
  EXPECT_EQ(tfield_bytes(a.field), tfield_bytes(c.field));
  EXPECT_EQ(a.field.times, std::vector<double>{8.0});
  EXPECT_EQ(a.field.provenance,
            "field-build test blend=weight_normalised sigma_m=0.5 "
            "cutoff_sigma2=30");
  // Every stored value is finite and |T^| <= 1 (a convex mix of unit
  // tensors).
  for (std::size_t k = 0; k < a.field.grid.size(); ++k)
    ASSERT_LE(std::hypot(a.field.frames[0].t11[k], a.field.frames[0].t12[k]),
              1.0f + 1e-6f);
}

TEST(KeyFrame, MapsWithoutBoundaryAreErrors) {
  const GridGeometry g{30, 20, 0.05, Eigen::Vector2d::Zero()};
  for (std::int8_t fill : {kCellFree, kCellOccupied, kCellUnknown}) {
    try {
      build_key_frame(make_floor_map(g, fill), KeyFrameOptions{}, "", "m.yaml");
      ADD_FAILURE() << "no error for fill " << int(fill);
    } catch (const Error& e) {
      EXPECT_EQ(e.file(), "m.yaml");
      EXPECT_NE(std::string(e.what()).find("no occupied cell borders a free"),
                std::string::npos)
          << e.what();
    }
  }
  // Occupied next to unknown only (no free cell) is no surface either.
  FloorMap map = make_floor_map(g, kCellUnknown);
  map.cells.at(10, 10) = kCellOccupied;
  EXPECT_THROW(build_key_frame(map, KeyFrameOptions{}), Error);
}

TEST(KeyFrame, OptionsAreValidated) {
  auto invalid = [](auto change) {
    KeyFrameOptions o;
    change(o);
    EXPECT_THROW(o.validate(), Error);
  };
  invalid([](KeyFrameOptions& o) { o.ds = 0; });
  invalid([](KeyFrameOptions& o) { o.ds = NAN; });
  invalid([](KeyFrameOptions& o) { o.sigma = -1; });
  invalid([](KeyFrameOptions& o) { o.margin = -0.1; });
  invalid([](KeyFrameOptions& o) { o.resolution = -0.05; });
  invalid([](KeyFrameOptions& o) { o.cutoff = 0; });
  invalid([](KeyFrameOptions& o) { o.min_coherence = 1.5; });
  invalid([](KeyFrameOptions& o) { o.tangent_radius = INFINITY; });
  invalid([](KeyFrameOptions& o) { o.time = NAN; });
  KeyFrameOptions o;
  EXPECT_NO_THROW(o.validate());
  EXPECT_EQ(o.effective_sigma(), 2.5 * 0.2);
  EXPECT_EQ(o.effective_tangent_radius(), 2.0 * 0.2);
  EXPECT_THROW(blend_constraints({}, GridGeometry{2, 2, 0.1, {}}, 0.5, 30),
               Error);
}

}  // namespace
}  // namespace ts

namespace ts {
namespace {

TEST(BoundaryCells, ScaleMapsUseTheMapsThresholdsLikeTheTopology) {
  // A "scale" map: occupancies between 0 and 100. With free_thresh 0.196
  // and occupied_thresh 0.65, 15 is free and 80 occupied (as FreeSpace of
  // lib/topo classes them), 50 is unknown: the cell with 80 next to 15 is
  // boundary, the one with 80 next to 50 is not.
  GridGeometry g{3, 1, 0.1, Eigen::Vector2d::Zero()};
  FloorMap map = make_floor_map(g, kCellUnknown);
  map.cells.at(0, 0) = 15;
  map.cells.at(1, 0) = 80;
  map.cells.at(2, 0) = 80;
  const Grid2D<std::uint8_t> b = boundary_cells(map);
  EXPECT_EQ(b.at(0, 0), 0);
  EXPECT_EQ(b.at(1, 0), 1);
  EXPECT_EQ(b.at(2, 0), 0);
  map.meta.free_thresh = 0.1;  // now 15 is undecided: no boundary at all
  EXPECT_EQ(boundary_cells(map).at(1, 0), 0);
}

}  // namespace
}  // namespace ts
