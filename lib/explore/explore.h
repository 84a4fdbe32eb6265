#pragma once
// The closed loop (Algorithm 1 of the paper; the explore tool): a simulated
// robot explores and reconstructs a scene it has never seen, guided by the
// time-varying tensor field of its own partial map.
//
// One run, in simulated robot time (seconds; the clock of the fields):
//  0. The scene: a generated one (preset + seed), a scene folder (scene.json
//     names the mesh, the ground-truth floor map and the start pose) or a
//     bare mesh (then the start pose must be given).
//  1. The initial scan: the base turns 360 degrees on the spot at the start
//     pose, at the camera's angular speed limit, scanning with the camera
//     at its mount (ready) pose. It ends at time tau_0.
//  2. Time step t (from tau_t): project the OctoMap onto the floor, build
//     the key frame T^t (field-build) and apply topological control
//     (topo-simplify, rule (b) with the previous step's gains), interpolate
//     the sequence T^{t-1} -> T^t of K + 1 frames (field-interp), extract
//     the topology of frame K (topo-extract), score its edges (info-gain),
//     route at the nearest trisector and test the termination rule
//     (route-plan), advect the robot path from sub-step m to K (path-
//     advect), optimise the camera trajectory under it (traj-opt), then
//     take the scans along it at the scan rate and integrate them into the
//     OctoMap (and the TSDF). tau_{t+1} = tau_t + (K - m) time_step / K.
//     Global routing out of an exhausted region (§4.2 "Path routing with
//     field topology", Fig. 7, 8; issue 13). Algorithm 1 only consults the
//     route at a trisector or after a stop, so a pathline that circles a
//     loop of the field in an explored room never reaches the gain
//     elsewhere. At the start of every sub-step, when global routing is on
//     (transit != "none"), the route has a target edge (not terminating),
//     the robot is not travelling already and more than transit_cooldown
//     time steps passed since a travel ended, the robot tests for LOCAL
//     EXHAUSTION: (a) at the first sub-step of a time step: the map's
//     entropy fell by less than transit_stall_fraction of its value over
//     the last transit_stall_steps time steps (all after the last travel
//     ended; a map whose entropy grew stalled too: scanning new space only
//     lowers it, the sensor noise on known surfaces raises it); or (b) no
//     accessible edge (a sample reachable by the robot disc, route_plan.h rule
//     1) of mean gain >= stop_gain has a sample (its polyline points without
//     samples) within transit_radius; or (c) the robot disc touches an occupied
//     cell (a wall the newest scans revealed: no pathline can start there; (c)
//     ignores the cooldown); or (d) the last pathline stopped the robot at
//     a wedge (wedge_stop, it moved less than half a sub-step) and the
//     route's target lies farther than transit_radius; or (e) at the first
//     sub-step of a time step: the robot stayed within stuck_distance of
//     its position at the end of each of the last 3 time steps (all after
//     the last travel ended): it turns back and forth between stops.
//     transit = "skeleton" (default): SKELETON ROUTING to the route's own
//     target (the least-cost exploration of the minimum-cost spanning tree
//     at the root, route_plan.h rule 5, c(e) = 1 / gain; when it lies
//     within transit_radius of the robot or within transit_visited_radius
//     of the target of a VISITED travel, the geodesic rule's target below
//     instead; a travel's target is visited when the travel ended within
//     transit_visited_radius of it or as near as the robot can get, no
//     path or a path of no length, not when transit_max_steps cut it off
//     farther away): the robot drives
//     along the tree path from the root to the target's edge
//     (route_skeleton of route_plan.h, plan_skeleton_path of transit.h),
//     re-planned from its pose at every sub-step along the current
//     route's tree to the fixed target. transit = "geodesic" (not in the
//     paper; the older rule): a straight collision-free geodesic to the
//     sample of largest gain of the accessible edge of largest mean gain
//     whose sample lies farther than transit_visited_radius from every
//     visited travel target and farther than
//     arrive_distance from the robot. A travel ends at the start of the first
//     sub-step where the robot is within arrive_distance of the target,
//     transit_max_steps time steps after it began, or when its path has no
//     length; that sub-step already advects. Trigger (c) without a target
//     farther than arrive_distance travels, by the routing in use, to the
//     robot's own position: the drivable point nearest to it, clear of the
//     wall. Harvested gain (§4.3's dead end "whose round trip gains nothing"):
//     route-plan sees every gain sample within arrive_distance of a travel
//     target the robot arrived at (ended within arrive_distance of it) as
//     0 (RoutePlanOptions::harvested), for the branch and for the stop
//     rule: the robot was there and the gain stayed, so it cannot be
//     scanned from the skeleton. So is the route's target when a trigger
//     fires, that target was seen (the robot within transit_radius of it,
//     or a travel ended within transit_visited_radius of it) and no other
//     target is left (seen_harvests): otherwise a gain the skeleton cannot
//     reduce keeps the stop rule off while the field circles.
//     Honest termination (issue 13 item 2): when the §4.2 rule fires, the
//     run only terminates if no reachable floor cell borders unknown space
//     inside the scene (lib/plan/frontier.h; the scene's extent is its
//     ground-truth floor map, or the mesh's bounding box). Otherwise, with
//     frontier_net on (default), the robot drives the geodesic path to the
//     nearest such frontier (motion mode "frontier", not in the paper; a
//     safety net, counted in the run's report) and the rule is tested
//     again at the next sub-step; with it off, the run stops with
//     stop_reason "stop rule with frontier left" (not terminated). A
//     frontier target the robot has stood within arrive_distance of at
//     the start of 5 sub-steps while it still borders unknown space is
//     given up (unknown cells within 0.5 m of it no longer count); a run
//     whose only frontier left was given up stops with "stop rule with
//     unobservable frontier left", not terminated.
//     The view net (part of the same safety net, view_net on by default):
//     the paper ends the run when "no information can be gained any more
//     from any point of the topological skeleton" (§7); a nook the
//     skeleton cannot see into (a bookshelf, the gap behind a television,
//     a corner behind a bed) is then never looked at, although the robot
//     could drive where it can be seen. So when the rule fires and no
//     floor frontier is left, the point gain of info-gain (the best view
//     quality over the robot's candidate views) is evaluated on a lattice
//     of view_spacing over the reachable floor (once per time step, on the
//     step's map). A point whose gain is >= view_gain (0.05: a point's
//     gain is the best of its views, not a mean along an edge, and the
//     paper's 0.01 there sends the robot after single voxels) is a view
//     target; the robot drives the geodesic path (mode "frontier") to the
//     one of largest gain / (1 + distance), and waits there (mode "wait")
//     so that traj-opt turns the camera to it. A target the robot has
//     stood at since the previous time step while it still has gain is
//     given up (gain >= view_gain within 0.5 m of it no longer counts). Counted
//     as view_fires / view_targets / view_given_up in the run's report. Motion
//     a base can execute (item 4): every path starts with an in-place turn from
//     the robot's heading and slows down in curves, so that the heading never
//     turns faster than the robot profile's max_angular_speed
//     (lib/plan/turn_rate.h); turning round after a stop is such a turn, not a
//     jump of the heading. The field is oriented by the direction of travel
//     (the way the last path moved at or after its executed end), which the
//     base's yaw follows with a lag during a turn; turning round reverses the
//     direction of travel (path-advect
//     --reference-yaw), and a turn the sub-step ends in goes on in the next.
//     Every executed sub-step is counted by its motion mode (field,
//     routed, skeleton, geodesic, frontier, wait) with its metres, plus the
//     seconds of in-place turns and standing: timeline.csv per step,
//     run.json and the JSON summary in total.
//  3. Repeat until the termination rule fires, the robot is stuck, a step
//     or time budget ends, or the stop flag is raised (Ctrl-C).
//
// Clock of the fields. Key frame T^t is stamped with tau_{t+1} - m dt (dt =
// time_step / K), so that in the next step's sequence (frame k at
// stamp(T^t) + k dt) frame m falls on tau_{t+1}, the robot's time. The
// first step has no T^{t-1}: its sequence runs from T^0 stamped tau_0 - m dt
// to T^0 (a constant field).
//
// Outputs (the run folder, written into a temporary folder beside it and
// renamed into place at the end, so a failed run leaves nothing): map.ot,
// mesh.ply (when TSDF fusion is available), path.tum, camera.tum, scans/
// (optional), metrics.json, timeline.csv, summary.png, coverage.png,
// run.json (this summary), scene/ (the built-in scene, so that eval can
// read it). See docs/formats.md "explore run folders".

