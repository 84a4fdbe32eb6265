// The topology graph (topo/topo_graph.h) of key frames built by field-build
// (lib/field/key_frame.h) on generated rooms: the index sum inside closed
// rooms, rotation invariance, the rectangle's connected graph along its
// medial axis, open edges of a partial scan, the free-space repair, lfs,
// the empty graph of a zero field, frame errors and determinism.

#include "topo/topo_graph.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <tuple>

#include "core/error.h"
#include "field/key_frame.h"
#include "io/tfield.h"
#include "io/topology_json.h"
#include "support/test_support.h"
#include "topo/free_space.h"
#include "topo/room_maps.h"

namespace ts {
namespace {

using testing::RoomShape;
using testing::RoomSpec;

struct Room {
  RoomSpec spec;
  FloorMap map;
  TensorField field;
};

Room make_room(RoomShape shape, double w, double h, double rotation = 0.0) {
  Room r;
  r.spec.shape = shape;
  r.spec.width = w;
  r.spec.height = h;
  r.spec.rotation_deg = rotation;
  r.map = testing::room_map(r.spec);
  r.field = build_key_frame(r.map, KeyFrameOptions{}).field;
  return r;
}

std::string describe(const RoomSpec& s) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s %.1f x %.1f m at %.0f deg",
                s.shape == RoomShape::kRectangle ? "rectangle" : "L-shape",
                s.width, s.height, s.rotation_deg);
  return buf;
}

std::string list_points(const std::vector<DegeneratePoint>& points) {
  std::ostringstream out;
  for (const DegeneratePoint& p : points)
    out << " " << to_string(p.type) << "(" << p.position.x() << ", "
        << p.position.y() << ")";
  return out.str();
}

// The map cells of the closed room: free cells and boundary cells (occupied
// with a free 4-neighbour). The boundary cell centres carry the tangent
// constraints, so the field is tangent to the loop through them and, if it
// turns with the walls at every corner, Poincare-Hopf gives index +1
// (winding sum +2) for the points inside.
Grid2D<std::uint8_t> closed_room_mask(const FloorMap& map,
                                      const GridGeometry& field) {
  Grid2D<std::uint8_t> mask(field, 0);
  const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
  for (int j = 0; j < field.height; ++j)
    for (int i = 0; i < field.width; ++i) {
      const Eigen::Vector2i c =
          map.cells.world_to_cell(field.cell_center(i, j));
      if (!map.cells.inside(c.x(), c.y())) continue;
      const std::int8_t v = map.cells.at(c.x(), c.y());
      bool in = v == kCellFree;
      for (int k = 0; k < 4 && !in && v == kCellOccupied; ++k) {
        const int a = c.x() + di[k], b = c.y() + dj[k];
        in = map.cells.inside(a, b) && map.cells.at(a, b) == kCellFree;
      }
      mask.at(i, j) = in;
    }
  return mask;
}

// Winding (units of 2 pi) of the doubled angle along the outline of the
// union of the dual squares whose four corners are in `mask`, from wrapped
// atan2 steps along every boundary side (valid where no outline value is
// zero and no step is exactly pi, i.e. for a generic field): an
// independent check of the detection's index count.
int outline_winding(const TensorFrame& f, const GridGeometry& g,
                    const Grid2D<std::uint8_t>& mask) {
  auto in = [&](int i, int j) {
    return i >= 0 && j >= 0 && i + 1 < g.width && j + 1 < g.height &&
           mask.at(i, j) && mask.at(i + 1, j) && mask.at(i + 1, j + 1) &&
           mask.at(i, j + 1);
  };
  auto phi = [&](int i, int j) {
    const std::size_t k = g.index(i, j);
    return std::atan2(f.t12[k], f.t11[k]);
  };
  double total = 0.0;
  // Side k of square (i, j), counter-clockwise, and the square across it.
  const int pi[4] = {0, 1, 1, 0}, pj[4] = {0, 0, 1, 1};
  const int ni[4] = {0, 1, 0, -1}, nj[4] = {-1, 0, 1, 0};
  for (int j = 0; j + 1 < g.height; ++j)
    for (int i = 0; i + 1 < g.width; ++i) {
      if (!in(i, j)) continue;
      for (int k = 0; k < 4; ++k) {
        if (in(i + ni[k], j + nj[k])) continue;
        const int q = (k + 1) & 3;
        const double d = phi(i + pi[q], j + pj[q]) - phi(i + pi[k], j + pj[k]);
        total += std::remainder(d, 2 * M_PI);
      }
    }
  return static_cast<int>(std::lround(total / (2 * M_PI)));
}

