// explore: the closed loop of the paper (Algorithm 1) in simulation. A robot
// explores and reconstructs a scene it has never seen, guided by the
// time-varying tensor field of its own partial map (lib/explore/explore.h).
//
//   explore [--scene SCENE_DIR|mesh [--start x,y,yaw]] [--robot fetch]
//           [--log-steps DIR] -o RUN_DIR
//
// SIGINT (Ctrl-C) or SIGTERM finishes the current time step, writes a
// consistent run folder (run.json: stop_reason "interrupted") and exits
// 128 + the signal (130, 143), so that make and other pipelines treat the
// run as failed. A second signal of the same kind kills at once.

#include <signal.h>

#include <atomic>
#include <csignal>
#include <iostream>

#include "common/stage_options.h"
#include "common/tool.h"
#include "core/error.h"
#include "core/parse.h"
#include "explore/explore.h"

namespace {

std::atomic<bool> g_stop{false};
// The first signal received (0: none), for the exit status.
volatile std::sig_atomic_t g_signal = 0;

// Async-signal-safe: only a lock-free atomic store and a sig_atomic_t.
extern "C" void on_signal(int sig) {
  if (g_signal == 0) g_signal = sig;
  g_stop.store(true);
}

// SA_RESETHAND: the handler runs once per signal, so a second Ctrl-C
// terminates the process the default way (nothing is then written; the
// run folder's temporary folder is left behind). SA_RESTART: reads and
// writes in progress are not cut short by EINTR.
void install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND | SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

struct Options {
  ts::ExploreOptions run;
  std::string start;  // "x,y,yaw"
  std::string interp = "spacetime";
  std::string solver = "dct";
  // The stage groups as registered (common/stage_options.h), for the step
  // log's replay flags.
  ts::app::StageFlags octree, key, detection, topology, simplify, solve, advect,
      traj;

  void validate() {
    if (!start.empty()) {
      run.start = ts::parse_pose2d(start, "--start");
      run.has_start = true;
    }
    ts::app::apply_interp_words(interp, solver, solve, run.interp);
    // A baseline planner drives without path advection (lib/baseline), so
    // advection flags would be parsed and ignored: a usage error.
    if (run.planner != "tensor" && !advect.first_given().empty())
      throw ts::Error(advect.first_given(),
                      "only applies to --planner tensor (the baseline '" +
                          run.planner + "' does not advect paths)");
    ts::ExploreOptions::ReplayFlags& f = run.replay_flags;
    f.map_build = octree.given();
    f.field_build = key.given();
    // One detection serves the topology and topological control.
    f.topo_simplify = join(simplify.given(), detection.given());
    f.field_interp = solve.given();
    f.topo_extract = join(topology.given(), detection.given());
    f.path_advect = advect.given();
    f.traj_opt = traj.given();
    run.validate();
  }

 private:
  static std::string join(const std::string& a, const std::string& b) {
    return a.empty() ? b : b.empty() ? a : a + " " + b;
  }
};

}  // namespace

