#include "fuzz_readers.h"

#include <octomap/OcTree.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "info/artifact_info.h"
#include "io/camera_intrinsics.h"
#include "io/camera_profile.h"
#include "io/constraints_csv.h"
#include "io/depth_image.h"
#include "io/floor_map.h"
#include "io/house_expo.h"
#include "io/mesh.h"
#include "io/octomap_io.h"
#include "io/path_events_json.h"
#include "io/point_cloud.h"
#include "io/robot_profile.h"
#include "io/route_json.h"
#include "io/scan_log.h"
#include "io/scene_info.h"
#include "io/tfield.h"
#include "io/timeline_csv.h"
#include "io/topology_json.h"
#include "io/tum_trajectory.h"

namespace ts::fuzz {

namespace {

const char kSource[] = "fuzz input";

class Scratch {
 public:
  Scratch() {
    const char* tmp = std::getenv("TMPDIR");
    std::string templ =
        std::string(tmp && *tmp ? tmp : "/tmp") + "/ts-fuzz-XXXXXX";
    if (!mkdtemp(templ.data())) {
      std::perror("fuzz: mkdtemp");
      std::abort();
    }
    path = templ;
  }
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string path;
};

// Writes `bytes` to <scratch>/<name> (its folder must exist); returns the path.
std::string put(const std::string& name, const std::string& bytes) {
  const std::string p = scratch_dir() + "/" + name;
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", p.c_str());
    std::abort();
  }
  return p;
}

template <typename T, T (*Read)(std::istream&, const std::string&)>
void stream_reader(const std::string& bytes) {
  std::istringstream in(bytes);
  (void)Read(in, kSource);
}

void octree(const std::string& bytes) {
  std::istringstream in(bytes);
  (void)read_octree(in, kSource);
}

// First byte even: the YAML document (read_map_yaml). Odd: the image bytes
// (PGM, PNG, ... through decode_map_image) with mode (bits 1-2 mod 3) and
// negate (bit 3) from that byte.
void floor_map(const std::string& bytes) {
  if (bytes.empty()) return;
  const auto selector = static_cast<std::uint8_t>(bytes[0]);
  const std::string rest = bytes.substr(1);
  if ((selector & 1) == 0) {
    std::istringstream in(rest);
    (void)read_map_yaml(in, "fuzz.yaml");
    return;
  }
  MapYaml meta;
  const int mode = (selector >> 1) % 3;
  meta.mode = mode == 0   ? MapMode::kTrinary
              : mode == 1 ? MapMode::kScale
                          : MapMode::kRaw;
  meta.negate = (selector >> 3) & 1;
  const std::vector<std::uint8_t> image(rest.begin(), rest.end());
  (void)decode_map_image(image, meta, "fuzz.pgm");
}

// First byte mod 4: the format hint (obj, ply, stl, off); the rest the file.
void mesh(const std::string& bytes) {
  if (bytes.empty()) return;
  static const char* const kHints[] = {"obj", "ply", "stl", "off"};
  std::istringstream in(bytes.substr(1));
  (void)read_mesh(in, kHints[static_cast<std::uint8_t>(bytes[0]) % 4], kSource);
}

// The other mesh formats of the format table, for which read_mesh has no
// structure check of its own. First byte mod 5: the hint (dae, gltf, glb,
// 3ds, fbx); the rest the file. Kept apart from `mesh` so that the saved
// inputs of that harness keep their hints.
void mesh_other(const std::string& bytes) {
  if (bytes.empty()) return;
  static const char* const kHints[] = {"dae", "gltf", "glb", "3ds", "fbx"};
  std::istringstream in(bytes.substr(1));
  (void)read_mesh(in, kHints[static_cast<std::uint8_t>(bytes[0]) % 5], kSource);
}

// info's JSON dispatch (metrics.json, and scene, topo, route, events and
// intrinsics told apart by content): the bytes as a file metrics.json.
void metrics_json(const std::string& bytes) {
  (void)artifact_info(put("metrics.json", bytes));
}

// The column tables of logged scan folders, read by ScanLog::open (which
// takes a folder; only the index is read, so the depth/ files are empty).
// First byte mod 5 chooses the table the rest is: 0 depth.txt, 1
// groundtruth.txt (TUM RGB-D layout), 2 pose.txt (simple layout), 3
// clouds.txt (point-cloud layout), 4 groundtruth.txt (stamped files).
void scan_index(const std::string& bytes) {
  if (bytes.empty()) return;
  static const char kTruth[] =
      "# timestamp tx ty tz qx qy qz qw\n"
      "1.0 0 0 0 0 0 0 1\n2.0 0.1 0 0 0 0 0 1\n"
      "3.0 0.2 0 0 0 0 0.7071068 0.7071068\n";
  static const char kDepthTxt[] =
      "# timestamp filename\n1.0 depth/1.png\n2.01 depth/2.png\n"
      "3.0 depth/3.png\n";
  const int which = static_cast<std::uint8_t>(bytes[0]) % 5;
  const std::string rest = bytes.substr(1);
  // One folder per case, made on first use.
  const std::string dir = "scan" + std::to_string(which);
  const std::string full = scratch_dir() + "/" + dir;
  struct stat st {};
  if (stat(full.c_str(), &st) != 0) {
    mkdir(full.c_str(), 0700);
    if (which != 3) {
      mkdir((full + "/depth").c_str(), 0700);
      for (const char* f : {"1.png", "2.png", "3.png"})
        put(dir + "/depth/" + f, "");
    }
  }
  switch (which) {
    case 0:
      put(dir + "/depth.txt", rest);
      put(dir + "/groundtruth.txt", kTruth);
      break;
    case 1:
      put(dir + "/depth.txt", kDepthTxt);
      put(dir + "/groundtruth.txt", rest);
      break;
    case 2:
      put(dir + "/pose.txt", rest);
      break;
    case 3:
      put(dir + "/clouds.txt", rest);
      put(dir + "/groundtruth.txt", kTruth);
      break;
    default:
      put(dir + "/groundtruth.txt", rest);
      break;
  }
  ScanLogOptions options;
  options.intrinsics = CameraIntrinsics{};  // no intrinsics.json needed
  (void)ScanLog::open(full, options);
}

}  // namespace

