// Global routing (plan/route_plan.h) on hand-made topology graphs with known
// gains: the known branch through a spanning tree that differs from the
// graph, termination exactly at the threshold, inaccessible high-gain edges
// ignored (and used again for a smaller robot), the root rule, leaving
// angles, unreachable targets, the contact test against brute force, Prim
// against a brute-force minimum spanning tree, errors and determinism.

#include "plan/route_plan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>

#include "core/error.h"
#include "io/route_json.h"

namespace ts {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A free 10 x 10 m map at 0.05 m, origin (0, 0).
FloorMap free_map() {
  GridGeometry g;
  g.width = 200;
  g.height = 200;
  g.resolution = 0.05;
  return make_floor_map(g, kCellFree);
}

void occupy_box(FloorMap* map, double x0, double y0, double x1, double y1) {
  const GridGeometry& g = map->cells.geometry();
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      const Eigen::Vector2d c = g.cell_center(i, j);
      if (c.x() >= x0 && c.x() <= x1 && c.y() >= y0 && c.y() <= y1)
        map->cells.at(i, j) = kCellOccupied;
    }
}

// A graph builder: nodes by type and position, straight edges sampled
// every 0.1 m with a constant gain.
struct GraphBuilder {
  TopologyGraph g;

  GraphBuilder() { g.grid = free_map().cells.geometry(); }

  int node(DegenerateType type, double x, double y) {
    DegeneratePoint p;
    p.id = static_cast<int>(g.points.size());
    p.type = type;
    p.winding = type == DegenerateType::kTrisector ? -1 : 1;
    p.position = {x, y};
    g.points.push_back(p);
    return p.id;
  }
  // An edge from node `from` to node `to`, or (to = -1) to the point `end`.
  int edge(int from, int to, double gain, Eigen::Vector2d end = {0, 0}) {
    TopoEdge e;
    e.id = static_cast<int>(g.edges.size());
    e.from = from;
    e.to = to;
    e.end = to >= 0 ? EdgeEnd::kDegeneratePoint : EdgeEnd::kUnknown;
    const Eigen::Vector2d a = g.points[from].position;
    const Eigen::Vector2d b = to >= 0 ? g.points[to].position : end;
    const int n =
        std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.1)));
    for (int k = 0; k <= n; ++k) e.polyline.push_back(a + (b - a) * k / n);
    e.length = (b - a).norm();
    e.samples = e.polyline;
    e.sample_gain.assign(e.samples.size(), gain);
    e.mean_gain = gain;
    e.cost = 1.0 / std::max(gain, 1e-6);
    g.edges.push_back(e);
    return e.id;
  }
};

Pose2D at(const TopologyGraph& g, int node, double dx = 0.0) {
  return {g.points[node].position.x() + dx, g.points[node].position.y(), 0.0};
}

const RouteTreeEdge* tree_edge(const RoutePlan& p, int edge) {
  for (const RouteTreeEdge& t : p.tree)
    if (t.edge == edge) return &t;
  return nullptr;
}

// Trisector T at (5, 5) with three explored corridors (gain < 0.01) to
// wedges east, north and west, each wedge with an open edge into unknown
// space, and a high-gain separatrix joining the east and north wedges.
// Hand-computed with c = 1 / gain:
//   Prim from T: e2 (166.67) -> W3, e5 (50) leaf, e0 (200) -> W1, e3 (1.25)
//   leaf, e6 (2) W1 -> W2, e4 (1.111) leaf; e1 (250) closes a cycle: out.
//   branch e0: targets e3 at 201.25, e6 at 202, e4 at 203.11 -> 201.25
//   branch e1: not in the tree (W2 is reached through e0, e6)
//   branch e2: target e5 at 166.67 + 50 = 216.67
// So the robot leaves east along e0, for the open edge e3 (gain 0.8), not
// along the cheapest first corridor e2 and not towards the largest gain
// (e4, 0.9) directly.
GraphBuilder three_corridors() {
  GraphBuilder b;
  const int t = b.node(DegenerateType::kTrisector, 5, 5);
  const int w1 = b.node(DegenerateType::kWedge, 7, 5);
  const int w2 = b.node(DegenerateType::kWedge, 5, 7);
  const int w3 = b.node(DegenerateType::kWedge, 3, 5);
  b.edge(t, w1, 0.005);            // e0 east
  b.edge(t, w2, 0.004);            // e1 north
  b.edge(t, w3, 0.006);            // e2 west
  b.edge(w1, -1, 0.8, {8.5, 5});   // e3 open, east
  b.edge(w2, -1, 0.9, {5, 8.5});   // e4 open, north
  b.edge(w3, -1, 0.02, {1.5, 5});  // e5 open, west
  b.edge(w1, w2, 0.5);             // e6 diagonal
  return b;
}

