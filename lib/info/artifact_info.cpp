#include "info/artifact_info.h"

#include <octomap/OcTree.h>
#include <sys/stat.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "core/parse.h"
#include "io/camera_intrinsics.h"
#include "io/constraints_csv.h"
#include "io/format_table.h"
#include "io/mesh.h"
#include "io/octomap_io.h"
#include "io/path_events_json.h"
#include "io/route_json.h"
#include "io/scene_info.h"
#include "io/tfield.h"
#include "io/timeline_csv.h"
#include "io/topology_json.h"
#include "io/tum_trajectory.h"

namespace ts {
namespace {

// ordered_json keeps the keys in the order written, so "path" and "format"
// come first and related keys stay together.
using Json = nlohmann::ordered_json;

constexpr int kIndent = 2;

Json head(const std::string& path, FileFormat format) {
  Json j;
  j["path"] = path;
  j["format"] = format_name(format);
  return j;
}

// The "format" tag of a JSON object file ("" for none, or not JSON), which
// tells the project's .json artifacts apart.
std::string json_format_tag(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  const Json doc = Json::parse(in, nullptr, false);
  if (!doc.is_object() || !doc.contains("format") || !doc["format"].is_string())
    return "";
  return doc["format"].get<std::string>();
}

Json provenance_json(const std::string& provenance) {
  return provenance.empty() ? Json(nullptr) : Json(provenance);
}

template <typename Vec>
Json vec_json(const Vec& v) {
  Json a = Json::array();
  for (Eigen::Index k = 0; k < v.size(); ++k)
    a.push_back(static_cast<double>(v[k]));
  return a;
}

// Running min / max of finite values; null when none was seen.
struct Range {
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  void add(double v) {
    min = std::min(min, v);
    max = std::max(max, v);
  }
  Json json() const {
    if (min > max) return nullptr;
    Json j;
    j["min"] = min;
    j["max"] = max;
    return j;
  }
};

// Axis-aligned box of 3D points; null when there are none.
template <typename Points>
Json bbox_json(const Points& points) {
  if (points.empty()) return nullptr;
  Eigen::Vector3d lo = points.front().template cast<double>();
  Eigen::Vector3d hi = lo;
  for (const auto& p : points) {
    lo = lo.cwiseMin(p.template cast<double>());
    hi = hi.cwiseMax(p.template cast<double>());
  }
  Json j;
  j["min"] = vec_json(lo);
  j["max"] = vec_json(hi);
  return j;
}

Json floor_map_json(const FloorMap& map, const std::string& path) {
  const auto& cells = map.cells;
  std::size_t free = 0, occupied = 0, unknown = 0;
  for (std::int8_t v : cells.data()) {
    if (v == kCellFree)
      ++free;
    else if (v == kCellOccupied)
      ++occupied;
    else if (v == kCellUnknown)
      ++unknown;
  }
  const std::size_t total = cells.size();
  const std::size_t known = total - unknown;
  const std::size_t partial = known - free - occupied;  // scale mode 1..99
  const double cell_area = cells.resolution() * cells.resolution();
  Json j = head(path, FileFormat::kFloorMap);
  j["width"] = cells.width();
  j["height"] = cells.height();
  j["resolution"] = cells.resolution();
  j["origin"] = {cells.origin().x(), cells.origin().y(), map.meta.origin_yaw};
  j["size_m"] = {cells.width() * cells.resolution(),
                 cells.height() * cells.resolution()};
  j["image"] = map.meta.image;
  j["mode"] = map.meta.mode == MapMode::kTrinary
                  ? "trinary"
                  : (map.meta.mode == MapMode::kScale ? "scale" : "raw");
  j["cells"] = {{"total", total},     {"known", known},
                {"free", free},       {"occupied", occupied},
                {"partial", partial}, {"unknown", unknown}};
  j["area_m2"] = {{"total", total * cell_area},
                  {"known", known * cell_area},
                  {"free", free * cell_area},
                  {"occupied", occupied * cell_area},
                  {"unknown", unknown * cell_area}};
  j["provenance"] = provenance_json(map.meta.provenance);
  return j;
}

Json octree_json(const octomap::OcTree& tree, const std::string& provenance,
                 bool binary, const std::string& path) {
  std::size_t leaves = 0, occupied_leaves = 0;
  double known = 0.0, occupied = 0.0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const double s = it.getSize();
    const double volume = s * s * s;
    ++leaves;
    known += volume;
    if (tree.isNodeOccupied(*it)) {
      ++occupied_leaves;
      occupied += volume;
    }
  }
  Json j = head(path, FileFormat::kOctree);
  j["encoding"] =
      binary ? "binary (.bt, maximum likelihood)" : "full (.ot, log-odds)";
  j["resolution"] = tree.getResolution();
  j["tree_depth"] = tree.getTreeDepth();
  j["nodes"] = tree.size();
  j["leaves"] = leaves;
  j["occupied_leaves"] = occupied_leaves;
  j["free_leaves"] = leaves - occupied_leaves;
  if (leaves == 0) {
    j["bbox"] = nullptr;
  } else {
    // getMetricMin/Max only read the tree but are not const in OctoMap.
    auto& t = const_cast<octomap::OcTree&>(tree);
    double x0, y0, z0, x1, y1, z1;
    t.getMetricMin(x0, y0, z0);
    t.getMetricMax(x1, y1, z1);
    j["bbox"] = {{"min", {x0, y0, z0}}, {"max", {x1, y1, z1}}};
  }
  j["volume_m3"] = {
      {"known", known}, {"occupied", occupied}, {"free", known - occupied}};
  j["occupancy_threshold"] = tree.getOccupancyThres();
  j["provenance"] = provenance_json(provenance);
  return j;
}

Json tensor_field_json(const TensorField& field, const std::string& path) {
  Range t11, t12, norm;
  std::size_t non_finite = 0;
  for (const TensorFrame& f : field.frames) {
    for (std::size_t k = 0; k < f.t11.size() && k < f.t12.size(); ++k) {
      const double a = f.t11[k], b = f.t12[k];
      if (!std::isfinite(a) || !std::isfinite(b)) {
        ++non_finite;
        continue;
      }
      t11.add(a);
      t12.add(b);
      norm.add(std::sqrt(a * a + b * b));
    }
  }
  Json j = head(path, FileFormat::kTensorField);
  j["width"] = field.grid.width;
  j["height"] = field.grid.height;
  j["resolution"] = field.grid.resolution;
  j["origin"] = vec_json(field.grid.origin);
  j["frames"] = field.frame_count();
  j["times"] = field.times;
  j["t11"] = t11.json();
  j["t12"] = t12.json();
  j["norm"] = norm.json();  // |T| = sqrt(t11^2 + t12^2), the anisotropy mu
  j["non_finite_cells"] = non_finite;
  j["provenance"] = provenance_json(field.provenance);
  return j;
}

Json vector_field_json(const VectorField& field, const std::string& path) {
  Range vx, vy, norm;
  std::size_t zero = 0;
  for (std::size_t k = 0; k < field.vx.size(); ++k) {
    const double a = field.vx[k], b = field.vy[k];
    vx.add(a);
    vy.add(b);
    norm.add(std::sqrt(a * a + b * b));
    zero += a == 0.0 && b == 0.0;
  }
  Json j = head(path, FileFormat::kVectorField);
  j["width"] = field.grid.width;
  j["height"] = field.grid.height;
  j["resolution"] = field.grid.resolution;
  j["origin"] = vec_json(field.grid.origin);
  j["time"] = field.time;
  j["vx"] = vx.json();
  j["vy"] = vy.json();
  j["norm"] = norm.json();  // |v|
  j["zero_cells"] = zero;   // exactly (0, 0): no direction
  j["provenance"] = provenance_json(field.provenance);
  return j;
}

Json trajectory_json(const std::vector<StampedPose>& poses,
                     const std::string& path) {
  Json j = head(path, FileFormat::kTrajectory);
  j["poses"] = poses.size();
  double length = 0.0;
  std::vector<Eigen::Vector3d> positions;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    positions.push_back(poses[k].pose.translation);
    if (k > 0)
      length +=
          (poses[k].pose.translation - poses[k - 1].pose.translation).norm();
  }
  if (poses.empty()) {
    j["first_time"] = nullptr;
    j["last_time"] = nullptr;
    j["duration_s"] = 0.0;
  } else {
    j["first_time"] = poses.front().time;
    j["last_time"] = poses.back().time;
    j["duration_s"] = poses.back().time - poses.front().time;
  }
  j["path_length_m"] = length;
  j["bbox"] = bbox_json(positions);
  return j;
}

