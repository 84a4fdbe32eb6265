// topo-extract end to end with the real binaries: a generated room through
// field-build, topo-extract and render (the topology layer's markers and
// lines where the graph says); the real Willow Garage map and geb079.bt's
// projection (runs, graph well formed, counts printed); frames of a
// sequence; a zero field; a frame out of range; determinism; info on
// topo.json. Error paths: topo_extract_cli_test.sh.

#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "io/floor_map.h"
#include "io/tfield.h"
#include "io/topology_json.h"
#include "map/render_map.h"
#include "support/test_support.h"
#include "topo/free_space.h"
#include "topo/room_maps.h"

namespace ts {
namespace {

using nlohmann::json;
using testing::quote;

// Checks that `g` is well formed on its own grid and map: node ids and
// edge ends valid (the reader checks those), polylines inside the field's
// grid, traced edges starting at their node, edges to a node ending there,
// open edges ending in unknown space; returns a one-line description.
std::string check_graph(const TopologyGraph& g, const FloorMap& map) {
  const FreeSpace space(map);
  const Eigen::Vector2d lo = g.grid.origin, hi = g.grid.max_corner();
  int open = 0;
  for (const TopoEdge& e : g.edges) {
    EXPECT_GE(e.from, 0);
    EXPECT_LT(e.from, static_cast<int>(g.points.size()));
    // Polylines are written to 1e-6 m, node positions exactly.
    EXPECT_LT((e.polyline.front() - g.points[e.from].position).norm(), 1e-6)
        << "edge " << e.id;
    if (e.to >= 0) {
      EXPECT_LT((e.polyline.back() - g.points[e.to].position).norm(), 1e-6)
          << "edge " << e.id;
    }
    for (const Eigen::Vector2d& p : e.polyline) {
      EXPECT_TRUE(p.x() >= lo.x() - 1e-6 && p.y() >= lo.y() - 1e-6 &&
                  p.x() <= hi.x() + 1e-6 && p.y() <= hi.y() + 1e-6)
          << "edge " << e.id << " leaves the grid at " << p.transpose();
    }
    if (e.open()) {
      ++open;
      EXPECT_EQ(space.classify(e.polyline.back()), SpaceClass::kUnknown);
    }
    if (e.end == EdgeEnd::kRepaired) {
      for (const Eigen::Vector2d& p : e.polyline)
        EXPECT_EQ(space.classify(p), SpaceClass::kFree) << "edge " << e.id;
    }
  }
  for (const DegeneratePoint& p : g.points)
    EXPECT_EQ(space.classify(p.position), SpaceClass::kFree);
  int w = 0, t = 0;
  for (const DegeneratePoint& p : g.points) {
    w += p.type == DegenerateType::kWedge;
    t += p.type == DegenerateType::kTrisector;
  }
  char buf[160];
  std::snprintf(buf, sizeof buf,
                "%zu degenerate points (%d wedges, %d trisectors; %d + %d "
                "outside free space), %zu edges, %d open",
                g.points.size(), w, t, g.excluded_occupied, g.excluded_unknown,
                g.edges.size(), open);
  return buf;
}

Rgb pixel(const cv::Mat& bgr, const Eigen::Vector2d& px) {
  const cv::Vec3b v =
      bgr.at<cv::Vec3b>(static_cast<int>(px.y()), static_cast<int>(px.x()));
  return {v[2], v[1], v[0]};
}

TEST(TopoExtractTool, RoomThroughFieldBuildTopoExtractAndRender) {
  testing::TempDir dir;
  testing::RoomSpec spec;
  spec.width = 4.0;
  spec.height = 3.0;
  write_floor_map(dir.file("room.yaml"), testing::room_map(spec));
  ASSERT_EQ(testing::run_tool("field-build",
                              "-q " + quote(dir.file("room.yaml")) + " -o " +
                                  quote(dir.file("key.tfield")))
                .status,
            0);
  const testing::CommandResult r = testing::run_tool(
      "topo-extract", quote(dir.file("key.tfield")) + " --map " +
                          quote(dir.file("room.yaml")) + " -o " +
                          quote(dir.file("topo.json")) + " --medial-axis");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["path"], dir.file("topo.json"));
  EXPECT_EQ(j["content"], "topology");
  EXPECT_EQ(j["wedges"], 2);
  EXPECT_EQ(j["trisectors"], 0);
  EXPECT_EQ(j["winding_sum"], 2);
  EXPECT_EQ(j["edges"], 1);
  EXPECT_EQ(j["components"], 1);
  EXPECT_GT(j["medial_axis_points"].get<int>(), 10);
  const TopologyGraph g = read_topology_json(dir.file("topo.json"));
  EXPECT_EQ(g.provenance.rfind("topo-extract ", 0), 0u) << g.provenance;
  EXPECT_NE(g.provenance.find("medial-axis=true"), std::string::npos);
  check_graph(g, read_floor_map(dir.file("room.yaml")));
  // info summarises the file the same way.
  const testing::CommandResult info =
      testing::run_tool("info", quote(dir.file("topo.json")));
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_EQ(json::parse(info.out), j);