TEST(RoutePlan, PicksTheKnownBranchThroughTheSpanningTree) {
  const GraphBuilder b = three_corridors();
  const RoutePlan p =
      plan_route(b.g, free_map(), at(b.g, 0, 0.2), RoutePlanOptions{});
  EXPECT_FALSE(p.terminate);
  EXPECT_EQ(p.trisector, 0);
  EXPECT_EQ(p.root, 0);
  EXPECT_NEAR(p.root_distance, 0.2, 1e-12);
  EXPECT_EQ(p.accessible_edges, 7);
  EXPECT_EQ(p.inaccessible_edges, 0);
  EXPECT_DOUBLE_EQ(p.max_remaining_gain, 0.9);

  // The tree, in Prim's order.
  ASSERT_EQ(p.tree.size(), 6u);
  const std::vector<int> order = {2, 5, 0, 3, 6, 4};
  for (std::size_t k = 0; k < order.size(); ++k)
    EXPECT_EQ(p.tree[k].edge, order[k]) << k;
  EXPECT_EQ(tree_edge(p, 1), nullptr);
  EXPECT_EQ(tree_edge(p, 6)->parent, 1);
  EXPECT_EQ(tree_edge(p, 6)->child, 2);
  EXPECT_EQ(tree_edge(p, 6)->branch_edge, 0);
  EXPECT_EQ(tree_edge(p, 4)->child, -1);
  EXPECT_NEAR(tree_edge(p, 4)->path_cost, 200 + 2 + 1 / 0.9, 1e-9);

  ASSERT_EQ(p.branches.size(), 3u);
  const RouteBranch& east = p.branches[0];
  const RouteBranch& north = p.branches[1];
  const RouteBranch& west = p.branches[2];
  EXPECT_EQ(east.edge, 0);
  EXPECT_EQ(east.neighbour, 1);
  EXPECT_TRUE(east.in_tree);
  EXPECT_NEAR(east.cost, 200 + 1.25, 1e-9);
  EXPECT_EQ(east.target_edge, 3);
  EXPECT_EQ(east.targets, 3);
  EXPECT_EQ(east.subtree_edges, 4);
  EXPECT_DOUBLE_EQ(east.max_gain, 0.9);
  EXPECT_NEAR(east.edge_cost, 200, 1e-9);
  EXPECT_FALSE(north.in_tree);
  EXPECT_TRUE(north.accessible);
  EXPECT_TRUE(std::isinf(north.cost));
  EXPECT_EQ(north.target_edge, -1);
  EXPECT_TRUE(west.in_tree);
  EXPECT_NEAR(west.cost, 1 / 0.006 + 50, 1e-9);
  EXPECT_EQ(west.target_edge, 5);

  EXPECT_EQ(p.branch, 0);
  EXPECT_EQ(p.branch_edge, 0);
  EXPECT_NEAR(p.branch_angle, 0.0, 1e-12);
  EXPECT_EQ(p.target_edge, 3);
  // Constant gain along e3 (16 samples, 7 .. 8.5 m): the middle one of the
  // tied samples, index 7 of 0..15, at x = 7 + 1.5 * 7 / 15 = 7.7.
  ASSERT_EQ(b.g.edges[3].samples.size(), 16u);
  EXPECT_NEAR((p.target - Eigen::Vector2d(7.7, 5)).norm(), 0.0, 1e-12);
  EXPECT_NE(p.reason.find("edge 0"), std::string::npos) << p.reason;
}

TEST(RoutePlan, TargetIsTheSampleOfLargestGain) {
  GraphBuilder b = three_corridors();
  b.g.edges[3].sample_gain[12] = 0.95;  // the mean stays as it was
  const RoutePlan p =
      plan_route(b.g, free_map(), at(b.g, 0), RoutePlanOptions{});
  EXPECT_EQ(p.target_edge, 3);
  EXPECT_EQ(p.target, b.g.edges[3].samples[12]);
}

