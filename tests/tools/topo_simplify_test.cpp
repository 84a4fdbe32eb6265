// The topo-simplify tool end to end on real maps (Willow Garage; geb079
// through map-project) and a rotated room: fewer degenerate points after
// than before, edits only inside the reported regions, a report of every
// candidate, the --gain and --robot inputs, and byte-identical reruns.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "field/synthetic_floor.h"
#include "io/floor_map.h"
#include "io/simplify_report.h"
#include "io/tfield.h"
#include "io/topology_json.h"
#include "support/test_support.h"
#include "topo/degenerate.h"
#include "topo/topo_graph.h"

namespace ts {
namespace {

using nlohmann::json;
using testing::quote;

json run_json(const std::string& tool, const std::string& args) {
  const testing::CommandResult r = testing::run_tool(tool, args);
  EXPECT_EQ(r.status, 0) << tool << " " << args << "\n" << r.err;
  return r.status == 0 ? json::parse(r.out) : json();
}

// Runs field-build on `map_yaml` and topo-simplify on its key frame; checks
// what every run must satisfy and returns the summary.
json build_and_simplify(const testing::TempDir& dir,
                        const std::string& map_yaml, const std::string& name) {
  const std::string key = dir.file(name + ".tfield");
  const std::string out = dir.file(name + "_simplified.tfield");
  const std::string report = dir.file(name + "_report.json");
  run_json("field-build", "-q " + quote(map_yaml) + " -o " + quote(key));
  const json s = run_json(
      "topo-simplify", "-q " + quote(key) + " --map " + quote(map_yaml) +
                           " --report " + quote(report) + " -o " + quote(out));
  if (s.is_null()) return s;
  EXPECT_EQ(s["path"], out);
  EXPECT_EQ(s["report"], report);

  // The output: the input's grid, one frame, chained provenance, and the
  // summary's "after" count is what detection finds in it.
  const TensorField in = read_tfield(key);
  const TensorField edited = read_tfield(out);
  EXPECT_TRUE(edited.grid.same_as(in.grid));
  EXPECT_EQ(edited.frame_count(), 1u);
  EXPECT_EQ(edited.provenance.rfind("topo-simplify ", 0), 0u);
  EXPECT_NE(edited.provenance.find(" | field-build "), std::string::npos);
  const std::vector<DegeneratePoint> after =
      detect_degenerate_points(edited.frames[0], edited.grid);
  EXPECT_EQ(s["after"]["points"], static_cast<int>(after.size()));

  // The report: every candidate with a rule, a status and a reason; the
  // counts agree with the summary; cells changed only inside the boxes of
  // the operations done.
  const json r = json::parse(testing::read_file(report));
  EXPECT_EQ(r["format"], kSimplifyReportFormatTag);
  EXPECT_EQ(r["before"], s["before"]);
  EXPECT_EQ(r["after"], s["after"]);
  EXPECT_TRUE(r["gain"].is_null());
  EXPECT_EQ(r["rules"]["dead_end"].get<std::string>().rfind("off", 0), 0u);
  EXPECT_NEAR(r["parameters"]["robot_radius_m"].get<double>(), 0.28, 1e-12);
  std::vector<std::array<int, 4>> boxes;
  int done = 0;
  for (const json& op : r["operations"]) {
    EXPECT_TRUE(op["status"] == "done" || op["status"] == "refused");
    EXPECT_FALSE(op["reason"].get<std::string>().empty());
    EXPECT_GE(op["points"].size(), 1u);
    if (op["status"] != "done") continue;
    ++done;
    boxes.push_back(op["region"]["box"].get<std::array<int, 4>>());
  }
  int counted = 0;
  for (const auto& [rule, c] : s["operations"].items())
    counted += c["done"].get<int>();
  EXPECT_EQ(done, counted);
  std::size_t outside = 0, changed = 0;
  for (int j = 0; j < in.grid.height; ++j)
    for (int i = 0; i < in.grid.width; ++i) {
      const std::size_t k = in.grid.index(i, j);
      if (in.frames[0].t11[k] == edited.frames[0].t11[k] &&
          in.frames[0].t12[k] == edited.frames[0].t12[k])
        continue;
      ++changed;
      bool inside = false;
      for (const auto& b : boxes)
        inside = inside || (i >= b[0] && i < b[2] && j >= b[1] && j < b[3]);
      outside += !inside;
    }
  EXPECT_EQ(outside, 0u);
  EXPECT_EQ(changed > 0, done > 0);
  std::cout << name << ": degenerate points " << s["before"]["points"] << " -> "
            << s["after"]["points"] << ", graph nodes " << s["before"]["nodes"]
            << " -> " << s["after"]["nodes"] << ", " << done
            << " operations done in " << s["rounds"] << " rounds\n";
  return s;
}

TEST(TopoSimplifyTool, WillowHasFewerDegeneratePointsAfter) {
  testing::TempDir dir;
  const json s = build_and_simplify(
      dir, testing::data_path("real/willow/willow-2010-02-18-0.10.yaml"),
      "willow");
  ASSERT_FALSE(s.is_null());
  EXPECT_LT(s["after"]["points"], s["before"]["points"]);
  EXPECT_LT(s["after"]["nodes"], s["before"]["nodes"]);
  EXPECT_GE(s["operations"]["cancel"]["done"].get<int>(), 5);
}

TEST(TopoSimplifyTool, Geb079HasFewerDegeneratePointsAfter) {
  testing::TempDir dir;
  const std::string bt = testing::data_path("real/octomap_geb079/geb079.bt");
  run_json("map-project",
           "-q " + quote(bt) + " -o " + quote(dir.file("geb.yaml")));
  const json s = build_and_simplify(dir, dir.file("geb.yaml"), "geb079");
  ASSERT_FALSE(s.is_null());
  EXPECT_LT(s["after"]["points"], s["before"]["points"]);
  EXPECT_LT(s["after"]["nodes"], s["before"]["nodes"]);
}

// A 4 x 3 m room rotated by 17 degrees, 0.1 m walls.
std::string write_room(const testing::TempDir& dir) {
  const std::string yaml = dir.file("room.yaml");
  write_floor_map(yaml, testing::room_map(4, 3, 17 * M_PI / 180, 0.1, 0.05));
  run_json("field-build",
           "-q " + quote(yaml) + " -o " + quote(dir.file("room.tfield")));
  return yaml;
}

TEST(TopoSimplifyTool, RerunsAreByteIdentical) {
  testing::TempDir dir;
  const std::string yaml = write_room(dir);
  const std::string args = "-q " + quote(dir.file("room.tfield")) + " --map " +
                           quote(yaml) + " --report " +
                           quote(dir.file("r.json")) + " -o " +
                           quote(dir.file("s.tfield"));
  const json a = run_json("topo-simplify", args);
  const std::string field = testing::read_file(dir.file("s.tfield"));
  const std::string report = testing::read_file(dir.file("r.json"));
  const json b = run_json("topo-simplify", args);
  EXPECT_EQ(a, b);
  EXPECT_EQ(testing::read_file(dir.file("s.tfield")), field);
  EXPECT_EQ(testing::read_file(dir.file("r.json")), report);
  // The rotated rectangle's field has just its two wedges (corner tangents
  // turn through the corners), so there is nothing to simplify.
  EXPECT_EQ(a["before"]["points"], 2);
  EXPECT_EQ(a["before"]["wedges"], 2);
  EXPECT_EQ(a["after"]["points"], 2);
}

TEST(TopoSimplifyTool, RobotProfileAndGainFile) {
  testing::TempDir dir;
  const std::string yaml = write_room(dir);
  const std::string key = dir.file("room.tfield");
  // A gain graph: the room's own topology with no information left on any
  // edge (what info-gain writes once a room is fully scanned).
  const TensorField field = read_tfield(key);
  const FloorMap map = read_floor_map(yaml);
  TopologyGraph g = extract_topology(field, 0, &map, TopologyOptions());
  ASSERT_FALSE(g.points.empty());
  for (TopoEdge& e : g.edges) {
    e.samples = e.polyline;
    e.sample_gain.assign(e.samples.size(), 0.001);
    e.mean_gain = 0.001;
    e.cost = 1000.0;
  }
  write_topology_json(dir.file("gain.json"), g);
  const json s = run_json(
      "topo-simplify",
      "-q " + quote(key) + " --map " + quote(yaml) + " --gain " +
          quote(dir.file("gain.json")) +
          " --robot turtlebot --no-cancel --no-corner --report " +
          quote(dir.file("r.json")) + " -o " + quote(dir.file("s.tfield")));
  ASSERT_FALSE(s.is_null());
  EXPECT_EQ(s["rules"]["dead_end"], "on");
  const json r = json::parse(testing::read_file(dir.file("r.json")));
  EXPECT_EQ(r["gain"], dir.file("gain.json"));
  EXPECT_NEAR(r["parameters"]["robot_radius_m"].get<double>(), 0.18, 1e-12);
  int dead_end = 0;
  for (const json& op : r["operations"])
    if (op["rule"] == "dead_end") {
      ++dead_end;
      // Every wedge considered found the gain graph's 0.001 around it.
      EXPECT_NEAR(op["numbers"]["gain"].get<double>(), 0.001, 1e-12);
    }
  EXPECT_GE(dead_end, 1);
}

}  // namespace
}  // namespace ts
