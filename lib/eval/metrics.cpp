#include "eval/metrics.h"

#include <octomap/OcTree.h>
#include <sys/stat.h>

#include <cmath>
#include <fstream>
#include <optional>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/parse.h"
#include "eval/coverage.h"
#include "eval/path_metrics.h"
#include "io/mesh.h"
#include "io/camera_profile.h"
#include "io/robot_profile.h"
#include "io/floor_map.h"
#include "io/octomap_io.h"
#include "io/point_cloud.h"
#include "io/scene_info.h"
#include "io/timeline_csv.h"
#include "io/tum_trajectory.h"

namespace ts {

namespace {

using Json = nlohmann::ordered_json;

bool is_dir(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

bool exists(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0;
}

// JSON has no infinity: non-finite numbers become null.
Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json stats_json(const DistanceStats& s) {
  Json j;
  j["samples"] = s.samples;
  j["area_m2"] = number(s.area_m2);
  j["mean_m"] = number(s.mean);
  j["rms_m"] = number(s.rms);
  j["median_m"] = number(s.median);
  j["p90_m"] = number(s.p90);
  j["max_m"] = number(s.max);
  j["within_fraction"] = number(s.within);
  return j;
}

// Mean and maximum of one compute-time column of the timeline.
Json time_stats(const std::vector<TimelineRow>& rows,
                double TimelineRow::*field) {
  double sum = 0.0, max = 0.0;
  for (const TimelineRow& r : rows) {
    sum += r.*field;
    max = std::max(max, r.*field);
  }
  Json j;
  j["mean_ms"] = rows.empty() ? 0.0 : sum / rows.size();
  j["max_ms"] = max;
  return j;
}

// Robot time and travel at the end of the first step reaching `level`.
void time_to(const std::vector<TimelineRow>& rows, double level, Json& c,
             const std::string& percent) {
  Json time = nullptr, travel = nullptr;
  for (const TimelineRow& r : rows)
    if (r.coverage >= level) {
      time = r.time_s;
      travel = r.travel_m;
      break;
    }
  c["time_to_" + percent + "_s"] = time;
  c["travel_to_" + percent + "_m"] = travel;
}

}  // namespace

void EvalOptions::validate() const {
  if (scene.empty()) throw Error("--scene", "is required");
  if (run.empty()) throw Error("--run", "is required");
  if (output.empty()) throw Error("--output", "is required");
  if (!missed.empty() && file_extension(missed) != ".ply")
    throw Error("--missed", "must name a .ply file");
  if (!std::isfinite(robot_height) || robot_height < 0.0)
    throw Error("--robot-height", "must be >= 0 (0: the scene's)");
  if (!(resample_dt > 0.0) || !std::isfinite(resample_dt))
    throw Error("--resample-dt", "must be > 0 s");
  if (!(mesh.spacing > 0.0) || !std::isfinite(mesh.spacing))
    throw Error("--sample-spacing", "must be > 0 m");
  if (!(mesh.threshold > 0.0) || !std::isfinite(mesh.threshold))
    throw Error("--threshold", "must be > 0 m");
  icp_options.validate();
  observable_options.validate();
}

std::string evaluate_run(const EvalOptions& o) {
  o.validate();
  // Inputs: every file is found and parsed before anything is computed.
  const std::string scene_json =
      is_dir(o.scene) ? o.scene + "/scene.json" : o.scene;
  const SceneInfo scene = read_scene_info(scene_json);
  const std::string scene_mesh = resolve_beside(scene_json, scene.mesh_file);
  if (!is_dir(o.run)) throw Error(o.run, "run folder not found");
  const std::string map_path = o.run + "/map.ot";
  const std::string mesh_path = o.run + "/mesh.ply";
  const std::string path_path = o.run + "/path.tum";
  const std::string camera_path = o.run + "/camera.tum";
  const std::string timeline_path = o.run + "/timeline.csv";
  const std::string scans_path = o.run + "/scans";
  for (const std::string& f :
       {map_path, mesh_path, path_path, camera_path, timeline_path})
    if (!exists(f)) throw Error(f, "missing from the run folder");
  check_not_input(o.output, {scene_json, scene_mesh, map_path, mesh_path,
                             path_path, camera_path, timeline_path});
  if (!o.missed.empty())
    check_not_input(o.missed, {scene_json, scene_mesh, map_path, mesh_path,
                               path_path, camera_path, timeline_path,
                               o.output});
  AtomicFile out(o.output);  // a bad output folder fails before the work
  std::optional<AtomicFile> missed_out;
  if (!o.missed.empty()) missed_out.emplace(o.missed);

  const TriangleMesh truth_mesh = read_mesh(scene_mesh);
  const OctreeFile map = read_octree(map_path);
  const TriangleMesh fused = read_mesh(mesh_path);
  const std::vector<StampedPose> path = read_tum(path_path);
  const std::vector<StampedPose> camera = read_tum(camera_path);
  // The robot: given, or the run's (run.json, which explore writes last).
  std::string robot_name = o.robot;
  if (robot_name.empty() && exists(o.run + "/run.json")) {
    try {
      std::ifstream in(o.run + "/run.json");
      const Json r = Json::parse(in);
      if (r.contains("robot") && r["robot"].is_string())
        robot_name = r["robot"].get<std::string>();
    } catch (const std::exception&) {
      throw Error(o.run + "/run.json", "not a JSON run summary");
    }
  }
  if (robot_name.empty()) robot_name = "fetch";
  std::optional<RobotProfile> robot;
  std::optional<CameraProfile> camera_profile;
  std::optional<FloorMap> truth_floor;
  if (o.observable) {
    robot = load_robot_profile(robot_name);
    camera_profile = load_camera_profile(robot->camera);
    truth_floor = read_floor_map(resolve_beside(scene_json, scene.floor_map_file));
  }
  const Timeline timeline = read_timeline(timeline_path);
  const bool with_scans = o.icp && is_dir(scans_path);
  std::optional<ScanLog> scans;
  if (with_scans) scans = ScanLog::open(scans_path);

  // Coverage of the final map.
  SurfaceVoxelOptions sv;
  sv.resolution = map.tree->getResolution();
  sv.epsilon = scene.epsilon;
  sv.robot_height = o.robot_height > 0.0 ? o.robot_height : scene.robot_height;
  sv.start = scene.start.position();
  GroundTruthSurface truth;
  try {
    truth = ground_truth_surface(truth_mesh, sv);
  } catch (const Error& e) {
    throw Error(scene_json, e.what());
  }
  std::vector<VoxelState> states;
  try {
    states = coverage_states(*map.tree, truth);
  } catch (const Error& e) {
    throw Error(map_path, e.what());
  }
  const CoverageRates cov = count_coverage(states);
  std::optional<Observability> seen;
  if (o.observable) {
    try {
      seen = observable_voxels(truth_mesh, truth, *truth_floor, *robot,
                               *camera_profile, sv.start,
                               o.observable_options);
    } catch (const Error& e) {
      throw Error(scene_json, e.what());
    }
  }

  const PathMetrics pm = path_metrics(path, o.resample_dt, path_path);
  // Completeness over the reference inside the ground-truth voxels.
  const double r = truth.resolution;
  auto in_truth = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3i v(static_cast<int>(std::floor(p.x() / r)),
                            static_cast<int>(std::floor(p.y() / r)),
                            static_cast<int>(std::floor(p.z() / r)));
    return std::binary_search(
        truth.voxels.begin(), truth.voxels.end(), v,
        [](const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
          return std::lexicographical_compare(a.data(), a.data() + 3, b.data(),
                                              b.data() + 3);
        });
  };
  const MeshComparison mc = compare_meshes(truth_mesh, fused, o.mesh, in_truth);

