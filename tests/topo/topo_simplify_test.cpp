// topo-simplify (§4.3): the Laplacian fills, the move and cancel edits with
// their verification, and the four rules on analytic fields whose
// degenerate points are known in closed form. Real maps are in
// tests/tools/topo_simplify_test.cpp.

#include "topo/topo_simplify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstring>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "field/synthetic_floor.h"
#include "io/simplify_report.h"
#include "topo/degenerate.h"
#include "topo/field_edit.h"
#include "topo/free_space.h"
#include "topo/separatrix.h"
#include "field/key_frame.h"
#include "topo/rotation_maps.h"

namespace ts {
namespace {

using Complex = std::complex<double>;
constexpr double kRes = 0.05;
constexpr double kPi = 3.14159265358979323846;

// n x n cells of 0.05 m centred at the origin.
GridGeometry square_grid(int n) {
  GridGeometry g;
  g.width = g.height = n;
  g.resolution = kRes;
  g.origin = Eigen::Vector2d(-0.5 * n * kRes, -0.5 * n * kRes);
  return g;
}

// The key frame (t11 + i t12)(p) = v(x + i y), sampled at the cell centres.
TensorField analytic_field(const GridGeometry& g,
                           const std::function<Complex(Complex)>& v) {
  TensorField f = TensorField::zeros(g, 1);
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      const Eigen::Vector2d p = g.cell_center(i, j);
      const Complex z = v(Complex(p.x(), p.y()));
      f.frames[0].t11[g.index(i, j)] = static_cast<float>(z.real());
      f.frames[0].t12[g.index(i, j)] = static_cast<float>(z.imag());
    }
  return f;
}

// A wedge at w and a trisector at t: V = (z - w) conj(z - t).
TensorField pair_field(const GridGeometry& g, Complex w, Complex t) {
  return analytic_field(g,
                        [=](Complex z) { return (z - w) * std::conj(z - t); });
}

// The same zeros with the line field turned so that the wedge's one
// separatrix (ray at arg c - arg(w - t)) points at the trisector:
// c = -(t - w)^2 / |t - w|^2.
TensorField facing_pair_field(const GridGeometry& g, Complex w, Complex t) {
  const Complex c = -(t - w) * (t - w) / std::norm(t - w);
  return analytic_field(
      g, [=](Complex z) { return c * (z - w) * std::conj(z - t); });
}

std::vector<DegeneratePoint> all_points(const TensorField& f) {
  return detect_degenerate_points(f.frames[0], f.grid);
}

Eigen::Vector2d vec(Complex z) { return {z.real(), z.imag()}; }

// Free inside, a ring of occupied cells two cells wide at the border.
FloorMap open_room(const GridGeometry& g) {
  const double edge = 0.5 * g.width * kRes - 2 * kRes;
  return testing::rasterise(g, [&](const Eigen::Vector2d& p) {
    return std::max(std::abs(p.x()), std::abs(p.y())) < edge ? kCellFree
                                                             : kCellOccupied;
  });
}

double wrap(double a) { return std::remainder(a, 2 * kPi); }

bool same_bits(float a, float b) { return std::memcmp(&a, &b, 4) == 0; }

const SimplifyReportEntry* find_entry(const SimplifyReport& r,
                                      const std::string& rule) {
  for (const SimplifyReportEntry& e : r.operations)
    if (e.rule == rule) return &e;
  return nullptr;
}

double number(const SimplifyReportEntry& e, const std::string& key) {
  for (const auto& [k, v] : e.numbers)
    if (k == key) return v;
  ADD_FAILURE() << "no number " << key;
  return NAN;
}

SimplifyOptions only(bool cancel, bool corner, bool trisector) {
  SimplifyOptions o;
  o.cancel = cancel;
  o.corner = corner;
  o.trisector = trisector;
  return o;
}

// --- Laplacian fills --------------------------------------------------------

TEST(HarmonicFill, ReproducesALinearFieldAndTouchesOnlyItsCells) {
  // Linear functions are discrete-harmonic: the fill must give them back.
  const GridGeometry g = square_grid(40);
  const TensorField f = analytic_field(g, [](Complex z) {
    return Complex(0.3 * z.real() - 0.2 * z.imag() + 0.1,
                   -0.1 * z.real() + 0.4 * z.imag());
  });
  TensorField h = f;
  for (float& v : h.frames[0].t11) v += 0.0f;
  const CellBox box{8, 10, 30, 28};
  std::vector<std::uint8_t> unknown(box.cells(), 0);
  // A ring-shaped unknown set inside the box, garbage in it before.
  for (int j = box.j0 + 1; j < box.j1 - 1; ++j)
    for (int i = box.i0 + 1; i < box.i1 - 1; ++i) {
      if (i > 16 && i < 20 && j > 16 && j < 20) continue;
      unknown[box.local(i, j)] = 1;
      h.frames[0].t11[g.index(i, j)] = 7.0f;
      h.frames[0].t12[g.index(i, j)] = -3.0f;
    }
  EXPECT_EQ(harmonic_fill(h.frames[0], g, box, unknown), 20u * 16u - 9u);
  double worst = 0.0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    worst = std::max(worst,
                     std::abs(double(h.frames[0].t11[k]) - f.frames[0].t11[k]));
    worst = std::max(worst,
                     std::abs(double(h.frames[0].t12[k]) - f.frames[0].t12[k]));
  }
  EXPECT_LT(worst, 1e-5);
}