  // render: the field, the map under it and the topology over it.
  const testing::CommandResult pic = testing::run_tool(
      "render", quote(dir.file("key.tfield")) + " " +
                    quote(dir.file("topo.json")) + " --map " +
                    quote(dir.file("room.yaml")) + " --scale 5 -o " +
                    quote(dir.file("topo.png")));
  ASSERT_EQ(pic.status, 0) << pic.err;
  EXPECT_EQ(json::parse(pic.out)["layers"][2]["layer"], "topology");
  const cv::Mat img = cv::imread(dir.file("topo.png"), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  const TensorField field = read_tfield(dir.file("key.tfield"));
  const Canvas canvas(field.grid, 5, kFreeColour);
  // The wedge markers are filled circles of the wedge colour centred on the
  // points; the separatrix between them is drawn in its colour (the
  // markers cover its ends, so look at its middle).
  for (const DegeneratePoint& p : g.points)
    EXPECT_EQ(pixel(img, canvas.world_to_pixel(p.position)), kWedgeColour);
  const Eigen::Vector2d mid =
      0.5 * (g.points[0].position + g.points[1].position);
  EXPECT_EQ(pixel(img, canvas.world_to_pixel(mid)), kSeparatrixColour);
  // Same input, same picture.
  ASSERT_EQ(testing::run_tool(
                "render", "-q " + quote(dir.file("key.tfield")) + " " +
                              quote(dir.file("topo.json")) + " --map " +
                              quote(dir.file("room.yaml")) + " --scale 5 -o " +
                              quote(dir.file("b.png")))
                .status,
            0);
  EXPECT_EQ(testing::read_file(dir.file("topo.png")),
            testing::read_file(dir.file("b.png")));
}

TEST(TopoExtractTool, PartialScanOpenEdgesAreDrawnDashed) {
  testing::TempDir dir;
  testing::RoomSpec spec;
  spec.width = 5.0;
  spec.height = 3.0;
  spec.scanned_up_to = 0.5;
  write_floor_map(dir.file("part.yaml"), testing::room_map(spec));
  ASSERT_EQ(
      testing::run_tool("field-build", "-q " + quote(dir.file("part.yaml")) +
                                           " -o " + quote(dir.file("k.tfield")))
          .status,
      0);
  const testing::CommandResult r = testing::run_tool(
      "topo-extract", "-q " + quote(dir.file("k.tfield")) + " --map " +
                          quote(dir.file("part.yaml")) + " -o " +
                          quote(dir.file("t.json")));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GE(json::parse(r.out)["open_edges"].get<int>(), 1);
  const TopologyGraph g = read_topology_json(dir.file("t.json"));
  std::printf("partial scan (tool): %s\n",
              check_graph(g, read_floor_map(dir.file("part.yaml"))).c_str());
  ASSERT_EQ(testing::run_tool("render", "-q " + quote(dir.file("part.yaml")) +
                                            " " + quote(dir.file("t.json")) +
                                            " --scale 5 -o " +
                                            quote(dir.file("p.png")))
                .status,
            0);
  const cv::Mat img = cv::imread(dir.file("p.png"), cv::IMREAD_COLOR);
  const FloorMap map = read_floor_map(dir.file("part.yaml"));
  const Canvas canvas(map.cells.geometry(), 5, kFreeColour);
  // Along an open edge some pixels have the open-edge colour (dashes) and
  // none of its points is drawn in the separatrix colour.
  int dash = 0, solid = 0;
  for (const TopoEdge& e : g.edges) {
    if (!e.open()) continue;
    for (std::size_t k = 1; k < e.polyline.size(); ++k) {
      const Rgb c = pixel(img, canvas.world_to_pixel(e.polyline[k]));
      dash += c == kOpenEdgeColour;
      solid += c == kSeparatrixColour;
    }
  }
  EXPECT_GT(dash, 0);
  EXPECT_EQ(solid, 0);
}

TEST(TopoExtractTool, WillowGarage) {
  testing::TempDir dir;
  const std::string yaml =
      testing::data_path("real/willow/willow-2010-02-18-0.10.yaml");
  ASSERT_EQ(testing::run_tool("field-build", "-q " + quote(yaml) + " -o " +
                                                 quote(dir.file("w.tfield")))
                .status,
            0);
  // Run in two folders with the same relative output name (the output path
  // is an option, so it is part of the provenance).
  testing::TempDir other;
  auto run_in = [&](const std::string& folder) {
    return testing::run("cd " + quote(folder) + " && " +
                        quote(testing::tool_path("topo-extract")) + " -q " +
                        quote(dir.file("w.tfield")) + " --map " + quote(yaml) +
                        " -o topo.json");
  };
  const testing::CommandResult r = run_in(dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const TopologyGraph g = read_topology_json(dir.file("topo.json"));
  std::printf("Willow Garage: %s\n",
              check_graph(g, read_floor_map(yaml)).c_str());
  EXPECT_GT(g.points.size(), 5u);
  EXPECT_GT(g.edges.size(), g.points.size());
  // Determinism: the same bytes again.
  ASSERT_EQ(run_in(other.path()).status, 0);
  EXPECT_EQ(testing::read_file(dir.file("topo.json")),
            testing::read_file(other.file("topo.json")));
}

TEST(TopoExtractTool, Geb079Projection) {
  testing::TempDir dir;
  const std::string bt = testing::data_path("real/octomap_geb079/geb079.bt");
  ASSERT_EQ(testing::run_tool("map-project", "-q " + quote(bt) + " -o " +
                                                 quote(dir.file("geb.yaml")))
                .status,
            0);
  ASSERT_EQ(testing::run_tool("field-build",
                              "-q " + quote(dir.file("geb.yaml")) + " -o " +
                                  quote(dir.file("geb.tfield")))
                .status,
            0);
  const testing::CommandResult r = testing::run_tool(
      "topo-extract", "-q " + quote(dir.file("geb.tfield")) + " --map " +
                          quote(dir.file("geb.yaml")) + " -o " +
                          quote(dir.file("geb.json")));
  ASSERT_EQ(r.status, 0) << r.err;
  const TopologyGraph g = read_topology_json(dir.file("geb.json"));
  std::printf("geb079: %s\n",
              check_graph(g, read_floor_map(dir.file("geb.yaml"))).c_str());
  EXPECT_GT(g.points.size(), 10u);
  EXPECT_EQ(json::parse(r.out)["nodes"], g.points.size());
}

TEST(TopoExtractTool, FramesOfASequenceZeroFieldAndFrameOutOfRange) {
  testing::TempDir dir;
  testing::RoomSpec spec;
  spec.width = 4.0;
  spec.height = 3.0;
  write_floor_map(dir.file("room.yaml"), testing::room_map(spec));
  ASSERT_EQ(testing::run_tool("field-build",
                              "-q " + quote(dir.file("room.yaml")) + " -o " +
                                  quote(dir.file("key.tfield")))
                .status,
            0);
  // A two-frame sequence: zeros at t = 0, the room's key frame at t = 4.
  TensorField key = read_tfield(dir.file("key.tfield"));
  TensorField seq = TensorField::zeros(key.grid, 2);
  seq.times = {0.0, 4.0};
  seq.frames[1] = key.frames[0];
  write_tfield(dir.file("seq.tfield"), seq);
  const std::string base = quote(dir.file("seq.tfield")) + " --map " +
                           quote(dir.file("room.yaml")) + " -o ";
  // Default: the last frame.
  testing::CommandResult r = testing::run_tool(
      "topo-extract", "-q " + base + quote(dir.file("last.json")));
  ASSERT_EQ(r.status, 0) << r.err;
  json j = json::parse(r.out);
  EXPECT_EQ(j["frame"], 1);
  EXPECT_EQ(j["time"], 4.0);
  EXPECT_EQ(j["wedges"], 2);
  // Frame 0, the zero field: a well-defined empty graph.
  r = testing::run_tool(
      "topo-extract",
      "-q " + base + quote(dir.file("zero.json")) + " --frame 0");
  ASSERT_EQ(r.status, 0) << r.err;
  j = json::parse(r.out);
  EXPECT_EQ(j["frame"], 0);
  EXPECT_EQ(j["nodes"], 0);
  EXPECT_EQ(j["edges"], 0);
  EXPECT_TRUE(read_topology_json(dir.file("zero.json")).points.empty());
  // Frame 2 does not exist: one error line, exit 1, no output.
  r = testing::run_tool("topo-extract",
                        base + quote(dir.file("bad.json")) + " --frame 2");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(r.err, "topo-extract: error: " + dir.file("seq.tfield") +
                       ": frame 2 is out of range: the field has 2 frame(s)\n");
  EXPECT_FALSE(testing::file_exists(dir.file("bad.json")));
}

}  // namespace
}  // namespace ts