TEST(TopoGraph, IndexSumInsideClosedEmptyRooms) {
  // Axis-aligned rooms: walls along the grid axes make t12 = 0 exactly and
  // the corner bisectors lines of zeros; the symbolic perturbation must
  // give index +1 (winding sum +2). The same rooms rotated by 17 degrees:
  // generic fields, whose count must equal the outline winding computed
  // independently, and be +2 too: field-build's corner tangents turn
  // through each corner (with --corner-own-wall they would not, and the
  // sign of ~1 degree staircase residuals would decide the turn).
  struct Case {
    RoomShape shape;
    double w, h, rotation;
  };
  const std::vector<Case> cases = {
      {RoomShape::kRectangle, 3.0, 3.0, 0.0},
      {RoomShape::kRectangle, 4.0, 3.0, 0.0},
      {RoomShape::kRectangle, 5.0, 3.0, 0.0},
      {RoomShape::kLShape, 4.0, 4.0, 0.0},
      {RoomShape::kLShape, 3.0, 3.0, 0.0},
      {RoomShape::kRectangle, 3.0, 3.0, 17.0},
      {RoomShape::kRectangle, 4.0, 3.0, 17.0},
      {RoomShape::kRectangle, 5.0, 3.0, 17.0},
      {RoomShape::kLShape, 4.0, 4.0, 17.0},
      {RoomShape::kLShape, 3.0, 3.0, 17.0},
  };
  for (const Case& c : cases) {
    const Room r = make_room(c.shape, c.w, c.h, c.rotation);
    const Grid2D<std::uint8_t> mask = closed_room_mask(r.map, r.field.grid);
    DetectionOptions o;
    o.mask = &mask;
    o.merge_radius = 0.0;
    const std::vector<DegeneratePoint> inside =
        detect_degenerate_points(r.field.frames[0], r.field.grid, o);
    int sum = 0;
    for (const DegeneratePoint& p : inside) sum += p.winding;
    std::string verdict = sum == 2 ? "index +1: ok" : "";
    if (c.rotation != 0.0) {
      const int outline =
          outline_winding(r.field.frames[0], r.field.grid, mask);
      EXPECT_EQ(sum, outline) << describe(r.spec);
      EXPECT_EQ(sum, 2) << describe(r.spec) << ":" << list_points(inside);
      if (sum != 2)
        verdict = "FAILS: the field itself winds " + std::to_string(outline) +
                  " x 2 pi along the walls' outline instead of 2: at corners "
                  "where the tangent switches from one wall to the other "
                  "without turning, the sign of the small residual (tangent "
                  "errors of ~1 degree on the 17-degree staircase) decides "
                  "which way the field turns";
    } else {
      EXPECT_EQ(sum, 2) << describe(r.spec) << ":" << list_points(inside);
    }
    std::printf("index sum: %s: %zu points, winding sum %d: %s;%s\n",
                describe(r.spec).c_str(), inside.size(), sum, verdict.c_str(),
                list_points(inside).c_str());
  }
}

// Constraints of eq. 3 placed analytically on the outline of `spec`'s room
// (rotated exactly): one every ~d_s along each wall with the wall's
// direction, and one at each corner whose tangent bisects the turn. The
// field is then exactly equivariant under rotation (up to sampling).
TensorField analytic_room_field(const RoomSpec& spec,
                                const GridGeometry& grid) {
  const std::vector<Eigen::Vector2d> poly = testing::room_outline(spec);
  std::vector<KeyFrameConstraint> constraints;
  const std::size_t n = poly.size();
  const double t = spec.rotation_deg * M_PI / 180.0;
  auto tensor = [&](const Eigen::Vector2d& dir) {
    const double th = std::atan2(dir.y(), dir.x()) + t;
    return Eigen::Vector2d(std::cos(2 * th), std::sin(2 * th));
  };
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d a = poly[k], b = poly[(k + 1) % n];
    const Eigen::Vector2d prev = poly[(k + n - 1) % n];
    const Eigen::Vector2d e = (b - a).normalized(),
                          ep = (a - prev).normalized();
    const int m =
        std::max(1, static_cast<int>(std::lround((b - a).norm() / 0.2)));
    for (int s = 0; s < m; ++s) {
      KeyFrameConstraint c;
      c.position = testing::room_to_map(spec, a + (b - a) * (double(s) / m));
      c.doubled = tensor(s == 0 ? Eigen::Vector2d(e + ep) : e);
      constraints.push_back(c);
    }
  }
  TensorField f;
  f.grid = grid;
  f.times = {0.0};
  f.frames = {blend_constraints(constraints, grid, 0.5, 30.0)};
  return f;
}