Json intrinsics_json(const CameraIntrinsics& c, const std::string& path) {
  constexpr double kDeg = 180.0 / M_PI;
  Json j = head(path, FileFormat::kJson);
  j["content"] = "camera intrinsics";
  // The keys exactly as the intrinsics file format writes them.
  std::ostringstream text;
  write_intrinsics(text, c);
  j.update(Json::parse(text.str()));
  // Full opening angles; |f| because a negative fy only flips the axis.
  j["fov_deg"] = {2.0 * std::atan(c.width / (2.0 * std::abs(c.fx))) * kDeg,
                  2.0 * std::atan(c.height / (2.0 * std::abs(c.fy))) * kDeg};
  return j;
}

// scene.json of a scene-gen folder: what it describes, counted.
Json scene_json(const SceneInfo& s, const std::string& path) {
  Json j = head(path, FileFormat::kJson);
  j["content"] = "scene";
  j["source"] = s.source;
  j["preset"] = s.preset.empty() ? Json(nullptr) : Json(s.preset);
  j["plan"] = s.plan.empty() ? Json(nullptr) : Json(s.plan);
  j["seed"] = s.seed;
  j["area_m2"] = s.area_m2;
  j["free_area_m2"] = s.free_area_m2;
  j["rooms"] = s.rooms.size();
  j["doors"] = s.doors.size();
  j["walls"] = s.walls.size();
  j["furniture"] = s.furniture.size();
  j["start"] = {{"x", s.start.x}, {"y", s.start.y}, {"yaw", s.start.yaw}};
  j["bbox"] = {{"min", {s.bbox_min.x(), s.bbox_min.y(), s.bbox_min.z()}},
               {"max", {s.bbox_max.x(), s.bbox_max.y(), s.bbox_max.z()}}};
  j["files"] = {{"mesh", s.mesh_file}, {"floor_map", s.floor_map_file}};
  j["provenance"] = s.provenance;
  return j;
}

