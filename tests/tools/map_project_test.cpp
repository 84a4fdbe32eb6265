// The map-project tool end to end on the real geb079 scan: the written map
// equals the library projection cell for cell, its summary and PGM header
// give the size derived from the octree's bounding box, and reruns (also in
// another folder) are byte-identical. Error paths: map_project_cli_test.sh.

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <nlohmann/json.hpp>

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

TEST(MapProjectTool, PrintConfigShowsTheParameters) {
  const testing::CommandResult r = testing::run_tool(
      "map-project", "in.ot -o out.yaml --robot-height 1.1 --print-config");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* key : {"robot-height=1.1", "floor-z=0", "epsilon=0.05",
                          "resolution=0.05", "margin=0"})
    EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
  EXPECT_FALSE(testing::file_exists("out.yaml"));
}

}  // namespace
}  // namespace ts