TEST(HarmonicFill, SingularRegionIsAnError) {
  const GridGeometry g = square_grid(12);
  TensorField f = pair_field(g, Complex(-0.1, 0), Complex(0.1, 0));
  const CellBox all{0, 0, 12, 12};
  const std::vector<std::uint8_t> unknown(all.cells(), 1);
  EXPECT_THROW(harmonic_fill(f.frames[0], g, all, unknown), Error);
}

TEST(PolarFill, RefusesABorderThatWindsAndRegularisesOneThatDoesNot) {
  const GridGeometry g = square_grid(60);
  // One wedge inside the capsule: the doubled angle winds once around it.
  TensorField wedge =
      analytic_field(g, [](Complex z) { return z - Complex(0.013, 0.021); });
  const EditRegion r = capsule_region(g, Eigen::Vector2d(0.013, 0.021),
                                      Eigen::Vector2d(0.013, 0.021), 4.0);
  std::string why;
  const TensorField before = wedge;
  EXPECT_EQ(polar_harmonic_fill(wedge.frames[0], g, r.box, r.inside, &why), 0u);
  EXPECT_NE(why.find("does not close up"), std::string::npos) << why;
  EXPECT_EQ(wedge.frames[0].t11, before.frames[0].t11);  // nothing written
  // A close pair (winding 0): no zero is left inside.
  TensorField pair =
      pair_field(g, Complex(-0.06, 0.011), Complex(0.07, -0.013));
  ASSERT_EQ(all_points(pair).size(), 2u);
  const EditRegion q = capsule_region(g, Eigen::Vector2d(-0.06, 0.011),
                                      Eigen::Vector2d(0.07, -0.013), 4.0);
  EXPECT_EQ(polar_harmonic_fill(pair.frames[0], g, q.box, q.inside, &why),
            q.cells);
  EXPECT_TRUE(all_points(pair).empty());
}

// --- the edits --------------------------------------------------------------

TEST(CancelPair, RemovesACloseAnalyticPairAndChangesOnlyItsRegion) {
  const GridGeometry g = square_grid(80);
  const Complex w(-0.1, 0.03), t(0.12, -0.02);
  const TensorField f = pair_field(g, w, t);
  const std::vector<DegeneratePoint> before = all_points(f);
  ASSERT_EQ(before.size(), 2u);
  const DegeneratePoint& pw = before[0].winding == 1 ? before[0] : before[1];
  const DegeneratePoint& pt = before[0].winding == 1 ? before[1] : before[0];
  ASSERT_EQ(pw.winding, 1);
  ASSERT_EQ(pt.winding, -1);
  EXPECT_LT((pw.position - vec(w)).norm(), 0.1 * kRes);
  EXPECT_LT((pt.position - vec(t)).norm(), 0.1 * kRes);

  TensorField h = f;
  const EditOptions o;
  const EditOutcome out = cancel_degenerate_pair(h, 0, pw, pt, o);
  ASSERT_TRUE(out.done) << out.reason;
  EXPECT_EQ(out.points_before, 2);
  EXPECT_EQ(out.points_after, 0);
  EXPECT_TRUE(all_points(h).empty());  // no new point anywhere
  // Bit-identical outside the capsule of the last margin tried.
  const double margin = o.initial_margin + (out.iterations - 1) * o.margin_step;
  const EditRegion region = capsule_region(g, pw.position, pt.position, margin);
  std::size_t changed = 0, outside = 0;
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      const std::size_t k = g.index(i, j);
      const bool diff = !same_bits(h.frames[0].t11[k], f.frames[0].t11[k]) ||
                        !same_bits(h.frames[0].t12[k], f.frames[0].t12[k]);
      changed += diff;
      const bool in =
          region.box.contains(i, j) && region.inside[region.box.local(i, j)];
      outside += diff && !in;
    }
  EXPECT_EQ(outside, 0u);
  EXPECT_GT(changed, 0u);
  EXPECT_LE(changed, out.cells);
  EXPECT_EQ(out.cells, region.cells);
}