TEST(RoutePlan, LeavingAnglesFollowTheEdgesAwayFromTheRoot) {
  GraphBuilder b = three_corridors();
  // An edge stored in the other direction: from the south wedge to T.
  const int w4 = b.node(DegenerateType::kWedge, 5, 3);
  b.edge(w4, 0, 0.3);
  const RoutePlan p =
      plan_route(b.g, free_map(), at(b.g, 0), RoutePlanOptions{});
  ASSERT_EQ(p.branches.size(), 4u);
  EXPECT_NEAR(p.branches[0].angle, 0.0, 1e-12);
  EXPECT_NEAR(p.branches[1].angle, kPi / 2, 1e-12);
  EXPECT_NEAR(p.branches[2].angle, kPi, 1e-12);
  EXPECT_NEAR(p.branches[3].angle, 3 * kPi / 2, 1e-12);
  EXPECT_EQ(p.branches[3].neighbour, w4);
  // Its own gain 0.3 (cost 3.33) now beats 201.25: leave south.
  EXPECT_EQ(p.branch_edge, 7);
  EXPECT_EQ(p.target_edge, 7);
  EXPECT_NEAR(p.branch_angle, 3 * kPi / 2, 1e-12);
}

TEST(RoutePlan, TerminatesWhenEveryGainIsBelowTheThresholdAndNotBefore) {
  GraphBuilder b = three_corridors();
  // Exploration proceeds: the gains fall edge by edge.
  for (TopoEdge& e : b.g.edges) e.mean_gain = std::min(e.mean_gain, 0.009);
  b.g.edges[4].mean_gain = 0.5;
  b.g.edges[3].mean_gain = 0.01;  // exactly the threshold: still a target
  const FloorMap map = free_map();
  const Pose2D pose = at(b.g, 0);
  RoutePlan p = plan_route(b.g, map, pose, RoutePlanOptions{});
  EXPECT_FALSE(p.terminate);
  EXPECT_DOUBLE_EQ(p.max_remaining_gain, 0.5);

  b.g.edges[4].mean_gain = 0.0;  // the north room is done
  p = plan_route(b.g, map, pose, RoutePlanOptions{});
  EXPECT_FALSE(p.terminate) << "edge 3 still has gain 0.01";
  EXPECT_DOUBLE_EQ(p.max_remaining_gain, 0.01);
  EXPECT_EQ(p.target_edge, 3);
  EXPECT_GE(p.branch, 0);

  b.g.edges[3].mean_gain = 0.0099;
  p = plan_route(b.g, map, pose, RoutePlanOptions{});
  EXPECT_TRUE(p.terminate);
  EXPECT_DOUBLE_EQ(p.max_remaining_gain, 0.0099);
  EXPECT_EQ(p.branch, -1);
  EXPECT_EQ(p.branch_edge, -1);
  EXPECT_EQ(p.target_edge, -1);
  for (const RouteBranch& br : p.branches) EXPECT_TRUE(std::isinf(br.cost));
  EXPECT_NE(p.reason.find("finished"), std::string::npos) << p.reason;

  // The threshold is an option: 0.005 reopens the exploration.
  RoutePlanOptions low;
  low.stop_gain = 0.005;
  p = plan_route(b.g, map, pose, low);
  EXPECT_FALSE(p.terminate);
  EXPECT_DOUBLE_EQ(p.stop_gain, 0.005);
}

