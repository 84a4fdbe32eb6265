// The transit path (plan/transit.h): on an L-shaped corridor the smoothed
// drivable path from one leg to the other is as long as the analytic
// shortest path of the robot disc round the inner corner (tangent, arc,
// tangent), keeps the robot radius from every occupied cell (brute force),
// reaches the target (or stops arrive_distance before it), runs on the
// clock (time = t0 + arc / speed, a pose at the sub-step's end) and ends
// with one transit event; path-advect --transit writes the same path.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/floor_map.h"
#include "io/path_events_json.h"
#include "io/route_json.h"
#include "io/tfield.h"
#include "io/tum_trajectory.h"
#include "plan/advect_scenes.h"
#include "plan/route_plan.h"
#include "plan/transit.h"
#include "support/test_support.h"

namespace ts {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The shortest path of a point that keeps distance r from the quadrant
// obstacle with its corner at c (the l_corridor's inner corner), from s to
// t on the free side: tangent + arc of radius r round c + tangent.
double corner_geodesic(const Eigen::Vector2d& s, const Eigen::Vector2d& t,
                       const Eigen::Vector2d& c, double r) {
  const Eigen::Vector2d a = s - c, b = t - c;
  const double between = std::acos(a.dot(b) / (a.norm() * b.norm()));
  const double wrap =
      2.0 * kPi - between - std::acos(r / a.norm()) - std::acos(r / b.norm());
  return std::sqrt(a.squaredNorm() - r * r) + r * wrap +
         std::sqrt(b.squaredNorm() - r * r);
}

double polyline_length(const std::vector<StampedPose>& p) {
  double l = 0.0;
  for (std::size_t k = 1; k < p.size(); ++k)
    l += (p[k].pose.translation - p[k - 1].pose.translation).norm();
  return l;
}

TEST(Transit, LCorridorFollowsTheGeodesicRoundTheCorner) {
  const FloorMap map = testing::l_corridor();
  const Pose2D start{-3.5, 0.0, 0.0};
  const Eigen::Vector2d target(0.0, 3.5);
  TransitOptions o;
  o.robot_radius = 0.28;
  o.arrive_distance = 0.0;  // all the way
  o.angular_speed = 0.0;    // the nominal clock (turn_rate_test.cpp)
  const AdvectedPath p = plan_transit(map, start, target, 2.0, 0.4, 5, o);
  const double exact = corner_geodesic(start.position(), target,
                                       Eigen::Vector2d(-0.6, 0.6), 0.28);
  EXPECT_NEAR(exact, 6.275, 5e-3);  // the hand computation
  // Vertices at cell centres outside the rounded corner: a little longer.
  EXPECT_GE(p.length, exact - 1e-3);
  EXPECT_LE(p.length, exact + 0.08);
  EXPECT_NEAR(polyline_length(p.poses), p.length, 1e-9);
  // Clearance >= the robot radius everywhere (1 mm brute force sampling).
  EXPECT_GE(testing::brute_clearance(p.poses, map), 0.28 - 1e-9);
  EXPECT_GE(p.clearance, 0.28 - 1e-12);
  // Reaches the target: the drivable cell centre nearest to it.
  const Eigen::Vector2d end = p.poses.back().pose.translation.head<2>();
  EXPECT_LE((end - target).norm(), 0.05 * std::sqrt(0.5) + 1e-9);
  EXPECT_LT(
      (p.poses.front().pose.translation.head<2>() - start.position()).norm(),
      1e-12);
  // The clock: t0 + arc / speed, the sub-step end at t0 + 0.4 s.
  double arc = 0.0;
  for (std::size_t k = 0; k < p.poses.size(); ++k) {
    if (k > 0)
      arc += (p.poses[k].pose.translation - p.poses[k - 1].pose.translation)
                 .norm();
    EXPECT_NEAR(p.poses[k].time, 2.0 + arc / 0.3, 1e-9) << k;
    if (k > 0) {
      EXPECT_LE((p.poses[k].pose.translation - p.poses[k - 1].pose.translation)
                    .norm(),
                0.05 + 1e-9);
    }
  }
  EXPECT_EQ(p.poses[p.sub_step_end].time, 2.4);
  EXPECT_NEAR(
      (p.poses[p.sub_step_end].pose.translation.head<2>() - start.position())
          .norm(),
      0.12, 1e-9);  // straight along the first leg
  EXPECT_NEAR(p.duration, p.length / 0.3, 1e-9);
  EXPECT_EQ(p.start_frame, 5);
  ASSERT_EQ(p.events.events.size(), 1u);
  EXPECT_EQ(p.events.events[0].type, PathEventType::kTransit);
  EXPECT_EQ(p.events.events[0].target, target);
  EXPECT_NEAR(p.events.events[0].time, p.poses.back().time, 1e-12);
  // Smooth: straight runs, no zig-zag of the cell path (a handful of
  // direction changes round the corner only).
  int turns = 0;
  for (std::size_t k = 1; k + 1 < p.poses.size(); ++k) {
    const Eigen::Vector3d a =
        p.poses[k].pose.translation - p.poses[k - 1].pose.translation;
    const Eigen::Vector3d b =
        p.poses[k + 1].pose.translation - p.poses[k].pose.translation;
    if (a.normalized().dot(b.normalized()) < 1.0 - 1e-9) ++turns;
  }
  EXPECT_LE(turns, 8);
}

// Rule 0: the disc keeps clear of unknown cells (a strip along the upper
// wall the camera has not seen yet), except those under the start disc;
// without the rule only the centre avoids them.
TEST(Transit, TheDiscStaysInKnownSpace) {
  FloorMap map = testing::straight_corridor();
  for (int j = 0; j < map.cells.height(); ++j)
    for (int i = 0; i < map.cells.width(); ++i) {
      const Eigen::Vector2d c = map.cells.cell_center(i, j);
      if (c.x() > -1.0 && c.x() < 1.0 && c.y() > 0.2 &&
          map.cells.at(i, j) == kCellFree)
        map.cells.at(i, j) = kCellUnknown;
    }
  const FloorMap strip = map;
  // Under the start disc too (the robot stands on floor it has not seen).
  for (int j = 0; j < map.cells.height(); ++j)
    for (int i = 0; i < map.cells.width(); ++i)
      if ((map.cells.cell_center(i, j) - Eigen::Vector2d(-3.0, 0.25)).norm() <
          0.2)
        map.cells.at(i, j) = kCellUnknown;
  const Pose2D start{-3.0, 0.25, 0.0};
  const Eigen::Vector2d target(3.0, 0.25);
  TransitOptions o;
  o.arrive_distance = 0.0;
  o.angular_speed = 0.0;
  const AdvectedPath p = plan_transit(map, start, target, 0.0, 0.4, 5, o);
  EXPECT_GE(testing::brute_clearance(p.poses, map), 0.28 - 1e-9);
  std::vector<StampedPose> after_start;
  for (const StampedPose& q : p.poses)
    if (q.pose.translation.x() > -2.0) after_start.push_back(q);
  ASSERT_GT(after_start.size(), 10u);
  EXPECT_GE(testing::brute_clearance(after_start, map, kCellUnknown),
            0.28 - 1e-9);
  EXPECT_NEAR(p.poses.back().pose.translation.x(), 3.0, 0.05);
  // The paper's rule: the path cuts past the strip's edge (centre in known
  // cells, disc over the unknown ones); its start must be known.
  o.unknown_blocks = false;
  const AdvectedPath q = plan_transit(strip, start, target, 0.0, 0.4, 5, o);
  std::vector<StampedPose> q_after;
  for (const StampedPose& r : q.poses)
    if (r.pose.translation.x() > -2.0) q_after.push_back(r);
  EXPECT_LT(testing::brute_clearance(q_after, map, kCellUnknown), 0.2);
}

// Rule 1's window: a robot standing nearer than its radius to a wall (0.25
// m) gets clear at once and never gets nearer on the way, though the
// target lies along the wall.
TEST(Transit, LeavesANearWallWithoutRunningAlongIt) {
  const FloorMap map = testing::straight_corridor();
  const Pose2D start{-3.0, 0.35, 0.0};
  TransitOptions o;
  o.arrive_distance = 0.0;
  o.angular_speed = 0.0;
  const AdvectedPath p =
      plan_transit(map, start, Eigen::Vector2d(3.0, 0.35), 0.0, 0.4, 5, o);
  EXPECT_GE(testing::brute_clearance(p.poses, map), 0.25 - 1e-9);
  std::vector<StampedPose> later;
  for (const StampedPose& q : p.poses)
    if ((q.pose.translation.head<2>() - start.position()).norm() > 0.15)
      later.push_back(q);
  ASSERT_GT(later.size(), 10u);
  EXPECT_GE(testing::brute_clearance(later, map), 0.28 - 1e-9);
}

TEST(Transit, StopsArriveDistanceBeforeTheTarget) {
  const FloorMap map = testing::l_corridor();
  TransitOptions o;
  o.arrive_distance = 0.5;
  const Eigen::Vector2d target(0.0, 3.5);
  const AdvectedPath p =
      plan_transit(map, {-3.5, 0.0, 0.0}, target, 0.0, 0.4, 0, o);
  const Eigen::Vector2d end = p.poses.back().pose.translation.head<2>();
  EXPECT_NEAR((end - target).norm(), 0.5, 1e-9);
  for (std::size_t k = 0; k + 1 < p.poses.size(); ++k)
    EXPECT_GT((p.poses[k].pose.translation.head<2>() - target).norm(),
              0.5 - 1e-9);
  // Already there: a path without length.
  const AdvectedPath here =
      plan_transit(map, {0.0, 3.2, 1.0}, target, 0.0, 0.4, 0, o);
  ASSERT_EQ(here.poses.size(), 1u);
  EXPECT_EQ(here.length, 0.0);
  EXPECT_EQ(here.events.events.back().type, PathEventType::kTransit);
}

TEST(Transit, UnreachableTargetEndsAtTheNearestDrivablePoint) {
  const FloorMap map = testing::l_corridor();
  TransitOptions o;
  o.arrive_distance = 0.1;
  // Far outside the corridor, beyond the leg's closed end.
  const Eigen::Vector2d target(0.0, 9.0);
  const AdvectedPath p =
      plan_transit(map, {-3.5, 0.0, 0.0}, target, 0.0, 0.4, 0, o);
  const Eigen::Vector2d end = p.poses.back().pose.translation.head<2>();
  // The drivable centres end 0.28 m below the wall at y = 4.
  EXPECT_NEAR(end.y(), 4.0 - 0.28 - 0.025, 0.026);
  EXPECT_GE(testing::brute_clearance(p.poses, map), 0.28 - 1e-9);
  EXPECT_NE(p.events.events.back().detail.find("nearest"), std::string::npos);
}

// Rule 0's start zone: unknown floor round the run's start is drivable.
// The corridor is unknown within 1.2 m of the start except under the start
// disc: without the zone no cell is drivable (an error), with a 1.2 m
// zone it drives to the target (and its disc stays out of the unknown
// cells outside the zone).
TEST(Transit, TheStartZoneIsDrivable) {
  FloorMap map = testing::straight_corridor();
  const Eigen::Vector2d s0(-3.0, 0.0);
  for (int j = 0; j < map.cells.height(); ++j)
    for (int i = 0; i < map.cells.width(); ++i) {
      const double d = (map.cells.cell_center(i, j) - s0).norm();
      if (map.cells.at(i, j) == kCellFree && d > 0.3 && d < 1.2)
        map.cells.at(i, j) = kCellUnknown;
    }
  const Pose2D start{s0.x(), s0.y(), 0.0};
  const Eigen::Vector2d target(3.0, 0.0);
  TransitOptions o;
  o.arrive_distance = 0.0;
  o.angular_speed = 0.0;
  EXPECT_THROW(plan_transit(map, start, target, 0.0, 0.4, 5, o), Error);
  o.start_zone.center = s0;
  o.start_zone.radius = 1.2;
  const AdvectedPath p = plan_transit(map, start, target, 0.0, 0.4, 5, o);
  EXPECT_NEAR(p.poses.back().pose.translation.x(), 3.0, 0.05);
  EXPECT_GE(testing::brute_clearance(p.poses, map), 0.28 - 1e-9);
}

TEST(Transit, BadStartThrows) {
  const FloorMap map = testing::l_corridor();
  TransitOptions o;
  EXPECT_THROW(plan_transit(map, {3.0, -3.0, 0.0}, {0, 3}, 0, 0.4, 0, o),
               Error);  // unknown space
  o.speed = 0.0;
  EXPECT_THROW(plan_transit(map, {-3.5, 0.0, 0.0}, {0, 3}, 0, 0.4, 0, o),
               Error);
}

TEST(Transit, ToolEqualsTheLibrary) {
  testing::TempDir dir;
  const FloorMap map0 = testing::l_corridor();
  write_floor_map(dir.file("floor.yaml"), map0);
  write_tfield(dir.file("seq.tfield"),
               testing::constant_sequence(testing::key_frame_of(map0)));
  const FloorMap map = read_floor_map(dir.file("floor.yaml"));
  RoutePlan route;
  route.target_edge = 3;
  route.target = Eigen::Vector2d(0.0, 3.5);
  route.reason = "hand-made";
  write_route_json(dir.file("route.json"), route);
  const std::string common = "-q " + testing::quote(dir.file("seq.tfield")) +
                             " --map " +
                             testing::quote(dir.file("floor.yaml")) +
                             " --pose -3.5,0,0 --start-frame 5 --robot fetch" +
                             " -o " + testing::quote(dir.file("path.tum"));
  const testing::CommandResult res = testing::run_tool(
      "path-advect", common + " --transit --route " +
                         testing::quote(dir.file("route.json")) + " --events " +
                         testing::quote(dir.file("ev.json")));
  ASSERT_EQ(res.status, 0) << res.err;
  TransitOptions o;
  o.robot_radius = 0.28;  // fetch's base radius
  const AdvectedPath lib =
      plan_transit(map, {-3.5, 0.0, 0.0}, route.target, 2.0, 0.4, 5, o);
  const std::vector<StampedPose> tum = read_tum(dir.file("path.tum"));
  ASSERT_EQ(tum.size(), lib.poses.size());
  for (std::size_t k = 0; k < tum.size(); ++k) {
    EXPECT_NEAR(tum[k].time, lib.poses[k].time, 1e-9);
    EXPECT_LT((tum[k].pose.translation - lib.poses[k].pose.translation).norm(),
              2e-9);
  }
  const PathEvents ev = read_path_events_json(dir.file("ev.json"));
  ASSERT_EQ(ev.events.size(), 1u);
  EXPECT_EQ(ev.events[0].type, PathEventType::kTransit);
  const nlohmann::json summary = nlohmann::json::parse(res.out);
  EXPECT_EQ(summary["end"].get<std::string>(), "transit");
  EXPECT_EQ(summary["sub_step_end"].get<std::size_t>(), lib.sub_step_end);
  // --target instead of the route's target: the same path.
  const testing::CommandResult with_target = testing::run_tool(
      "path-advect", common + " --transit --target 0,3.5");
  ASSERT_EQ(with_target.status, 0) << with_target.err;
  EXPECT_EQ(read_tum(dir.file("path.tum")).size(), lib.poses.size());
  // --transit without --route or --target is a usage error, so is --target
  // without --transit; a route without a target is an error about the
  // route file.
  EXPECT_EQ(testing::run_tool("path-advect", common + " --target 0,3.5").status,
            2);
  EXPECT_EQ(testing::run_tool("path-advect", common + " --transit").status, 2);
  route.target_edge = -1;
  write_route_json(dir.file("route2.json"), route);
  const testing::CommandResult bad = testing::run_tool(
      "path-advect",
      common + " --transit --route " + testing::quote(dir.file("route2.json")));
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("route2.json"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("no target"), std::string::npos) << bad.err;
}

// Skeleton routing (plan_skeleton_path): in an open 4 m x 4 m room the
// geodesic from corner to corner is the diagonal (~4.2 m), but along an
// L-shaped skeleton the path follows the L (~6 m), keeps within the band
// of it, and ends with a skeleton_route event at the target.
double distance_to_polylines(
    const Eigen::Vector2d& p,
    const std::vector<std::vector<Eigen::Vector2d>>& lines) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& line : lines)
    for (std::size_t k = 1; k < line.size(); ++k) {
      const Eigen::Vector2d a = line[k - 1], d = line[k] - a;
      const double u = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
      best = std::min(best, (a + u * d - p).norm());
    }
  return best;
}

