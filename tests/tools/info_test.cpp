// The info tool end to end: its JSON summaries of real and written files,
// checked against numbers computed here independently (PGM pixels, OctoMap
// leaves, hand-made trajectories and fields).

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "io/camera_intrinsics.h"
#include "io/depth_image.h"
#include "io/mesh.h"
#include "io/point_cloud.h"
#include "io/tfield.h"
#include "io/tum_trajectory.h"
#include "support/test_support.h"

namespace ts {
namespace {

using nlohmann::json;
using testing::data_path;
using testing::quote;
using testing::run_tool;

json info(const std::string& args) {
  const testing::CommandResult r = run_tool("info", args);
  EXPECT_EQ(r.status, 0) << r.err;
  return json::parse(r.out);
}

TEST(InfoTool, WillowFloorMapMatchesItsPgm) {
  const std::string yaml = data_path("real/willow/willow-2010-02-18-0.10.yaml");
  const json j = info(quote(yaml));
  EXPECT_EQ(j["path"], yaml);
  EXPECT_EQ(j["format"], "floor_map");

  // The real size from the P5 header: "P5", a comment, "566 608", "255".
  std::istringstream pgm(
      testing::read_file(data_path("real/willow/willow-2010-02-18-0.10.pgm")));
  std::string magic, line;
  int w = 0, h = 0, maxval = 0;
  pgm >> magic;
  pgm >> std::ws;
  while (pgm.peek() == '#') std::getline(pgm, line);
  pgm >> w >> h >> maxval;
  pgm.get();  // the single whitespace before the pixels
  ASSERT_EQ(magic, "P5");
  ASSERT_EQ(maxval, 255);
  EXPECT_EQ(j["width"], w);
  EXPECT_EQ(j["height"], h);
  EXPECT_EQ(w, 566);
  EXPECT_EQ(h, 608);
  EXPECT_DOUBLE_EQ(j["resolution"].get<double>(), 0.1);
  EXPECT_EQ(j["origin"], json({0.0, 0.0, 0.0}));

  // Trinary thresholds 0.65 / 0.196 on occ = (255 - p) / 255: occupied for
  // p <= 89, free for p >= 206, unknown in between (map_saver's 205).
  std::string pixels(static_cast<std::size_t>(w) * h, '\0');
  pgm.read(&pixels[0], static_cast<std::streamsize>(pixels.size()));
  ASSERT_TRUE(pgm);
  long free = 0, occupied = 0;
  for (unsigned char p : pixels) {
    free += (p >= 206);
    occupied += (p <= 89);
  }
  const json& cells = j["cells"];
  EXPECT_EQ(cells["total"], 1L * w * h);
  EXPECT_EQ(cells["free"], free);
  EXPECT_EQ(cells["occupied"], occupied);
  EXPECT_EQ(cells["unknown"], 1L * w * h - free - occupied);
  EXPECT_EQ(cells["known"], free + occupied);
  EXPECT_NEAR(j["area_m2"]["free"].get<double>(), free * 0.01, 1e-9);
  EXPECT_NEAR(j["area_m2"]["occupied"].get<double>(), occupied * 0.01, 1e-9);
  EXPECT_NEAR(j["size_m"][0].get<double>(), 56.6, 1e-9);
}

TEST(InfoTool, OctreeSummaryMatchesOctoMap) {
  const std::string bt = data_path("real/octomap_geb079/geb079.bt");
  const json j = info(quote(bt));
  EXPECT_EQ(j["format"], "octree");
  octomap::OcTree tree(0.1);
  ASSERT_TRUE(tree.readBinary(bt));
  std::size_t leaves = 0, occupied = 0;
  double volume = 0.0, occupied_volume = 0.0;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    const double v = std::pow(it.getSize(), 3);
    ++leaves;
    volume += v;
    if (tree.isNodeOccupied(*it)) {
      ++occupied;
      occupied_volume += v;
    }
  }
  EXPECT_EQ(j["leaves"], leaves);
  EXPECT_EQ(j["occupied_leaves"], occupied);
  EXPECT_DOUBLE_EQ(j["resolution"].get<double>(), 0.08);
  EXPECT_NEAR(j["volume_m3"]["known"].get<double>(), volume, 1e-6);
  EXPECT_NEAR(j["volume_m3"]["occupied"].get<double>(), occupied_volume, 1e-6);
  // The building floor: x [-8, 30.96], y [-7.52, 7.44], z [-0.32, 2.8].
  EXPECT_NEAR(j["bbox"]["min"][0].get<double>(), -8.0, 1e-6);
  EXPECT_NEAR(j["bbox"]["max"][0].get<double>(), 30.96, 1e-6);
  EXPECT_NEAR(j["bbox"]["min"][2].get<double>(), -0.32, 1e-6);
  EXPECT_NEAR(j["bbox"]["max"][2].get<double>(), 2.8, 1e-6);
  EXPECT_TRUE(j["provenance"].is_null());
}

TEST(InfoTool, SeveralFilesGiveAnArrayInArgumentOrder) {
  const std::string a = data_path("real/map_server_test/testmap.yaml");
  const std::string b = data_path("real/map_server_test/testmap2.yaml");
  const json j = info(quote(b) + " " + quote(a));
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["path"], b);
  EXPECT_EQ(j[1]["path"], a);
  EXPECT_EQ(j[0]["width"], 12);
  EXPECT_EQ(j[1]["width"], 10);
  // testmap.png per map_server's own test (data README): 29 occupied cells
  // (7 + 7 + 1 + 1 + 4 * 3 + 1 by rows), no unknown ones.
  EXPECT_EQ(j[1]["cells"]["occupied"], 29);
  EXPECT_EQ(j[1]["cells"]["unknown"], 0);
}