// RoutePlanOptions::harvested: gain left where the robot has been counts 0,
// for routing and for the stop rule; elsewhere the gains stay.
TEST(RoutePlan, HarvestedPlacesCountNoGain) {
  GraphBuilder b = three_corridors();
  for (TopoEdge& e : b.g.edges) {
    e.sample_gain.assign(e.samples.size(), 0.0);
    e.mean_gain = 0.0;
  }
  TopoEdge& north = b.g.edges[4];
  north.sample_gain.assign(north.samples.size(), 0.5);
  north.mean_gain = 0.5;
  const FloorMap map = free_map();
  const Pose2D pose = at(b.g, 0);
  RoutePlanOptions o;
  EXPECT_FALSE(plan_route(b.g, map, pose, o).terminate);
  // A harvested place that covers the edge's samples: the stop rule fires.
  Eigen::Vector2d mid = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& q : north.samples) mid += q;
  mid /= static_cast<double>(north.samples.size());
  double reach = 0.0;
  for (const Eigen::Vector2d& q : north.samples)
    reach = std::max(reach, (q - mid).norm());
  o.harvested = {mid};
  o.harvested_radius = reach + 1e-9;
  RoutePlan p = plan_route(b.g, map, pose, o);
  EXPECT_TRUE(p.terminate) << p.reason;
  EXPECT_DOUBLE_EQ(p.max_remaining_gain, 0.0);
  // Covering half of them halves the edge's mean gain (0.25 >= 0.01: the
  // exploration goes on, towards that edge).
  o.harvested_radius = 0.0;
  std::size_t covered = 0;
  std::vector<Eigen::Vector2d> half;
  for (std::size_t k = 0; k < north.samples.size(); k += 2) {
    half.push_back(north.samples[k]);
    ++covered;
  }
  o.harvested = half;
  p = plan_route(b.g, map, pose, o);
  EXPECT_FALSE(p.terminate);
  EXPECT_NEAR(p.max_remaining_gain,
              0.5 * double(north.samples.size() - covered) /
                  double(north.samples.size()),
              1e-12);
  EXPECT_EQ(p.target_edge, 4);
  // Bad options.
  o.harvested_radius = -1.0;
  EXPECT_THROW(plan_route(b.g, map, pose, o), Error);
}

TEST(RoutePlan, IgnoresAnInaccessibleHighGainEdge) {
  GraphBuilder b = three_corridors();
  // A wall across the map at x = 6.5..6.6 with a 0.3 m door at y = 5: the
  // Fetch disc (0.28 m radius) cannot pass the door, a 0.1 m disc can. W1
  // (7, 5) and the open edge e3 beyond it lie wholly behind the wall; e0
  // (T -> W1) and e6 (W1 -> W2) have samples on the robot's side.
  FloorMap map = free_map();
  occupy_box(&map, 6.5, 0.0, 6.6, 4.85);
  occupy_box(&map, 6.5, 5.15, 6.6, 10.0);
  // Make e3 the only edge worth exploring.
  for (TopoEdge& e : b.g.edges) e.mean_gain = std::min(e.mean_gain, 0.009);
  b.g.edges[3].mean_gain = 0.9;
  b.g.edges[3].sample_gain.assign(b.g.edges[3].samples.size(), 0.9);

  // The strict per-point contact test fails e0 (through the door) for
  // Fetch, not for the small robot, and passes e3 (0.4 m from the wall).
  ContactTest fetch(map, 0.28);
  EXPECT_TRUE(fetch.accessible(b.g.edges[3]));
  EXPECT_FALSE(fetch.accessible(b.g.edges[0]));
  EXPECT_FALSE(edge_accessible(b.g.edges[0], map, 0.28));
  EXPECT_TRUE(edge_accessible(b.g.edges[0], map, 0.1));
  // Reachability from T: e3 is out of reach, every other edge is not.
  const ReachableSpace reach(map, fetch, b.g.points[0].position);
  EXPECT_FALSE(reach.accessible(b.g.edges[3]));
  for (int k : {0, 1, 2, 4, 5, 6}) EXPECT_TRUE(reach.accessible(b.g.edges[k]));
  EXPECT_FALSE(reach.reachable({8.0, 5.0}));
  EXPECT_TRUE(reach.reachable({6.2, 5.0}));
  EXPECT_FALSE(reach.reachable({6.4, 5.0}));  // the disc would touch

  RoutePlan p = plan_route(b.g, map, at(b.g, 0), RoutePlanOptions{});
  EXPECT_TRUE(p.terminate);
  EXPECT_EQ(p.inaccessible_edges, 1);
  EXPECT_DOUBLE_EQ(p.max_inaccessible_gain, 0.9);
  EXPECT_DOUBLE_EQ(p.max_remaining_gain, 0.009);
  EXPECT_EQ(tree_edge(p, 3), nullptr);

  // With gain left elsewhere the route goes there, not to e3.
  b.g.edges[5].mean_gain = 0.05;
  p = plan_route(b.g, map, at(b.g, 0), RoutePlanOptions{});
  EXPECT_FALSE(p.terminate);
  EXPECT_EQ(p.target_edge, 5);
  EXPECT_EQ(p.branch_edge, 2);

  // A smaller robot passes the door: e3 is accessible again and the only
  // target.
  b.g.edges[5].mean_gain = 0.009;
  RoutePlanOptions small;
  small.robot_radius = 0.1;
  p = plan_route(b.g, map, at(b.g, 0), small);
  EXPECT_EQ(p.inaccessible_edges, 0);
  EXPECT_EQ(p.target_edge, 3);
  EXPECT_EQ(p.branch_edge, 0);

  // Closing the door: e3 is out of reach for the small robot too, and the
  // robot starting beyond the wall (at W1) reaches e3 but not e1, e2, e4, e5.
  occupy_box(&map, 6.5, 4.8, 6.6, 5.2);
  p = plan_route(b.g, map, at(b.g, 0), small);
  EXPECT_EQ(p.inaccessible_edges, 1);
  EXPECT_TRUE(p.terminate);
  p = plan_route(b.g, map, at(b.g, 1), small);
  EXPECT_EQ(p.accessible_edges, 3);  // e0, e3, e6 (their eastern samples)
  EXPECT_EQ(p.target_edge, 3);
}