TEST(TopoGraph, RotationBy17DegreesKeepsTheDegeneratePoints) {
  // Detection on a rotation-equivariant field: the same number and types of
  // points, within 2 cells of each other after rotating back.
  const GridGeometry grid{160, 160, 0.05, {-4.0, -4.0}};
  for (const auto& [shape, w, h] :
       std::vector<std::tuple<RoomShape, double, double>>{
           {RoomShape::kRectangle, 4.0, 3.0},
           {RoomShape::kRectangle, 5.0, 3.0},
           {RoomShape::kRectangle, 3.0, 3.0},
           {RoomShape::kLShape, 4.0, 4.0},
           {RoomShape::kLShape, 3.0, 3.0}}) {
    RoomSpec a;
    a.shape = shape;
    a.width = w;
    a.height = h;
    RoomSpec b = a;
    b.rotation_deg = 17.0;
    // Inside the room only (the field outside has points of its own).
    auto points = [&](const RoomSpec& spec) {
      const TensorField f = analytic_room_field(spec, grid);
      Grid2D<std::uint8_t> mask(grid, 0);
      const std::vector<Eigen::Vector2d> poly = testing::room_outline(spec);
      for (int j = 0; j < grid.height; ++j)
        for (int i = 0; i < grid.width; ++i)
          mask.at(i, j) = testing::inside_polygon(
              poly, testing::map_to_room(spec, grid.cell_center(i, j)));
      DetectionOptions o;
      o.mask = &mask;
      return detect_degenerate_points(f.frames[0], grid, o);
    };
    const std::vector<DegeneratePoint> pa = points(a), pb = points(b);
    std::map<DegenerateType, int> ca, cb;
    for (const DegeneratePoint& p : pa) ++ca[p.type];
    for (const DegeneratePoint& p : pb) ++cb[p.type];
    std::printf("rotation (analytic constraints): %s:%s | 17 deg:%s\n",
                describe(a).c_str(), list_points(pa).c_str(),
                list_points(pb).c_str());
    EXPECT_EQ(ca, cb) << describe(a) << ":" << list_points(pa)
                      << "\n17 deg:" << list_points(pb);
    int sum = 0;
    for (const DegeneratePoint& p : pa) sum += p.winding;
    EXPECT_EQ(sum, 2) << describe(a);
    std::vector<bool> used(pa.size(), false);
    for (const DegeneratePoint& q : pb) {
      const Eigen::Vector2d back = testing::map_to_room(b, q.position);
      double best = 1e9;
      int k_best = -1;
      for (std::size_t k = 0; k < pa.size(); ++k) {
        if (used[k] || pa[k].type != q.type) continue;
        const double d = (pa[k].position - back).norm();
        if (d < best) {
          best = d;
          k_best = static_cast<int>(k);
        }
      }
      ASSERT_GE(k_best, 0) << describe(a) << ": unmatched "
                           << to_string(q.type);
      used[k_best] = true;
      EXPECT_LT(best, 2 * grid.resolution)
          << describe(a) << ": " << to_string(q.type) << " at "
          << back.transpose() << " (room frame)";
    }
  }
}

