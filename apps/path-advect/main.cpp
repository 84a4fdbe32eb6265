// path-advect: the robot path advected through the sub-step field sequence
// (§4.2 "Path generation by particle advection", "Path splitting at
// degenerate points"; §6 "Handling of collisions", docking; design.md §5):
// RK4 pathline over three sub-steps oriented to the heading, wedge stop
// with slow-down, trisector docking, leaving along a routed branch, wall
// retreat, blocking and the unknown-space look-ahead (lib/plan/path_advect.h
// states every rule exactly). Writes the path as TUM, optionally the events
// as JSON, and prints a JSON summary.
//
//   path-advect seq.tfield --map floor.yaml --pose x,y,yaw
//       [--route route.json] [--robot fetch | --robot-radius r]
//       [--events events.json] -o path.tum
//   path-advect seq.tfield --map floor.yaml --pose x,y,yaw --transit
//       (--route route.json | --target x,y) [--arrive-distance 0.5]
//       -o path.tum
//   path-advect seq.tfield --map floor.yaml --pose x,y,yaw --skeleton
//       --topology topo.json --route route.json --target x,y -o path.tum

#include <cmath>
#include <iostream>
#include <limits>

#include "common/stage_options.h"
#include "common/tool.h"
#include "core/error.h"
#include "core/parse.h"
#include "plan/path_advect.h"

namespace {

struct Options {
  ts::PathAdvectFiles files;
  std::string pose_text;        // "x,y,yaw" (m, m, rad)
  std::string target_text;      // --target "x,y" (m)
  std::string start_zone_text;  // --start-zone "x,y,r" (m)
  ts::Pose2D pose;
  ts::PathAdvectOptions advect;
  double reference_yaw = std::numeric_limits<double>::quiet_NaN();  // rad

  Options() { files.robot = "fetch"; }

  void validate() {
    pose = ts::parse_pose2d(pose_text, "--pose");
    if (!start_zone_text.empty()) {
      const std::vector<double> z =
          ts::parse_double_list(start_zone_text, "--start-zone", "x,y,r", 3);
      advect.start_zone.center = {z[0], z[1]};
      advect.start_zone.radius = z[2];
    }
    advect.validate();
    if (!target_text.empty()) {
      const std::vector<double> t =
          ts::parse_double_list(target_text, "--target", "x,y", 2);
      files.has_target = true;
      files.target = {t[0], t[1]};
      if (!files.transit && !files.skeleton)
        throw ts::Error("--target", "is for --transit or --skeleton only");
    }
    if (files.skeleton &&
        (!files.has_target || files.route.empty() || files.topology.empty()))
      throw ts::Error("--skeleton",
                      "needs --target x,y, --route route.json and --topology "
                      "topo.json");
    if (!files.topology.empty() && !files.skeleton)
      throw ts::Error("--topology", "is for --skeleton only");
    if (!(std::isfinite(files.skeleton_weight) && files.skeleton_weight >= 0))
      throw ts::Error("--skeleton-weight", "must be >= 0 per metre");
    if (!(std::isfinite(files.skeleton_band) && files.skeleton_band >= 0))
      throw ts::Error("--skeleton-band", "must be >= 0 metres");
    if (!std::isnan(files.angular_speed_deg) &&
        !(std::isfinite(files.angular_speed_deg) &&
          files.angular_speed_deg >= 0))
      throw ts::Error("--angular-speed", "must be >= 0 degrees per second");
    if (!std::isnan(reference_yaw)) {
      if (!std::isfinite(reference_yaw))
        throw ts::Error("--reference-yaw", "must be a finite angle (rad)");
      files.has_reference_yaw = true;
      files.reference_yaw = reference_yaw;
    }
    if (files.transit && !files.has_target && files.route.empty())
      throw ts::Error("--transit",
                      "needs --target x,y or --route route.json (its target)");
    if (!(std::isfinite(files.arrive_distance) && files.arrive_distance >= 0))
      throw ts::Error("--arrive-distance", "must be >= 0 metres");
  }
};

}  // namespace