TEST(ReachableSpace, SeedsFromAStartNearAWall) {
  FloorMap map = free_map();
  occupy_box(&map, 0.0, 0.0, 10.0, 1.0);  // a wall along the bottom
  const ContactTest fetch(map, 0.28);
  // 0.15 m above the wall: the disc touches it, but the robot can move off.
  const ReachableSpace reach(map, fetch, {5.0, 1.15});
  EXPECT_FALSE(reach.reachable({5.0, 1.15}));
  EXPECT_TRUE(reach.reachable({5.0, 1.4}));
  EXPECT_TRUE(reach.reachable({9.0, 9.0}));
  // A start inside the wall reaches nothing.
  const ReachableSpace none(map, fetch, {5.0, 0.5});
  EXPECT_EQ(none.reachable_cells(), 0u);
}

// The lattice points of the reachable space: every reachable cell centre
// whose world indices are multiples of spacing / resolution, wherever the
// map's origin lies (the view net's and the observability's candidates).
TEST(ReachableSpace, LatticePointsStayOnTheWorldLattice) {
  FloorMap map = free_map();
  occupy_box(&map, 0.0, 0.0, 10.0, 1.0);
  const ContactTest fetch(map, 0.28);
  const ReachableSpace reach(map, fetch, {5.0, 5.0});
  const std::vector<Eigen::Vector2d> pts = reach.lattice_points(0.25);
  // Cells 0, 5, 10, ... of 200 per axis: 40 columns; rows from the first
  // multiple of 5 whose centre lies at >= 1.0 + 0.28 m, to the top.
  std::size_t expected = 0;
  for (int j = 0; j < 200; j += 5)
    for (int i = 0; i < 200; i += 5)
      if (reach.reachable(map.cells.geometry().cell_center(i, j))) ++expected;
  EXPECT_EQ(pts.size(), expected);
  EXPECT_GT(expected, 1000u);
  for (const Eigen::Vector2d& p : pts) {
    EXPECT_TRUE(reach.reachable(p));
    const double u = std::floor(p.x() / 0.05) / 5.0, v = std::floor(p.y() / 0.05) / 5.0;
    EXPECT_EQ(u, std::round(u)) << p.transpose();
    EXPECT_EQ(v, std::round(v)) << p.transpose();
  }
  // A map whose origin is shifted by 3 cells: the same world lattice.
  FloorMap shifted = free_map();
  GridGeometry g = shifted.cells.geometry();
  g.origin = Eigen::Vector2d(-0.15, -0.15);
  shifted = make_floor_map(g, kCellFree);
  const ContactTest c2(shifted, 0.28);
  for (const Eigen::Vector2d& p :
       ReachableSpace(shifted, c2, {5.0, 5.0}).lattice_points(0.25)) {
    const double u = std::floor(p.x() / 0.05) / 5.0;
    EXPECT_EQ(u, std::round(u)) << p.transpose();
  }
}

