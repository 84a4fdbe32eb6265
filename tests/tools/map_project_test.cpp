// The map-project tool end to end on the real geb079 scan: the written map
// equals the library projection cell for cell, its summary and PGM header
// give the size derived from the octree's bounding box, and reruns (also in
// another folder) are byte-identical. The floor: on a room whose floor
// scatters 0.12 m above z = 0 (as a real Kinect floor at 3-4 m range does)
// the default floor marks the floor as obstacles and warns, --floor auto
// finds it, raises epsilon and maps it free; a given --epsilon wins; no
// floor is an error. Other error paths: map_project_cli_test.sh.

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "io/floor_map.h"
#include "io/octomap_io.h"
#include "map/floor_projection.h"
#include "support/test_support.h"

namespace ts {
namespace {

using nlohmann::json;
using testing::quote;

const std::string kGeb = "real/octomap_geb079/geb079.bt";

// Runs map-project inside `dir` with a relative output name.
testing::CommandResult project_in(const std::string& dir,
                                  const std::string& args) {
  return testing::run("cd " + quote(dir) + " && " +
                      quote(testing::tool_path("map-project")) + " " + args);
}

TEST(MapProjectTool, Geb079EndToEnd) {
  testing::TempDir a, b;
  const std::string in = quote(testing::data_path(kGeb));
  const testing::CommandResult r = project_in(a.path(), in + " -o floor.yaml");
  ASSERT_EQ(r.status, 0) << r.err;

  // Summary: bbox x [-8, 30.96], y [-7.52, 7.44] at 0.05 m snapped outwards
  // -> [-8, 31] x [-7.55, 7.45] = 780 x 300 cells.
  const json j = json::parse(r.out);
  EXPECT_EQ(j["path"], "floor.yaml");
  EXPECT_EQ(j["width"], 780);
  EXPECT_EQ(j["height"], 300);
  EXPECT_DOUBLE_EQ(j["resolution"].get<double>(), 0.05);
  EXPECT_NEAR(j["origin"][0].get<double>(), -8.0, 1e-9);
  EXPECT_NEAR(j["origin"][1].get<double>(), -7.55, 1e-9);
  const json& cells = j["cells"];
  EXPECT_EQ(cells["free"].get<long>() + cells["occupied"].get<long>() +
                cells["unknown"].get<long>(),
            780 * 300);
  EXPECT_NEAR(j["area_m2"]["free"].get<double>(),
              cells["free"].get<long>() * 0.0025, 1e-9);

  // The PGM's header has the same size, and both files are complete maps.
  const std::string pgm = testing::read_file(a.file("floor.pgm"));
  EXPECT_EQ(pgm.rfind("P5", 0), 0u);
  EXPECT_NE(pgm.find("\n780 300\n255\n"), std::string::npos);
  const FloorMap written = read_floor_map(a.file("floor.yaml"));
  EXPECT_NE(written.meta.provenance.find("map-project"), std::string::npos);
  EXPECT_NE(written.meta.provenance.find("robot-height=1.5"),
            std::string::npos);

  // Cell for cell what the library computes from the same tree.
  const OctreeFile tree = read_octree(testing::data_path(kGeb));
  const FloorMap expected = project_floor(*tree.tree, ProjectionOptions());
  ASSERT_TRUE(written.cells.geometry().same_as(expected.cells.geometry()));
  EXPECT_EQ(written.cells.data(), expected.cells.data());
  long free = 0;
  for (std::int8_t v : written.cells.data()) free += (v == kCellFree);
  EXPECT_EQ(cells["free"].get<long>(), free);

  // Deterministic: a rerun in place and a run in another folder give the
  // same bytes.
  const std::string yaml1 = testing::read_file(a.file("floor.yaml"));
  ASSERT_EQ(project_in(a.path(), in + " -o floor.yaml -q").status, 0);
  ASSERT_EQ(project_in(b.path(), in + " -o floor.yaml").status, 0);
  EXPECT_EQ(testing::read_file(a.file("floor.yaml")), yaml1);
  EXPECT_EQ(testing::read_file(a.file("floor.pgm")), pgm);
  EXPECT_EQ(testing::read_file(b.file("floor.yaml")), yaml1);
  EXPECT_EQ(testing::read_file(b.file("floor.pgm")), pgm);
  // Only the two outputs, no temporary files.
  EXPECT_EQ(testing::list_dir(a.path()),
            (std::vector<std::string>{"floor.pgm", "floor.yaml"}));
}

TEST(MapProjectTool, OptionsReachTheProjection) {
  testing::TempDir dir;
  const testing::CommandResult r = testing::run_tool(
      "map-project", quote(testing::data_path(kGeb)) + " -o " +
                         quote(dir.file("m.yaml")) +
                         " --bounds 0,-1,5,2.01 --resolution 0.1 "
                         "--robot-height 1.1 --epsilon 0.1");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["width"], 50);   // [0, 5] / 0.1
  EXPECT_EQ(j["height"], 31);  // [-1, 2.1]: 2.01 snaps up to 2.1
  EXPECT_DOUBLE_EQ(j["resolution"].get<double>(), 0.1);