int main(int argc, char** argv) {
  ts::app::Tool tool(
      "path-advect",
      "Advect the robot path through a sub-step tensor field sequence (paper "
      "§4.2, §6): the major eigenvectors oriented to the heading (< 90 deg, "
      "sign continuous at every RK4 stage), dp/ds = V(p; t_m + s / speed), "
      "bilinear in space and linear in time, over --sub-steps sub-steps; "
      "slow down and stop at the closest wedge ahead (wedge_stop), dock to a "
      "trisector passed within --dock-distance (trisector_dock), leave a "
      "trisector along the branch of --route, first move away along the wall "
      "normal when nearer than --wall-clearance to a wall, never nearer than "
      "the robot radius to an occupied cell (blocked), flag unknown space "
      "the pathline reaches within --look-ahead-unknown (enters_unknown). "
      "Writes the path (TUM: z = 0, yaw from the tangent), optionally the "
      "events (JSON), and prints a JSON summary.");
  Options o;
  ts::PathAdvectOptions& a = o.advect;
  CLI::App& cli = tool.cli();
  cli.option_defaults()->always_capture_default();
  cli.add_option("input", o.files.input,
                 "Sub-step field sequence (.tfield, frames 0..K of "
                 "field-interp)")
      ->required();
  cli.add_option("--map", o.files.map,
                 "Floor map .yaml (ROS map_server): obstacles, free and "
                 "unknown space")
      ->required();
  cli.add_option("--pose", o.pose_text,
                 "Robot pose x,y,yaw (m, m, rad; floor frame)")
      ->required();
  cli.add_option("-o,--output", o.files.output,
                 "Robot path (TUM trajectory: time x y 0 qx qy qz qw)")
      ->required();
  cli.add_option("--route", o.files.route,
                 "Route plan (route.json of route-plan): leave along its "
                 "branch");
  cli.add_flag("--transit", o.files.transit,
               "Instead of advecting: the shortest smoothed path the robot "
               "disc can drive to the target of --route (explore's transit "
               "out of an exhausted part of the scene; lib/plan/transit.h)");
  cli.add_option("--target", o.target_text,
                 "--transit: go to this point x,y (m, floor frame) instead "
                 "of the route's target");
  cli.add_flag("--skeleton", o.files.skeleton,
               "Instead of advecting: skeleton routing to --target along the "
               "spanning-tree path of --route over the graph --topology "
               "(explore's default routing, §4.2 Fig. 7-8; "
               "lib/plan/transit.h plan_skeleton_path)");
  cli.add_option("--topology", o.files.topology,
                 "--skeleton: the topology graph (topo.json) the route was "
                 "planned on");
  cli.add_option("--skeleton-weight", o.files.skeleton_weight,
                 "--skeleton: path cost per metre of distance from the "
                 "skeleton (1/m)");
  cli.add_option("--skeleton-band", o.files.skeleton_band,
                 "--skeleton: shortcuts stay this near the skeleton (m)");
  cli.add_option("--arrive-distance", o.files.arrive_distance,
                 "--transit, --skeleton: the path ends this near the target "
                 "(m)");
  cli.add_option("--reference-yaw", o.reference_yaw,
                 "Orient the field to this direction (rad) instead of the "
                 "pose's yaw; the robot still starts facing the pose's yaw "
                 "and turns on the spot (explore's turn round after a stop)");
  cli.add_option("--angular-speed", o.files.angular_speed_deg,
                 "Turn-rate limit of the base (deg/s; 0: off; default: the "
                 "robot profile's max_angular_speed_deg, 40 with "
                 "--robot-radius)");
  cli.add_option(
      "--events", o.files.events,
      "Events output (.json): wedge_stop, trisector_dock, "
      "route_branch, wall_retreat, blocked, enters_unknown, end, transit");
  const ts::app::RobotRadiusOption robot(
      cli, &o.files.robot, &a.robot_radius,
      "Robot profile (name in data/robots or a .json path): its base radius "
      "is the collision radius",
      "Collision radius (m), instead of the robot profile's base radius");
  cli.add_option("--speed", a.speed, "Robot speed (m/s; paper: 0.3)");
  cli.add_option("--start-frame", a.start_frame,
                 "Sub-step m to start at (frame index; -1: K / 2, the "
                 "paper's middle frame)");
  cli.add_option("--sub-steps", a.sub_steps,
                 "Pathline length in sub-steps (paper: 3, the robot "
                 "executes one)");
  cli.add_option("--step", a.step, "RK4 step along the path (m)");
  ts::app::add_advect_options(cli, a, ts::app::Spelling::kStage);
  cli.add_flag("!--drive-into-unknown", a.unknown_blocks,
               "Let the robot disc reach into unknown space (the paper's "
               "rule: only the camera looks there first). Default: the disc "
               "stays in known space, the path is cut before unknown cells "
               "(rule 13; also for --transit and --skeleton)");
  cli.add_option("--start-zone", o.start_zone_text,
                 "x,y,r (m): unknown cells within r of (x,y) count as known "
                 "free for the known-space rule (the sensor's blind zone "
                 "around the run's start; explore's steps.mk START_ZONE)");
  ts::app::add_detection_options(cli, a.detection);  // as topo-extract
  cli.add_option("--separatrix-check-radius",
                 a.detection.separatrix_check_radius,
                 "Degenerate point detection: radius of the separatrix check "
                 "circle (cells; as topo-extract)");
  return tool.main(
      argc, argv,
      [&] {
        robot.resolve();
        o.validate();
      },
      [&] {
        std::cout << ts::advect_path_file(o.files, o.pose, o.advect,
                                          tool.provenance())
                  << '\n';
      });
}