Json mesh_json(const TriangleMesh& mesh, const std::string& path) {
  Json j = head(path, FileFormat::kMesh);
  j["vertices"] = mesh.vertices.size();
  j["triangles"] = mesh.triangles.size();
  j["bbox"] = bbox_json(mesh.vertices);
  // Edges keyed by their end points' coordinates (sorted), so that a file
  // whose triangles do not share vertex indices is judged by geometry.
  using Key = std::array<float, 6>;
  std::map<Key, int> edges;
  double area = 0.0;
  std::map<long, std::pair<double, double>> up;  // cm bin -> (area, area*z)
  const double cos10 = std::cos(10.0 * M_PI / 180.0);
  for (const Eigen::Vector3i& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3f& a = mesh.vertices[t[k]];
      const Eigen::Vector3f& b = mesh.vertices[t[(k + 1) % 3]];
      Key key{a.x(), a.y(), a.z(), b.x(), b.y(), b.z()};
      if (std::lexicographical_compare(key.begin() + 3, key.end(), key.begin(),
                                       key.begin() + 3))
        key = {b.x(), b.y(), b.z(), a.x(), a.y(), a.z()};
      ++edges[key];
    }
    const Eigen::Vector3d p0 = mesh.vertices[t[0]].cast<double>();
    const Eigen::Vector3d n = (mesh.vertices[t[1]].cast<double>() - p0)
                                  .cross(mesh.vertices[t[2]].cast<double>() - p0);
    const double a2 = n.norm();  // twice the area
    area += 0.5 * a2;
    if (a2 > 0 && n.z() / a2 >= cos10) {
      const double z = (p0.z() + mesh.vertices[t[1]].z() +
                        mesh.vertices[t[2]].z()) / 3.0;
      auto& bin = up[std::lround(z * 100.0)];
      bin.first += 0.5 * a2;
      bin.second += 0.5 * a2 * z;
    }
  }
  std::size_t boundary = 0, non_manifold = 0;
  for (const auto& e : edges) {
    boundary += e.second == 1;
    non_manifold += e.second > 2;
  }
  j["surface_area_m2"] = area;
  j["closed"] = !mesh.triangles.empty() && boundary == 0 && non_manifold == 0;
  j["boundary_edges"] = boundary;
  j["non_manifold_edges"] = non_manifold;
  double extent = 0.0;
  if (!mesh.vertices.empty()) {
    Eigen::Vector3f lo = mesh.vertices[0], hi = lo;
    for (const Eigen::Vector3f& v : mesh.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    extent = static_cast<double>((hi - lo).maxCoeff());
  }
  j["units_guess"] = extent <= 300.0    ? "metres"
                     : extent <= 3000.0 ? "centimetres"
                                        : "millimetres";
  double fullest = 0.0;
  for (const auto& b : up) fullest = std::max(fullest, b.second.first);
  j["floor_z"] = nullptr;
  j["floor_area_m2"] = nullptr;
  for (const auto& b : up)  // ascending height
    if (b.second.first >= 0.5 * fullest) {
      // To the micrometre: the weighted mean carries float noise.
      j["floor_z"] = std::round(b.second.second / b.second.first * 1e6) / 1e6;
      j["floor_area_m2"] = b.second.first;
      break;
    }
  return j;
}