TEST(MovePoint, WarpCarriesAWedgeToItsTargetWithItsSeparatrices) {
  const GridGeometry g = square_grid(100);
  const Complex c(0.013, -0.021);
  const TensorField f = analytic_field(g, [=](Complex z) {
    return (z - c) - 0.6 * std::conj(z - c);  // a wedge with three rays
  });
  const std::vector<DegeneratePoint> p = all_points(f);
  ASSERT_EQ(p.size(), 1u);
  ASSERT_EQ(p[0].separatrix_angles.size(), 3u);
  for (double d : {0.2, 0.6, 1.1}) {
    TensorField h = f;
    const Eigen::Vector2d target = p[0].position + Eigen::Vector2d(-d, 0.0123);
    const EditOutcome out =
        move_degenerate_point(h, 0, p[0], target, EditOptions());
    ASSERT_TRUE(out.done) << d << ": " << out.reason;
    EXPECT_EQ(out.method, "warp");
    EXPECT_LE(out.landing_error, 1.0);
    const std::vector<DegeneratePoint> q = all_points(h);
    ASSERT_EQ(q.size(), 1u) << d;
    EXPECT_EQ(q[0].winding, 1);
    EXPECT_LT((q[0].position - target).norm(), kRes) << d;
    EXPECT_NEAR((q[0].position - out.landed).norm(), 0.0, 1e-12);
    ASSERT_EQ(q[0].separatrix_angles.size(), 3u);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(q[0].separatrix_angles[k], p[0].separatrix_angles[k],
                  2 * kPi / 180)
          << d;
  }
}

TEST(MovePoint, KeepsAnotherPointInTheWayExactlyWhereItWas) {
  // Two wedges and a trisector; the trisector sits right behind the wedge
  // being moved, in the warp's support, so the Laplacian move is used and
  // the trisector (and the far wedge) must be found again bit for bit.
  const GridGeometry g = square_grid(100);
  const Complex w1(0.011, 0.007), t(0.36, 0.013), w2(-1.2, 0.6);
  const TensorField f = analytic_field(
      g, [=](Complex z) { return (z - w1) * std::conj(z - t) * (z - w2); });
  const std::vector<DegeneratePoint> p = all_points(f);
  ASSERT_EQ(p.size(), 3u);
  const DegeneratePoint* moved = nullptr;
  for (const DegeneratePoint& q : p)
    if ((q.position - vec(w1)).norm() < kRes) moved = &q;
  ASSERT_NE(moved, nullptr);
  TensorField h = f;
  const Eigen::Vector2d target = moved->position + Eigen::Vector2d(-0.15, 0.0);
  const EditOutcome out =
      move_degenerate_point(h, 0, *moved, target, EditOptions());
  ASSERT_TRUE(out.done) << out.reason;
  EXPECT_EQ(out.method, "laplacian");
  const std::vector<DegeneratePoint> q = all_points(h);
  ASSERT_EQ(q.size(), 3u);
  int kept = 0, landed = 0;
  for (const DegeneratePoint& a : q) {
    for (const DegeneratePoint& b : p)
      if (&b != moved && a.winding == b.winding && a.position == b.position)
        ++kept;
    if (a.winding == 1 && (a.position - target).norm() <= kRes) ++landed;
  }
  EXPECT_EQ(kept, 2);
  EXPECT_EQ(landed, 1);
}

TEST(MovePoint, RefusesTargetsAtTheBorderAndUndoes) {
  const GridGeometry g = square_grid(40);
  const TensorField f =
      analytic_field(g, [](Complex z) { return z - Complex(0.01, 0.02); });
  const std::vector<DegeneratePoint> p = all_points(f);
  ASSERT_EQ(p.size(), 1u);
  TensorField h = f;
  const EditOutcome out =
      move_degenerate_point(h, 0, p[0], g.cell_center(0, 20), EditOptions());
  EXPECT_FALSE(out.done);
  EXPECT_NE(out.reason.find("border"), std::string::npos);
  EXPECT_EQ(h.frames[0].t11, f.frames[0].t11);
  EXPECT_EQ(h.frames[0].t12, f.frames[0].t12);
}

