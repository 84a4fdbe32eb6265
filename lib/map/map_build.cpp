#include "map/map_build.h"
#include "map/scan_insertion.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "core/parse.h"
#include "io/camera_intrinsics.h"
#include "io/camera_profile.h"
#include "io/octomap_io.h"
#include "map/floor_estimate.h"

namespace ts {

namespace {

void require(bool ok, const std::string& option, const std::string& what) {
  if (!ok) throw Error(option, what);
}

bool is_probability(double p) { return p > 0.0 && p < 1.0; }

// Leaf counts and the bounding box of the occupied leaves of `tree`.
void fill_tree_stats(const octomap::OcTree& tree, MapBuildSummary& s) {
  s.resolution = tree.getResolution();
  s.leaves = 0;
  s.occupied_leaves = 0;
  Eigen::Vector3d lo =
      Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    ++s.leaves;
    if (!tree.isNodeOccupied(*it)) continue;
    ++s.occupied_leaves;
    const double half = 0.5 * it.getSize();
    const Eigen::Vector3d c(it.getX(), it.getY(), it.getZ());
    lo = lo.cwiseMin(c - Eigen::Vector3d::Constant(half));
    hi = hi.cwiseMax(c + Eigen::Vector3d::Constant(half));
  }
  if (s.occupied_leaves > 0) {
    s.bbox_min = lo;
    s.bbox_max = hi;
  } else {
    s.bbox_min = s.bbox_max = Eigen::Vector3d::Zero();
  }
}

}  // namespace

void MapBuildOptions::validate() const {
  require(!scans.empty(), "SCANS_DIR", "no scan folder given");
  const OctreeParams& p = octree;
  require(std::isfinite(p.resolution) && p.resolution > 0.0, "--resolution",
          "the voxel size must be > 0 metres");
  require(is_probability(p.prob_hit) && p.prob_hit > 0.5, "--prob-hit",
          "P(occupied | hit) must lie in (0.5, 1)");
  require(is_probability(p.prob_miss) && p.prob_miss < 0.5, "--prob-miss",
          "P(occupied | miss) must lie in (0, 0.5)");
  // The occupancy threshold is 0.5: a clamp on the wrong side of it would
  // make voxels unable to become free (or occupied).
  require(is_probability(p.clamp_min) && p.clamp_min < 0.5, "--clamp-min",
          "the lower clamping threshold must lie in (0, 0.5)");
  require(is_probability(p.clamp_max) && p.clamp_max > 0.5, "--clamp-max",
          "the upper clamping threshold must lie in (0.5, 1)");
  require(std::isfinite(p.max_range), "--max-range", "must be finite");
  require(stride >= 1, "--stride", "the pixel stride must be >= 1");
  require(level_stride >= 1, "--level-stride", "the pixel stride must be >= 1");
  require(std::isfinite(association_tolerance) && association_tolerance > 0.0,
          "--association-tolerance", "must be > 0 seconds");
  require(!std::isnan(from) && !std::isnan(until) && from < until, "--from",
          "the time window needs --from < --until");
  up_axis_rotation(up_axis);  // throws on an unknown axis
  require(!has_world_to_floor || up_axis == "+z", "--world-to-floor",
          "give either --up-axis or --world-to-floor, not both");
  const std::string ext = file_extension(output);
  require(ext == ".ot" || ext == ".bt", output.empty() ? "--output" : output,
          "the output map must end in .ot (full log-odds) or .bt (binary)");
}