TEST(InfoTool, Trajectory) {
  testing::TempDir dir;
  std::vector<StampedPose> poses(3);
  poses[0].time = 1.0;
  poses[1].time = 2.0;
  poses[1].pose.translation = {3.0, 4.0, 0.0};
  poses[2].time = 4.5;
  poses[2].pose.translation = {3.0, 4.0, 12.0};
  write_tum(dir.file("path.tum"), poses);
  const json j = info(quote(dir.file("path.tum")));
  EXPECT_EQ(j["format"], "trajectory");
  EXPECT_EQ(j["poses"], 3);
  EXPECT_DOUBLE_EQ(j["first_time"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["last_time"].get<double>(), 4.5);
  EXPECT_NEAR(j["duration_s"].get<double>(), 3.5, 1e-9);
  EXPECT_NEAR(j["path_length_m"].get<double>(), 5.0 + 12.0, 1e-9);
  EXPECT_NEAR(j["bbox"]["max"][2].get<double>(), 12.0, 1e-9);
}

TEST(InfoTool, TensorField) {
  testing::TempDir dir;
  GridGeometry g{2, 1, 0.5, Eigen::Vector2d(1.0, -2.0)};
  TensorField f = TensorField::zeros(g, 2);
  f.times = {0.0, 4.0};
  f.frames[0].t11 = {3.0f, -1.0f};
  f.frames[0].t12 = {4.0f, 0.0f};
  f.frames[1].t11 = {0.0f, 0.5f};
  f.frames[1].t12 = {-2.0f, 0.0f};
  f.provenance = "hand-made";
  write_tfield(dir.file("f.tfield"), f);
  const json j = info(quote(dir.file("f.tfield")));
  EXPECT_EQ(j["format"], "tensor_field");
  EXPECT_EQ(j["width"], 2);
  EXPECT_EQ(j["height"], 1);
  EXPECT_EQ(j["frames"], 2);
  EXPECT_EQ(j["times"], json({0.0, 4.0}));
  EXPECT_DOUBLE_EQ(j["t11"]["min"].get<double>(), -1.0);
  EXPECT_DOUBLE_EQ(j["t11"]["max"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(j["t12"]["min"].get<double>(), -2.0);
  EXPECT_DOUBLE_EQ(j["t12"]["max"].get<double>(), 4.0);
  EXPECT_DOUBLE_EQ(j["norm"]["min"].get<double>(), 0.5);  // |(0.5, 0)|
  EXPECT_DOUBLE_EQ(j["norm"]["max"].get<double>(), 5.0);  // |(3, 4)|
  EXPECT_EQ(j["provenance"], "hand-made");
}

TEST(InfoTool, IntrinsicsPointCloudAndDepth) {
  testing::TempDir dir;
  CameraIntrinsics c;
  c.fx = 320.0;   // width 640: horizontal field of view 2 atan(1) = 90 deg
  c.fy = -240.0;  // height 480: vertical 90 deg too (sign ignored)
  write_intrinsics(dir.file("cam.json"), c);
  json j = info(quote(dir.file("cam.json")));
  EXPECT_EQ(j["content"], "camera intrinsics");
  EXPECT_DOUBLE_EQ(j["fx"].get<double>(), 320.0);
  EXPECT_NEAR(j["fov_deg"][0].get<double>(), 90.0, 1e-9);
  EXPECT_NEAR(j["fov_deg"][1].get<double>(), 90.0, 1e-9);

  write_point_cloud(dir.file("c.ply"),
                    {Eigen::Vector3f(1, 2, 3), Eigen::Vector3f(-1, 5, 0),
                     Eigen::Vector3f(0, 0, 7)});
  j = info(quote(dir.file("c.ply")));
  EXPECT_EQ(j["points"], 3);
  EXPECT_EQ(j["bbox"]["min"], json({-1.0, 0.0, 0.0}));
  EXPECT_EQ(j["bbox"]["max"], json({1.0, 5.0, 7.0}));

  const std::string png = data_path("real/icl_nuim_5/depth/1.png");
  j = info(quote(png));
  const cv::Mat d = cv::imread(png, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(d.type(), CV_16UC1);
  cv::Mat valid = d > 0;
  double lo, hi;
  cv::minMaxLoc(d, &lo, &hi, nullptr, nullptr, valid);
  EXPECT_EQ(j["width"], 640);
  EXPECT_EQ(j["height"], 480);
  EXPECT_EQ(j["valid_pixels"], cv::countNonZero(valid));
  EXPECT_DOUBLE_EQ(j["raw"]["min"].get<double>(), lo);
  EXPECT_DOUBLE_EQ(j["raw"]["max"].get<double>(), hi);

  // A float TIFF in metres: 0 and NaN hold no measurement.
  DepthImage m;
  m.width = 3;
  m.height = 1;
  m.metres = {1.5f, 0.0f, 4.25f};
  write_depth_image(dir.file("d.tiff"), m);
  j = info(quote(dir.file("d.tiff")));
  EXPECT_EQ(j["format"], "depth_image");
  EXPECT_EQ(j["valid_pixels"], 2);
  EXPECT_EQ(j["metres"]["min"], 1.5);
  EXPECT_EQ(j["metres"]["max"], 4.25);
  EXPECT_FALSE(j.contains("raw"));
}

TEST(InfoTool, ScanFolder) {
  // The ICL-NUIM frames in the simple layout, with the intrinsics the data
  // README gives (linked, not copied: only intrinsics.json is written).
  testing::TempDir dir;
  const std::string icl = data_path("real/icl_nuim_5");
  ASSERT_EQ(
      testing::run("ln -s " + quote(icl + "/depth") + " " +
                   quote(dir.file("depth")) + " && ln -s " +
                   quote(icl + "/pose.txt") + " " + quote(dir.file("pose.txt")))
          .status,
      0);
  CameraIntrinsics c;
  c.fx = 481.2;
  c.fy = -480.0;
  write_intrinsics(dir.file("intrinsics.json"), c);
  const json j = info(quote(dir.path()));
  EXPECT_EQ(j["format"], "scan_folder");
  EXPECT_EQ(j["layout"], "simple");
  EXPECT_EQ(j["frames"], 5);
  EXPECT_EQ(j["frames_with_pose"], 5);
  EXPECT_DOUBLE_EQ(j["time"]["min"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["time"]["max"].get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(j["intrinsics"]["fy"].get<double>(), -480.0);

  // Frames named by timestamp with a groundtruth trajectory, no depth.txt.
  testing::TempDir stamped;
  testing::run("mkdir " + quote(stamped.file("depth")));
  for (const char* t : {"100.5", "101.25"})
    testing::write_file(stamped.file(std::string("depth/") + t + ".png"),
                        testing::read_file(icl + "/depth/1.png"));
  testing::write_file(stamped.file("groundtruth.txt"), "100.5 0 0 0 0 0 0 1\n");
  write_intrinsics(stamped.file("intrinsics.json"), c);
  const json s = info(quote(stamped.path()));
  EXPECT_EQ(s["layout"], "stamped-files");
  EXPECT_EQ(s["frames"], 2);
  EXPECT_EQ(s["frames_with_pose"], 1);
  EXPECT_DOUBLE_EQ(s["time"]["max"].get<double>(), 101.25);
}

// A closed box x [0, 2] y [0, 3] z [0, 1] as 12 outward triangles.
TriangleMesh box_mesh(float scale) {
  TriangleMesh m;
  for (int k = 0; k < 8; ++k)
    m.vertices.emplace_back(scale * 2.0f * (k & 1), scale * 3.0f * ((k >> 1) & 1),
                            scale * 1.0f * ((k >> 2) & 1));
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6},   // bottom, top
                 {0, 1, 4}, {1, 5, 4}, {2, 6, 3}, {3, 6, 7},   // y = 0, y = 3
                 {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};  // x = 0, x = 2
  return m;
}

TEST(InfoTool, MeshesOfEveryReaderFormat) {
  testing::TempDir dir;
  // A closed box: its top (z = 1, 6 m^2) is the only face up.
  write_mesh(dir.file("box.obj"), box_mesh(1.0f));
  json j = info(quote(dir.file("box.obj")));
  EXPECT_EQ(j["format"], "mesh");
  EXPECT_EQ(j["vertices"], 8);
  EXPECT_EQ(j["triangles"], 12);
  EXPECT_EQ(j["bbox"]["min"], json({0.0, 0.0, 0.0}));
  EXPECT_EQ(j["bbox"]["max"], json({2.0, 3.0, 1.0}));
  EXPECT_NEAR(j["surface_area_m2"].get<double>(), 2 * (6 + 2 + 3), 1e-9);
  EXPECT_EQ(j["closed"], true);
  EXPECT_EQ(j["boundary_edges"], 0);
  EXPECT_EQ(j["non_manifold_edges"], 0);
  EXPECT_EQ(j["units_guess"], "metres");
  EXPECT_DOUBLE_EQ(j["floor_z"].get<double>(), 1.0);
  EXPECT_NEAR(j["floor_area_m2"].get<double>(), 6.0, 1e-9);

  // A 20 x 30 x 10 m box in millimetres (extent 30000 > 3000), as binary
  // PLY (a PLY with faces is a mesh, not a point cloud); then the first
  // box without its top: open, nothing faces up.
  write_mesh(dir.file("box_mm.ply"), box_mesh(10000.0f));
  j = info(quote(dir.file("box_mm.ply")));
  EXPECT_EQ(j["format"], "mesh");
  EXPECT_EQ(j["units_guess"], "millimetres");
  EXPECT_EQ(j["closed"], true);
  TriangleMesh open = box_mesh(1.0f);
  open.triangles.erase(open.triangles.begin() + 2, open.triangles.begin() + 4);
  write_mesh(dir.file("open.obj"), open);
  j = info(quote(dir.file("open.obj")));
  EXPECT_EQ(j["closed"], false);
  EXPECT_EQ(j["boundary_edges"], 4);  // the rim of the missing top
  EXPECT_TRUE(j["floor_z"].is_null());
  EXPECT_TRUE(j["floor_area_m2"].is_null());

  // ASCII STL: every facet has its own corners; judged by position it is
  // still a closed tetrahedron. Its base (z = 0) faces down.
  testing::write_file(dir.file("tet.stl"),
                      "solid t\n"
                      "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\n"
                      "vertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\n"
                      "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\n"
                      "vertex 1 0 0\nvertex 0 0 1\nendloop\nendfacet\n"
                      "facet normal -1 0 0\nouter loop\nvertex 0 0 0\n"
                      "vertex 0 0 1\nvertex 0 1 0\nendloop\nendfacet\n"
                      "facet normal 1 1 1\nouter loop\nvertex 1 0 0\n"
                      "vertex 0 1 0\nvertex 0 0 1\nendloop\nendfacet\n"
                      "endsolid t\n");
  j = info(quote(dir.file("tet.stl")));
  EXPECT_EQ(j["format"], "mesh");
  EXPECT_EQ(j["triangles"], 4);
  EXPECT_EQ(j["closed"], true);
  EXPECT_TRUE(j["floor_z"].is_null());  // the slanted face is 54.7 deg off

  // A floor (10 m^2 at z = 0) under a table top (1 m^2 at 0.75 m): the
  // floor is the lowest bin with at least half the fullest bin's area.
  TriangleMesh room;
  room.vertices = {{0, 0, 0}, {5, 0, 0}, {5, 2, 0}, {0, 2, 0},
                   {1, 1, 0.75f}, {2, 1, 0.75f}, {2, 2, 0.75f}, {1, 2, 0.75f}};
  room.triangles = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}};
  write_mesh(dir.file("room.obj"), room);
  j = info(quote(dir.file("room.obj")));
  EXPECT_DOUBLE_EQ(j["floor_z"].get<double>(), 0.0);
  EXPECT_NEAR(j["floor_area_m2"].get<double>(), 10.0, 1e-9);
  EXPECT_NEAR(j["surface_area_m2"].get<double>(), 11.0, 1e-9);
  EXPECT_EQ(j["closed"], false);
}

TEST(InfoTool, RealTsdfMesh) {
  // recon-fuse's mesh of the real ICL-NUIM frames (world +y up): a large
  // open surface; info does not mistake the binary PLY for a point cloud.
  testing::TempDir dir;
  const auto r = run_tool("recon-fuse",
                          quote(data_path("real/icl_nuim_5")) +
                              " --camera icl-nuim --voxel-size 0.05 "
                              "--truncation 0.15 -q -o " +
                              quote(dir.file("mesh.ply")));
  ASSERT_EQ(r.status, 0) << r.err;
  const TriangleMesh m = read_mesh(dir.file("mesh.ply"));
  const json j = info(quote(dir.file("mesh.ply")));
  EXPECT_EQ(j["format"], "mesh");
  EXPECT_EQ(j["triangles"], m.triangles.size());
  EXPECT_EQ(j["closed"], false);
  EXPECT_GT(j["boundary_edges"].get<int>(), 0);
  EXPECT_EQ(j["units_guess"], "metres");
}

}  // namespace
}  // namespace ts