// True when a PLY file's header declares at least one face: a mesh, not a
// point cloud.
bool ply_has_faces(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  for (int n = 0; n < 200 && std::getline(in, line); ++n) {
    if (line.rfind("end_header", 0) == 0) break;
    std::istringstream words(line);
    std::string element, name;
    long count = 0;
    if (words >> element >> name >> count && element == "element" &&
        name == "face")
      return count > 0;
  }
  return false;
}

Json point_cloud_json(const PointList& points, const std::string& path) {
  Json j = head(path, FileFormat::kPointCloud);
  j["points"] = points.size();
  j["bbox"] = bbox_json(points);
  return j;
}

Json depth_image_json(const DepthImage& image, const std::string& path) {
  std::size_t valid = 0;
  Range values;
  for (std::size_t k = 0; k < image.pixels(); ++k) {
    // Scale 1: stored values for 16-bit images, metres for float ones.
    const double v = image.depth_m(k, 1.0);
    if (v == 0.0) continue;
    ++valid;
    values.add(v);
  }
  Json j = head(path, FileFormat::kDepthImage);
  j["width"] = image.width;
  j["height"] = image.height;
  j["valid_pixels"] = valid;
  if (image.is_metric())
    j["metres"] = values.json();  // 32-bit float image: depth in metres
  else
    j["raw"] = values.json();  // stored values; metres = raw / depth_scale
  return j;
}

const char* layout_name(ScanLayout layout) {
  switch (layout) {
    case ScanLayout::kTumRgbd:
      return "tum-rgbd";
    case ScanLayout::kSimple:
      return "simple";
    case ScanLayout::kPointClouds:
      return "point-clouds";
    case ScanLayout::kStampedFiles:
      return "stamped-files";
  }
  return "unknown";
}