Eigen::Matrix3d up_axis_rotation(const std::string& axis) {
  // Written out instead of AngleAxis so that the entries are exactly 0/±1.
  Eigen::Matrix3d r;
  if (axis == "+z") {
    r.setIdentity();
  } else if (axis == "-z") {
    r << 1, 0, 0, 0, -1, 0, 0, 0, -1;  // 180 degrees about x
  } else if (axis == "+y") {
    r << 1, 0, 0, 0, 0, -1, 0, 1, 0;  // +90 degrees about x
  } else if (axis == "-y") {
    r << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // -90 degrees about x
  } else if (axis == "+x") {
    r << 0, 0, -1, 0, 1, 0, 1, 0, 0;  // -90 degrees about y
  } else if (axis == "-x") {
    r << 0, 0, 1, 0, 1, 0, -1, 0, 0;  // +90 degrees about y
  } else {
    throw Error("--up-axis", "unknown up axis '" + axis +
                                 "' (expected +x, -x, +y, -y, +z or -z)");
  }
  return r;
}

Eigen::Isometry3d world_to_floor_transform(const MapBuildOptions& options) {
  if (options.has_world_to_floor) return options.world_to_floor.isometry();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = up_axis_rotation(options.up_axis);
  return t;
}

void set_sensor_model(octomap::OcTree& tree, const OctreeParams& p) {
  tree.setProbHit(p.prob_hit);
  tree.setProbMiss(p.prob_miss);
  tree.setClampingThresMin(p.clamp_min);
  tree.setClampingThresMax(p.clamp_max);
}

double octomap_max_range(const OctreeParams& params, double camera_max_range) {
  // OctoMap's convention: a negative maxrange means unlimited.
  const double max_range =
      params.max_range < 0.0 ? camera_max_range : params.max_range;
  return max_range > 0.0 ? max_range : -1.0;
}

void insert_frame(octomap::OcTree& tree,
                  const std::vector<Eigen::Vector3f>& points,
                  const Eigen::Isometry3d& camera_to_floor, double max_range) {
  octomap::Pointcloud cloud;
  cloud.reserve(points.size());
  for (const Eigen::Vector3f& q : points) {
    const Eigen::Vector3d w = camera_to_floor * q.cast<double>();
    cloud.push_back(static_cast<float>(w.x()), static_cast<float>(w.y()),
                    static_cast<float>(w.z()));
  }
  const Eigen::Vector3d o = camera_to_floor.translation();
  insert_scan(tree, cloud, octomap::point3d(o.x(), o.y(), o.z()), max_range,
              /*lazy_eval=*/true);
}

MapBuildSummary insert_scans(const ScanLog& log, const MapBuildOptions& options,
                             octomap::OcTree& tree) {
  const OctreeParams& p = options.octree;
  if (tree.getResolution() != p.resolution)
    throw Error("--resolution", "the map has a resolution of " +
                                    format_double(tree.getResolution()) +
                                    " m, the options " +
                                    format_double(p.resolution) + " m");
  if (options.stride < 1) throw Error("--stride", "must be >= 1");
  set_sensor_model(tree, p);
  const double max_range = octomap_max_range(
      p, log.has_intrinsics() ? log.intrinsics().max_range : 0.0);
  const Eigen::Isometry3d world_to_floor = world_to_floor_transform(options);

  MapBuildSummary summary;
  const auto& entries = log.entries();
  std::size_t in_window = 0;
  for (const ScanEntry& e : entries)
    if (e.time >= options.from && e.time < options.until) ++in_window;
  Progress progress("inserting frames", in_window);
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const ScanEntry& e = entries[i];
    if (!(e.time >= options.from && e.time < options.until)) {
      ++summary.frames_out_of_window;
      continue;
    }
    if (!e.has_pose) {
      summary.skipped.push_back({e.time, e.file, e.skip_reason});
      log_warning(e.file + ": skipped: " + e.skip_reason);
      progress.step();
      continue;
    }
    const std::vector<Eigen::Vector3f> points =
        log.load_points(i, options.stride);
    // lazy_eval: inner nodes are updated once after the last frame (below)
    // instead of after every voxel update; the leaves are the same.
    insert_frame(tree, points, world_to_floor * e.camera_to_world.isometry(),
                 max_range);
    ++summary.frames_used;
    summary.points_inserted += points.size();
    log_debug(e.file + ": " + std::to_string(points.size()) + " points");
    progress.step();
  }
  tree.updateInnerOccupancy();
  tree.prune();
  progress.finish();
  summary.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  fill_tree_stats(tree, summary);
  return summary;
}