TEST(RoutePlan, RootsAtTheTrisectorWithinTheRadiusElseTheNearestNode) {
  const GraphBuilder b = three_corridors();
  const FloorMap map = free_map();
  RoutePlan p = plan_route(b.g, map, {5.0, 5.45, 0.0}, RoutePlanOptions{});
  EXPECT_EQ(p.trisector, 0);
  EXPECT_EQ(p.root, 0);
  // 0.6 m from T, 1.4 m from W2: not at the trisector; the root is still T
  // (the nearest node) and the plan still names a direction.
  p = plan_route(b.g, map, {5.0, 5.6, 0.0}, RoutePlanOptions{});
  EXPECT_EQ(p.trisector, -1);
  EXPECT_EQ(p.root, 0);
  EXPECT_EQ(p.branch_edge, 0);
  EXPECT_NE(p.reason.find("no trisector within 0.5 m"), std::string::npos)
      << p.reason;
  // Near the east wedge: rooted there; its cheapest target is its own
  // open edge e3 (1.25) ahead of e6 (2).
  p = plan_route(b.g, map, {6.9, 5.0, 0.0}, RoutePlanOptions{});
  EXPECT_EQ(p.trisector, -1);
  EXPECT_EQ(p.root, 1);
  EXPECT_EQ(p.branch_edge, 3);
  EXPECT_NEAR(p.branches[p.branch].cost, 1.25, 1e-12);
  // A larger radius reaches the trisector from there.
  RoutePlanOptions wide;
  wide.trisector_radius = 2.5;
  p = plan_route(b.g, map, {6.9, 5.0, 0.0}, wide);
  EXPECT_EQ(p.trisector, 0);
}

TEST(RoutePlan, HeadsForAnUnreachableTargetWithoutABranch) {
  GraphBuilder b = three_corridors();
  for (TopoEdge& e : b.g.edges) e.mean_gain = 0.001;
  // A separate component far away with gain left.
  const int a = b.node(DegenerateType::kTrisector, 1, 1);
  const int c = b.node(DegenerateType::kWedge, 3, 1);
  b.edge(a, c, 0.3);  // e7
  const RoutePlan p =
      plan_route(b.g, free_map(), at(b.g, 0), RoutePlanOptions{});
  EXPECT_FALSE(p.terminate);
  EXPECT_EQ(p.trisector, 0);
  EXPECT_EQ(p.branch, -1);
  EXPECT_EQ(p.branch_edge, -1);
  EXPECT_EQ(p.target_edge, 7);
  EXPECT_NE(p.reason.find("without a branch"), std::string::npos) << p.reason;
}

TEST(RoutePlan, EmptyAndInaccessibleGraphsGiveNoGroundsToStop) {
  GraphBuilder b;
  b.node(DegenerateType::kWedge, 5, 5);
  RoutePlan p = plan_route(b.g, free_map(), {5, 5, 0}, RoutePlanOptions{});
  EXPECT_FALSE(p.terminate);
  EXPECT_EQ(p.root, 0);
  EXPECT_EQ(p.branch, -1);
  GraphBuilder none;
  p = plan_route(none.g, free_map(), {5, 5, 0}, RoutePlanOptions{});
  EXPECT_FALSE(p.terminate);
  EXPECT_EQ(p.root, -1);
  // Every edge blocked.
  GraphBuilder c = three_corridors();
  FloorMap map = free_map();
  occupy_box(&map, 0, 0, 10, 10);
  p = plan_route(c.g, map, at(c.g, 0), RoutePlanOptions{});
  EXPECT_FALSE(p.terminate);
  EXPECT_EQ(p.accessible_edges, 0);
  EXPECT_TRUE(p.tree.empty());
}

TEST(RoutePlan, RejectsGraphsWithoutGainsBadPosesAndOptions) {
  GraphBuilder b = three_corridors();
  const FloorMap map = free_map();
  b.g.edges[2].mean_gain = -1.0;  // as topo-extract leaves it
  try {
    plan_route(b.g, map, at(b.g, 0), RoutePlanOptions{});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("run info-gain"), std::string::npos)
        << e.what();
  }
  const GraphBuilder good = three_corridors();
  EXPECT_THROW(plan_route(good.g, map, {-0.1, 5, 0}, RoutePlanOptions{}),
               Error);
  EXPECT_THROW(plan_route(good.g, map, {5, 10.0, 0}, RoutePlanOptions{}),
               Error);
  EXPECT_THROW(plan_route(good.g, map, {5, NAN, 0}, RoutePlanOptions{}), Error);
  for (double g : {0.0, -0.1, 1.5, std::nan("")}) {
    RoutePlanOptions o;
    o.stop_gain = g;
    EXPECT_THROW(o.validate(), Error) << g;
  }
  RoutePlanOptions o;
  o.robot_radius = -0.1;
  EXPECT_THROW(o.validate(), Error);
  o = RoutePlanOptions{};
  o.trisector_radius = INFINITY;
  EXPECT_THROW(o.validate(), Error);
}