// --- the rules --------------------------------------------------------------

TEST(Rules, CancelsACloseAnalyticPair) {
  const GridGeometry g = square_grid(80);
  const TensorField f =
      pair_field(g, Complex(-0.1, 0.03), Complex(0.12, -0.02));
  const FloorMap map = open_room(g);
  const SimplifyResult r =
      simplify_topology(f, map, nullptr, SimplifyOptions());
  EXPECT_EQ(r.report.before.points, 2);
  EXPECT_EQ(r.report.before.nodes, 2);
  EXPECT_EQ(r.report.after.points, 0);
  EXPECT_EQ(r.report.after.nodes, 0);
  const SimplifyReportEntry* e = find_entry(r.report, "cancel");
  ASSERT_NE(e, nullptr);
  EXPECT_TRUE(e->done) << e->reason;
  // d_skel along the graph is at least the straight distance 0.226 m and
  // lfs is the distance to the ring of walls (about 1.8 m each).
  EXPECT_GT(number(*e, "d_skel_m"), 0.2);
  EXPECT_LT(number(*e, "d_skel_m"), number(*e, "lfs_sum_m"));
  EXPECT_NEAR(number(*e, "lfs_wedge_m"), 1.8, 0.15);
  EXPECT_GT(e->region_cells, 0u);
  EXPECT_EQ(r.report.done_count("cancel"), 1);
}

// Two free-standing pillars (occupied discs of radius 0.1 m) beside the
// points make both lfs small: the pair is topologically significant.
FloorMap pillars(const GridGeometry& g, Complex a, Complex b) {
  const double edge = 0.5 * g.width * kRes - 2 * kRes;
  return testing::rasterise(g, [&](const Eigen::Vector2d& p) {
    const Complex z(p.x(), p.y());
    if (std::abs(z - a - Complex(0, 0.22)) < 0.1 ||
        std::abs(z - b - Complex(0, -0.22)) < 0.1 ||
        std::max(std::abs(p.x()), std::abs(p.y())) >= edge)
      return kCellOccupied;
    return kCellFree;
  });
}

TEST(Rules, RefusesAPairFailingTheLfsRule) {
  const GridGeometry g = square_grid(100);
  const Complex w(-0.5, 0.03), t(0.52, -0.02);
  const TensorField f = pair_field(g, w, t);
  const FloorMap map = pillars(g, w, t);
  const SimplifyResult r =
      simplify_topology(f, map, nullptr, only(true, false, false));
  const SimplifyReportEntry* e = find_entry(r.report, "cancel");
  ASSERT_NE(e, nullptr);
  EXPECT_FALSE(e->done);
  EXPECT_NE(e->reason.find("significant"), std::string::npos) << e->reason;
  EXPECT_GE(number(*e, "d_skel_m"), 1.0);
  EXPECT_LT(number(*e, "lfs_sum_m"), 0.4);
  EXPECT_EQ(e->iterations, 0);  // no edit tried
  EXPECT_EQ(r.report.after.points, 2);
  EXPECT_EQ(r.field.frames[0].t11, f.frames[0].t11);
  EXPECT_EQ(r.field.frames[0].t12, f.frames[0].t12);
}

// A corner of two walls meeting at `degrees` (80 by default) with its apex
// at (-0.8, 0), opening towards +x; walls 0.2 m thick, unknown beyond.
FloorMap corner_at_left(const GridGeometry& g, double degrees = 80.0) {
  const double half = 0.5 * degrees * kPi / 180.0, apex = -0.8;
  const double back = 0.2 / std::sin(half);
  return testing::rasterise(g, [&](const Eigen::Vector2d& p) {
    if (p.x() > apex && std::abs(p.y()) < (p.x() - apex) * std::tan(half))
      return kCellFree;
    if (p.x() > apex - back &&
        std::abs(p.y()) < (p.x() - apex + back) * std::tan(half))
      return kCellOccupied;
    return kCellUnknown;
  });
}