Eigen::Isometry3d level_world_to_floor(const ScanLog& log,
                                       const MapBuildOptions& options,
                                       MapBuildSummary& summary) {
  const Eigen::Isometry3d w2f = world_to_floor_transform(options);
  const double max_range = octomap_max_range(
      options.octree, log.has_intrinsics() ? log.intrinsics().max_range : 0.0);
  const int stride = std::max(options.stride, options.level_stride);
  std::vector<Eigen::Vector3d> points;
  const auto& entries = log.entries();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const ScanEntry& e = entries[i];
    if (!(e.time >= options.from && e.time < options.until) || !e.has_pose)
      continue;
    const Eigen::Isometry3d c2f = w2f * e.camera_to_world.isometry();
    for (const Eigen::Vector3f& q : log.load_points(i, stride)) {
      // Beyond the range OctoMap uses the depth is too noisy to be a
      // surface (those rays only clear space).
      if (max_range > 0.0 && q.norm() > max_range) continue;
      points.push_back(c2f * q.cast<double>());
    }
  }
  if (points.empty())
    throw Error(options.scans,
                "--level: no measured point to find the "
                "floor in");
  // One point per voxel, the mean of the points in it: the density of depth
  // pixels (dense nearby, sparse far away and at grazing angles) would
  // otherwise decide which plane is large, while the means keep the
  // sub-voxel precision that voxel centres lose.
  const double res = options.octree.resolution;
  std::vector<std::pair<std::array<long, 3>, std::size_t>> keyed;
  keyed.reserve(points.size());
  for (std::size_t k = 0; k < points.size(); ++k)
    keyed.push_back({{static_cast<long>(std::floor(points[k].x() / res)),
                      static_cast<long>(std::floor(points[k].y() / res)),
                      static_cast<long>(std::floor(points[k].z() / res))},
                     k});
  std::sort(keyed.begin(), keyed.end());
  std::vector<Eigen::Vector3d> means;
  for (std::size_t a = 0; a < keyed.size();) {
    std::size_t b = a;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (; b < keyed.size() && keyed[b].first == keyed[a].first; ++b)
      sum += points[keyed[b].second];
    means.push_back(sum / static_cast<double>(b - a));
    a = b;
  }
  const FloorEstimate est = estimate_floor(means, res, {}, options.scans);
  Eigen::Isometry3d level = Eigen::Isometry3d::Identity();
  level.linear() =
      Eigen::Quaterniond::FromTwoVectors(est.normal, Eigen::Vector3d::UnitZ())
          .toRotationMatrix();
  level.translation() = Eigen::Vector3d(0, 0, -(level * est.centroid).z());
  const Eigen::Isometry3d result = level * w2f;
  summary.levelled = true;
  summary.level_tilt_deg = est.tilt_deg;
  summary.level_normal = est.normal;
  summary.level_floor_z = est.plane_z;
  summary.level_spread = est.spread;
  summary.world_to_floor = Pose3D::from_isometry(result);
  log_info(options.scans + ": levelled a floor tilted by " +
           format_double(est.tilt_deg) +
           " deg at z = " + format_double(est.plane_z) + " m");
  return result;
}