TEST(SkeletonPath, FollowsTheSkeletonNotTheDiagonal) {
  const FloorMap map =
      testing::corridor_map({{0.0, 0.0, 4.0, 4.0}}, {0.0, 0.0}, {4.0, 4.0});
  const Pose2D start{0.6, 0.6, 0.0};
  const Eigen::Vector2d target(3.4, 3.4);
  TransitOptions o;
  o.robot_radius = 0.28;
  o.arrive_distance = 0.0;
  const AdvectedPath straight = plan_transit(map, start, target, 0.0, 0.4, 5, o);
  EXPECT_LT(straight.length, 4.2);  // the diagonal, 2.8 sqrt(2) = 3.96
  SkeletonCorridor sk;
  sk.polylines = {{{0.6, 0.6}, {3.4, 0.6}}, {{3.4, 0.6}, {3.4, 3.4}}};
  const AdvectedPath p =
      plan_skeleton_path(map, start, target, sk, 0.0, 0.4, 5, o);
  // The L is 5.6 m long; shortcuts within the band cut its corner by up
  // to ~0.3 m.
  EXPECT_GT(p.length, 5.1);
  EXPECT_LT(p.length, 5.7);
  double worst = 0.0;
  for (const StampedPose& q : p.poses)
    worst = std::max(worst, distance_to_polylines(
                                q.pose.translation.head<2>(), sk.polylines));
  EXPECT_LE(worst, sk.band + 0.05);
  EXPECT_GE(testing::brute_clearance(p.poses, map), 0.28 - 1e-9);
  ASSERT_FALSE(p.events.events.empty());
  EXPECT_EQ(p.events.events.back().type, PathEventType::kSkeletonRoute);
  EXPECT_LE((p.poses.back().pose.translation.head<2>() - target).norm(), 0.05);
  // The yaw never turns faster than the limit (40 deg/s by default).
  for (std::size_t k = 1; k < p.poses.size(); ++k) {
    const double dt = p.poses[k].time - p.poses[k - 1].time;
    const double dy = std::abs(std::remainder(
        p.poses[k].pose.to_2d().yaw - p.poses[k - 1].pose.to_2d().yaw,
        2.0 * kPi));
    EXPECT_LE(dy, o.angular_speed * dt * (1 + 1e-9) + 1e-12) << k;
  }
  // Without a skeleton there is nothing to follow.
  EXPECT_THROW(plan_skeleton_path(map, start, target, SkeletonCorridor{}, 0.0,
                                  0.4, 5, o),
               Error);
}