TEST(TopoGraph, RotationOfFieldBuildRooms) {
  // The same comparison on fields built by field-build from the rasterised
  // rooms: here the field itself changes with the rotation (staircase
  // walls, corner tangents), not only its sampling. The graph's nodes at
  // 17 degrees are those at 0 degrees turned by 17 degrees, to 0.15 m,
  // with the same types; the winding sum is +2. The square room is the
  // non-generic case: its four corner bisectors meet at the centre (a point
  // of index +1, i.e. winding +2), which any perturbation splits into
  // points near the centre, so only their total and place are fixed.
  for (const auto& [shape, w, h] :
       std::vector<std::tuple<RoomShape, double, double>>{
           {RoomShape::kRectangle, 4.0, 3.0},
           {RoomShape::kRectangle, 5.0, 3.0},
           {RoomShape::kRectangle, 3.0, 3.0},
           {RoomShape::kLShape, 4.0, 4.0},
           {RoomShape::kLShape, 3.0, 3.0}}) {
    std::vector<DegeneratePoint> unturned;
    for (double rot : {0.0, 17.0}) {
      const Room r = make_room(shape, w, h, rot);
      const TopologyGraph g = extract_topology(r.field, 0, &r.map, {});
      int sum = 0;
      for (const DegeneratePoint& p : g.points) {
        sum += p.winding;
        EXPECT_EQ(p.id, &p - g.points.data());
      }
      const std::string what =
          describe(r.spec) + ":" + list_points(g.points);
      EXPECT_EQ(sum, 2) << what;
      const bool square = shape == RoomShape::kRectangle && w == h;
      if (square) {
        for (const DegeneratePoint& p : g.points)
          EXPECT_LT(p.position.norm(), 0.15) << what;
        continue;
      }
      EXPECT_EQ(g.points.size(), 2u) << what;
      for (const DegeneratePoint& p : g.points)
        EXPECT_EQ(p.type, DegenerateType::kWedge) << what;
      if (rot == 0.0) {
        unturned = g.points;
        continue;
      }
      for (const DegeneratePoint& e : unturned) {
        const Eigen::Vector2d want = testing::room_to_map(r.spec, e.position);
        double nearest = 1e9;
        for (const DegeneratePoint& p : g.points)
          nearest = std::min(nearest, (p.position - want).norm());
        EXPECT_LT(nearest, 0.15) << what << ": expected near "
                                 << want.transpose();
      }
    }
  }
}

// Distance from p to the medial axis of the w x h rectangle centred at 0
// (w >= h): the central segment and the four corner bisectors.
double rectangle_medial_axis_distance(double w, double h,
                                      const Eigen::Vector2d& p) {
  const double a = w / 2, b = h / 2, c = a - b;
  const Eigen::Vector2d l(-c, 0), r(c, 0);
  double d = testing::segment_distance(p, l, r);
  d = std::min(d, testing::segment_distance(p, l, {-a, -b}));
  d = std::min(d, testing::segment_distance(p, l, {-a, b}));
  d = std::min(d, testing::segment_distance(p, r, {a, -b}));
  d = std::min(d, testing::segment_distance(p, r, {a, b}));
  return d;
}

TEST(TopoGraph, ExtractFileCountsThePointsOfTheFollowedFrames) {
  // A sequence of K + 1 = 5 frames: the summary lists frames m..K = 2..4
  // with their points in free space (here all copies of the room's key
  // frame: 2 wedges each).
  const Room r = make_room(RoomShape::kRectangle, 4.0, 3.0, 17.0);
  TensorField seq = r.field;
  seq.times = {0.0, 1.0, 2.0, 3.0, 4.0};
  seq.frames.assign(5, r.field.frames[0]);
  const testing::TempDir dir;
  {
    std::ofstream out(dir.file("seq.tfield"), std::ios::binary);
    write_tfield(out, seq);
  }
  write_floor_map(dir.file("room.yaml"), r.map);
  const nlohmann::json j = nlohmann::json::parse(extract_topology_file(
      dir.file("seq.tfield"), -1, dir.file("room.yaml"),
      dir.file("topo.json"), {}, "test"));
  ASSERT_TRUE(j.contains("followed_frames")) << j.dump();
  const nlohmann::json& f = j["followed_frames"];
  ASSERT_EQ(f.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(f[k]["frame"], k + 2);
    EXPECT_EQ(f[k]["wedges"], 2);
    EXPECT_EQ(f[k]["trisectors"], 0);
  }
}

