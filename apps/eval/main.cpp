// eval: the metrics of an explore run against its scene's ground truth
// (§7.1; lib/eval/metrics.h): coverage of the ground-truth surface voxels
// (strict, and with one voxel of tolerance along the surface normal), time
// and travel to 90 % / 99 % coverage, travel, scanning time, mean absolute
// angular acceleration of the path, degenerate points and compute times over
// time, mesh accuracy and completeness, frame-to-model ICP RMSE. Writes
// metrics.json and prints it.
//
//   eval --scene SCENE_DIR --run RUN_DIR -o metrics.json

#include <iostream>

#include "common/tool.h"
#include "eval/metrics.h"

int main(int argc, char** argv) {
  ts::app::Tool tool(
      "eval",
      "Evaluate an explore run folder (map.ot, mesh.ply, path.tum, "
      "camera.tum, timeline.csv, optional scans/) against a scene-gen "
      "scene: coverage rate of the ground-truth surface voxels below the "
      "robot height (paper §7.1) - 'coverage': the voxel itself observed "
      "occupied (strict); 'coverage_normal_tolerance': it or one of its two "
      "neighbours along the surface normal - with the robot time and travel "
      "to 90 % and 99 % (strict) coverage, travel distance, scanning time, "
      "mean "
      "absolute angular acceleration of the robot path, the timeline's "
      "curves and compute times (Table 2), mesh accuracy and completeness "
      "(% within a threshold) and the RMSE of frame-to-model ICP. Writes "
      "metrics.json and prints it.");
  ts::EvalOptions o;
  bool no_icp = false;
  CLI::App& cli = tool.cli();
  cli.option_defaults()->always_capture_default();
  cli.add_option("--scene", o.scene, "Scene folder of scene-gen (scene.json)")
      ->required();
  cli.add_option("--run", o.run, "Run folder written by explore")->required();
  cli.add_option("-o,--output", o.output, "Metrics to write (.json)")
      ->required();
  cli.add_option("--missed", o.missed,
                 "Also write the centres of the ground-truth voxels neither "
                 "coverage rate counts (.ply; map-free ones first)");
  cli.add_option("--robot", o.robot,
                 "Robot profile (name or path) whose camera poses decide which "
                 "voxels are observable; default: the run's (run.json), else "
                 "fetch");
  bool no_observable = false;
  cli.add_flag("--no-observable", no_observable,
               "Skip coverage_observable (the strict rate over the voxels "
               "some camera pose of the robot can see)");
  cli.add_option("--robot-height", o.robot_height,
                 "Top of the ground-truth band (m); 0: the scene's "
                 "robot_height");
  cli.add_option("--resample-dt", o.resample_dt,
                 "Time step of the uniform resampling of the path for the "
                 "angular acceleration (s)");
  cli.add_option("--sample-spacing", o.mesh.spacing,
                 "Spacing of the surface samples of both meshes (m)");
  cli.add_option("--threshold", o.mesh.threshold,
                 "Accuracy / completeness threshold (m)");
  cli.add_flag("--no-icp", no_icp, "Skip the ICP RMSE even with scans/");
  cli.add_option("--icp-frames", o.icp_options.frames,
                 "Frames registered by ICP (evenly spaced)");
  cli.add_option("--icp-stride", o.icp_options.pixel_stride,
                 "Depth pixel stride of the ICP frames");
  cli.add_option("--icp-max-distance", o.icp_options.max_correspondence,
                 "ICP correspondence and inlier distance (m)");
  cli.add_option("--icp-iterations", o.icp_options.max_iterations,
                 "ICP iterations at most");
  return tool.main(
      argc, argv,
      [&] {
        o.icp = !no_icp;
        o.observable = !no_observable;
        o.validate();
      },
      [&] {
        o.provenance = tool.provenance();
        std::cout << ts::evaluate_run(o) << '\n';
      });
}