// route_skeleton: the tree path from the root to the tree edge nearest the
// target, root first; the whole graph without a tree.
TEST(SkeletonPath, RouteSkeletonWalksTheTreeFromTheRoot) {
  TopologyGraph g;
  auto edge = [&](int id, Eigen::Vector2d a, Eigen::Vector2d b) {
    TopoEdge e;
    e.id = id;
    e.polyline = {a, b};
    g.edges.push_back(e);
  };
  edge(0, {0, 0}, {1, 0});   // node 0 -> node 1
  edge(1, {1, 0}, {1, 1});   // node 1 -> node 2
  edge(2, {0, 0}, {-1, 0});  // node 0 -> node 3
  RoutePlan r;
  r.root = 0;
  RouteTreeEdge t0, t1, t2;
  t0.edge = 0, t0.parent = 0, t0.child = 1;
  t1.edge = 1, t1.parent = 1, t1.child = 2;
  t2.edge = 2, t2.parent = 0, t2.child = 3;
  r.tree = {t0, t2, t1};
  const auto to_e1 = route_skeleton(g, r, {1.1, 0.9});
  ASSERT_EQ(to_e1.size(), 2u);
  EXPECT_EQ(to_e1[0], g.edges[0].polyline);
  EXPECT_EQ(to_e1[1], g.edges[1].polyline);
  const auto to_e2 = route_skeleton(g, r, {-0.9, 0.1});
  ASSERT_EQ(to_e2.size(), 1u);
  EXPECT_EQ(to_e2[0], g.edges[2].polyline);
  r.tree.clear();
  EXPECT_EQ(route_skeleton(g, r, {0, 0}).size(), 3u);
  EXPECT_TRUE(route_skeleton(TopologyGraph{}, r, {0, 0}).empty());
}

}  // namespace
}  // namespace ts