TEST(TopoGraph, RectangleGraphIsConnectedAndFollowsTheMedialAxis) {
  const Room r = make_room(RoomShape::kRectangle, 4.0, 3.0);
  TopologyOptions o;
  o.medial_axis = true;
  const TopologyGraph g = extract_topology(r.field, 0, &r.map, o);
  ASSERT_EQ(g.points.size(), 2u);
  for (const DegeneratePoint& p : g.points)
    EXPECT_EQ(p.type, DegenerateType::kWedge);
  // Connected by tracing alone: one separatrix, traced (not repaired), the
  // duplicate traces from the other wedge and the extra rays removed.
  ASSERT_EQ(g.edges.size(), 1u);
  EXPECT_EQ(g.edges[0].end, EdgeEnd::kDegeneratePoint);
  EXPECT_EQ(std::set<int>({g.edges[0].from, g.edges[0].to}),
            std::set<int>({0, 1}));
  const std::vector<int> comp = node_components(g);
  EXPECT_EQ(comp, std::vector<int>({0, 0}));
  // Skeleton vs the analytic medial axis of the free interior, within
  // 3 cells (0.15 m); the wedges sit where the corner bisectors meet.
  const double tol = 0.15;
  for (const DegeneratePoint& p : g.points)
    EXPECT_LT(rectangle_medial_axis_distance(4.0, 3.0, p.position), tol)
        << p.position.transpose();
  for (const Eigen::Vector2d& q : g.edges[0].polyline)
    EXPECT_LT(rectangle_medial_axis_distance(4.0, 3.0, q), tol)
        << q.transpose();
  // The medial axis by thinning: Zhang-Suen erodes the branches to the
  // convex corners, leaving the central segment x in [-0.5, 0.5], y = 0,
  // with radius 1.5 m (+ half a cell: distances are to cell centres).
  ASSERT_GE(g.medial_axis.size(), 15u);
  int off = 0;
  double lo = 1e9, hi = -1e9;
  for (const MedialAxisPoint& m : g.medial_axis) {
    off += rectangle_medial_axis_distance(4.0, 3.0, m.position) > 0.075;
    lo = std::min(lo, m.position.x());
    hi = std::max(hi, m.position.x());
    EXPECT_NEAR(m.radius, 1.5 + 0.025, 0.06);
  }
  EXPECT_LE(off, static_cast<int>(g.medial_axis.size()) / 20);
  EXPECT_LT(lo, -0.4);
  EXPECT_GT(hi, 0.4);
  // Conformity: the graph's skeleton lies on the computed medial axis.
  for (const Eigen::Vector2d& q : g.edges[0].polyline) {
    double best = 1e9;
    for (const MedialAxisPoint& m : g.medial_axis)
      best = std::min(best, (m.position - q).norm());
    EXPECT_LT(best, tol);
  }
}

TEST(TopoGraph, PartialScanHasOpenEdgesIntoTheUnknown) {
  // A 5 x 3 m room of which only x < 0.5 m (room frame) was scanned: the
  // right part, its walls and everything beyond are unknown.
  Room r;
  r.spec.width = 5.0;
  r.spec.height = 3.0;
  r.spec.scanned_up_to = 0.5;
  r.map = testing::room_map(r.spec);
  r.field = build_key_frame(r.map, KeyFrameOptions{}).field;
  const TopologyGraph g = extract_topology(r.field, 0, &r.map, {});
  ASSERT_FALSE(g.points.empty());
  const FreeSpace space(r.map);
  int open = 0;
  for (const TopoEdge& e : g.edges) {
    if (!e.open()) continue;
    ++open;
    EXPECT_EQ(e.to, -1);
    const Eigen::Vector2d end = e.polyline.back();
    EXPECT_EQ(space.classify(end), SpaceClass::kUnknown);
    // It left through the unscanned side, heading into it.
    EXPECT_GT(end.x(), 0.5 - 0.05) << end.transpose();
    ASSERT_GE(e.polyline.size(), 2u);
    const Eigen::Vector2d last = end - e.polyline[e.polyline.size() - 2];
    EXPECT_GT(last.x(), 0.0);
  }
  EXPECT_GE(open, 1);
  std::printf("partial scan: %zu points, %zu edges, %d open\n", g.points.size(),
              g.edges.size(), open);
}

