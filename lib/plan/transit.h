#pragma once
// The transit path: how explore leaves a part of the scene that has nothing
// left to scan (a documented departure from the paper, which only routes at
// trisectors and stops). The robot drives straight for the route's target
// (route-plan's target point) along the shortest path its disc can drive,
// instead of following the field. Positions in metres, floor frame; angles
// in radians; times in seconds of the field clock.
//
// The rule, exactly:
//  0. Known space (TransitOptions::unknown_blocks, the default): the map's
//     unknown cells are taken as occupied, except those whose square the
//     start disc overlaps (the robot stands there) or the start zone does
//     (TransitOptions::start_zone, as path_advect.h rule 13), which are
//     taken as free; rules 1-7 then run on that map.
//  1. Drivable cells: the cells of ReachableSpace (route_plan.h) from the
//     start, i.e. known-free cells whose centre disc of robot_radius touches
//     no occupied cell, 8-connected to the robot. When the start cell is
//     not clear itself (the robot stands nearer than its radius to a wall),
//     the known-free cells within (radius - c0) + 2 cells of it (c0 the
//     robot's clearance; a square window) whose centre is no nearer to an
//     occupied cell than the robot is (exact clearance) are drivable too,
//     and the start cell itself, so that the path leaves the wall at once
//     instead of running along it.
//  2. Goal: the drivable cell centre nearest (Euclidean) to the target
//     (ties: the lower row-major cell index).
//  3. Path: the geodesic shortest path from the robot to the goal through
//     the drivable cells (geodesic_voronoi of lib/topo/free_space.h: 8-
//     connected, 5-7 chamfer metric, no corner cutting), as the robot
//     position followed by the cell centres.
//  4. Smoothing (shortcuts): from the first point, the path jumps straight
//     to the farthest following point such that every jump on the way there
//     is allowed too (greedy forward extension); a jump [a, b] is allowed
//     when its clearance from every occupied cell square is >= robot_radius
//     (the exact segment-square test of obstacle_clearance.h, as rule 8 of
//     path advection) and every point of it sampled every resolution / 2
//     lies in a known-free cell (no shortcut through unknown space). A jump
//     to the next point is always taken.
//  5. Arrival: the path ends where it first comes within arrive_distance of
//     the target (on a segment: the first such point), else at the goal;
//     when the start disc touches an occupied cell, only from the first
//     path point on whose disc does not (the robot first gets clear).
//  6. Poses every `step` metres of arc length along the smoothed path (and
//     at its vertices and its end), time t0 + arc / speed, yaw the
//     direction of the segment leaving the pose (the last one: the segment
//     reaching it; a path without length keeps the start yaw), plus one
//     pose exactly at t0 + sub_step (sub_step_end, the part the robot
//     executes, as for advected paths) when the path lasts that long.
//  7. One event, `transit`, at the end (target = the target).

#include <Eigen/Core>
#include <vector>

#include "core/plan_types.h"
#include "core/pose.h"
#include "core/topology.h"
#include "io/floor_map.h"
#include "plan/path_advect.h"

namespace ts {

struct TransitOptions {
  double speed = 0.3;            // m/s, robot speed (§6)
  double robot_radius = 0.28;    // m, never closer to occupied cells
  double arrive_distance = 0.5;  // m, the path ends this near the target
  double step = 0.05;            // m, pose spacing along the path
  // rad/s, the base's turn-rate limit: after rule 6 the poses are re-timed
  // by limit_turn_rate (turn_rate.h) from the start yaw; <= 0: off.
  double angular_speed = 40.0 * 3.14159265358979323846 / 180.0;
  // Rule 0: the robot disc stays in known space (path_advect.h rule 13):
  // the map's unknown cells count as occupied, except those the start
  // disc overlaps. false: unknown cells are only not drivable for the
  // centre (rule 1) and the shortcuts (rule 4).
  bool unknown_blocks = true;
  StartZone start_zone;  // rule 0: unknown cells taken as free
  // Throws ts::Error("--<option>", ...) unless speed > 0, robot_radius >=
  // 0, arrive_distance >= 0, 0 < step <= 1, all finite.
  void validate() const;
};

// The transit path from `start` towards `target` (rules above), starting at
// time `start_time` (s) of sub-step `start_frame` whose duration is
// `sub_step` (s). Throws ts::Error("--pose", ...) when the start is outside
// the map or not in a known-free cell, or the robot disc reaches no
// drivable cell from it.
AdvectedPath plan_transit(const FloorMap& map, const Pose2D& start,
                          const Eigen::Vector2d& target, double start_time,
                          double sub_step, int start_frame,
                          const TransitOptions& options);

// Skeleton routing (§4.2 "Path routing with field topology", Fig. 7, 8):
// the robot drives to `target` ALONG the topological skeleton instead of
// straight. `skeleton` holds the polylines to follow (route_skeleton of
// route_plan.h: the spanning-tree path from the routing root to the target
// edge). The rules are those of plan_transit with two changes:
//  3'. Path: the least-cost path through the drivable cells (8-connected,
//      no corner cutting, as rule 3) where a step of length l between cell
//      centres a and b costs l (1 + weight (d(a) + d(b)) / 2), d the
//      distance (metres, 3-4 chamfer over the map grid) from the cell to
//      the nearest skeleton point (polylines sampled every resolution /
//      2). With weight = 10 per metre, a detour of 1 m that stays on the
//      skeleton is preferred to a cut 0.1 m away from it. Ties: lower cell
//      index first (deterministic).
//  4'. Shortcuts as rule 4, and in addition every sampled point q of a
//      jump [a, b] keeps d(q) <= max(band, d(a), d(b)) + sqrt(2) cells
//      (d is a cell's distance: the slack lets a jump between points of
//      equal d cross cells a fraction farther), so that smoothing never
//      leaves the skeleton's band.
//  7'. The event is `skeleton_route` (target = the target).
// An empty skeleton is an error (nothing to follow: use plan_transit).
struct SkeletonCorridor {
  std::vector<std::vector<Eigen::Vector2d>> polylines;  // metres
  double weight = 10.0;  // 1/m, the cost of distance from the skeleton
  double band = 0.3;     // m, shortcuts stay this near the skeleton
};
// The corridor skeleton routing to `target` follows on `graph` for `route`
// (route_skeleton of route_plan.h) with the given weight (1/m) and band (m);
// empty polylines when the graph has no edges.
SkeletonCorridor skeleton_corridor(const TopologyGraph& graph,
                                   const RoutePlan& route,
                                   const Eigen::Vector2d& target,
                                   double weight, double band);
AdvectedPath plan_skeleton_path(const FloorMap& map, const Pose2D& start,
                                const Eigen::Vector2d& target,
                                const SkeletonCorridor& skeleton,
                                double start_time, double sub_step,
                                int start_frame, const TransitOptions& options);

// Rule 6 on a polyline already subdivided: `points` (metres, the robot's
// position first) with their arc lengths `arc` (m, from 0). Inserts the
// point at the sub-step's end (arc speed * sub_step, when the polyline is
// that long) into both, then stamps a pose per point: yaw of the segment
// leaving it (the last: the segment reaching it; a single point keeps
// start.yaw), time start_time + arc / speed (m/s), the inserted point
// exactly start_time + sub_step (s). Fills poses, sub_step_end, length,
// duration, start_time and start_frame; nothing else (no turn-rate limit).
AdvectedPath stamp_polyline(std::vector<Eigen::Vector2d>* points,
                            std::vector<double>* arc, const Pose2D& start,
                            double start_time, double sub_step,
                            int start_frame, double speed);

}  // namespace ts