  ProjectionOptions o;
  o.bounds = Eigen::Vector4d(0, -1, 5, 2.01);
  o.resolution = 0.1;
  o.robot_height = 1.1;
  o.epsilon = 0.1;
  const OctreeFile tree = read_octree(testing::data_path(kGeb));
  const FloorMap expected = project_floor(*tree.tree, o);
  EXPECT_EQ(read_floor_map(dir.file("m.yaml")).cells.data(),
            expected.cells.data());
  // ... and differ from the defaults over the same bounds (lower band).
  o.robot_height = 1.5;
  o.epsilon = 0.05;
  EXPECT_NE(project_floor(*tree.tree, o).cells.data(), expected.cells.data());
}

// A 6 x 5 m room scanned from (3, 2.5, 1.2): the floor's points scatter
// uniformly 0..0.12 m above z = 0, 2.5 m walls; rays clear free space.
// Without a floor (`floor` false) only the walls are seen.
std::string scattered_floor_map(const testing::TempDir& dir,
                                bool floor = true) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> lift(0.0, 0.12);
  octomap::Pointcloud cloud;
  for (double x = 0.02; x < 6; x += 0.04)
    for (double y = 0.02; y < 5; y += 0.04)
      if (floor) cloud.push_back(x, y, lift(rng));
  for (double z = 0.0; z < 2.5; z += 0.04) {
    for (double x = 0.02; x < 6; x += 0.04) {
      cloud.push_back(x, -0.02, z);
      cloud.push_back(x, 5.02, z);
    }
    for (double y = 0.02; y < 5; y += 0.04) {
      cloud.push_back(-0.02, y, z);
      cloud.push_back(6.02, y, z);
    }
  }
  octomap::OcTree tree(0.05);
  tree.insertPointCloud(cloud, octomap::point3d(3, 2.5, 1.2));
  const std::string path = dir.file(floor ? "room.bt" : "walls.bt");
  std::ofstream out(path, std::ios::binary);
  write_octree_binary(out, tree, "test");
  return path;
}

// Occupied cells with centres inside the room, 0.2 m away from the walls
// (the floor area).
long occupied_inside(const std::string& yaml) {
  const FloorMap m = read_floor_map(yaml);
  long n = 0;
  for (int j = 0; j < m.cells.height(); ++j)
    for (int i = 0; i < m.cells.width(); ++i) {
      const Eigen::Vector2d c = m.cells.cell_center(i, j);
      if (c.x() > 0.2 && c.x() < 5.8 && c.y() > 0.2 && c.y() < 4.8 &&
          m.cells.at(i, j) == kCellOccupied)
        ++n;
    }
  return n;
}