TEST(TopoGraph, RepairJoinsComponentsThroughFreeSpaceOnly) {
  const Room r = make_room(RoomShape::kRectangle, 4.0, 3.0);
  // Separatrices too short to reach anything: two components, joined by
  // one repaired edge along a free-space path.
  TopologyOptions o;
  o.trace.max_length = 0.1;
  const TopologyGraph g = extract_topology(r.field, 0, &r.map, o);
  ASSERT_EQ(g.points.size(), 2u);
  int repaired = 0;
  const FreeSpace space(r.map);
  for (const TopoEdge& e : g.edges) {
    if (e.end != EdgeEnd::kRepaired) continue;
    ++repaired;
    EXPECT_EQ(e.from, 0);
    EXPECT_EQ(e.to, 1);
    EXPECT_EQ(e.polyline.front(), g.points[0].position);
    EXPECT_EQ(e.polyline.back(), g.points[1].position);
    for (const Eigen::Vector2d& q : e.polyline)
      EXPECT_EQ(space.classify(q), SpaceClass::kFree);
    const double straight =
        (g.points[0].position - g.points[1].position).norm();
    EXPECT_GE(e.length, straight - 1e-9);
    EXPECT_LT(e.length, straight * 1.1);
  }
  EXPECT_EQ(repaired, 1);
  EXPECT_EQ(node_components(g), std::vector<int>({0, 0}));
  o.repair = false;
  EXPECT_EQ(node_components(extract_topology(r.field, 0, &r.map, o)),
            std::vector<int>({0, 1}));

  // A wall across the room: two closed rooms. Nodes on either side are
  // never joined through the wall.
  Room split = make_room(RoomShape::kRectangle, 6.0, 2.0);
  const Eigen::Vector2i mid = split.map.cells.world_to_cell({0.0, 0.0});
  for (int j = 0; j < split.map.cells.height(); ++j)
    for (int di = -1; di <= 1; ++di)
      if (split.map.cells.at(mid.x() + di, j) == kCellFree)
        split.map.cells.at(mid.x() + di, j) = kCellOccupied;
  split.field = build_key_frame(split.map, KeyFrameOptions{}).field;
  const TopologyGraph gs = extract_topology(split.field, 0, &split.map, {});
  const double wall_x = split.map.cells.cell_center(mid.x(), 0).x();
  int left = 0, right = 0;
  for (const DegeneratePoint& p : gs.points)
    (p.position.x() < wall_x ? left : right)++;
  ASSERT_GT(left, 0);
  ASSERT_GT(right, 0);
  const std::vector<int> comp = node_components(gs);
  for (const TopoEdge& e : gs.edges) {
    if (e.to < 0) continue;
    EXPECT_EQ(gs.points[e.from].position.x() < wall_x,
              gs.points[e.to].position.x() < wall_x)
        << "edge " << e.id << " crosses the wall (" << to_string(e.end) << ")";
  }
  for (std::size_t a = 0; a < gs.points.size(); ++a)
    for (std::size_t b = 0; b < gs.points.size(); ++b)
      if ((gs.points[a].position.x() < wall_x) !=
          (gs.points[b].position.x() < wall_x)) {
        EXPECT_NE(comp[a], comp[b]);
      }
}

TEST(TopoGraph, LfsIsTheDistanceToTheNearestOccupiedCell) {
  const Room r = make_room(RoomShape::kLShape, 4.0, 4.0, 17.0);
  const TopologyGraph g = extract_topology(r.field, 0, &r.map, {});
  ASSERT_FALSE(g.points.empty());
  for (const DegeneratePoint& p : g.points) {
    double best = 1e9;
    for (int j = 0; j < r.map.cells.height(); ++j)
      for (int i = 0; i < r.map.cells.width(); ++i)
        if (r.map.cells.at(i, j) == kCellOccupied)
          best = std::min(best,
                          (r.map.cells.cell_center(i, j) - p.position).norm());
    EXPECT_NEAR(p.lfs, best, 1e-9);
  }
  // No map: unknown.
  const TopologyGraph free = extract_topology(r.field, 0, nullptr, {});
  for (const DegeneratePoint& p : free.points) EXPECT_EQ(p.lfs, -1.0);
}

TEST(TopoGraph, ZeroFieldOutOfRangeFrameAndDeterminism) {
  const Room r = make_room(RoomShape::kLShape, 4.0, 4.0, 17.0);
  const TensorField zero = TensorField::zeros(r.field.grid, 2);
  const TopologyGraph empty = extract_topology(zero, 1, &r.map, {});
  EXPECT_TRUE(empty.points.empty());
  EXPECT_TRUE(empty.edges.empty());
  EXPECT_EQ(empty.frame, 1);
  EXPECT_EQ(empty.time, 1.0);
  try {
    extract_topology(zero, 2, &r.map, {}, "seq.tfield");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "seq.tfield");
    EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos);
  }
  std::ostringstream a, b;
  write_topology_json(a, extract_topology(r.field, 0, &r.map, {}));
  write_topology_json(b, extract_topology(r.field, 0, &r.map, {}));
  EXPECT_EQ(a.str(), b.str());
  EXPECT_GT(a.str().size(), 200u);
}

}  // namespace
}  // namespace ts
