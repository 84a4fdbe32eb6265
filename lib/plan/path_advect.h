#pragma once
// Local planning: the robot path advected through the time-varying tensor
// field (§4.2 "Path generation by particle advection", "Path splitting at
// degenerate points", §6 "Handling of collisions", "Extraction and utility
// of field topology"; the path-advect tool).
//
// Inputs: the sub-step sequence seq (frames 0..K of one time step, frame
// times in seconds), the floor map, the robot's pose, the sub-step m to
// start at, optionally the route plan. Output: the path (stamped base poses,
// z = 0, yaw from the tangent, timestamps from the robot speed) and its
// events. Positions in metres, floor frame; angles in radians.
//
// The rules, exactly:
//  1. Clock. Sub-step duration dt = (t_K - t_0) / K (the mean frame
//     spacing). The pathline is integrated in its nominal arc length s from
//     the start; its field time is t(s) = t_m + s / speed (so s = speed (t -
//     t_m)), sampled by FieldSampler: bilinear in space, linear in time
//     between the frames of seq, the last frame held after t_K. The path
//     covers sub_steps sub-steps: s <= S = sub_steps * dt * speed (the robot
//     executes the first sub-step; §4.2, Fig. 4), unless an event ends it
//     sooner.
//  2. Orientation. V(p; t) = the unit major eigenvector of T(p, t), with
//     its sign chosen so that it makes an angle < 90° with a reference
//     direction (dot product >= 0; at exactly 90° the representative of
//     FieldSampler::major_direction is kept). The first RK4 stage of the
//     first step is referred to the robot's heading (yaw), or to the route's
//     branch direction when a route is given; every later stage to the stage
//     before it (k2 to k1, k3 to k2, k4 to k3) and the first stage of each
//     step to the last stage (k4) of the step before. Where T = 0 exactly
//     (no direction) a stage takes its reference direction. Step: RK4 with
//     `step` metres of s (the last step shortened to end at S).
//  3. Wall retreat (§6). When the start's clearance c0 (distance to the
//     nearest occupied cell square) is < wall_clearance - retreat_deadband
//     (a retreat of millimetres would cost an in-place turn to the normal
//     and back, rule 12, for nothing), the robot first
//     moves straight along the wall normal (away from the nearest occupied
//     point) by up to wall_clearance - c0, in increments of min(step,
//     resolution / 2), as long as every increment ends in a known free cell
//     and strictly increases the clearance (so it stops in a corridor too
//     narrow for the full distance, and never steps into unknown space). The
//     retreat consumes arc length s like the pathline. Event wall_retreat
//     (target = the nearest occupied point). Then the pathline starts at the
//     retreat's end, still oriented by the robot's heading.
//  4. Route (§4.2 "Stop and choose a branch at a trisector"). With a route
//     that has a branch (branch >= 0, not terminating), the reference
//     direction is its branch_angle; when the route was planned at a
//     trisector (trisector >= 0) the robot first moves straight along that
//     direction by branch_leave_distance (leaving the degenerate core, where
//     the field direction is arbitrary), then follows the field oriented to
//     it. Event route_branch at the start. A terminating route, or one
//     without a branch, throws (there is nothing to follow).
//  5. Look-ahead. The pathline is continued beyond S (the "probe", never
//     part of the path) up to s = max(S + slow_down_distance,
//     look_ahead_unknown), stopping where it would be blocked (rule 8).
//  6. Degenerate points. Detected (topo/degenerate.h, `detection` options,
//     the same absolute zero tolerance as on the whole frame) in every frame
//     whose time is nearest to the time of some pathline point, in a window
//     around those points (max(dock_distance, wedge_distance) plus a
//     margin); only points in known free space count (as topo-extract's
//     nodes). Winding > 0 counts as a wedge, < 0 as a trisector. The
//     distance of a pathline point to the wedges / trisectors is measured
//     to the points of the frame nearest in time to that point.
//  7. Wedge stop. The closest wedge ahead: along the pathline (path and
//     probe), the first local minimum of the distance to the nearest wedge
//     that is < wedge_distance and is preceded by a larger distance (the
//     pathline approaches it; a robot starting at a wedge does not stop
//     there again). The stop point is the pathline point closest to that
//     wedge (refined on the segments either side). If it lies within the
//     path, the path ends there with a wedge_stop event (the caller
//     replans). Slow-down: within slow_down_distance (polyline arc length
//     d to go) of the stop point, also when it lies beyond the path's end
//     in the probe, the robot decelerates uniformly, v = speed sqrt(d /
//     slow_down_distance) (deceleration speed^2 / (2 slow_down_distance)),
//     reaching 0 at the stop point; only the timestamps change (the
//     geometry is the pathline of the nominal clock, rule 1).
//  8. Blocked (§6). Every straight segment of the path keeps a clearance
//     >= robot_radius from every occupied cell square (exact segment-square
//     distances). A segment that would violate it is cut at its last safe
//     point (bisection to 1e-4 m) and the path ends there with a blocked
//     event; so is a segment leaving the floor map's grid.
//  9. Docking (§6). Along the path, the first local minimum of the distance
//     to the nearest trisector that is < dock_distance, preceded by a
//     larger distance and followed by a larger one (the path approaches,
//     then leaves the trisector) docks: the path is cut at the closest
//     point, then goes straight to the trisector (when that segment passes
//     rule 8; otherwise it stays at the closest point) and ends with a
//     trisector_dock event (target = the trisector's position).
// 10. Unknown space (§6). When the pathline (path or probe) within
//     look_ahead_unknown of arc length enters a cell that is not known
//     (unknown, or outside the map), event enters_unknown: target = the
//     first such pathline point, position / time = the path pose nearest
//     to it (the camera looks there first).
// 11. Ends. The earliest of wedge stop, docking and blocking ends the path;
//     otherwise it ends at S with an end event. Events are in time order.
// 12. Turn rate (when angular_speed > 0): the timestamps are then re-timed
//     by limit_turn_rate (turn_rate.h) from the robot's yaw `start.yaw`:
//     an in-place turn first when the path leaves in another direction,
//     slower curves, sub_step_end re-inserted at t_m + dt.
// 13. Known space (unknown_blocks, on by default; a departure from the
//     paper, whose robot re-plans while it scans, where ours plans a time
//     step ahead on the map of the step's start): the robot disc keeps
//     clear of unknown cells too, so that it never drives into an obstacle
//     it has not seen. Every straight segment of the path keeps a clearance
//     >= robot_radius from every unknown cell square, except the cells the
//     start disc overlaps (the robot stands there) and those whose square
//     comes nearer than start_zone.radius to start_zone.center (the
//     sensor's blind zone around the run's start pose, plan_types.h);
//     the path is cut at the
//     last safe point (bisection, as rule 8) and ends with a blocked event
//     (target = the nearest unknown point; AdvectedPath::unknown_stop).
//     The probe (rule 5) is not cut, so rule 10 still sees where the
//     pathline enters unknown space; when it does not (the disc, not the
//     centre, meets the unknown cells), an enters_unknown event targets the
//     nearest unknown point, so that the camera looks there (§6).
// Timestamps: t_m plus the travel time along the polyline at the speed
// (rule 7's profile, also applied before a dock's end). Yaw: the direction
// of the segment leaving a pose (the last pose: the segment reaching it).
// Poses: the start, the wall retreat / branch leave points, the RK4 nodes
// (every `step` of s), the end point, and one more pose exactly at t_m + dt
// (sub_step_end, the end of the sub-step the robot executes).

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/plan_types.h"
#include "core/pose.h"
#include "core/tensor_field.h"
#include "io/floor_map.h"
#include "topo/degenerate.h"