TEST(Rules, MovesASharpWedgeIntoItsCorner) {
  const GridGeometry g = square_grid(80);
  const Complex c(0.013, -0.021);
  // Linear wedge z + b conj z, b = -0.6: rays at 0 and +-35.26 degrees; the
  // hyperbolic sector spans the other 289.5 degrees around 180 degrees, so
  // its two separatrices meet at 70.53 degrees and the corner is at 180.
  const TensorField f = analytic_field(
      g, [=](Complex z) { return (z - c) - 0.6 * std::conj(z - c); });
  const FloorMap map = corner_at_left(g);
  // The walls measure about 80 degrees: sharp for a margin of 5 (below
  // 90 - 5), not for the default 10 (the knife edge stays out).
  SimplifyOptions o = only(false, true, false);
  const SimplifyResult kept = simplify_topology(f, map, nullptr, o);
  const SimplifyReportEntry* k = find_entry(kept.report, "corner");
  ASSERT_NE(k, nullptr);
  EXPECT_FALSE(k->done);
  EXPECT_NEAR(number(*k, "wall_angle_deg"), 80.0, 3.0);
  o.corner_margin = 5.0;
  const SimplifyResult r = simplify_topology(f, map, nullptr, o);
  const SimplifyReportEntry* e = find_entry(r.report, "corner");
  ASSERT_NE(e, nullptr);
  ASSERT_TRUE(e->done) << e->reason;
  const double analytic = 2 * std::asin(std::sqrt(1.0 / 3.0)) * 180 / kPi;
  EXPECT_NEAR(number(*e, "angle_deg"), analytic, 2.0);
  EXPECT_NEAR(number(*e, "direction_deg"), 180.0, 2.0);
  // The target: on the way to the apex, the last point with a clearance of
  // 1.5 cells (0.075 m) to the walls' cell centres: about 0.075 / sin(40)
  // = 0.117 m from the apex, i.e. near x = -0.68 (minus rasterisation).
  ASSERT_TRUE(e->has_target && e->has_landed);
  EXPECT_NEAR(e->target.y(), c.imag(), 1e-9);
  EXPECT_GT(e->target.x(), -0.8);
  EXPECT_LT(e->target.x(), -0.6);
  EXPECT_LE((e->landed - e->target).norm(), kRes);  // within one cell
  const FreeSpace space(map);
  const Grid2D<float> distance = obstacle_distance(space);
  EXPECT_GE(local_feature_size(space, distance, e->target), 1.5 * kRes);
  const std::vector<DegeneratePoint> q = all_points(r.field);
  ASSERT_EQ(q.size(), 1u);
  EXPECT_EQ(q[0].winding, 1);
  EXPECT_LE((q[0].position - e->target).norm(), kRes);
}

// Rule (a) on key frames built by field-build: the end wedges of a
// rectangular room (junctions of right-angle corners) stay at 0, 17 and
// 45 degrees, whatever their sectors measure; at a 60-degree corner the
// walls are sharp and its wedge moves.
std::vector<const SimplifyReportEntry*> corner_entries(const SimplifyReport& r) {
  std::vector<const SimplifyReportEntry*> out;
  for (const SimplifyReportEntry& e : r.operations)
    if (e.rule == "corner") out.push_back(&e);
  return out;
}

TEST(Rules, RightAngleCornersNeverMoveTheRoomsWedges) {
  const testing::PolygonScene room = testing::rotation_scenes()[0];
  for (double deg : {0.0, 17.0, 45.0}) {
    const FloorMap map = testing::polygon_scene_map(room, deg, {0.0, 0.0});
    const KeyFrame key = build_key_frame(map, KeyFrameOptions{});
    const SimplifyResult r =
        simplify_topology(key.field, map, nullptr, only(false, true, false));
    for (const SimplifyReportEntry* e : corner_entries(r.report)) {
      EXPECT_FALSE(e->done) << deg << ": " << e->reason;
      for (const auto& [name, value] : e->numbers)
        if (name == "wall_angle_deg") {
          EXPECT_GE(value, 80.0) << deg;
        }
    }
    EXPECT_EQ(r.report.after.wedges, r.report.before.wedges) << deg;
    EXPECT_EQ(r.field.frames[0].t11, key.field.frames[0].t11) << deg;
  }
}