TEST(MapProjectTool, FloorAutoOnAScatteredFloor) {
  testing::TempDir dir;
  const std::string room = quote(scattered_floor_map(dir));
  // The default floor (z = 0, epsilon 0.05): floor points above 0.05 m
  // become obstacles all over the room, and the tool says so.
  auto r = testing::run_tool("map-project",
                             room + " -o " + quote(dir.file("given.yaml")));
  ASSERT_EQ(r.status, 0) << r.err;
  json j = json::parse(r.out);
  EXPECT_EQ(j["floor"]["mode"], "given");
  EXPECT_EQ(j["floor"]["floor_z"], 0.0);
  EXPECT_EQ(j["floor"]["epsilon"], 0.05);
  EXPECT_GT(j["floor"]["low_occupied_fraction"].get<double>(), 0.3);
  EXPECT_NE(r.err.find("map-project: warning: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the floor height or epsilon is probably wrong"),
            std::string::npos)
      << r.err;
  const long wrong = occupied_inside(dir.file("given.yaml"));
  EXPECT_GT(wrong, 1000);  // of 28 x 23 m^2 / 0.0025 = ~8900 cells

  // --floor auto: the floor at z = 0, spread two voxel layers (centres
  // 0.025 .. 0.125), epsilon = 0.1 + 0.05 = 0.15: the floor is free.
  r = testing::run_tool(
      "map-project", room + " --floor auto -o " + quote(dir.file("auto.yaml")));
  ASSERT_EQ(r.status, 0) << r.err;
  j = json::parse(r.out);
  const json& f = j["floor"];
  EXPECT_EQ(f["mode"], "auto");
  EXPECT_NEAR(f["floor_z"].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(f["spread"].get<double>(), 0.1, 1e-9);
  EXPECT_NEAR(f["epsilon"].get<double>(), 0.15, 1e-9);
  EXPECT_LT(f["tilt_deg"].get<double>(), 0.5);
  EXPECT_NEAR(f["plane_z"].get<double>(), 0.075, 0.03);
  EXPECT_GT(f["inliers"].get<int>(), 5000);
  EXPECT_LT(f["low_occupied_fraction"].get<double>(), 0.1);
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  EXPECT_EQ(occupied_inside(dir.file("auto.yaml")), 0);
  // The map records the floor it was projected with.
  EXPECT_NE(read_floor_map(dir.file("auto.yaml"))
                .meta.provenance.find("floor_z_used=0 epsilon_used=0.15"),
            std::string::npos);
  EXPECT_GT(j["cells"]["free"].get<long>(), 8000);

  // A given epsilon wins over the estimated one.
  r = testing::run_tool(
      "map-project",
      room + " --floor auto --epsilon 0.07 -o " + quote(dir.file("eps.yaml")));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["floor"]["epsilon"], 0.07);
  EXPECT_GT(occupied_inside(dir.file("eps.yaml")), 100);

  // Usage errors (2) and no floor (1): one error line, no output.
  for (const std::string& bad :
       {std::string(" --floor auto --floor-max-tilt 50"),
        std::string(" --floor up")}) {
    r = testing::run_tool("map-project",
                          room + bad + " -o " + quote(dir.file("bad.yaml")));
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
  }
  r = testing::run_tool("map-project", quote(scattered_floor_map(dir, false)) +
                                           " --floor auto -q -o " +
                                           quote(dir.file("bad.yaml")));
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.err.rfind("map-project: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("no floor found"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(testing::file_exists(dir.file("bad.yaml")));
  EXPECT_FALSE(testing::file_exists(dir.file("bad.pgm")));
}

TEST(MapProjectTool, PrintConfigShowsTheParameters) {
  const testing::CommandResult r = testing::run_tool(
      "map-project", "in.ot -o out.yaml --robot-height 1.1 --print-config");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* key : {"robot-height=1.1", "floor-z=0", "epsilon=0.05",
                          "resolution=0.05", "margin=0", "floor=\"given\""})
    EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
  EXPECT_FALSE(testing::file_exists("out.yaml"));
}

}  // namespace
}  // namespace ts