const std::string& scratch_dir() {
  static Scratch dir;
  return dir.path;
}

const std::vector<FuzzReader>& fuzz_readers() {
  static const std::vector<FuzzReader> readers = {
      {"tfield", stream_reader<TensorField, read_tfield>},
      {"floor_map", floor_map},
      {"tum", stream_reader<std::vector<StampedPose>, read_tum>},
      {"scan_index", scan_index},
      {"intrinsics", stream_reader<CameraIntrinsics, read_intrinsics>},
      {"camera_profile", stream_reader<CameraProfile, read_camera_profile>},
      {"robot_profile", stream_reader<RobotProfile, read_robot_profile>},
      {"topology_json", stream_reader<TopologyGraph, read_topology_json>},
      {"route_json", stream_reader<RoutePlan, read_route_json>},
      {"path_events_json", stream_reader<PathEvents, read_path_events_json>},
      {"scene_json", stream_reader<SceneInfo, read_scene_info>},
      {"metrics_json", metrics_json},
      {"house_expo", stream_reader<HouseExpoPlan, read_house_expo>},
      {"constraints_csv", stream_reader<std::vector<TangentConstraint>,
                                        read_constraints_csv>},
      {"timeline_csv", stream_reader<Timeline, read_timeline>},
      {"depth_image", stream_reader<DepthImage, read_depth_image>},
      {"pcd", stream_reader<PointList, read_pcd>},
      {"ply", stream_reader<PointList, read_ply>},
      {"octree", octree},
      {"mesh", mesh},
      {"mesh_other", mesh_other},
  };
  return readers;
}

const FuzzReader* find_fuzz_reader(const std::string& name) {
  for (const FuzzReader& r : fuzz_readers())
    if (name == r.name) return &r;
  return nullptr;
}

}  // namespace ts::fuzz