#include <atomic>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "camera/traj_opt.h"
#include "core/plan_types.h"
#include "core/pose.h"
#include "field/key_frame.h"
#include "field/space_time.h"
#include "io/timeline_csv.h"
#include "map/floor_projection.h"
#include "map/map_build.h"
#include "plan/path_advect.h"
#include "recon/tsdf_fusion.h"
#include "topo/topo_graph.h"
#include "topo/topo_simplify.h"

namespace ts {

struct ExploreOptions {
  // The scene: a scene folder or a mesh file; empty: the built-in scene
  // (generated from `preset` and `scene_seed`).
  std::string scene;
  std::string preset = "medium";
  std::uint64_t scene_seed = 7;
  // --start given. A bare mesh without it: mesh_floor (sim/mesh_floor.h)
  // finds the floor (the mesh is moved so that it lies at z = 0), the
  // ground-truth map and the start pose.
  bool has_start = false;
  Pose2D start;  // floor frame, metres / radians

  // Who chooses the robot's path (issue 16, lib/baseline/planner.h):
  // "tensor" (the paper's loop above) or a baseline ("frontier",
  // "harmonic", "potential", "nbv"). A
  // baseline replaces routing and advection at every sub-step; the field
  // is still built (its degenerate points are reported), the edge gains
  // are not scored.
  std::string planner = "tensor";

