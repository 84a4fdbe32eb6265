// Writes the seed corpora of the fuzz harnesses: fuzz_make_seeds <out_dir>
// makes <out_dir>/<harness>/<name> for every harness. Seeds are the
// repository's real files where they are small (map_server test maps,
// HouseExpo plan, camera and robot profiles, the ICL-NUIM pose list) and
// small files written by the project's own writers otherwise (a crop of a
// real ICL-NUIM depth frame in the three depth formats, a tensor field, an
// octree of a few scans, topology, route, events, scene, tables, clouds,
// meshes), so every seed is a valid file of its format. Harnesses with a
// selector byte (floor_map, mesh, scan_index) get it prepended.

#include <assimp/Exporter.hpp>
#include <assimp/scene.h>
#include <octomap/OcTree.h>
#include <Eigen/Geometry>
#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>

#include "core/error.h"
#include "core/plan_types.h"
#include "core/topology.h"
#include "io/camera_intrinsics.h"
#include "io/constraints_csv.h"
#include "io/depth_image.h"
#include "io/floor_map.h"
#include "io/mesh.h"
#include "io/octomap_io.h"
#include "io/path_events_json.h"
#include "io/point_cloud.h"
#include "io/route_json.h"
#include "io/scene_info.h"
#include "io/tfield.h"
#include "io/timeline_csv.h"
#include "io/topology_json.h"
#include "io/tum_trajectory.h"

#ifndef TS_SOURCE_DIR
#error "TS_SOURCE_DIR must be defined"
#endif

using namespace ts;