Json scan_log_json(const ScanLog& log, const std::string& path) {
  std::size_t with_pose = 0;
  Range time;
  for (const ScanEntry& e : log.entries()) {
    if (e.has_pose) ++with_pose;
    time.add(e.time);
  }
  Json j = head(path, FileFormat::kScanFolder);
  j["layout"] = layout_name(log.layout());
  j["frames"] = log.entries().size();
  j["frames_with_pose"] = with_pose;
  j["time"] = time.json();
  if (log.has_intrinsics()) {
    Json c = intrinsics_json(log.intrinsics(), "");
    c.erase("path");
    c.erase("format");
    c.erase("content");
    j["intrinsics"] = c;
  } else {
    j["intrinsics"] = nullptr;
  }
  return j;
}

std::string known_extensions() {
  std::string out;
  for (const FormatEntry& e : format_table()) {
    if (!out.empty()) out += " ";
    out += e.extension;
  }
  return out;
}

// events.json: the number of events of each type, in time order.
Json path_events_json(const PathEvents& events, const std::string& path) {
  Json j = head(path, FileFormat::kJson);
  j["content"] = "path events";
  j["events"] = events.events.size();
  Json by_type = Json::object();
  for (const PathEvent& e : events.events) {
    const char* name = to_string(e.type);
    by_type[name] = by_type.contains(name) ? by_type[name].get<int>() + 1 : 1;
  }
  j["by_type"] = by_type;
  if (!events.events.empty()) {
    j["first_time"] = events.events.front().time;
    j["last_time"] = events.events.back().time;
    j["last"] = to_string(events.events.back().type);
  }
  j["provenance"] = provenance_json(events.provenance);
  return j;
}

// The first line of a CSV file that is neither blank nor a '#' comment.
std::string first_csv_row(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, "cannot open for reading");
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty() && line[0] != '#') return line;
  }
  return "";
}

// timeline.csv of explore (told apart by its header line) or key-frame
// constraints (x,y,theta rows).
Json csv_json(const std::string& path) {
  Json j = head(path, FileFormat::kCsv);
  // Every timeline layout (io/timeline_csv.h) starts so.
  if (first_csv_row(path).rfind("step,time_s,", 0) == 0) {
    const Timeline t = read_timeline(path);
    j["content"] = "explore timeline";
    j["steps"] = t.rows.size();
    if (!t.rows.empty()) {
      const TimelineRow& last = t.rows.back();
      j["last_time_s"] = last.time_s;
      j["coverage"] = last.coverage;
      j["entropy_bits"] = last.entropy_bits;
      j["travel_m"] = last.travel_m;
      j["degenerate_points"] = last.degenerate_points;
      double field = 0, path_ms = 0, traj = 0, other = 0, planning = 0,
             simulation = 0;
      for (const TimelineRow& r : t.rows) {
        field += r.field_ms;
        path_ms += r.path_ms;
        traj += r.trajectory_ms;
        other += r.other_ms;
        planning += r.planning_ms();
        simulation += r.simulation_ms();
      }
      const double n = static_cast<double>(t.rows.size());
      j["mean_step_ms"] = {{"field", field / n},
                           {"path", path_ms / n},
                           {"trajectory", traj / n},
                           {"other", other / n}};
      // The sums need the parts (not in the older layouts).
      if (last.parts_timed) {
        j["mean_step_ms"]["planning"] = planning / n;
        j["mean_step_ms"]["simulation"] = simulation / n;
      }
    }
    j["provenance"] = provenance_json(t.provenance);
    return j;
  }
  const std::vector<TangentConstraint> c = read_constraints_csv(path);
  j["content"] = "key-frame constraints";
  j["constraints"] = c.size();
  return j;
}