namespace ts {

struct PathAdvectOptions {
  double speed = 0.3;                   // m/s, robot speed (§6)
  int start_frame = -1;                 // sub-step m to start at; -1: K / 2
  int sub_steps = 3;                    // pathline length in sub-steps (§4.2)
  double dock_distance = 0.5;           // m, trisector docking (§6)
  double wall_clearance = 0.3;          // m, move away from nearer walls (§6)
  double robot_radius = 0.28;           // m, never closer to occupied cells
  double look_ahead_unknown = 2.0;      // m, enters_unknown radius (§6)
  double step = 0.05;                   // m, RK4 step along the path
  double wedge_distance = 0.5;          // m, a wedge passed this close stops
  double slow_down_distance = 0.5;      // m, deceleration before a wedge stop
  double branch_leave_distance = 0.15;  // m, straight out of a trisector
  double retreat_deadband = 0.03;       // m, rule 3: no retreat this near
                                        // wall_clearance
  bool unknown_blocks = true;           // rule 13: the disc stays in known
                                        // space (false: the paper's rule)
  StartZone start_zone;                 // rule 13: unknown but drivable
                                        // (path-advect --start-zone)
  // rad/s, the base's turn-rate limit (robot profile; lib/plan/turn_rate.h):
  // the path starts with an in-place turn from the robot's yaw and slows
  // down in curves. <= 0: off (timestamps of the nominal clock, rule 1).
  double angular_speed = 40.0 * 3.14159265358979323846 / 180.0;
  DetectionOptions detection;           // degenerate points (as topo-extract)