TEST(Rules, ASixtyDegreeCornerMovesItsWedgeWithTheDefaultMargin) {
  // The sharp wedge of MovesASharpWedgeIntoItsCorner in a corner of 60
  // degrees: the walls measure 60, below 90 - 10, so it moves.
  const GridGeometry g = square_grid(80);
  const Complex c(0.013, -0.021);
  const TensorField f = analytic_field(
      g, [=](Complex z) { return (z - c) - 0.6 * std::conj(z - c); });
  const SimplifyResult r = simplify_topology(f, corner_at_left(g, 60.0),
                                             nullptr, only(false, true, false));
  const SimplifyReportEntry* e = find_entry(r.report, "corner");
  ASSERT_NE(e, nullptr);
  EXPECT_TRUE(e->done) << e->reason;
  EXPECT_NEAR(number(*e, "wall_angle_deg"), 60.0, 3.0);
  EXPECT_NEAR(number(*e, "wall_threshold_deg"), 80.0, 1e-12);
  EXPECT_LT(e->target.x(), -0.5);
}

// The routing separatrices of the trisector nearest to p traced in `f`:
// the smallest clearance of the point and of their samples within `reach`.
double routing_clearance(const TensorField& f, const FloorMap& map,
                         const Eigen::Vector2d& p, double reach) {
  std::vector<DegeneratePoint> points = all_points(f);
  int id = -1;
  for (std::size_t k = 0; k < points.size(); ++k) {
    points[k].id = static_cast<int>(k);
    if (points[k].winding == -1 &&
        (id < 0 ||
         (points[k].position - p).norm() < (points[id].position - p).norm()))
      id = static_cast<int>(k);
  }
  EXPECT_GE(id, 0);
  const FreeSpace space(map);
  const Grid2D<float> distance = obstacle_distance(space);
  const SeparatrixTracer tracer(f, 0, points, space, TraceOptions());
  double c = local_feature_size(space, distance, points[id].position);
  int routing = 0;
  for (double angle : points[id].separatrix_angles) {
    const SeparatrixTrace t = tracer.trace(id, angle);
    if (t.end != EdgeEnd::kDegeneratePoint && t.end != EdgeEnd::kUnknown)
      continue;
    ++routing;
    double s = 0.0;
    for (std::size_t k = 1; k < t.polyline.size(); ++k) {
      s += (t.polyline[k] - t.polyline[k - 1]).norm();
      if (s > reach) break;
      c = std::min(c, local_feature_size(space, distance, t.polyline[k]));
    }
  }
  EXPECT_GE(routing, 1);
  return c;
}

TEST(Rules, MovesATrisectorAwayFromAWallUntilCollisionFree) {
  const GridGeometry g = square_grid(80);
  const Complex t(0.021, 0.172);
  const TensorField f =
      analytic_field(g, [=](Complex z) { return std::conj(z - t); });
  // Occupied below y = 0 (0.3 m thick), free above up to 1.5 m from the
  // centre, unknown beyond: the rays at 0 and 120 degrees end in unknown
  // space (open edges), the one at 240 degrees in the wall.
  const FloorMap map = testing::rasterise(g, [](const Eigen::Vector2d& p) {
    if (std::abs(p.x()) > 1.5 || p.y() > 1.5 || p.y() < -0.3)
      return kCellUnknown;
    return p.y() < 0.0 ? kCellOccupied : kCellFree;
  });
  const double need = 0.28 + 0.5 * kRes;
  EXPECT_LT(routing_clearance(f, map, vec(t), 0.5), need);  // collides now
  const SimplifyResult r =
      simplify_topology(f, map, nullptr, only(false, false, true));
  const SimplifyReportEntry* e = find_entry(r.report, "trisector");
  ASSERT_NE(e, nullptr);
  ASSERT_TRUE(e->done) << e->reason;
  EXPECT_NEAR(number(*e, "required_clearance_m"), need, 1e-12);
  EXPECT_LT(number(*e, "clearance_m"), need);
  EXPECT_GE(number(*e, "clearance_after_m"), need);
  EXPECT_LE((e->landed - e->target).norm(), kRes);
  // Clearance is measured to the centre of the nearest wall cell (y =
  // -0.025): the point now sits at least `need` above it.
  EXPECT_GT(e->landed.y() + 0.5 * kRes, need);
  EXPECT_LT(number(*e, "move_m"), 0.25);  // the nearest feasible position
  EXPECT_GE(routing_clearance(r.field, map, e->landed, 0.5), need);
  EXPECT_EQ(all_points(r.field).size(), 1u);
}

