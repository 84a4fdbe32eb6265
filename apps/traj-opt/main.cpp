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
#include "common/stage_options.h"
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
  ts::app::add_traj_options(cli, o.traj, ts::app::Spelling::kStage);
  cli.add_flag("--no-smoothing", o.traj.no_smoothing,
               "omega_L = omega_A = 0 (the paper's Fig. 18 ablation)");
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