Json artifact_json(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) throw Error(path, "no such file or folder");
  const FileFormat format = format_for_path(path);
  switch (format) {
    case FileFormat::kFloorMap:
      return floor_map_json(read_floor_map(path), path);
    case FileFormat::kOctree: {
      const OctreeFile f = read_octree(path);
      return octree_json(*f.tree, f.provenance, f.binary, path);
    }
    case FileFormat::kTensorField:
      return tensor_field_json(read_tfield(path), path);
    case FileFormat::kVectorField:
      return vector_field_json(read_vfield(path), path);
    case FileFormat::kTrajectory:
      return trajectory_json(read_tum(path), path);
    case FileFormat::kJson:
      // Told apart by content: a scene.json names its format.
      if (is_scene_info(path)) return scene_json(read_scene_info(path), path);
      if (is_topology_json(path))  // topo.json: "format": "tensorscan-topology"
        return Json::parse(topology_info(read_topology_json(path), path));
      {
        const std::string tag = json_format_tag(path);
        if (tag == kRouteFormatTag)  // route.json of route-plan
          return Json::parse(route_summary(read_route_json(path), path));
        if (tag == "tensorscan-path-events")  // events.json of path-advect
          return path_events_json(read_path_events_json(path), path);
        if (tag == "tensorscan-metrics") {           // eval's metrics.json
          std::ifstream in(path, std::ios::binary);  // a summary: shown whole
          Json j = head(path, FileFormat::kJson);
          j["content"] = "run metrics";
          j["metrics"] = Json::parse(in);
          return j;
        }
      }
      return intrinsics_json(read_intrinsics(path), path);
    case FileFormat::kPointCloud:
      if (file_extension(path) == ".ply" && ply_has_faces(path))
        return mesh_json(read_mesh(path), path);
      return point_cloud_json(read_point_cloud(path), path);
    case FileFormat::kMesh:
      return mesh_json(read_mesh(path), path);
    case FileFormat::kDepthImage:
      return depth_image_json(read_depth_image(path), path);
    case FileFormat::kScanFolder:
      return scan_log_json(ScanLog::open(path), path);
    case FileFormat::kCsv:
      return csv_json(path);
    case FileFormat::kUnknown:
      break;
  }
  throw Error(path, "unknown file type (known: " + known_extensions() +
                        ", or a scan folder)");
}

}  // namespace

std::string floor_map_info(const FloorMap& map, const std::string& path) {
  return floor_map_json(map, path).dump(kIndent);
}
std::string mesh_info(const TriangleMesh& mesh, const std::string& path) {
  return mesh_json(mesh, path).dump(kIndent);
}
std::string octree_info(const octomap::OcTree& tree,
                        const std::string& provenance, bool binary,
                        const std::string& path) {
  return octree_json(tree, provenance, binary, path).dump(kIndent);
}
std::string vector_field_info(const VectorField& field,
                              const std::string& path) {
  return vector_field_json(field, path).dump(kIndent);
}

std::string tensor_field_info(const TensorField& field,
                              const std::string& path) {
  return tensor_field_json(field, path).dump(kIndent);
}
std::string trajectory_info(const std::vector<StampedPose>& poses,
                            const std::string& path) {
  return trajectory_json(poses, path).dump(kIndent);
}
std::string intrinsics_info(const CameraIntrinsics& camera,
                            const std::string& path) {
  return intrinsics_json(camera, path).dump(kIndent);
}
std::string point_cloud_info(const PointList& points, const std::string& path) {
  return point_cloud_json(points, path).dump(kIndent);
}
std::string depth_image_info(const DepthImage& image, const std::string& path) {
  return depth_image_json(image, path).dump(kIndent);
}
std::string scan_log_info(const ScanLog& log, const std::string& path) {
  return scan_log_json(log, path).dump(kIndent);
}

std::string artifact_info(const std::string& path) {
  return artifact_json(path).dump(kIndent);
}

std::string artifacts_info(const std::vector<std::string>& paths) {
  if (paths.size() == 1) return artifact_info(paths.front());
  Json all = Json::array();
  for (const std::string& p : paths) all.push_back(artifact_json(p));
  return all.dump(kIndent);
}

}  // namespace ts