// A gain graph with one wedge node at p and gain `gain` on samples around.
TopologyGraph gain_graph(const GridGeometry& g, const Eigen::Vector2d& p,
                         double gain) {
  TopologyGraph graph;
  graph.grid = g;
  DegeneratePoint node;
  node.position = p;
  node.winding = 1;
  graph.points.push_back(node);
  TopoEdge e;
  e.from = 0;
  e.end = EdgeEnd::kObstacle;
  for (int k = 0; k < 5; ++k) {
    e.polyline.push_back(p + Eigen::Vector2d(0.1 * k, 0.05));
    e.samples.push_back(e.polyline.back());
    e.sample_gain.push_back(gain);
  }
  e.length = 0.4;
  e.mean_gain = gain;
  graph.edges.push_back(e);
  return graph;
}

TEST(Rules, DeadEndWedgeMovesOnlyWithoutGainLeft) {
  const GridGeometry g = square_grid(100);
  const Complex w(-0.5, 0.03), t(0.52, -0.02);
  const TensorField f = facing_pair_field(g, w, t);
  const std::vector<DegeneratePoint> p = all_points(f);
  ASSERT_EQ(p.size(), 2u);
  const DegeneratePoint& pw = p[0].winding == 1 ? p[0] : p[1];
  ASSERT_EQ(pw.separatrix_angles.size(), 1u);
  EXPECT_NEAR(wrap(pw.separatrix_angles[0] - std::arg(t - w)), 0.0, 0.02);
  const FloorMap map = pillars(g, w, t);  // the pair is not cancellable
  const SimplifyOptions o = only(true, false, false);

  const SimplifyResult off = simplify_topology(f, map, nullptr, o);
  EXPECT_EQ(find_entry(off.report, "dead_end"), nullptr);
  bool said_off = false;
  for (const auto& [rule, state] : off.report.rules)
    said_off = said_off || (rule == "dead_end" && state.rfind("off", 0) == 0);
  EXPECT_TRUE(said_off);

  const TopologyGraph busy = gain_graph(g, vec(w), 0.4);
  const SimplifyResult left = simplify_topology(f, map, &busy, o);
  const SimplifyReportEntry* e = find_entry(left.report, "dead_end");
  ASSERT_NE(e, nullptr);
  EXPECT_FALSE(e->done);
  EXPECT_NEAR(number(*e, "gain"), 0.4, 1e-12);
  EXPECT_NE(e->reason.find("information is left"), std::string::npos);

  const TopologyGraph done = gain_graph(g, vec(w), 0.001);
  const SimplifyResult moved = simplify_topology(f, map, &done, o);
  e = find_entry(moved.report, "dead_end");
  ASSERT_NE(e, nullptr);
  ASSERT_TRUE(e->done) << e->reason;
  EXPECT_NEAR(number(*e, "gain"), 0.001, 1e-12);
  EXPECT_EQ(number(*e, "separatrices"), 1.0);
  // The wedge now sits dead_end_keep = 6 cells (of separatrix arc) short of
  // the trisector: the 1 m end path is gone.
  EXPECT_GT(number(*e, "end_path_m"), 1.0);
  EXPECT_LE((e->landed - e->target).norm(), kRes);
  const std::vector<DegeneratePoint> q = all_points(moved.field);
  ASSERT_EQ(q.size(), 2u);
  const double gap = (q[0].position - q[1].position).norm();
  EXPECT_GT(gap, 4 * kRes);
  EXPECT_LT(gap, 7 * kRes);
}

TEST(Rules, SkeletonDistancesFollowTheJoiningEdges) {
  TopologyGraph graph;
  graph.points.resize(4);
  const auto edge = [&](int a, int b, double l) {
    TopoEdge e;
    e.from = a;
    e.to = b;
    e.length = l;
    graph.edges.push_back(e);
  };
  edge(0, 1, 1.0);
  edge(1, 2, 2.0);
  edge(0, 2, 5.0);
  edge(2, 2, 0.1);  // a loop: ignored
  TopoEdge open;    // an edge into unknown space joins nothing
  open.from = 3;
  graph.edges.push_back(open);
  const std::vector<double> d = skeleton_distances(graph, 0);
  EXPECT_DOUBLE_EQ(d[0], 0.0);
  EXPECT_DOUBLE_EQ(d[1], 1.0);
  EXPECT_DOUBLE_EQ(d[2], 3.0);
  EXPECT_TRUE(std::isinf(d[3]));
}

