#include "map/info_gain.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <utility>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "core/parse.h"
#include "io/camera_profile.h"
#include "io/octomap_io.h"
#include "io/topology_json.h"

namespace ts {

double edge_cost(double mean_gain) {
  return 1.0 / std::max(mean_gain, kMinEdgeGain);
}

void InfoGainOptions::validate() const {
  view.validate();
  if (!std::isfinite(robot_height) || robot_height < 0.0)
    throw Error("--robot-height", "must be >= 0 (0: the robot profile's)");
  if (!std::isfinite(sample_spacing) || !(sample_spacing > 0.0))
    throw Error("--sample-spacing", "must be > 0");
  if (yaws < 1 || yaws > 360) throw Error("--yaws", "must be in [1, 360]");
  if (heights < 1 || heights > 50)
    throw Error("--heights", "must be in [1, 50]");
  if (pitches < 1 || pitches > 90)
    throw Error("--pitches", "must be in [1, 90]");
}

namespace {

// n values evenly spread over [lo, hi], ends included; the middle for n = 1.
std::vector<double> spread(double lo, double hi, int n) {
  if (n == 1) return {0.5 * (lo + hi)};
  std::vector<double> v;
  for (int k = 0; k < n; ++k) v.push_back(lo + (hi - lo) * k / (n - 1));
  return v;
}

}  // namespace

std::vector<GainView> candidate_views(const RobotProfile& robot,
                                      const InfoGainOptions& options) {
  options.validate();
  std::vector<double> heights, pitches;
  if (robot.mounting == CameraMounting::kEyeInHand) {
    if (!robot.workspace)
      throw Error(robot.name, "an eye-in-hand robot needs a workspace");
    const ArmWorkspace& w = *robot.workspace;
    heights = spread(w.min_height, w.max_height, options.heights);
    pitches = spread(w.min_pitch, w.max_pitch, options.pitches);
  } else {
    heights = {robot.mount.position.z()};
    pitches = {robot.mount.pitch};
  }
  std::vector<GainView> views;
  for (int k = 0; k < options.yaws; ++k) {
    const double yaw = 2.0 * M_PI * k / options.yaws;
    for (double h : heights)
      for (double p : pitches) views.push_back({h, yaw, p});
  }
  return views;
}

std::vector<Eigen::Vector2d> edge_samples(
    const std::vector<Eigen::Vector2d>& polyline, double spacing) {
  if (!(spacing > 0.0)) throw Error("--sample-spacing", "must be > 0");
  if (polyline.empty()) return {};
  std::vector<double> s(polyline.size(), 0.0);  // arc length at each vertex
  for (std::size_t k = 1; k < polyline.size(); ++k)
    s[k] = s[k - 1] + (polyline[k] - polyline[k - 1]).norm();
  const double length = s.back();
  if (!(length > 0.0)) return {polyline.front()};
  const int n =
      std::max(1, static_cast<int>(std::ceil(length / spacing - 1e-9)));
  std::vector<Eigen::Vector2d> out;
  out.reserve(n + 1);
  std::size_t seg = 1;
  for (int k = 0; k <= n; ++k) {
    if (k == n) {
      out.push_back(polyline.back());
      break;
    }
    const double target = length * k / n;
    while (seg + 1 < polyline.size() && s[seg] < target) ++seg;
    const double l = s[seg] - s[seg - 1];
    const double t =
        l > 0.0 ? std::clamp((target - s[seg - 1]) / l, 0.0, 1.0) : 0.0;
    out.push_back(polyline[seg - 1] + t * (polyline[seg] - polyline[seg - 1]));
  }
  return out;
}

double mean_edge_gain(const std::vector<double>& g) {
  if (g.empty()) return 0.0;
  if (g.size() == 1) return g[0];
  double sum = 0.5 * (g.front() + g.back());
  for (std::size_t k = 1; k + 1 < g.size(); ++k) sum += g[k];
  return sum / static_cast<double>(g.size() - 1);
}

namespace {

std::vector<Pose3D> view_poses(const std::vector<GainView>& views,
                               const Eigen::Vector2d& p, double floor_z) {
  std::vector<Pose3D> poses;
  poses.reserve(views.size());
  for (const GainView& v : views)
    poses.push_back(optical_pose(
        Eigen::Vector3d(p.x(), p.y(), floor_z + v.height), v.yaw, v.pitch));
  return poses;
}

}  // namespace

double point_gain(const EntropyVolume& volume, const CameraIntrinsics& camera,
                  const std::vector<GainView>& views,
                  const Eigen::Vector2d& p) {
  return point_gains(volume, camera, views, {p})[0];
}

std::vector<double> point_gains(const EntropyVolume& volume,
                                const CameraIntrinsics& camera,
                                const std::vector<GainView>& views,
                                const std::vector<Eigen::Vector2d>& points) {
  if (views.empty()) throw Error("", "the point gain needs at least one view");
  if (points.empty()) return {};
  const double floor_z = volume.options().floor_z;
  std::vector<Pose3D> poses;
  poses.reserve(points.size() * views.size());
  for (const Eigen::Vector2d& p : points) {
    const std::vector<Pose3D> v = view_poses(views, p, floor_z);
    poses.insert(poses.end(), v.begin(), v.end());
  }
  return best_view_qualities(volume, camera, poses, views.size());
}

InfoGainSummary compute_info_gain(const EntropyVolume& volume,
                                  const CameraIntrinsics& camera,
                                  const std::vector<GainView>& views,
                                  double sample_spacing, TopologyGraph* graph) {
  if (views.empty()) throw Error("", "info gain needs at least one view");
  // Distinct sample positions (edges sharing a node share its samples).
  std::map<std::pair<double, double>, int> index;
  std::vector<Eigen::Vector2d> points;
  std::vector<std::vector<int>> edge_points(graph->edges.size());
  InfoGainSummary s;
  for (std::size_t e = 0; e < graph->edges.size(); ++e) {
    TopoEdge& edge = graph->edges[e];
    edge.samples = edge_samples(edge.polyline, sample_spacing);
    for (const Eigen::Vector2d& p : edge.samples) {
      const auto it =
          index.emplace(std::make_pair(p.x(), p.y()), points.size()).first;
      if (it->second == static_cast<int>(points.size())) points.push_back(p);
      edge_points[e].push_back(it->second);
    }
    s.samples += static_cast<int>(edge.samples.size());
  }
  const std::vector<double> gain = point_gains(volume, camera, views, points);
  s.edges = static_cast<int>(graph->edges.size());
  s.unique_points = static_cast<int>(points.size());
  s.views_per_point = static_cast<int>(views.size());
  double sum = 0.0;
  for (std::size_t e = 0; e < graph->edges.size(); ++e) {
    TopoEdge& edge = graph->edges[e];
    edge.sample_gain.clear();
    for (int k : edge_points[e]) edge.sample_gain.push_back(gain[k]);
    edge.mean_gain = mean_edge_gain(edge.sample_gain);
    edge.cost = edge_cost(edge.mean_gain);
    sum += edge.mean_gain;
    s.max_gain = std::max(s.max_gain, edge.mean_gain);
    s.zero_gain_edges += edge.mean_gain < kMinEdgeGain;
  }
  for (double g : gain) s.max_sample_gain = std::max(s.max_sample_gain, g);
  s.mean_gain = s.edges ? sum / s.edges : 0.0;
  return s;
}

std::string info_gain_file(const std::string& map_path,
                           const std::string& topo_path,
                           const std::string& output,
                           const std::string& robot_name,
                           const InfoGainOptions& options,
                           const std::string& provenance) {
  options.validate();
  if (file_extension(output) != ".json")
    throw Error(output, "the output must be a .json file");
  check_not_input(output, {map_path, topo_path});
  const RobotProfile robot = load_robot_profile(robot_name);
  const CameraProfile camera = load_camera_profile(
      options.camera.empty() ? robot.camera : options.camera);
  const OctreeFile map = read_octree(map_path);
  TopologyGraph graph = read_topology_json(topo_path);
  ViewQualityOptions view = options.view;
  view.robot_height =
      options.robot_height > 0.0 ? options.robot_height : robot.height;
  const EntropyVolume volume(*map.tree, view);
  const std::vector<GainView> views = candidate_views(robot, options);
  log_debug("entropy volume " + std::to_string(volume.size().x()) + " x " +
            std::to_string(volume.size().y()) + " x " +
            std::to_string(volume.size().z()) + " voxels; " +
            std::to_string(views.size()) + " views per sample");
  const InfoGainSummary s = compute_info_gain(volume, camera.intrinsics, views,
                                              options.sample_spacing, &graph);
  graph.provenance = graph.provenance.empty()
                         ? provenance
                         : provenance + " | " + graph.provenance;
  write_topology_json(output, graph);

  nlohmann::ordered_json j;
  j["output"] = output;
  j["robot"] = robot.name;
  j["camera"] = camera.name;
  j["edges"] = s.edges;
  j["samples"] = s.samples;
  j["unique_points"] = s.unique_points;
  j["views_per_point"] = s.views_per_point;
  j["mean_gain"] = s.mean_gain;
  j["max_gain"] = s.max_gain;
  j["max_sample_gain"] = s.max_sample_gain;
  j["zero_gain_edges"] = s.zero_gain_edges;
  const Eigen::Vector3i n = volume.size();
  j["volume"] = {{"size", {n.x(), n.y(), n.z()}},
                 {"resolution", volume.resolution()},
                 {"band_z", {volume.band_min_z(), volume.band_max_z()}}};
  j["total_entropy_bits"] = volume.total_entropy();
  return j.dump(2);
}

}  // namespace ts