// The contact test against brute force: every occupied cell's square, its
// exact distance to the point, over random maps, points (inside and
// outside the map, on cell borders) and radii (0 included).
TEST(ContactTest, AgreesWithBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 6; ++trial) {
    GridGeometry g;
    g.width = 40;
    g.height = 30;
    g.resolution = 0.05;
    g.origin = {-0.7, 0.3};
    FloorMap map = make_floor_map(g, kCellFree);
    for (std::size_t k = 0; k < g.size(); ++k) {
      const double r = u(rng);
      map.cells[k] = r < 0.03  ? kCellOccupied
                     : r < 0.1 ? kCellUnknown
                               : kCellFree;
    }
    for (double radius : {0.0, 0.05, 0.13, 0.28}) {
      const ContactTest test(map, radius);
      for (int n = 0; n < 400; ++n) {
        Eigen::Vector2d p(g.origin.x() - 0.3 + u(rng) * 2.6,
                          g.origin.y() - 0.3 + u(rng) * 2.1);
        if (n % 4 == 0)  // on a cell border
          p.x() =
              g.origin.x() + std::round((p.x() - g.origin.x()) / 0.05) * 0.05;
        bool brute = false;
        for (int j = 0; j < g.height && !brute; ++j)
          for (int i = 0; i < g.width && !brute; ++i) {
            if (map.cells.at(i, j) != kCellOccupied) continue;
            // The closed square [x0, x1] x [y0, y1] of cell (i, j).
            const double x0 = g.origin.x() + i * 0.05, x1 = x0 + 0.05;
            const double y0 = g.origin.y() + j * 0.05, y1 = y0 + 0.05;
            const double dx = std::max({x0 - p.x(), 0.0, p.x() - x1});
            const double dy = std::max({y0 - p.y(), 0.0, p.y() - y1});
            const double d = std::hypot(dx, dy);
            brute = d < radius || d == 0.0;
          }
        ASSERT_EQ(test.touches(p), brute)
            << "trial " << trial << " r " << radius << " p " << p.transpose();
      }
    }
  }
  // Tangent: a disc exactly 0.25 m from an occupied cell's side does not
  // touch it; a hair closer does.
  FloorMap map = free_map();
  map.cells.at(100, 100) = kCellOccupied;  // [5, 5.05] x [5, 5.05]
  const ContactTest t(map, 0.25);
  EXPECT_FALSE(t.touches({5.3, 5.02}));
  EXPECT_TRUE(t.touches({5.2999, 5.02}));
  EXPECT_TRUE(t.touches({5.02, 5.02}));
  const ContactTest none(free_map(), 0.28);
  EXPECT_FALSE(none.touches({5, 5}));
}