TEST(Rules, HyperbolicSectorOfLinearWedges) {
  const GridGeometry g = square_grid(40);
  for (double b : {-0.45, -0.6, -0.8}) {
    const TensorField f = analytic_field(g, [=](Complex z) {
      const Complex u = z - Complex(0.012, 0.017);
      return u + b * std::conj(u);
    });
    const std::vector<DegeneratePoint> p = all_points(f);
    ASSERT_EQ(p.size(), 1u);
    ASSERT_EQ(p[0].separatrix_angles.size(), 3u) << b;
    const WedgeSector s = wedge_hyperbolic_sector(f, 0, p[0]);
    ASSERT_TRUE(s.found) << b;
    // Rays at 0 and +-asin(sqrt((1 + 3b) / (4b))).
    const double ray = std::asin(std::sqrt((1 + 3 * b) / (4 * b)));
    EXPECT_NEAR(s.angle, 2 * ray, 1e-3) << b;
    EXPECT_NEAR(s.direction, kPi, 1e-3) << b;
    EXPECT_NEAR(s.width, 2 * kPi - 2 * ray, 1e-3) << b;
  }
}

// --- bad input and options -----------------------------------------------

TEST(Rules, BadInput) {
  const GridGeometry g = square_grid(40);
  const FloorMap map = open_room(g);
  const TensorField zero = TensorField::zeros(g, 1);
  try {
    simplify_topology(zero, map, nullptr, SimplifyOptions(), "key.tfield",
                      "m.yaml");
    ADD_FAILURE() << "no error for a zero field";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "key.tfield");
    EXPECT_NE(std::string(e.what()).find("zero everywhere"), std::string::npos);
  }
  TensorField seq = pair_field(g, Complex(-0.1, 0), Complex(0.1, 0));
  seq.frames.push_back(seq.frames[0]);
  seq.times.push_back(1.0);
  EXPECT_THROW(simplify_topology(seq, map, nullptr, SimplifyOptions()), Error);
  const TensorField f = pair_field(g, Complex(-0.1, 0), Complex(0.1, 0));
  GridGeometry coarse = g;
  coarse.resolution = 0.1;
  coarse.width = coarse.height = 20;
  try {
    simplify_topology(f, make_floor_map(coarse, kCellFree), nullptr,
                      SimplifyOptions(), "key.tfield", "m.yaml");
    ADD_FAILURE() << "no error for another resolution";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "m.yaml");
    EXPECT_NE(std::string(e.what()).find("resolution"), std::string::npos);
  }
  GridGeometry shifted = g;
  shifted.origin.x() += 0.02;
  EXPECT_THROW(simplify_topology(f, make_floor_map(shifted, kCellFree), nullptr,
                                 SimplifyOptions()),
               Error);
  GridGeometry far = g;
  far.origin.x() += 100.0;
  EXPECT_THROW(simplify_topology(f, make_floor_map(far, kCellFree), nullptr,
                                 SimplifyOptions()),
               Error);
  SimplifyOptions bad;
  bad.corner_angle = 0.0;
  try {
    bad.validate();
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "--corner-angle");
  }
  bad = SimplifyOptions();
  bad.edit.initial_margin = 1.0;
  EXPECT_THROW(bad.validate(), Error);
}

TEST(SimplifyReport, WritesOneTaggedObject) {
  const GridGeometry g = square_grid(80);
  const TensorField f =
      pair_field(g, Complex(-0.1, 0.03), Complex(0.12, -0.02));
  SimplifyResult r =
      simplify_topology(f, open_room(g), nullptr, SimplifyOptions());
  r.report.input = "key.tfield";
  std::ostringstream a, b;
  write_simplify_report(a, r.report);
  write_simplify_report(b, r.report);
  EXPECT_EQ(a.str(), b.str());
  const nlohmann::json j = nlohmann::json::parse(a.str());
  EXPECT_EQ(j["format"], kSimplifyReportFormatTag);
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["input"], "key.tfield");
  EXPECT_TRUE(j["gain"].is_null());
  EXPECT_EQ(j["before"]["points"], 2);
  EXPECT_EQ(j["after"]["points"], 0);
  EXPECT_EQ(j["operation_counts"]["cancel"]["done"], 1);
  ASSERT_EQ(j["operations"].size(), r.report.operations.size());
  EXPECT_EQ(j["operations"][0]["status"], "done");
  EXPECT_EQ(j["operations"][0]["region"]["box"].size(), 4u);
  r.report.operations[0].numbers.emplace_back("bad", NAN);
  std::ostringstream c;
  EXPECT_THROW(write_simplify_report(c, r.report), Error);
}

}  // namespace
}  // namespace ts