  std::string robot = "fetch";  // robot profile name or path
  std::string camera;           // camera profile; empty: the robot's

  std::string output;       // the run folder
  bool force = false;       // replace an existing run folder
  std::string log_steps;    // per-step log folder; empty: none
  bool save_scans = false;  // write scans/ into the run folder

  // The planning clock (§3, §6).
  double time_step = 4.0;    // seconds between key frames
  int sub_steps = 10;        // K
  int start_frame = -1;      // m; -1: K / 2
  double robot_speed = 0.3;  // m/s along the advected path (§6)
  double turn_speed = 40.0;  // degrees/s of the initial turn (a_m, §6)
  // Scanning.
  double scan_rate = 5.0;  // frames per second along the camera trajectory
  int map_stride = 4;      // depth pixel stride of the OctoMap insertion
  bool noise = true;       // the camera profile's depth noise
  // TSDF fusion (mesh.ply): every fuse_every-th frame (frame numbers
  // counted from 0) into a volume of tsdf.voxel_size. explore's default
  // is coarser than recon-fuse's 1 cm: fusing every frame at 1 cm costs
  // more than everything else together on a CPU; recon-fuse on the saved
  // scans (--save-scans) gives the fine mesh afterwards.
  int fuse_every = 5;
  TsdfOptions tsdf;
  std::uint64_t seed = 0;  // noise seed
  // Budgets: the run stops (and says so) when one is used up; 0: none.
  int max_steps = 400;
  double max_time = 1800.0;  // simulated robot seconds
  double max_wall = 0.0;     // wall-clock seconds
  // Stuck: stop when the robot stayed within stuck_distance metres of its
  // position stuck_steps time steps ago all that time.
  int stuck_steps = 10;
  double stuck_distance = 0.3;

  // Global routing out of an exhausted part of the scene (see 2. above):
  // "skeleton" (the paper's topology routing), "geodesic" (not in the
  // paper) or "none".
  std::string transit = "skeleton";
  double skeleton_weight = 10.0;  // 1/m, SkeletonCorridor::weight
  double skeleton_band = 0.3;     // m, SkeletonCorridor::band
  // The robot disc stays in space known free at the step's start
  // (path_advect.h rule 13, transit.h rule 0; not in the paper, whose
  // robot re-plans while it scans).
  bool unknown_blocks = true;
  // Radius (m) of the start zone (core/plan_types.h StartZone), the disc
  // around the start pose that the known-space rule takes as drivable
  // although unknown. -1: the camera's blind zone, floor_blind_radius
  // (camera/blind_zone.h) of the mount with a fixed camera (Fetch with
  // --fixed-camera: 1.83 m), none (0) with a camera the arm moves, which
  // looks down at the floor around the base. Not in the paper (whose
  // robot drives into unknown space).
  double start_zone = -1.0;
  // Honest termination's safety net (see 2. above; not in the paper).
  bool frontier_net = true;
  int frontier_min_cells = 1;    // frontier clusters smaller are ignored
  bool view_net = true;          // view targets when no frontier is left
  double view_spacing = 0.25;    // m, lattice of the view net's candidates
  double view_gain = 0.05;       // point gain a view target needs
  double stop_gain = 0.01;       // §4.2 termination threshold on edge gain
  double transit_radius = 1.5;   // m, R of the local exhaustion test
  double arrive_distance = 0.5;  // m, transit ends this near the target
  int transit_cooldown = 2;      // time steps without a new transit after
                                 // one ended
  int transit_stall_steps = 5;   // entropy stall window (time steps; 0: off)
  double transit_stall_fraction = 0.0025;  // relative entropy drop
  int transit_max_steps = 15;  // a transit lasts at most this many steps
  double transit_visited_radius = 1.0;  // m, targets near ended transits
                                        // are not chosen again

  // Ablation switches (§7).
  bool global_routing = true;  // --no-global-routing (Fig. 16, Table 1)
  bool topo_control = true;    // --no-topo-control (Fig. 17)
  bool fixed_camera = false;   // --fixed-camera (Fig. 18); turtlebot: always
  bool smoothing = true;       // --no-smoothing (Fig. 18)