// Prim's tree against the exact minimum spanning forest weight (Kruskal on
// the same accessible edges, leaf edges always in) of random graphs; every
// node reachable from the root is in the tree and every path cost is the
// sum along the tree.
TEST(RoutePlan, SpanningTreeIsMinimal) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    GraphBuilder b;
    const int n = 3 + trial % 6;
    for (int k = 0; k < n; ++k)
      b.node(k == 0 ? DegenerateType::kTrisector : DegenerateType::kWedge,
             1 + 8 * u(rng), 1 + 8 * u(rng));
    const int m = n + static_cast<int>(u(rng) * 2 * n);
    for (int k = 0; k < m; ++k) {
      const int a = static_cast<int>(u(rng) * n);
      const int c = u(rng) < 0.2 ? -1 : static_cast<int>(u(rng) * n);
      b.edge(a, c, 0.001 + u(rng), {u(rng) * 9, u(rng) * 9});
    }
    const RoutePlan p =
        plan_route(b.g, free_map(), at(b.g, 0), RoutePlanOptions{});
    // Nodes reachable from the root (edges joining two nodes).
    std::vector<int> comp(n);
    std::iota(comp.begin(), comp.end(), 0);
    std::function<int(int)> find = [&](int x) {
      return comp[x] == x ? x : comp[x] = find(comp[x]);
    };
    std::vector<int> order(m);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
      return b.g.edges[x].cost < b.g.edges[y].cost;
    });
    for (int k : order) {
      const TopoEdge& e = b.g.edges[k];
      if (e.to >= 0 && e.to != e.from) comp[find(e.from)] = find(e.to);
    }
    // Kruskal restricted to the root's component.
    std::vector<int> k2(n);
    std::iota(k2.begin(), k2.end(), 0);
    std::function<int(int)> find2 = [&](int x) {
      return k2[x] == x ? x : k2[x] = find2(k2[x]);
    };
    double kruskal = 0.0;
    int expected_edges = 0;
    for (int k : order) {
      const TopoEdge& e = b.g.edges[k];
      if (find(e.from) != find(0)) continue;
      if (e.to < 0 || e.to == e.from) {
        kruskal += 1.0 / e.mean_gain;
        ++expected_edges;
      } else if (find2(e.from) != find2(e.to)) {
        k2[find2(e.from)] = find2(e.to);
        kruskal += 1.0 / e.mean_gain;
        ++expected_edges;
      }
    }
    double prim = 0.0;
    std::vector<double> node_cost(n, -1.0);
    node_cost[0] = 0.0;
    for (const RouteTreeEdge& t : p.tree) {
      prim += t.cost;
      ASSERT_GE(node_cost[t.parent], 0.0) << "parent not yet in the tree";
      EXPECT_NEAR(t.path_cost, node_cost[t.parent] + t.cost, 1e-9);
      if (t.child >= 0) {
        EXPECT_LT(node_cost[t.child], 0.0) << "child added twice";
        node_cost[t.child] = t.path_cost;
      }
    }
    EXPECT_EQ(static_cast<int>(p.tree.size()), expected_edges) << trial;
    EXPECT_NEAR(prim, kruskal, 1e-9 * kruskal) << trial;
    for (int v = 0; v < n; ++v)
      EXPECT_EQ(node_cost[v] >= 0.0, find(v) == find(0)) << trial << " " << v;
  }
}

// With the caller's contact test and reachable space (explore shares one
// per step): the same plan, JSON text for text, for both robots, from both
// sides of the wall (the door open and closed), and harvested places; a
// contact test of another radius is refused.
TEST(RoutePlan, SharedContactAndReachGiveTheSamePlan) {
  GraphBuilder b = three_corridors();
  FloorMap map = free_map();
  occupy_box(&map, 6.5, 0.0, 6.6, 4.85);
  occupy_box(&map, 6.5, 5.15, 6.6, 10.0);
  b.g.edges[5].mean_gain = 0.05;
  auto json = [](const RoutePlan& p) {
    std::ostringstream s;
    write_route_json(s, p);
    return s.str();
  };
  for (int door = 0; door < 2; ++door) {
    if (door) occupy_box(&map, 6.5, 4.8, 6.6, 5.2);
    for (double radius : {0.28, 0.1})
      for (int node : {0, 1}) {
        RoutePlanOptions o;
        o.robot_radius = radius;
        if (node) o.harvested = {b.g.points[1].position};
        const Pose2D pose = at(b.g, node);
        const ContactTest contact(map, radius);
        const ReachableSpace reach(map, contact, pose.position());
        EXPECT_EQ(json(plan_route(b.g, map, pose, o, contact, reach)),
                  json(plan_route(b.g, map, pose, o)))
            << "door " << door << " radius " << radius << " node " << node;
      }
  }
  const ContactTest other(map, 0.1);
  const ReachableSpace reach(map, other, at(b.g, 0).position());
  EXPECT_THROW(
      plan_route(b.g, map, at(b.g, 0), RoutePlanOptions{}, other, reach),
      Error);
}

TEST(RoutePlan, IsDeterministic) {
  const GraphBuilder b = three_corridors();
  std::ostringstream a, c;
  write_route_json(a, plan_route(b.g, free_map(), at(b.g, 0), {}));
  write_route_json(c, plan_route(b.g, free_map(), at(b.g, 0), {}));
  EXPECT_EQ(a.str(), c.str());
}

}  // namespace
}  // namespace ts
