// Path advection (plan/path_advect.h) through key frames built by
// field-build on generated corridors: a straight corridor (parallel path,
// clearance, orientation, wall retreat), an L (smooth turn, bounded
// curvature), a dead end (wedge stop with slow-down), a T-junction
// (trisector docking; leaving along a routed branch), unknown space ahead,
// blocking, a time-varying sequence (space-time vs linear interpolation),
// bad input, determinism.

#include "plan/path_advect.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include <random>
#include <sstream>

#include "core/error.h"
#include "core/geometry2d.h"
#include "io/path_events_json.h"
#include "plan/advect_scenes.h"
#include "sim/scene_gen.h"
#include "topo/degenerate.h"
#include "topo/room_maps.h"

namespace ts {
namespace {

using testing::constant_sequence;
using testing::key_frame_of;
using testing::yaw_of;

Eigen::Vector2d xy(const StampedPose& p) {
  return p.pose.translation.head<2>();
}

const PathEvent& last_event(const AdvectedPath& p) {
  return p.events.events.back();
}

int count(const AdvectedPath& p, PathEventType t) {
  int n = 0;
  for (const PathEvent& e : p.events.events) n += e.type == t;
  return n;
}

std::string describe(const AdvectedPath& p) {
  std::string s;
  for (const PathEvent& e : p.events.events)
    s += std::string(" ") + to_string(e.type) + "@(" +
         std::to_string(e.position.x()) + "," + std::to_string(e.position.y()) +
         ") " + e.detail + ";";
  return s;
}

// Everything a valid path satisfies: starts at the start at t_m, time
// increases, z = 0, consecutive poses at most one RK4 step apart (plus
// the docking segment), the clearance.
void expect_valid(const AdvectedPath& p, const Pose2D& start,
                  const FloorMap& map, const PathAdvectOptions& o) {
  ASSERT_FALSE(p.poses.empty());
  EXPECT_NEAR(xy(p.poses.front()).x(), start.x, 1e-12);
  EXPECT_NEAR(xy(p.poses.front()).y(), start.y, 1e-12);
  EXPECT_DOUBLE_EQ(p.poses.front().time, p.start_time);
  for (std::size_t k = 1; k < p.poses.size(); ++k) {
    EXPECT_GT(p.poses[k].time, p.poses[k - 1].time) << k;
    EXPECT_EQ(p.poses[k].pose.translation.z(), 0.0);
  }
  EXPECT_GE(testing::brute_clearance(p.poses, map), o.robot_radius);
  EXPECT_GE(p.clearance, o.robot_radius);
  ASSERT_FALSE(p.events.events.empty());
  for (std::size_t k = 1; k < p.events.events.size(); ++k)
    EXPECT_LE(p.events.events[k - 1].time, p.events.events[k].time);
}

TEST(PathAdvect, StraightCorridorIsParallelToTheWalls) {
  const FloorMap map = testing::straight_corridor();
  const TensorField seq = constant_sequence(key_frame_of(map));
  PathAdvectOptions o;
  o.angular_speed = 0.0;  // rules 1-11 on the nominal clock
  for (double y0 : {0.0, 0.2, -0.25}) {
    for (double yaw : {0.3, -0.3, M_PI - 0.4}) {
      const Pose2D start{-1.0, y0, yaw};
      const AdvectedPath p = advect_path(seq, map, start, nullptr, o);
      SCOPED_TRACE("y0 " + std::to_string(y0) + " yaw " + std::to_string(yaw) +
                   describe(p));
      expect_valid(p, start, map, o);
      EXPECT_EQ(last_event(p).type, PathEventType::kEnd);
      // Three sub-steps of 0.4 s at 0.3 m/s: 0.36 m, every pose at the start
      // line's y (the field is exactly (1, 0) along the corridor's middle).
      EXPECT_NEAR(p.length, 3 * 0.4 * 0.3, 1e-6);
      EXPECT_NEAR(p.duration, 1.2, 1e-6);
      const double dir = std::cos(yaw) > 0 ? 1.0 : -1.0;
      for (const StampedPose& q : p.poses) {
        EXPECT_NEAR(xy(q).y(), y0, 2e-3);
        EXPECT_NEAR(std::cos(yaw_of(q)), dir, 1e-4);
      }
      EXPECT_NEAR(xy(p.poses.back()).x(), -1.0 + dir * 0.36, 1e-3);
      EXPECT_LT(p.max_curvature, 0.05);
    }
  }
}

TEST(PathAdvect, WallRetreatMovesAlongTheNormalFirst) {
  const FloorMap map = testing::straight_corridor();
  const TensorField seq = constant_sequence(key_frame_of(map));
  PathAdvectOptions o;
  o.angular_speed = 0.0;  // rules 1-11 on the nominal clock
  o.robot_radius = 0.18;  // a turtlebot: 0.42 m from the wall's cells is free
  const Pose2D start{1.0, 0.6 - 0.2, 0.0};  // 0.2 m from the upper wall
  const AdvectedPath p = advect_path(seq, map, start, nullptr, o);
  SCOPED_TRACE(describe(p));
  expect_valid(p, start, map, o);
  ASSERT_EQ(p.events.events.front().type, PathEventType::kWallRetreat);
  EXPECT_NEAR(p.events.events.front().target.y(), 0.6, 1e-9);
  // The first move: straight down (the wall normal) by 0.3 - 0.2 = 0.1 m.
  EXPECT_NEAR(xy(p.poses[1]).x(), 1.0, 1e-9);
  EXPECT_NEAR(xy(p.poses[1]).y(), 0.3, 1e-9);
  EXPECT_NEAR(yaw_of(p.poses[0]), -M_PI / 2, 1e-9);
  // Then along the corridor, 0.3 m from the wall.
  for (std::size_t k = 1; k < p.poses.size(); ++k)
    EXPECT_NEAR(xy(p.poses[k]).y(), 0.3, 2e-3);
  EXPECT_NEAR(p.length, 0.36, 1e-6);
  EXPECT_GT(xy(p.poses.back()).x(), 1.25);
  // Without room (the middle of a 0.5 m corridor) it does not retreat.
  const FloorMap narrow =
      testing::corridor_map({{-3, -0.25, 3, 0.25}}, {-3.1, -0.35}, {3.1, 0.35});
  const TensorField narrow_seq = constant_sequence(key_frame_of(narrow));
  const AdvectedPath q =
      advect_path(narrow_seq, narrow, {0.0, 0.0, 0.0}, nullptr, o);
  EXPECT_EQ(count(q, PathEventType::kWallRetreat), 0) << describe(q);
}

// The degenerate points of a key frame found on the whole frame (the
// reference for the windowed detection inside advect_path).
std::vector<DegeneratePoint> points_of(const TensorField& key, int winding) {
  std::vector<DegeneratePoint> out;
  for (const DegeneratePoint& p :
       detect_degenerate_points(key.frames.front(), key.grid))
    if (p.winding == winding) out.push_back(p);
  return out;
}

TEST(PathAdvect, LCorridorTurnsSmoothly) {
  const FloorMap map = testing::l_corridor();
  const TensorField seq = constant_sequence(key_frame_of(map));
  // Starts across the middle of the first leg (farther out, the field of
  // field-build hugs the walls: the path is blocked at the inner corner or
  // against the outer wall, see BlockedPathsAreCutBeforeTheRadius).
  double worst = 0.0;
  for (double y0 : {-0.1, 0.0, 0.1}) {
    const Pose2D start{-3.0, y0, 0.0};
    AdvectedPath p[2];
    for (int fine = 0; fine < 2; ++fine) {
      PathAdvectOptions o;
      o.angular_speed = 0.0;  // rules 1-11 on the nominal clock
    o.angular_speed = 0.0;  // rules 1-11 on the nominal clock
  o.angular_speed = 0.0;  // rules 1-11 on the nominal clock
      o.sub_steps = 40;  // 4.8 m: through the corner, into the second leg
      o.step = fine ? 0.0125 : 0.05;
      p[fine] = advect_path(seq, map, start, nullptr, o);
      SCOPED_TRACE("y0 " + std::to_string(y0) + describe(p[fine]));
      expect_valid(p[fine], start, map, o);
      EXPECT_EQ(last_event(p[fine]).type, PathEventType::kEnd);
      // The polyline is the chord of the pathline: at most s = 4.8 m.
      EXPECT_LE(p[fine].length, 40 * 0.4 * 0.3 + 1e-9);
      EXPECT_GT(p[fine].length, 40 * 0.4 * 0.3 - 2e-3);
      // It went round the corner: heading up the second leg, inside it.
      const StampedPose& end = p[fine].poses.back();
      EXPECT_GT(xy(end).y(), 1.5);
      EXPECT_LT(std::abs(xy(end).x()), 0.6 - o.robot_radius);
      EXPECT_NEAR(yaw_of(end), M_PI / 2, 0.05);
    }
    // RK4 converges: a step four times smaller ends within 2 mm.
    EXPECT_LT((xy(p[0].poses.back()) - xy(p[1].poses.back())).norm(), 2e-3);
    // Smoothly: a kink would show a discrete curvature growing like 1 /
    // step (x4); a smooth turn converges. Bounded by a 6 cm radius (the
    // field of field-build turns quickly on the corner's diagonal).
    EXPECT_LT(p[1].max_curvature, 1.5 * p[0].max_curvature + 0.5);
    EXPECT_LT(p[1].max_curvature, 16.0);
    std::printf(
        "L corridor y0 %+.1f: max curvature %.2f 1/m (step 0.05), "
        "%.2f 1/m (step 0.0125)\n",
        y0, p[0].max_curvature, p[1].max_curvature);
    worst = std::max(worst, p[1].max_curvature);
  }
  RecordProperty("max_curvature", std::to_string(worst));
}

TEST(PathAdvect, DeadEndStopsAtItsWedge) {
  const FloorMap map = testing::dead_end_corridor();
  const TensorField key = key_frame_of(map);
  const TensorField seq = constant_sequence(key);
  const std::vector<DegeneratePoint> wedges = points_of(key, 1);
  // The wedge of the closed end, inside the corridor before x = 0.
  const DegeneratePoint* end_wedge = nullptr;
  for (const DegeneratePoint& w : wedges)
    if (w.position.x() > -1.0) end_wedge = &w;
  ASSERT_NE(end_wedge, nullptr);
  PathAdvectOptions o;
  o.angular_speed = 0.0;  // rules 1-11 on the nominal clock
  o.sub_steps = 30;  // long enough to get there from 2 m away
  for (double y0 : {0.0, 0.15, -0.3}) {
    const Pose2D start{-2.0, y0, 0.0};
    const AdvectedPath p = advect_path(seq, map, start, nullptr, o);
    SCOPED_TRACE("y0 " + std::to_string(y0) + describe(p));
    expect_valid(p, start, map, o);
    ASSERT_EQ(last_event(p).type, PathEventType::kWedgeStop);
    const PathEvent& e = last_event(p);
    // At (the closest point to) the wedge of the full-frame detection,
    // before the end of the corridor.
    EXPECT_NEAR((e.target - end_wedge->position).norm(), 0.0, 1e-9);
    EXPECT_LT((e.position - end_wedge->position).norm(), o.wedge_distance);
    EXPECT_LT(e.position.x(), -o.robot_radius);
    EXPECT_NEAR((xy(p.poses.back()) - e.position).norm(), 0.0, 1e-12);
    EXPECT_LT(p.length, 2.0);
    // Slow-down: full speed until slow_down_distance before the stop, then
    // v = speed sqrt(d / D): the last D metres take 2 D / speed.
    double sigma = 0.0, t_zone = -1.0;
    for (std::size_t k = 1; k < p.poses.size(); ++k) {
      const double l = (xy(p.poses[k]) - xy(p.poses[k - 1])).norm();
      const double dt = p.poses[k].time - p.poses[k - 1].time;
      if (sigma + l <= p.length - o.slow_down_distance)
        EXPECT_NEAR(dt, l / o.speed, 1e-9) << k;
      else
        EXPECT_GT(dt, l / o.speed - 1e-12) << k;
      if (sigma <= p.length - o.slow_down_distance &&
          sigma + l > p.length - o.slow_down_distance) {
        const double u = (p.length - o.slow_down_distance - sigma) / l;
        t_zone = p.poses[k - 1].time + u * l / o.speed;
      }
      sigma += l;
    }
    ASSERT_GE(t_zone, 0.0);
    EXPECT_NEAR(p.poses.back().time - t_zone,
                2.0 * o.slow_down_distance / o.speed, 1e-9);
  }
  // A robot standing at the wedge is not stopped again: it turns away.
  const Pose2D at{end_wedge->position.x(), end_wedge->position.y(), M_PI};
  const AdvectedPath again = advect_path(seq, map, at, nullptr, o);
  EXPECT_NE(last_event(again).type, PathEventType::kWedgeStop)
      << describe(again);
}

TEST(PathAdvect, TJunctionDocksAtItsTrisector) {
  const FloorMap map = testing::t_junction();
  const TensorField key = key_frame_of(map);
  const TensorField seq = constant_sequence(key);
  const std::vector<DegeneratePoint> trisectors = points_of(key, -1);
  ASSERT_EQ(trisectors.size(), 1u);
  const Eigen::Vector2d tri = trisectors.front().position;
  PathAdvectOptions o;
  o.angular_speed = 0.0;  // rules 1-11 on the nominal clock
  o.sub_steps = 30;
  int docked = 0;
  for (double y0 : {-0.1, -0.2, -0.3}) {
    const Pose2D start{-3.0, y0, 0.0};
    const AdvectedPath p = advect_path(seq, map, start, nullptr, o);
    SCOPED_TRACE("y0 " + std::to_string(y0) + describe(p));
    expect_valid(p, start, map, o);
    // The closest approach of the same path without docking decides.
    PathAdvectOptions no_dock = o;
    no_dock.dock_distance = 0.0;
    const AdvectedPath free_run =
        advect_path(seq, map, start, nullptr, no_dock);
    double closest = 1e9;
    std::size_t at = 0;
    for (std::size_t k = 0; k < free_run.poses.size(); ++k)
      if ((xy(free_run.poses[k]) - tri).norm() < closest) {
        closest = (xy(free_run.poses[k]) - tri).norm();
        at = k;
      }
    const bool passes =
        closest < o.dock_distance && at > 0 && at + 1 < free_run.poses.size();
    if (!passes) continue;
    ++docked;
    ASSERT_EQ(last_event(p).type, PathEventType::kTrisectorDock);
    EXPECT_NEAR((last_event(p).target - tri).norm(), 0.0, 1e-9);
    EXPECT_NEAR((xy(p.poses.back()) - tri).norm(), 0.0, 1e-9);
    // Up to the point of closest approach it is the undocked path.
    EXPECT_LE(p.length, free_run.length);
  }
  EXPECT_GE(docked, 2);
  // A path that passes farther than the docking distance does not dock.
  PathAdvectOptions small = o;
  small.dock_distance = 0.05;
  const AdvectedPath far =
      advect_path(seq, map, {-3.0, -0.2, 0.0}, nullptr, small);
  EXPECT_NE(last_event(far).type, PathEventType::kTrisectorDock)
      << describe(far);
}

TEST(PathAdvect, RouteLeavesTheTrisectorAlongItsBranch) {
  const FloorMap map = testing::t_junction();
  const TensorField key = key_frame_of(map);
  const TensorField seq = constant_sequence(key);
  const std::vector<DegeneratePoint> trisectors = points_of(key, -1);
  ASSERT_EQ(trisectors.size(), 1u);
  const Eigen::Vector2d tri = trisectors.front().position;
  PathAdvectOptions o;
  o.angular_speed = 0.0;  // rules 1-11 on the nominal clock
  o.sub_steps = 10;  // 1.2 m
  struct Case {
    double angle;
    Eigen::Vector2d direction;
  };
  for (const Case& c :
       {Case{M_PI / 2, {0, 1}}, Case{M_PI, {-1, 0}}, Case{0.0, {1, 0}}}) {
    RoutePlan route;
    route.trisector = 0;
    route.branch = 0;
    route.branch_edge = 3;
    route.branch_angle = c.angle;
    // The robot's heading points elsewhere: the route decides.
    const Pose2D start{tri.x(), tri.y(), c.angle + 2.0};
    const AdvectedPath p = advect_path(seq, map, start, &route, o);
    SCOPED_TRACE("angle " + std::to_string(c.angle) + describe(p));
    expect_valid(p, start, map, o);
    ASSERT_EQ(p.events.events.front().type, PathEventType::kRouteBranch);
    EXPECT_EQ(p.events.events.front().point, 0);
    // The first 0.15 m straight along the branch.
    EXPECT_NEAR((xy(p.poses[1]) - tri).normalized().dot(c.direction), 1.0,
                1e-9);
    const Eigen::Vector2d moved = xy(p.poses.back()) - tri;
    EXPECT_GT(moved.dot(c.direction), 0.6);
    EXPECT_EQ(count(p, PathEventType::kTrisectorDock), 0);
  }
  RoutePlan stop;
  stop.terminate = true;
  EXPECT_THROW(advect_path(seq, map, {tri.x(), tri.y(), 0}, &stop, o), Error);
  RoutePlan none;
  EXPECT_THROW(advect_path(seq, map, {tri.x(), tri.y(), 0}, &none, o), Error);
}

TEST(PathAdvect, BlockedPathsAreCutBeforeTheRadius) {
  // In the T-junction, a path along the upper half of the bar follows the
  // field round the corner of the stem and would graze the wall there.
  const FloorMap map = testing::t_junction();
  const TensorField seq = constant_sequence(key_frame_of(map));
  PathAdvectOptions o;
  o.angular_speed = 0.0;  // rules 1-11 on the nominal clock
  o.sub_steps = 30;
  const Pose2D start{-3.0, 0.2, 0.0};
  const AdvectedPath p = advect_path(seq, map, start, nullptr, o);
  SCOPED_TRACE(describe(p));
  expect_valid(p, start, map, o);
  ASSERT_EQ(last_event(p).type, PathEventType::kBlocked);
  // Cut within the bisection tolerance of the radius.
  EXPECT_NEAR(testing::brute_clearance(p.poses, map), o.robot_radius, 2e-4);
  EXPECT_EQ(map.cells.at(map.cells.world_to_cell(last_event(p).target).x(),
                         map.cells.world_to_cell(last_event(p).target).y()),
            kCellOccupied);
  // A smaller robot gets farther along the same pathline.
  PathAdvectOptions thin = o;
  thin.robot_radius = 0.1;
  const AdvectedPath q = advect_path(seq, map, start, nullptr, thin);
  EXPECT_GT(q.length, p.length + 0.05) << describe(q);
}

// The straight corridor with the cells whose centre satisfies `unknown`
// (and that are free) set to unknown: what the robot has not seen yet.
template <typename Pred>
FloorMap corridor_with_unknown(Pred unknown) {
  FloorMap map = testing::straight_corridor();
  for (int j = 0; j < map.cells.height(); ++j)
    for (int i = 0; i < map.cells.width(); ++i)
      if (map.cells.at(i, j) == kCellFree && unknown(map.cells.cell_center(i, j)))
        map.cells.at(i, j) = kCellUnknown;
  return map;
}

// Rule 13's start zone: the floor round the start pose that a base-fixed
// camera never sees. Everything beyond the start disc is unknown: without
// the zone the path is cut at once, with a 1 m zone round the run's start
// (0, 0) it runs its full length, also from a later pose inside the zone,
// and is cut where the disc would leave the zone.
TEST(PathAdvect, TheStartZoneIsDrivable) {
  const FloorMap map = corridor_with_unknown(
      [](const Eigen::Vector2d& c) { return c.norm() > 0.3; });
  // The field of the whole corridor (the known part alone has no wall).
  const TensorField seq =
      constant_sequence(key_frame_of(testing::straight_corridor()));
  PathAdvectOptions o;
  o.angular_speed = 0.0;
  const AdvectedPath none = advect_path(seq, map, {0.0, 0.0, 0.0}, nullptr, o);
  EXPECT_EQ(last_event(none).type, PathEventType::kBlocked) << describe(none);
  EXPECT_LT(none.length, 0.1);
  o.start_zone.center = {0.0, 0.0};
  o.start_zone.radius = 1.0;
  const AdvectedPath zone = advect_path(seq, map, {0.0, 0.0, 0.0}, nullptr, o);
  EXPECT_EQ(last_event(zone).type, PathEventType::kEnd) << describe(zone);
  EXPECT_NEAR(zone.length, 3 * 0.4 * 0.3, 1e-6);
  const AdvectedPath later =
      advect_path(seq, map, {0.3, 0.0, 0.0}, nullptr, o);
  EXPECT_EQ(last_event(later).type, PathEventType::kEnd) << describe(later);
  // From x = 0.5 the disc would pass the zone's edge: unknown cells whose
  // square lies 1 m or more from (0, 0) begin at the cell edge at or above
  // x = 1, so the centre stops 0.28 m before it.
  const GridGeometry& g = map.cells.geometry();
  const double edge =
      g.origin.x() +
      std::ceil((1.0 - g.origin.x()) / g.resolution - 1e-9) * g.resolution;
  const AdvectedPath out = advect_path(seq, map, {0.5, 0.0, 0.0}, nullptr, o);
  ASSERT_EQ(last_event(out).type, PathEventType::kBlocked) << describe(out);
  EXPECT_TRUE(out.unknown_stop);
  EXPECT_NEAR(xy(out.poses.back()).x(), edge - o.robot_radius, 2e-4);
  o.start_zone.radius = -1.0;
  EXPECT_THROW(o.validate(), Error);
}

TEST(PathAdvect, UnknownSpaceAheadIsFlagged) {
  // The corridor was scanned up to x = 1 only.
  const FloorMap map =
      corridor_with_unknown([](const Eigen::Vector2d& c) { return c.x() > 1.0; });
  const TensorField seq = constant_sequence(key_frame_of(map));
  PathAdvectOptions o;
  o.angular_speed = 0.0;  // rules 1-11 on the nominal clock
  const AdvectedPath p = advect_path(seq, map, {0.0, 0.0, 0.0}, nullptr, o);
  SCOPED_TRACE(describe(p));
  ASSERT_EQ(count(p, PathEventType::kEntersUnknown), 1);
  for (const PathEvent& e : p.events.events) {
    if (e.type != PathEventType::kEntersUnknown) continue;
    // The first pathline point beyond x = 1 (RK4 nodes every 5 cm), and the
    // path pose nearest to it: the path's end.
    EXPECT_GT(e.target.x(), 1.0);
    EXPECT_LE(e.target.x(), 1.05 + 1e-9);
    EXPECT_NEAR(e.target.y(), 0.0, 1e-3);
    EXPECT_NEAR((e.position - xy(p.poses.back())).norm(), 0.0, 1e-12);
  }
  // 2.5 m before the unknown space: beyond the look-ahead.
  const AdvectedPath q = advect_path(seq, map, {-1.5, 0.0, 0.0}, nullptr, o);
  EXPECT_EQ(count(q, PathEventType::kEntersUnknown), 0) << describe(q);
  o.look_ahead_unknown = 3.0;
  const AdvectedPath r = advect_path(seq, map, {-1.5, 0.0, 0.0}, nullptr, o);
  EXPECT_EQ(count(r, PathEventType::kEntersUnknown), 1) << describe(r);
}

// Rule 13: the disc stays in known space. The corridor is known up to x =
// 1 only: a path that would carry the disc over the unknown cells is cut
// where the disc would touch them, and ends with a blocked event whose
// target is unknown; without the rule (the paper's) it runs on.
TEST(PathAdvect, TheDiscStaysInKnownSpace) {
  const FloorMap map =
      corridor_with_unknown([](const Eigen::Vector2d& c) { return c.x() > 1.0; });
  const GridGeometry& g = map.cells.geometry();
  const TensorField seq = constant_sequence(key_frame_of(map));
  PathAdvectOptions o;
  o.angular_speed = 0.0;
  const Pose2D start{0.5, 0.0, 0.0};
  const AdvectedPath p = advect_path(seq, map, start, nullptr, o);
  SCOPED_TRACE(describe(p));
  expect_valid(p, start, map, o);
  ASSERT_EQ(last_event(p).type, PathEventType::kBlocked);
  EXPECT_TRUE(p.unknown_stop);
  // The first unknown cell square begins at the cell edge above x = 1;
  // the disc stops within the bisection tolerance of touching it.
  const double edge = g.origin.x() +
                      std::ceil((1.0 - g.origin.x()) / g.resolution - 0.5) *
                          g.resolution;
  EXPECT_NEAR(xy(p.poses.back()).x(), edge - o.robot_radius, 2e-4);
  EXPECT_EQ(map.cells.at(map.cells.world_to_cell(last_event(p).target +
                                                 Eigen::Vector2d(1e-6, 0))
                             .x(),
                         0),
            kCellUnknown);
  EXPECT_EQ(count(p, PathEventType::kEntersUnknown), 1);
  // The paper's rule: the disc may reach into unknown space.
  PathAdvectOptions paper = o;
  paper.unknown_blocks = false;
  const AdvectedPath q = advect_path(seq, map, start, nullptr, paper);
  EXPECT_EQ(last_event(q).type, PathEventType::kEnd) << describe(q);
  EXPECT_FALSE(q.unknown_stop);
  EXPECT_NEAR(q.length, 3 * 0.4 * 0.3, 1e-6);

  // Unknown beside the path (y > 0.35 from x = 0.7 on): the centre never
  // enters it, the disc of a robot at y = 0.1 would; the camera is sent
  // there (an enters_unknown event at an unknown point).
  const FloorMap side = corridor_with_unknown(
      [](const Eigen::Vector2d& c) { return c.x() > 0.7 && c.y() > 0.35; });
  const TensorField side_seq = constant_sequence(key_frame_of(side));
  const Pose2D low{0.3, 0.1, 0.0};
  const AdvectedPath r = advect_path(side_seq, side, low, nullptr, o);
  SCOPED_TRACE(describe(r));
  ASSERT_EQ(last_event(r).type, PathEventType::kBlocked);
  EXPECT_TRUE(r.unknown_stop);
  EXPECT_LT(xy(r.poses.back()).x(), 0.7);
  ASSERT_EQ(count(r, PathEventType::kEntersUnknown), 1);
  for (const PathEvent& e : r.events.events)
    if (e.type == PathEventType::kEntersUnknown) {
      EXPECT_GE(e.target.y(), 0.35 - 0.025 - 1e-9);
      EXPECT_GE(e.target.x(), 0.7 - 0.025 - 1e-9);
    }
  // A robot on the middle line keeps its disc clear of it: no cut.
  const AdvectedPath mid = advect_path(side_seq, side, {0.3, -0.05, 0.0},
                                       nullptr, o);
  EXPECT_EQ(last_event(mid).type, PathEventType::kEnd) << describe(mid);

  // The cells under the robot's own disc do not count (it stands there).
  const FloorMap under = corridor_with_unknown(
      [](const Eigen::Vector2d& c) { return c.norm() < 0.2; });
  const TensorField under_seq = constant_sequence(key_frame_of(under));
  const AdvectedPath u =
      advect_path(under_seq, under, {0.0, 0.0, 0.0}, nullptr, o);
  EXPECT_EQ(last_event(u).type, PathEventType::kEnd) << describe(u);
  EXPECT_NEAR(u.length, 3 * 0.4 * 0.3, 1e-6);
}

// The robot's executed path over one time step, as explore runs it: for
// sub-steps s = m..K-1, advect from the current pose starting at frame s
// and execute the poses of the first sub-step (up to t_s + dt).
std::vector<StampedPose> receding_path(const TensorField& seq,
                                       const FloorMap& map, Pose2D pose,
                                       const PathAdvectOptions& o, int m) {
  PathAdvector advector(seq, map, o);
  const int K = static_cast<int>(seq.frame_count()) - 1;
  std::vector<StampedPose> out;
  for (int s = m; s < K; ++s) {
    const AdvectedPath p = advector.advect(pose, nullptr, s);
    // The executed part ends exactly at the next frame's time.
    EXPECT_DOUBLE_EQ(p.poses[p.sub_step_end].time, seq.times[s + 1]);
    for (std::size_t k = out.empty() ? 0 : 1; k <= p.sub_step_end; ++k)
      out.push_back(p.poses[k]);
    const StampedPose& last = out.back();
    pose = {last.pose.translation.x(), last.pose.translation.y(), yaw_of(last)};
  }
  return out;
}

TEST(PathAdvect, TimeVaryingSequenceGivesASmoothPath) {
  // Two scenes whose key frames differ: (a) the L corridor, of which the
  // previous scan saw the first leg up to x = -0.3 only (the corner
  // unknown): over the sub-steps the field turns from straight on to round
  // the corner; (b) a 5 x 4 m room whose right half (x > 0) was unknown.
  struct Scene {
    const char* name;
    FloorMap now;
    double unknown_beyond;
    Pose2D start;
    double min_end_y;  // (a): it turned into the new leg
  };
  testing::RoomSpec spec;
  spec.width = 5.0;
  spec.height = 4.0;
  const Scene scenes[] = {
      {"L corridor", testing::l_corridor(), -0.3, {-2.0, 0.0, 0.0}, 0.5},
      {"room", testing::room_map(spec), 0.0, {-2.0, 0.8, 0.0}, -10.0}};
  for (const Scene& sc : scenes) {
    FloorMap before = sc.now;
    for (int j = 0; j < before.cells.height(); ++j)
      for (int i = 0; i < before.cells.width(); ++i)
        if (before.cells.cell_center(i, j).x() > sc.unknown_beyond)
          before.cells.at(i, j) = kCellUnknown;
    const TensorField prev = key_frame_of(before), key = key_frame_of(sc.now);
    PathAdvectOptions o;
    o.angular_speed = 0.0;  // rules 1-11 on the nominal clock
  o.angular_speed = 0.0;  // rules 1-11 on the nominal clock
    o.step = 0.02;
    o.sub_steps = 10;  // the whole sequence, frames 0..10
    double acc[2];
    for (int method = 0; method < 2; ++method) {
      InterpOptions io;
      io.method =
          method == 0 ? InterpMethod::kSpaceTime : InterpMethod::kLinear;
      io.time_step = 8.0;  // 2.4 m over the sequence
      const TensorField seq = interpolate_key_frames(prev, key, io);
      const AdvectedPath p =
          PathAdvector(seq, sc.now, o).advect(sc.start, nullptr, 0);
      SCOPED_TRACE(std::string(sc.name) + describe(p));
      expect_valid(p, sc.start, sc.now, o);
      EXPECT_EQ(last_event(p).type, PathEventType::kEnd);
      // Continuous: poses at most one step apart, the heading turning by
      // less than 0.3 rad per 2 cm (curvature < 15 1/m, as in the L test).
      for (std::size_t k = 1; k < p.poses.size(); ++k) {
        EXPECT_LE((xy(p.poses[k]) - xy(p.poses[k - 1])).norm(), o.step + 1e-9);
        EXPECT_LT(std::abs(testing::wrap_pi(yaw_of(p.poses[k]) -
                                            yaw_of(p.poses[k - 1]))),
                  0.3);
      }
      EXPECT_GT(xy(p.poses.back()).y(), sc.min_end_y);
      acc[method] = testing::mean_angular_acceleration(p.poses);
      // The paths of consecutive sub-steps connect (§4.2, Fig. 4):
      // executing one sub-step of each re-advected path retraces the long
      // path.
      const std::vector<StampedPose> r =
          receding_path(seq, sc.now, sc.start, o, 0);
      ASSERT_GE(r.size(), 2u);
      double gap = 0.0;
      for (const StampedPose& q : r) {
        double d = 1e9;
        for (std::size_t k = 0; k + 1 < p.poses.size(); ++k)
          d = std::min(d, point_segment_distance(xy(q), xy(p.poses[k]),
                                                 xy(p.poses[k + 1])));
        gap = std::max(gap, d);
      }
      // Restarts fall between RK4 nodes: equal to the integration error.
      EXPECT_LT(gap, 1e-3);
    }
    std::printf(
        "time-varying %s: mean |angular acceleration| space-time (DCT) %.4f, "
        "linear %.4f rad/s^2\n",
        sc.name, acc[0], acc[1]);
    RecordProperty(std::string(sc.name) + " space_time",
                   std::to_string(acc[0]));
    RecordProperty(std::string(sc.name) + " linear", std::to_string(acc[1]));
    // Both sequences give paths without kinks (a kink of 0.1 rad at 0.3
    // m/s and 2 cm steps alone would add about 0.1 / 0.067^2 / n).
    EXPECT_LT(acc[0], 2.0);
    EXPECT_LT(acc[1], 2.0);
  }
}

TEST(PathAdvect, SafeFromRandomStartsInGeneratedScenes) {
  for (ScenePreset preset : {ScenePreset::kSmall, ScenePreset::kMedium}) {
    SceneOptions so;
    so.seed = 7;
    const Scene scene = generate_scene(preset, so);
    const FloorMap& map = scene.floor_map;
    const TensorField seq = constant_sequence(key_frame_of(map));
    PathAdvectOptions o;
    o.angular_speed = 0.0;  // rules 1-11 on the nominal clock
  o.angular_speed = 0.0;  // rules 1-11 on the nominal clock
    o.sub_steps = 10;  // 1.2 m paths: more chances to go wrong
    const PathAdvector advector(seq, map, o);
    // Free cells whose centre clears every occupied cell square by the
    // robot radius (brute force over the occupied cells).
    const GridGeometry& g = map.cells.geometry();
    std::vector<Eigen::Vector2d> occupied, starts;
    for (int j = 0; j < g.height; ++j)
      for (int i = 0; i < g.width; ++i)
        if (map.cells.at(i, j) == kCellOccupied)
          occupied.push_back(g.cell_center(i, j));
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> ci(0, g.width - 1), cj(0, g.height - 1);
    std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
    int paths = 0, blocked = 0, too_near = 0;
    double worst = 1e9;
    while (paths < 200) {
      const int i = ci(rng), j = cj(rng);
      if (map.cells.at(i, j) != kCellFree) continue;
      const Eigen::Vector2d c = g.cell_center(i, j);
      double clear = 1e9;
      for (const Eigen::Vector2d& q : occupied)
        clear =
            std::min(clear, ((c - q).cwiseAbs().array() - 0.5 * g.resolution)
                                .max(0.0)
                                .matrix()
                                .norm());
      const Pose2D start{c.x(), c.y(), yaw(rng)};
      if (clear < o.robot_radius) {
        // Too near: refused, never a path.
        if (too_near++ < 5) {
          EXPECT_THROW(advector.advect(start, nullptr), Error);
        }
        continue;
      }
      const AdvectedPath p = advector.advect(start, nullptr);
      ++paths;
      blocked += last_event(p).type == PathEventType::kBlocked;
      const double b = testing::brute_clearance(p.poses, map);
      worst = std::min(worst, b);
      ASSERT_GE(b, o.robot_radius)
          << preset_name(preset) << " start " << c.transpose() << describe(p);
    }
    std::printf("%s: 200 paths, %d blocked, smallest clearance %.4f m\n",
                preset_name(preset), blocked, worst);
  }
}

TEST(PathAdvect, BadInputIsAClearError) {
  const FloorMap map = testing::straight_corridor();
  const TensorField key = key_frame_of(map);
  const TensorField seq = constant_sequence(key);
  PathAdvectOptions o;
  o.angular_speed = 0.0;  // rules 1-11 on the nominal clock
  auto message = [&](const TensorField& s, const Pose2D& start,
                     const PathAdvectOptions& opt) {
    try {
      advect_path(s, map, start, nullptr, opt);
    } catch (const Error& e) {
      return e.message();
    }
    return std::string("no error");
  };
  EXPECT_NE(message(seq, {0.0, 0.65, 0.0}, o).find("occupied cell"),
            std::string::npos);  // inside the wall
  EXPECT_NE(message(seq, {0.0, 0.45, 0.0}, o).find("nearer than the robot"),
            std::string::npos);  // 0.15 m from it
  EXPECT_NE(message(seq, {20.0, 0.0, 0.0}, o).find("outside the floor map"),
            std::string::npos);
  EXPECT_NE(message(seq, {0.0, NAN, 0.0}, o).find("finite"), std::string::npos);
  EXPECT_NE(message(key, {0.0, 0.0, 0.0}, o).find("has 1 frame"),
            std::string::npos);  // a key frame, not a sequence
  TensorField flat = seq;
  for (double& t : flat.times) t = 2.0;
  EXPECT_NE(message(flat, {0.0, 0.0, 0.0}, o).find("do not increase"),
            std::string::npos);
  PathAdvectOptions late = o;
  late.start_frame = 11;
  EXPECT_NE(message(seq, {0.0, 0.0, 0.0}, late).find("out of range"),
            std::string::npos);
  PathAdvectOptions bad = o;
  bad.speed = 0.0;
  EXPECT_THROW(bad.validate(), Error);
  bad = o;
  bad.step = -1;
  EXPECT_THROW(bad.validate(), Error);
  bad = o;
  bad.sub_steps = 0;
  EXPECT_THROW(bad.validate(), Error);
  bad = o;
  bad.dock_distance = NAN;
  EXPECT_THROW(bad.validate(), Error);
}

TEST(PathAdvect, DeterministicAndTheSameThroughTheAdvector) {
  const FloorMap map = testing::t_junction();
  const TensorField seq = constant_sequence(key_frame_of(map));
  PathAdvectOptions o;
  o.angular_speed = 0.0;  // rules 1-11 on the nominal clock
  o.sub_steps = 20;
  const PathAdvector advector(seq, map, o);
  for (double y0 : {-0.3, 0.0, 0.25}) {
    const Pose2D start{-2.0, y0, 0.1};
    const AdvectedPath a = advect_path(seq, map, start, nullptr, o);
    const AdvectedPath b = advector.advect(start, nullptr);
    std::ostringstream ea, eb;
    write_path_events_json(ea, a.events);
    write_path_events_json(eb, b.events);
    EXPECT_EQ(ea.str(), eb.str());
    ASSERT_EQ(a.poses.size(), b.poses.size());
    for (std::size_t k = 0; k < a.poses.size(); ++k) {
      EXPECT_EQ(a.poses[k].time, b.poses[k].time);
      EXPECT_EQ(a.poses[k].pose.translation, b.poses[k].pose.translation);
    }
  }
  // The start frame: m = K / 2 by default, t_m its time.
  const AdvectedPath p = advector.advect({-2.0, 0.0, 0.0}, nullptr);
  EXPECT_EQ(p.start_frame, 5);
  EXPECT_DOUBLE_EQ(p.start_time, 2.0);
  const AdvectedPath q = advector.advect({-2.0, 0.0, 0.0}, nullptr, 8);
  EXPECT_EQ(q.start_frame, 8);
  EXPECT_DOUBLE_EQ(q.poses.front().time, 8 * 0.4);
}

// Rule 12: with the turn-rate limit, a robot facing 90 degrees off the
// corridor first turns on the spot for (pi/2) / omega, then drives the
// same pathline as without the limit (the geometry is the planner's, only
// the clock changes); the executed sub-step (0.4 s) is all turning.
TEST(PathAdvect, TurnRateLimitTurnsOnTheSpotFirst) {
  const FloorMap map = testing::straight_corridor();
  const TensorField seq = constant_sequence(key_frame_of(map));
  PathAdvectOptions free_turn;
  free_turn.angular_speed = 0.0;
  PathAdvectOptions limited;  // 40 deg/s, the default
  const Pose2D start{-1.0, 0.0, M_PI / 2};
  const double reference = 0.0;  // the field oriented along +x
  const AdvectedPath a =
      PathAdvector(seq, map, free_turn).advect(start, nullptr, -1, reference);
  const AdvectedPath b =
      PathAdvector(seq, map, limited).advect(start, nullptr, -1, reference);
  const double turn = (M_PI / 2) / limited.angular_speed;
  EXPECT_NEAR(turn, 2.25, 1e-12);
  EXPECT_NEAR(a.length, 0.36, 1e-6);
  EXPECT_NEAR(b.duration, a.duration + turn, 1e-6);
  EXPECT_NEAR(xy(b.poses.back()).x(), xy(a.poses.back()).x(), 1e-12);
  EXPECT_LT((xy(b.poses[b.sub_step_end]) - start.position()).norm(), 1e-12);
  EXPECT_NEAR(yaw_of(b.poses[b.sub_step_end]),
              M_PI / 2 - 0.4 * limited.angular_speed, 1e-9);
  EXPECT_NEAR(yaw_of(b.poses.front()), M_PI / 2, 1e-12);
}

}  // namespace
}  // namespace ts
