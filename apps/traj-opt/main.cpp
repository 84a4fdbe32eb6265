// traj-opt: the 6-DoF camera trajectory under the robot path of the next
// interval (§5, §6; docs/design.md §5; lib/camera/traj_opt.h). Eye-in-hand
// robots: candidate views in the arm workspace, the exact DP of eq. 8,
// Hermite positions and rotation-minimising orientations; fixed cameras:
// the base pose composed with the mount. Writes the camera trajectory
// (TUM), optionally the report, and prints the JSON summary.
//
//   traj-opt path.tum --map map.ot [--robot fetch|turtlebot]
//            [--events events.json] [--report report.json] -o camera.tum

#include <iostream>

#include "camera/traj_opt.h"
#include "common/tool.h"
#include "core/error.h"

namespace {

struct Options {
  ts::TrajOptFiles files;
  ts::TrajOptOptions traj;
  ts::ViewQualityOptions quality;

  void validate() const {
    traj.validate();
    quality.validate();
  }
};

}  // namespace

int main(int argc, char** argv) {
  ts::app::Tool tool(
      "traj-opt",
      "Optimise the camera trajectory along a robot path (paper §5): C "
      "candidate views per path sample inside the arm workspace Psi, each "
      "with its best viewing angle; one per sample by the exact dynamic "
      "programme of eq. 8 (view quality, second differences of position "
      "and angle, speed limits v_m and a_m); cubic Hermite positions and "
      "rotation-minimising orientations; look-at views towards unknown "
      "space the path enters (§6). A fixed camera (turtlebot, "
      "--fixed-camera) is the base pose composed with its mount. Writes "
      "the camera trajectory (TUM) and prints a JSON summary.");
  Options o;
  CLI::App& cli = tool.cli();
  cli.option_defaults()->always_capture_default();
  cli.add_option("path", o.files.path, "Robot path of the interval (TUM)")
      ->required();
  cli.add_option("--map", o.files.map,
                 "OctoMap (.ot/.bt) of the scene so far: view quality and "
                 "occupied candidates")
      ->required();
  cli.add_option("-o,--output", o.files.output,
                 "Camera trajectory (TUM, camera-to-world)")
      ->required();
  cli.add_option("--robot", o.files.robot,
                 "Robot profile: fetch (eye-in-hand), turtlebot (fixed), or "
                 "a .json path");
  cli.add_option("--camera", o.files.camera,
                 "Camera profile (name or .json); default: the robot's");
  cli.add_option("--events", o.files.events,
                 "events.json of path-advect: enters_unknown events trigger "
                 "look-at views (§6) at the samples within --look-radius of "
                 "their target, whatever the event's time (also after the "
                 "path's end)");
  cli.add_option("--report", o.files.report,
                 "Write the report (.json): energies, chosen candidates, "
                 "relaxation, measured speeds");
  cli.add_option("--samples", o.traj.samples, "S, path samples (§5.1)");
  cli.add_option("--candidates", o.traj.candidates,
                 "C, candidate views per path sample (§6)");
  cli.add_option("--omega-v", o.traj.omega_v,
                 "omega_V, weight of the view quality in eq. 8");
  cli.add_option("--omega-l", o.traj.omega_l,
                 "omega_L, weight of the position second differences "
                 "(1/m^2)");
  cli.add_option("--omega-a", o.traj.omega_a,
                 "omega_A, weight of the angle second differences (1/rad^2)");
  cli.add_flag("--no-smoothing", o.traj.no_smoothing,
               "omega_L = omega_A = 0 (the paper's Fig. 18 ablation)");
  cli.add_option("--max-speed", o.traj.max_speed,
                 "v_m, maximal camera speed (m/s, §6)");
  cli.add_option("--max-angular-speed", o.traj.max_angular_speed_deg,
                 "a_m, maximal camera angular speed (degrees/s, §6)");
  cli.add_option("--rate", o.traj.rate, "Output poses per second");
  cli.add_option("--yaw-samples", o.traj.yaw_samples,
                 "Viewing yaws tried per candidate across the workspace's "
                 "yaw range");
  cli.add_option("--pitch-samples", o.traj.pitch_samples,
                 "Viewing pitches tried per candidate across the "
                 "workspace's pitch range");
  cli.add_option("--look-radius", o.traj.look_radius,
                 "Samples within this distance (m) of unknown space the path "
                 "enters look at it (§6)");
  cli.add_option("--tangents", o.traj.tangents,
                 "Hermite tangents: paper (§5.2: along the look-at x up "
                 "cross product as far as the motion runs along it, else "
                 "along the motion; always the motion's speed) or central "
                 "(Catmull-Rom)")
      ->check(CLI::IsMember({"paper", "central"}));
  cli.add_flag("--fixed-camera", o.traj.fixed_camera,
               "Keep the camera at the robot's mount: base pose composed "
               "with the mount, no optimisation (ablation)");
  cli.add_option("--floor-z", o.quality.floor_z,
                 "Height of the floor in the map's frame (m)");
  cli.add_option("--margin", o.quality.margin,
                 "Unknown space around the map's bounding box that views "
                 "can see into (m)");
  cli.add_option("--ray-columns", o.quality.ray_columns,
                 "Columns of the reduced ray grid of a view");
  cli.add_option("--ray-rows", o.quality.ray_rows,
                 "Rows of the reduced ray grid of a view");
  return tool.main(
      argc, argv, [&] { o.validate(); },
      [&] {
        std::cout << ts::optimise_camera_trajectory_file(
                         o.files, o.traj, o.quality, tool.provenance())
                  << '\n';
      });
}