  Json j;
  j["format"] = "tensorscan-metrics";
  j["version"] = 1;
  j["provenance"] = o.provenance;
  j["scene"] = o.scene;
  j["run"] = o.run;
  Json& c = j["coverage"];  // strict: the voxel itself occupied
  c["rate"] = cov.strict.rate();
  c["observed_voxels"] = cov.strict.observed;
  c["ground_truth_voxels"] = cov.strict.total;
  c["resolution_m"] = r;
  c["band_m"] = {sv.epsilon, sv.robot_height};
  time_to(timeline.rows, 0.9, c, "90");
  time_to(timeline.rows, 0.99, c, "99");
  Json& cn = j["coverage_normal_tolerance"];  // or one step along the normal
  cn["rate"] = cov.normal.rate();
  cn["observed_voxels"] = cov.normal.observed;
  cn["ground_truth_voxels"] = cov.normal.total;
  // Strict over the voxels some camera pose of the robot can see (an extra
  // figure beside the headline rate; observable.h).
  if (seen) {
    const CoverageCount oc = observable_coverage(states, *seen);
    Json& co = j["coverage_observable"];
    co["rate"] = oc.rate();
    co["observed_voxels"] = oc.observed;
    co["observable_voxels"] = oc.total;
    co["robot"] = robot_name;
    co["base_positions"] = seen->base_positions;
    co["camera_centres"] = seen->camera_centres;
    // The observable voxels the strict rate misses, by the map's state of
    // the voxel: what the explorer could have seen and did not.
    std::size_t by_state[4] = {0, 0, 0, 0};
    for (std::size_t q = 0; q < states.size() && q < seen->observable.size();
         ++q)
      if (seen->observable[q]) ++by_state[static_cast<int>(states[q])];
    Json& om = co["missed"];
    om["normal_only_voxels"] = by_state[int(VoxelState::kNormalOnly)];
    om["free_voxels"] = by_state[int(VoxelState::kMissedFree)];
    om["unknown_voxels"] = by_state[int(VoxelState::kMissedUnknown)];
  } else {
    j["coverage_observable"] = nullptr;
  }
  // The voxels neither rate counts, by the map's state of the voxel itself.
  Json& cm = j["coverage_missed"];
  cm["free_voxels"] = cov.missed_free;
  cm["unknown_voxels"] = cov.missed_unknown;
  Json& p = j["path"];
  p["poses"] = pm.poses;
  p["travel_m"] = pm.travel_m;
  p["scanning_time_s"] = pm.duration_s;
  p["mean_speed_mps"] = pm.mean_speed;
  p["mean_abs_angular_acceleration_rad_s2"] = pm.mean_abs_angular_acceleration;
  p["resample_dt_s"] = pm.resample_dt;
  p["angular_samples"] = pm.angular_samples;
  Json& cam = j["camera"];
  cam["poses"] = camera.size();
  cam["travel_m"] = path_length_3d(camera);
  cam["duration_s"] =
      camera.empty() ? 0.0 : camera.back().time - camera.front().time;
  Json& rec = j["reconstruction"];
  rec["threshold_m"] = mc.threshold;
  rec["sample_spacing_m"] = o.mesh.spacing;
  rec["accuracy"] = stats_json(mc.accuracy);
  rec["completeness"] = stats_json(mc.completeness);
  if (with_scans) {
    const IcpResult icp = frame_to_model_icp(*scans, fused, o.icp_options);
    Json& i = j["icp"];
    i["frames"] = icp.frames;
    i["mean_rmse_m"] = icp.mean_rmse;
    i["max_rmse_m"] = icp.max_rmse;
    i["mean_inlier_fraction"] = icp.mean_inlier_fraction;
    i["mean_translation_m"] = icp.mean_translation;
    i["mean_rotation_deg"] = icp.mean_rotation_deg;
    i["max_correspondence_m"] = o.icp_options.max_correspondence;
    i["pixel_stride"] = o.icp_options.pixel_stride;
  } else {
    j["icp"] = nullptr;
  }
  Json& t = j["timeline"];
  const std::vector<TimelineRow>& rows = timeline.rows;
  t["steps"] = rows.size();
  Json times = Json::array(), coverage = Json::array(), entropy = Json::array(),
       degenerate = Json::array(), wedges = Json::array(),
       trisectors = Json::array(), normal = Json::array();
  for (const TimelineRow& row : rows) {
    times.push_back(row.time_s);
    coverage.push_back(row.coverage);
    // -1: the step's normal-tolerance coverage was not measured (older
    // timelines): null.
    normal.push_back(row.coverage_normal >= 0.0 ? Json(row.coverage_normal)
                                                : Json(nullptr));
    entropy.push_back(row.entropy_bits);
    degenerate.push_back(row.degenerate_points);
    wedges.push_back(row.wedges);
    trisectors.push_back(row.trisectors);
  }
  t["time_s"] = times;
  t["coverage"] = coverage;
  t["coverage_normal_tolerance"] = normal;
  t["entropy_bits"] = entropy;
  t["degenerate_points"] = degenerate;
  t["wedges"] = wedges;
  t["trisectors"] = trisectors;
  Json& ms = t["compute"];
  ms["field"] = time_stats(rows, &TimelineRow::field_ms);
  ms["path"] = time_stats(rows, &TimelineRow::path_ms);
  ms["trajectory"] = time_stats(rows, &TimelineRow::trajectory_ms);
  ms["other"] = time_stats(rows, &TimelineRow::other_ms);

  if (missed_out) {
    // The centres of the missed voxels (floor frame, m), free ones first.
    PointList points;
    for (VoxelState want :
         {VoxelState::kMissedFree, VoxelState::kMissedUnknown})
      for (std::size_t q = 0; q < states.size(); ++q)
        if (states[q] == want)
          points.push_back(
              ((truth.voxels[q].cast<double>().array() + 0.5) * r)
                  .matrix()
                  .cast<float>());
    write_ply(missed_out->stream(), points);
  }

  const std::string text = j.dump();
  out.stream() << text << '\n';
  if (missed_out) missed_out->commit();
  out.commit();
  return text;
}

}  // namespace ts