namespace {

std::string g_out;
int g_count = 0;

std::string slurp(const std::string& rel) {
  std::ifstream in(std::string(TS_SOURCE_DIR) + "/" + rel, std::ios::binary);
  if (!in) throw Error(rel, "seed source missing");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void seed(const std::string& harness, const std::string& name,
          const std::string& bytes) {
  const std::string dir = g_out + "/" + harness;
  mkdir(g_out.c_str(), 0755);
  mkdir(dir.c_str(), 0755);
  std::ofstream out(dir + "/" + name, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw Error(dir + "/" + name, "cannot write seed");
  ++g_count;
}

// A seed made by a writer; a writer that refuses is reported, not fatal.
void written(const std::string& harness, const std::string& name,
             const std::function<void(std::ostream&)>& write,
             const std::string& prefix = "") {
  try {
    std::ostringstream s;
    write(s);
    seed(harness, name, prefix + s.str());
  } catch (const Error& e) {
    std::cerr << "fuzz_make_seeds: " << harness << "/" << name << ": "
              << e.message() << "\n";
  }
}

// A tetrahedron as an assimp scene, for assimp's exporters (the seeds of
// the mesh formats the project does not write itself).
void exported_seeds(const TriangleMesh& mesh) {
  aiScene scene;
  scene.mRootNode = new aiNode();
  scene.mRootNode->mNumMeshes = 1;
  scene.mRootNode->mMeshes = new unsigned[1]{0};
  scene.mNumMeshes = 1;
  scene.mMeshes = new aiMesh*[1];
  aiMesh* m = new aiMesh();
  scene.mMeshes[0] = m;
  scene.mNumMaterials = 1;
  scene.mMaterials = new aiMaterial*[1]{new aiMaterial()};
  m->mMaterialIndex = 0;
  m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  m->mNumVertices = static_cast<unsigned>(mesh.vertices.size());
  m->mVertices = new aiVector3D[m->mNumVertices];
  for (unsigned i = 0; i < m->mNumVertices; ++i)
    m->mVertices[i] = aiVector3D(mesh.vertices[i].x(), mesh.vertices[i].y(),
                                 mesh.vertices[i].z());
  m->mNumFaces = static_cast<unsigned>(mesh.triangles.size());
  m->mFaces = new aiFace[m->mNumFaces];
  for (unsigned f = 0; f < m->mNumFaces; ++f) {
    m->mFaces[f].mNumIndices = 3;
    m->mFaces[f].mIndices = new unsigned[3];
    for (int k = 0; k < 3; ++k)
      m->mFaces[f].mIndices[k] = static_cast<unsigned>(mesh.triangles[f][k]);
  }
  // Selector bytes as fuzz_readers.cpp's mesh_other reads them.
  const struct {
    const char* format;
    const char* name;
    char selector;
  } kExports[] = {{"collada", "tetra.dae", 0}, {"gltf2", "tetra.gltf", 1},
                  {"glb2", "tetra.glb", 2},     {"3ds", "tetra.3ds", 3},
                  {"fbx", "tetra.fbx", 4}};
  Assimp::Exporter exporter;
  for (const auto& e : kExports) {
    const aiExportDataBlob* blob = exporter.ExportToBlob(&scene, e.format);
    if (blob == nullptr) {
      std::cerr << "fuzz_make_seeds: mesh_other/" << e.name << ": "
                << exporter.GetErrorString() << "\n";
      continue;
    }
    // A format whose export has several files (glTF's .bin) keeps only the
    // first: the buffer goes missing, which the reader must report.
    seed("mesh_other", e.name,
         std::string(1, e.selector) +
             std::string(static_cast<const char*>(blob->data), blob->size));
  }
}

TensorField small_field() {
  GridGeometry g;
  g.width = 3;
  g.height = 2;
  g.resolution = 0.1;
  g.origin = {-0.15, 0.05};
  TensorField f = TensorField::zeros(g, 2);
  for (std::size_t k = 0; k < g.size(); ++k) {
    f.frames[0].t11[k] = 0.5f - 0.1f * k;
    f.frames[0].t12[k] = 0.25f * k;
    f.frames[1].t11[k] = -0.5f;
    f.frames[1].t12[k] = 1.0f;
  }
  f.times = {0.0, 1.5};
  f.provenance = "fuzz seed";
  return f;
}

TopologyGraph small_graph() {
  TopologyGraph t;
  t.grid = small_field().grid;
  t.time = 1.5;
  t.frame = 1;
  DegeneratePoint w;
  w.id = 0;
  w.type = DegenerateType::kWedge;
  w.winding = 1;
  w.position = {0.0, 0.1};
  w.separatrix_angles = {0.5};
  w.delta = 0.5;
  w.lfs = 0.3;
  DegeneratePoint s = w;
  s.id = 1;
  s.type = DegenerateType::kTrisector;
  s.winding = -1;
  s.position = {0.1, 0.2};
  s.separatrix_angles = {0.0, 2.0, 4.0};
  t.points = {w, s};
  TopoEdge e;
  e.id = 0;
  e.from = 0;
  e.to = 1;
  e.end = EdgeEnd::kDegeneratePoint;
  e.polyline = {{0.0, 0.1}, {0.05, 0.15}, {0.1, 0.2}};
  e.length = std::sqrt(0.02);
  e.samples = {{0.05, 0.15}};
  e.sample_gain = {0.4};
  e.mean_gain = 0.4;
  e.cost = 2.5;
  t.edges = {e};
  t.medial_axis = {{{0.05, 0.1}, 0.2}};
  t.provenance = "fuzz seed";
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_make_seeds OUT_DIR\n";
    return 2;
  }
  g_out = argv[1];
  try {
    // Real files of the repository (small ones).
    for (const char* y : {"tests/data/real/map_server_test/testmap.yaml",
                          "tests/data/real/map_server_test/testmap2.yaml",
                          "tests/data/real/willow/willow-2010-02-18-0.10.yaml"})
      seed("floor_map", std::string("yaml_") + std::to_string(g_count),
           std::string(1, '\0') + slurp(y));
    seed("floor_map", "png_1",
         "\x01" + slurp("tests/data/real/map_server_test/testmap.png"));
    seed("floor_map", "png_2",
         "\x03" + slurp("tests/data/real/map_server_test/testmap2.png"));
    seed("house_expo", "0004d52d.json",
         slurp("tests/data/real/house_expo/0004d52d.json"));
    for (const char* c : {"icl-nuim", "kinect-v1", "tum-fr1"})
      seed("camera_profile", c,
           slurp(std::string("data/cameras/") + c + ".json"));
    seed("robot_profile", "fetch", slurp("data/robots/fetch.json"));
    seed("robot_profile", "turtlebot", slurp("data/robots/turtlebot.json"));
    seed("robot_profile", "fetch_fast_turn",
         slurp("tests/data/robots/fetch_fast_turn.json"));
    seed("scan_index", "pose_icl",
         "\x02" + slurp("tests/data/real/icl_nuim_5/pose.txt"));
    seed("scan_index", "depth_txt",
         std::string(1, '\0') +
             "# timestamp filename\n1.0 depth/1.png\n2.0 depth/2.png\n");
    seed("scan_index", "truth",
         "\x01" + std::string("1.0 0 0 0 0 0 0 1\n2.01 1 2 3 0 0 0 1\n"));
    seed("scan_index", "clouds", "\x03" + std::string("1.0 clouds/a.pcd\n"));
    seed("scan_index", "stamped", "\x04" + std::string("1 0 0 0 0 0 0 1\n"));

    // A floor map image as map_saver writes it.
    FloorMap fm;
    fm.cells = Grid2D<std::int8_t>(4, 3, 0.05, {0.0, 0.0}, kCellUnknown);
    fm.cells.at(0, 0) = kCellOccupied;
    fm.cells.at(1, 1) = kCellFree;
    written("floor_map", "pgm", [&](std::ostream& o) { write_map_pgm(o, fm); },
            "\x01");
    written("floor_map", "yaml_written",
            [&](std::ostream& o) { write_map_yaml(o, fm, "m.pgm"); },
            std::string(1, '\0'));

    // Depth images: a 16 x 12 crop of the first ICL-NUIM frame.
    {
      std::istringstream in(slurp("tests/data/real/icl_nuim_5/depth/1.png"));
      const DepthImage full = read_depth_image(in, "1.png");
      DepthImage crop;
      crop.width = 16;
      crop.height = 12;
      DepthImage metric = crop;
      for (int v = 0; v < crop.height; ++v)
        for (int u = 0; u < crop.width; ++u) {
          const std::uint16_t raw =
              full.raw[static_cast<std::size_t>(v * 20) * full.width + u * 20];
          crop.raw.push_back(raw);
          metric.metres.push_back(raw / 5000.0f);
        }
      written("depth_image", "crop.png",
              [&](std::ostream& o) { write_depth_image(o, crop, DepthFormat::kPng16); });
      written("depth_image", "crop.pgm",
              [&](std::ostream& o) { write_depth_image(o, crop, DepthFormat::kPgm16); });
      written("depth_image", "crop.tif", [&](std::ostream& o) {
        write_depth_image(o, metric, DepthFormat::kTiffFloat);
      });
    }

    const TensorField field = small_field();
    written("tfield", "small.tfield",
            [&](std::ostream& o) { write_tfield(o, field); });

    std::vector<StampedPose> poses(3);
    for (int k = 0; k < 3; ++k) {
      poses[k].time = 1.0 + 0.5 * k;
      poses[k].pose.translation = Eigen::Vector3d(0.1 * k, -0.2, 1.0);
      poses[k].pose.rotation =
          Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * k, Eigen::Vector3d::UnitZ()));
    }
    written("tum", "three.tum", [&](std::ostream& o) { write_tum(o, poses, {"fuzz seed"}); });

    written("intrinsics", "default.json",
            [&](std::ostream& o) { write_intrinsics(o, CameraIntrinsics{}); });

    const TopologyGraph graph = small_graph();
    written("topology_json", "small.json",
            [&](std::ostream& o) { write_topology_json(o, graph); });

    RoutePlan plan;
    plan.stop_gain = 0.01;
    plan.trisector = 1;
    plan.branch = 0;
    plan.branch_edge = 0;
    plan.target_edge = 0;
    RouteBranch b;
    b.edge = 0;
    b.neighbour = 0;
    b.angle = 2.0;
    b.in_tree = true;
    b.edge_gain = 0.4;
    b.edge_cost = 2.5;
    b.cost = 2.5;
    b.max_gain = 0.4;
    plan.branches = {b};
    written("route_json", "small.json",
            [&](std::ostream& o) { write_route_json(o, plan); });

    PathEvents events;
    for (int k = 0; k < 3; ++k) {
      PathEvent e;
      e.type = k == 0 ? PathEventType::kWallRetreat
                      : k == 1 ? PathEventType::kBlocked : PathEventType::kEnd;
      e.time = 0.5 * k;
      e.position = {0.1 * k, 0.2};
      e.point = k == 1 ? 1 : -1;
      e.detail = k == 1 ? "wall ahead" : "";
      events.events.push_back(e);
    }
    written("path_events_json", "three.json",
            [&](std::ostream& o) { write_path_events_json(o, events); });

    SceneInfo scene;
    scene.provenance = "fuzz seed";
    scene.source = "preset";
    scene.preset = "small";
    scene.seed = 7;
    scene.wall_height = 2.5;
    scene.outer_wall_thickness = 0.2;
    scene.inner_wall_thickness = 0.1;
    scene.area_m2 = 12;
    scene.free_area_m2 = 10;
    scene.bbox_min = {-0.2, -0.2, 0};
    scene.bbox_max = {4.2, 3.2, 2.5};
    scene.start = {1.0, 1.0, 0.0};
    scene.start_clearance = 0.5;
    scene.outline = {{0, 0}, {4, 0}, {4, 3}, {0, 3}};
    written("scene_json", "small.json",
            [&](std::ostream& o) { write_scene_info(o, scene); });

    std::vector<TangentConstraint> cons(2);
    cons[0].position = {0.5, 1.0};
    cons[0].theta = 0.25;
    cons[1].position = {-1.0, 2.0};
    cons[1].theta = -1.5;
    written("constraints_csv", "two.csv",
            [&](std::ostream& o) { write_constraints_csv(o, cons); });

    std::vector<TimelineRow> rows(2);
    rows[1].step = 1;
    rows[1].time_s = 3.0;
    rows[1].coverage = 0.25;
    rows[1].entropy_bits = 100;
    rows[1].travel_m = 1.5;
    written("timeline_csv", "two.csv",
            [&](std::ostream& o) { write_timeline(o, rows, "fuzz seed"); });

    const PointList points = {{0, 0, 0}, {1, 2, 3}, {-0.5f, 0.25f, 4}};
    written("pcd", "three.pcd", [&](std::ostream& o) { write_pcd(o, points); });
    seed("pcd", "ascii.pcd",
         "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
         "COUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\n"
         "DATA ascii\n0 0 0\n1 2 3\n");
    written("ply", "three.ply", [&](std::ostream& o) { write_ply(o, points); });
    seed("ply", "ascii.ply",
         "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
         "property float y\nproperty float z\nend_header\n0 0 0\n1 2 3\n");

    TriangleMesh mesh;
    mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    mesh.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    written("mesh", "tetra.obj", [&](std::ostream& o) { write_obj(o, mesh); },
            std::string(1, '\0'));
    written("mesh", "tetra.ply",
            [&](std::ostream& o) { write_mesh_ply(o, mesh); }, "\x01");
    seed("mesh", "tri.stl",
         "\x02solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 "
         "0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n");
    seed("mesh", "tri.off", "\x03OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    exported_seeds(mesh);
    // A glTF whose buffer is a data URI, so that it stands alone.
    seed("mesh_other", "tri.gltf",
         "\x01" R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"scene":0,"nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"buffers":[{"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA","byteLength":36}],"bufferViews":[{"buffer":0,"byteLength":36}],"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}]})");

    // An octree of a few rays, in both formats.
    octomap::OcTree tree(0.2);
    for (int k = 0; k < 6; ++k)
      tree.insertRay(octomap::point3d(0, 0, 0.5),
                     octomap::point3d(1.0f + 0.1f * k, 0.3f * k - 0.6f, 0.5f));
    written("octree", "small.ot",
            [&](std::ostream& o) { write_octree(o, tree, "fuzz seed"); });
    written("octree", "small.bt",
            [&](std::ostream& o) { write_octree_binary(o, tree, ""); });

    // info's JSON dispatch: metrics.json and the other tagged formats.
    seed("metrics_json", "metrics.json",
         "{\"format\": \"tensorscan-metrics\", \"version\": 1, \"coverage\": "
         "{\"strict\": 0.5}, \"path\": {\"length_m\": 3.25}}\n");
    written("metrics_json", "topo.json",
            [&](std::ostream& o) { write_topology_json(o, graph); });
    written("metrics_json", "route.json",
            [&](std::ostream& o) { write_route_json(o, plan); });
    written("metrics_json", "events.json",
            [&](std::ostream& o) { write_path_events_json(o, events); });
    written("metrics_json", "scene.json",
            [&](std::ostream& o) { write_scene_info(o, scene); });
    written("metrics_json", "intrinsics.json",
            [&](std::ostream& o) { write_intrinsics(o, CameraIntrinsics{}); });
  } catch (const Error& e) {
    std::cerr << "fuzz_make_seeds: error: " << e.message() << "\n";
    return 1;
  }
  std::cout << "fuzz_make_seeds: " << g_count << " seeds in " << g_out << "\n";
  return 0;
}