  // Stage options (the individual tools' defaults; robot height and radius
  // are taken from the robot profile).
  OctreeParams octree;
  ProjectionOptions projection;
  KeyFrameOptions key;
  SimplifyOptions simplify;
  InterpOptions interp;  // sub_steps and time_step are set from above
  // The topology of every frame; its detection also verifies the edits of
  // topological control (simplify.topology.detection is not used).
  TopologyOptions topology;
  // Path advection's rules (dock, wedge and slow-down distances, wall
  // clearance and retreat dead band, look-ahead, branch leave). Speed,
  // frames, RK4 step, radius, turn rate and the known-space rule are set
  // from the fields above and the robot profile (advect.speed etc. unused).
  PathAdvectOptions advect;
  // traj-opt (§6: S = 10 path samples, C = 10 candidate views per sample;
  // fewer make the camera stage cheaper in tests). fixed_camera and
  // no_smoothing are set from fixed_camera and smoothing above.
  TrajOptOptions traj;

  // The stage flags given on explore's command line, spelt as the stage
  // tools take them ("--ds 0.35 --no-repair"; apps/common/stage_options.h),
  // per tool of the replay. The step log writes them into steps.mk so that
  // examples/replay runs every stage with them; nothing else reads them.
  struct ReplayFlags {
    std::string map_build;      // OctoMap options
    std::string field_build;    // key frame
    std::string topo_simplify;  // simplification and detection
    std::string field_interp;   // space-time solve
    std::string topo_extract;   // topology and detection
    std::string path_advect;    // advection rules
    std::string traj_opt;       // traj-opt
  } replay_flags;

  ExploreOptions() {
    tsdf.voxel_size = 0.02;
    tsdf.truncation = 0.08;
  }
  int effective_start_frame() const {
    return start_frame < 0 ? sub_steps / 2 : start_frame;
  }
  // Throws ts::Error("--<option>", ...) for an invalid value.
  void validate() const;
};

struct ExploreSummary {
  std::string output;     // the run folder
  std::string log_steps;  // the step log folder, or ""
  std::string scene;      // what was explored ("built-in medium seed 7")
  std::string robot;
  std::string planner;  // ExploreOptions::planner
  // The baseline's counters (BaselinePlanner::counters; empty for tensor).
  std::vector<std::pair<std::string, int>> planner_counters;
  std::string stop_reason;  // "terminated", "step budget", "time budget",
                            // "wall-clock budget", "stuck", "interrupted",
                            // "stop rule with frontier left" (frontier net
                            // off), "stop rule with unobservable frontier
                            // left" (only given-up frontier remains)
  bool terminated = false;  // the §4.2 stop rule fired and no reachable
                            // frontier was left
  int steps = 0;            // planning time steps done
  std::size_t frames = 0;   // scans taken
  // Final coverage, [0, 1], of the ground-truth surface voxels of the
  // scene mesh (lib/eval/coverage.h; also for a bare mesh).
  double coverage = 0.0;
  double entropy_bits = 0.0;
  double travel_m = 0.0;
  double robot_time_s = 0.0;  // simulated
  double wall_time_s = 0.0;   // measured (not in the JSON: re-runs equal)
  // Coverage with the normal-direction tolerance (looser; -1: unknown).
  double coverage_normal = -1.0;
  // Mean per-step compute times, milliseconds: the four of timeline.csv,
  // their parts, and the planning and simulation sums
  // (TimelineRow::planning_ms, simulation_ms).
  double field_ms = 0.0, path_ms = 0.0, trajectory_ms = 0.0, other_ms = 0.0;
  StepParts parts;
  double planning_ms = 0.0, simulation_ms = 0.0;
  // Where the motion came from (all steps; the initial turn separately).
  MotionTally motion;
  double initial_turn_s = 0.0;
  int skeleton_routes = 0;    // skeleton routings started
  int geodesic_transits = 0;  // geodesic transits started
  int frontier_fires = 0;     // sub-steps where the graph rule fired with
                              // reachable frontier left
  int frontier_given_up = 0;  // frontier targets the robot stood at for 5
                              // sub-steps without seeing them
  int seen_harvests = 0;      // targets harvested when seen and nowhere new
  int view_fires = 0;         // sub-steps where the graph rule fired with no
                              // frontier but a view target left
  int view_targets = 0;       // distinct view targets driven to
  int view_given_up = 0;      // view targets given up (gain left after a step)

  // One JSON object (without wall-clock figures, so that re-runs print the
  // same text; they are in run.json and on stderr).
  std::string to_json() const;
};

// Runs the loop. `stop` (may be null) is polled after every time step:
// when it becomes true the step is finished and the outputs are written as
// for any other stop. `provenance` goes into every output. Throws
// ts::Error on bad input (unreadable scene, a scene without a start pose,
// a start in an obstacle, an existing output folder without force, a
// folder that cannot be written) before any work is done.
ExploreSummary run_explore(const ExploreOptions& options,
                           const std::string& provenance,
                           const std::atomic<bool>* stop = nullptr);

}  // namespace ts