  // Throws ts::Error("--<option>", ...) unless speed > 0, start_frame >=
  // -1, 1 <= sub_steps <= 10000, 0 < step <= 1, the distances >= 0 and
  // finite, and the detection options are valid without a mask (the floor
  // map decides which points count, rule 6).
  void validate() const;
};

struct AdvectedPath {
  std::vector<StampedPose> poses;  // base poses, floor frame
  PathEvents events;
  int start_frame = 0;      // m
  double start_time = 0.0;  // t_m, seconds
  double length = 0.0;      // metres along the poses
  double duration = 0.0;    // seconds from the first to the last pose
  // Largest discrete curvature |turn angle| / mean adjacent segment length
  // at the interior poses, 1/m (0 for fewer than three poses).
  double max_curvature = 0.0;
  double clearance = 0.0;  // m, smallest segment clearance of the path
                           // (reported up to 1 m)
  // Index of the pose at t_m + dt, the end of the first sub-step (the part
  // the robot executes, §4.2): inserted on the polyline where the time
  // profile reaches it; the last pose when the path ends sooner.
  std::size_t sub_step_end = 0;
  // The path ends blocked by unknown space (rule 13): the robot waits
  // there for the map to grow, it did not meet a wall.
  bool unknown_stop = false;
};

// Everything advect() needs that depends only on the sequence and the map
// (the field sampler, the map's classes, each frame's largest |T|), built
// once and reused for every sub-step of a time step. Keeps references:
// `sequence` and `map` must outlive it. Throws ts::Error(source, ...) when
// the sequence has fewer than two frames or its frame times do not
// increase, and on invalid options.
class PathAdvector {
 public:
  PathAdvector(const TensorField& sequence, const FloorMap& map,
               const PathAdvectOptions& options,
               const std::string& source = "");
  ~PathAdvector();
  PathAdvector(const PathAdvector&) = delete;
  PathAdvector& operator=(const PathAdvector&) = delete;

  // The path from `start` beginning at sub-step `start_frame` (-1: the
  // options' start_frame). Throws ts::Error when the start is outside the
  // map or the field grid, inside an occupied cell or nearer than
  // robot_radius to one, or start_frame is out of range; ts::Error("route",
  // ...) for a route without a branch to follow.
  // `reference_yaw` (radians; NaN: start.yaw) is the direction the field
  // is oriented to without a route (rule 2): explore passes the reversed
  // heading when the robot must turn round; start.yaw stays the robot's
  // physical heading, from which rule 12 turns it.
  AdvectedPath advect(const Pose2D& start, const RoutePlan* route,
                      int start_frame = -1,
                      double reference_yaw =
                          std::numeric_limits<double>::quiet_NaN()) const;

  const PathAdvectOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Throws ts::Error when the start pose is outside the map or inside / too
// near an obstacle, or the sequence has fewer than two frames.
// (PathAdvector(sequence, map, options).advect(start, route).)
AdvectedPath advect_path(const TensorField& sequence, const FloorMap& map,
                         const Pose2D& start, const RoutePlan* route,
                         const PathAdvectOptions& options);

// The files of the path-advect tool.
struct PathAdvectFiles {
  std::string input;   // seq.tfield (frames 0..K)
  std::string map;     // floor.yaml (map_server)
  std::string route;   // route.json, or empty
  std::string robot;   // robot profile name / path (its base_radius
                       // replaces options.robot_radius), or empty
  std::string events;  // events.json output, or empty
  std::string output;  // path.tum
  // Instead of advecting: the transit path (lib/plan/transit.h) to
  // `target`, or to the route's target (then the route is required, with a
  // target edge), on the clock of
  // the sequence (start at frame start_frame's time, sub-step = the mean
  // frame spacing), arriving within arrive_distance metres of the target.
  // has_target: transit to `target` (metres) instead of the route's.
  bool transit = false;
  double arrive_distance = 0.5;
  bool has_target = false;
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
  // Instead of advecting: the skeleton path (plan_skeleton_path of transit.h) to
  // `target` (has_target required) along the topology graph `topology`
  // (topo.json with gains) and the route's spanning tree (route required).
  bool skeleton = false;
  std::string topology;
  double skeleton_weight = 10.0;  // 1/m, SkeletonCorridor::weight
  double skeleton_band = 0.3;     // m, SkeletonCorridor::band
  // deg/s, the turn-rate limit; NaN: the robot profile's (with --robot),
  // else PathAdvectOptions::angular_speed.
  double angular_speed_deg = std::numeric_limits<double>::quiet_NaN();
  // The field's reference direction (radians) instead of the pose's yaw.
  bool has_reference_yaw = false;
  double reference_yaw = 0.0;
};

// Reads the inputs, advects, writes path.tum (with a provenance comment)
// and events.json atomically, never over an input, both prepared before
// either is committed, and returns the JSON summary: poses, sub_step_end
// (index of the pose ending the first sub-step), length_m,
// duration_s, max_curvature, clearance_m, start frame / time, the end
// event and the event counts.
std::string advect_path_file(const PathAdvectFiles& files, const Pose2D& start,
                             PathAdvectOptions options,
                             const std::string& provenance);

}  // namespace ts
