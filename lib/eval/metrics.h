#pragma once
// eval: the metrics of one explore run against its scene's ground truth
// (§7.1, DESIGN.md §6), written as metrics.json (docs/formats.md "Run
// metrics"). The pieces are library functions explore also calls every time
// step: surface_coverage (coverage.h), path_metrics (path_metrics.h),
// compare_meshes (mesh_metrics.h), frame_to_model_icp (icp_rmse.h).
//
// A run folder holds map.ot (floor frame), mesh.ply (fused mesh, floor
// frame), path.tum (robot base, z = 0), camera.tum, timeline.csv
// (io/timeline_csv.h) and optionally scans/ (TUM RGB-D; then the ICP RMSE
// is measured).
//
// Time and travel to 90 % and 99 % coverage: the robot time (timeline
// time_s, s, the run's clock from 0 at the start pose) and the path length
// so far (travel_m) at the end of the first time step whose timeline
// `coverage` (strict) is >= 0.9 (0.99); null when no step reaches it. The
// timeline's `coverage_normal` column gives the normal-tolerance series
// (null for the steps that did not measure it).

#include <string>

#include "eval/icp_rmse.h"
#include "eval/mesh_metrics.h"
#include "eval/observable.h"

namespace ts {

struct EvalOptions {
  std::string scene;   // scene-gen folder (or its scene.json)
  std::string run;     // run folder
  std::string output;  // metrics.json
  // Optional point cloud (.ply, binary) of the centres of the ground-truth
  // voxels neither coverage rate counts (floor frame, m): the missed ones
  // the map holds as free first, then the unknown ones. Empty: none.
  std::string missed;
  // Top of the ground-truth band, metres; 0: the scene's robot_height (its
  // floor map's band). The band's bottom is the scene's epsilon.
  double robot_height = 0.0;
  // The robot profile (name or path) whose camera poses decide which
  // voxels are observable (observable.h); empty: the run's run.json
  // "robot", else "fetch".
  std::string robot;
  bool observable = true;  // compute coverage_observable (observable.h)
  ObservableOptions observable_options;
  double resample_dt = 0.4;  // s, angular acceleration (path_metrics.h)
  MeshCompareOptions mesh;
  bool icp = true;  // measure the ICP RMSE when the run has scans/
  IcpOptions icp_options;
  std::string provenance;

  // Throws ts::Error(<option>, ...) on a missing scene, run or output, a
  // negative robot height, dt <= 0, or invalid mesh / ICP options.
  void validate() const;
};

// Reads everything (all inputs are checked before any output is made),
// computes the metrics, writes `output` atomically (never over an input)
// and returns the JSON text written (one line). Throws ts::Error naming
// the file on a missing or malformed input.
std::string evaluate_run(const EvalOptions& options);

}  // namespace ts