MapBuildSummary build_map(const MapBuildOptions& options) {
  options.validate();
  check_not_input(options.output, {options.map_in, options.intrinsics});
  // Opened first so that a missing output folder fails before the work.
  AtomicFile out(options.output);

  ScanLogOptions log_options;
  log_options.association_tolerance = options.association_tolerance;
  if (!options.intrinsics.empty())
    log_options.intrinsics = load_camera_intrinsics(options.intrinsics);
  const ScanLog log = ScanLog::open(options.scans, log_options);

  std::unique_ptr<octomap::OcTree> tree;
  if (!options.map_in.empty()) {
    OctreeFile previous = read_octree(options.map_in);
    if (previous.tree->getResolution() != options.octree.resolution)
      throw Error(options.map_in,
                  "has a resolution of " +
                      format_double(previous.tree->getResolution()) +
                      " m but --resolution is " +
                      format_double(options.octree.resolution) +
                      " m; pass the map's resolution");
    tree = std::move(previous.tree);
  } else {
    tree = std::make_unique<octomap::OcTree>(options.octree.resolution);
  }

  MapBuildSummary level;
  MapBuildOptions used = options;
  if (options.level) {
    used.world_to_floor =
        Pose3D::from_isometry(level_world_to_floor(log, options, level));
    used.has_world_to_floor = true;
    used.up_axis = "+z";
  }
  MapBuildSummary summary = insert_scans(log, used, *tree);
  if (level.levelled) {
    summary.levelled = true;
    summary.level_tilt_deg = level.level_tilt_deg;
    summary.level_normal = level.level_normal;
    summary.level_floor_z = level.level_floor_z;
    summary.level_spread = level.level_spread;
    summary.world_to_floor = level.world_to_floor;
  }
  summary.output = options.output;
  if (summary.frames_used == 0) {
    // A map without a single frame in it is never what was asked for (a
    // misnamed folder, a time window that misses the log, poses that pair
    // with nothing); fail instead of writing an empty map.
    std::ostringstream why;
    why << "no usable frame: " << log.entries().size() << " frames";
    if (summary.frames_out_of_window > 0)
      why << ", " << summary.frames_out_of_window << " outside --from/--until";
    if (!summary.skipped.empty())
      why << ", " << summary.skipped.size() << " without a pose ("
          << summary.skipped.front().reason << ")";
    throw Error(options.scans, why.str());
  }
  {
    std::ostringstream msg;
    msg << summary.frames_used << " frames, " << summary.points_inserted
        << " points in " << summary.seconds << " s";
    if (summary.seconds > 0)
      msg << " (" << summary.frames_used / summary.seconds << " frames/s)";
    log_info(msg.str());
  }
  if (file_extension(options.output) == ".bt")
    write_octree_binary(out.stream(), *tree, options.provenance);
  else
    write_octree(out.stream(), *tree, options.provenance);
  out.commit();
  return summary;
}

std::string MapBuildSummary::to_json() const {
  nlohmann::ordered_json j;
  j["output"] = output;
  j["frames_used"] = frames_used;
  j["frames_skipped"] = skipped.size();
  j["frames_out_of_window"] = frames_out_of_window;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const SkippedFrame& s : skipped)
    list.push_back({{"time", s.time}, {"file", s.file}, {"reason", s.reason}});
  j["skipped"] = list;
  j["points_inserted"] = points_inserted;
  j["leaves"] = leaves;
  j["occupied_leaves"] = occupied_leaves;
  j["resolution"] = resolution;
  if (levelled) {
    const Pose3D& p = world_to_floor;
    char w2f[256];
    std::snprintf(w2f, sizeof w2f, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g",
                  p.translation.x(), p.translation.y(), p.translation.z(),
                  p.rotation.x(), p.rotation.y(), p.rotation.z(),
                  p.rotation.w());
    j["level"] = {
        {"tilt_deg", level_tilt_deg},
        {"normal", {level_normal.x(), level_normal.y(), level_normal.z()}},
        {"floor_z", level_floor_z},
        {"spread", level_spread},
        {"world_to_floor", w2f}};
  } else {
    j["level"] = nullptr;
  }
  if (occupied_leaves > 0) {
    j["bbox"] = {{"frame", "floor"},
                 {"min", {bbox_min.x(), bbox_min.y(), bbox_min.z()}},
                 {"max", {bbox_max.x(), bbox_max.y(), bbox_max.z()}}};
  } else {
    j["bbox"] = nullptr;
  }
  return j.dump(2);
}

}  // namespace ts