int main(int argc, char** argv) {
  ts::app::Tool tool(
      "explore",
      "Autonomous exploration and reconstruction in simulation (the paper's "
      "Algorithm 1): after a 360-degree turn at the start, every time step "
      "projects the OctoMap onto the floor, builds the key-frame tensor "
      "field with topological control, interpolates the smooth sequence "
      "T^{t-1} -> T^t, extracts its topology and gains, routes at "
      "trisectors, advects the robot path over sub-steps m..K, optimises "
      "the camera trajectory under it and integrates the simulated scans "
      "into the OctoMap and the TSDF, until the termination rule fires or a "
      "budget ends. Without --scene it explores a built-in medium scene "
      "(fixed seed) with the fetch robot. Writes the run folder and prints "
      "its JSON summary.");
  Options o;
  ts::ExploreOptions& r = o.run;
  CLI::App& cli = tool.cli();
  cli.option_defaults()->always_capture_default();
  cli.add_option("-o,--output", r.output, "Run folder to write")->required();
  cli.add_option("--scene", r.scene,
                 "Scene folder (scene-gen, HouseExpo) or mesh file; default: "
                 "the built-in scene");
  cli.add_option("--preset", r.preset,
                 "Built-in scene preset (small, medium, large, office)");
  cli.add_option("--scene-seed", r.scene_seed, "Built-in scene seed");
  cli.add_option("--start", o.start,
                 "Start pose x,y,yaw (m, m, rad; floor frame); overrides "
                 "scene.json. A bare mesh without it: the floor is fitted "
                 "(and moved to z = 0), the ground-truth map ray cast and "
                 "the start put in the most open cell of the largest free "
                 "area (lib/sim/mesh_floor.h)");
  cli.add_option("--robot", r.robot,
                 "Robot profile (fetch: eye-in-hand; turtlebot: fixed "
                 "camera) or .json path");
  cli.add_option("--camera", r.camera, "Camera profile (default: the robot's)");
  cli.add_option("--planner", r.planner,
                 "Who chooses the path: tensor (the paper's loop) or a "
                 "baseline: frontier (Yamauchi 1997), harmonic (Shade & "
                 "Newman 2011), potential (Khatib 1986), nbv (Bircher et al. "
                 "2016)");
  cli.add_flag("--force", r.force, "Replace an existing run folder / log");
  cli.add_option("--log-steps", r.log_steps,
                 "Folder for every time step's stage inputs and outputs (the "
                 "replay Makefile's input)");
  cli.add_flag("--save-scans", r.save_scans,
               "Write the scans (TUM RGB-D) into RUN_DIR/scans");
  cli.add_option("--time-step", r.time_step,
                 "Time step between key frames (s; paper: 4)");
  cli.add_option("--sub-steps", r.sub_steps, "Sub-steps K (paper: 10)");
  cli.add_option("--start-frame", r.start_frame,
                 "Sub-step m the path starts at (-1: K / 2)");
  cli.add_option("--speed", r.robot_speed, "Robot speed (m/s; paper: 0.3)");
  cli.add_option("--turn-speed", r.turn_speed,
                 "Angular speed of the initial 360-degree turn (deg/s)");
  cli.add_option("--scan-rate", r.scan_rate,
                 "Frames per second along the camera trajectory");
  cli.add_option("--map-stride", r.map_stride,
                 "Depth pixel stride of the OctoMap insertion (1: full "
                 "resolution)");
  cli.add_flag("!--no-noise", r.noise, "Exact depths (no sensor noise)");
  cli.add_option("--seed", r.seed, "Depth noise seed");
  cli.add_option("--max-steps", r.max_steps, "Step budget (0: none)");
  cli.add_option("--max-time", r.max_time,
                 "Simulated robot time budget (s; 0: none)");
  cli.add_option("--max-wall", r.max_wall, "Wall-clock budget (s; 0: none)");
  cli.add_option("--stuck-steps", r.stuck_steps,
                 "Stop (\"stuck\") when the robot stayed within "
                 "--stuck-distance of its position this many steps ago all "
                 "that time (0: never)");
  cli.add_option("--stuck-distance", r.stuck_distance, "See --stuck-steps (m)");
  cli.add_option("--transit", r.transit,
                 "Global routing out of an exhausted region: skeleton (the "
                 "paper's routing along the topology graph's spanning tree, "
                 "§4.2), geodesic (a straight collision-free path to the "
                 "best remaining target; not in the paper) or none (the "
                 "local loop alone)")
      ->check(CLI::IsMember({"skeleton", "geodesic", "none"}));
  cli.add_option("--skeleton-weight", r.skeleton_weight,
                 "Skeleton routing: path cost per metre of distance from the "
                 "skeleton (1/m)");
  cli.add_option("--skeleton-band", r.skeleton_band,
                 "Skeleton routing: shortcuts stay this near the skeleton (m)");
  cli.add_flag("!--drive-into-unknown", r.unknown_blocks,
               "Let the robot disc reach into space still unknown at the "
               "step's start (the paper's rule: the camera looks there "
               "first). Default: every path keeps the disc in known space, "
               "so that the robot never meets an obstacle it has not seen");
  cli.add_option("--start-zone", r.start_zone,
                 "Radius (m) of the disc around the start pose that the "
                 "known-space rule takes as drivable although unknown (the "
                 "camera's blind zone). -1: from the mount with a fixed "
                 "camera (floor nearer than the camera sees), 0 with a "
                 "moving camera");
  cli.add_flag("!--no-frontier-net", r.frontier_net,
               "When the stop rule fires with reachable floor bordering "
               "unknown space, stop (\"stop rule with frontier left\") "
               "instead of driving to the nearest frontier (the net is not "
               "in the paper; its share of the motion is reported)");
  cli.add_option("--frontier-min-cells", r.frontier_min_cells,
                 "Frontier clusters of fewer cells are ignored");
  cli.add_flag("!--no-view-net", r.view_net,
               "When the stop rule fires with no floor frontier left, stop "
               "instead of driving to the reachable point of most point gain "
               "(>= --view-gain) to look at what the skeleton cannot see "
               "(not in the paper; counted as view_fires)");
  cli.add_option("--view-gain", r.view_gain,
                 "View net: the point gain (best view quality, 0-1) a view "
                 "target needs");
  cli.add_option("--view-spacing", r.view_spacing,
                 "View net: spacing of its candidate points on the reachable "
                 "floor (m)");
  cli.add_option("--stop-gain", r.stop_gain,
                 "Termination rule: stop when every accessible edge has mean "
                 "gain below this (§4.2: 0.01)");
  cli.add_option("--transit-radius", r.transit_radius,
                 "Local exhaustion: no accessible edge with gain >= the stop "
                 "gain within this distance (m) sends the robot in transit "
                 "to its target (not in the paper)");
  cli.add_option(
      "--arrive-distance", r.arrive_distance,
      "Skeleton routing and transits end this near their target (m)");
  cli.add_option("--transit-cooldown", r.transit_cooldown,
                 "Time steps without a new transit after one ended");
  cli.add_option("--transit-stall-steps", r.transit_stall_steps,
                 "Local exhaustion also when the map's entropy fell by less "
                 "than --transit-stall-fraction over this many time steps "
                 "(0: off)");
  cli.add_option("--transit-stall-fraction", r.transit_stall_fraction,
                 "See --transit-stall-steps (relative drop)");
  cli.add_option("--transit-max-steps", r.transit_max_steps,
                 "A transit ends after this many time steps at the latest");
  cli.add_option("--transit-visited-radius", r.transit_visited_radius,
                 "Targets this near a place where a transit ended are not "
                 "chosen again (m)");
  cli.add_option("--interp", o.interp,
                 "Field sequence: spacetime (eq. 4-5) or linear (Fig. 14)");
  cli.add_flag("!--no-global-routing", r.global_routing,
               "Ignore the route plan at trisectors (Fig. 16, Table 1)");
  cli.add_flag("!--no-topo-control", r.topo_control,
               "Skip topological control of the key frames (Fig. 17)");
  cli.add_flag("--fixed-camera", r.fixed_camera,
               "Camera fixed at the robot's mount pose (Fig. 18)");
  cli.add_flag("!--no-smoothing", r.smoothing,
               "Camera trajectory without the speed smoothing terms "
               "(Fig. 18)");
  cli.add_option("--fuse-every", r.fuse_every,
                 "Fuse every n-th frame into the TSDF (mesh.ply)");
  // The stages' own flags (common/stage_options.h): as in field-build,
  // topo-extract and topo-simplify; with the stage's prefix for map-build
  // (--octree-), recon-fuse (--tsdf-), field-interp (--interp-),
  // path-advect (--advect-) and traj-opt (--traj-). One detection serves
  // the topology and topological control (ExploreOptions::topology).
  using ts::app::Spelling;
  o.octree = ts::app::add_octree_options(cli, r.octree, Spelling::kExplore);
  ts::app::add_tsdf_options(cli, r.tsdf, Spelling::kExplore);
  o.key = ts::app::add_key_frame_options(cli, r.key);
  o.detection = ts::app::add_detection_options(cli, r.topology.detection);
  o.topology = ts::app::add_topology_options(cli, r.topology);
  o.simplify = ts::app::add_simplify_options(cli, r.simplify);
  o.solve =
      ts::app::add_interp_options(cli, r.interp, o.solver, Spelling::kExplore);
  o.advect = ts::app::add_advect_options(cli, r.advect, Spelling::kExplore);
  o.traj = ts::app::add_traj_options(cli, r.traj, Spelling::kExplore);
  install_signal_handlers();
  const int status = tool.main(
      argc, argv, [&] { o.validate(); },
      [&] {
        const ts::ExploreSummary s =
            ts::run_explore(o.run, tool.provenance(), &g_stop);
        std::cout << s.to_json() << '\n';
      });
  // Interrupted: the outputs are written (marked "interrupted") but the run
  // is not the one asked for, so the exit status says failure, the shell's
  // way (128 + signal number). A runtime or usage error keeps its 1 or 2.
  if (status == 0 && g_signal != 0) return 128 + g_signal;
  return status;
}
