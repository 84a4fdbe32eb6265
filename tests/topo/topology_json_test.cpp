// The topo.json format (io/topology_json.h): write -> read -> write gives
// the same bytes and the same graph (polylines to 1e-6 m), the gain fields
// and the medial axis round-trip, the reader's checks each name the key,
// sniffing tells topology files from other JSON, and the info summary.

#include "io/topology_json.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "support/test_support.h"

namespace ts {
namespace {

TopologyGraph sample_graph() {
  TopologyGraph g;
  g.grid = {120, 80, 0.05, {-3.0, -2.0}};
  g.time = 2.4;
  g.frame = 6;
  g.provenance = "topo-extract 0.1.0 input=\"seq.tfield\" frame=6";
  g.excluded_occupied = 3;
  g.excluded_unknown = 1;
  DegeneratePoint w;
  w.id = 0;
  w.type = DegenerateType::kWedge;
  w.winding = 1;
  w.position = {0.123456789012345, -0.5};
  w.separatrix_angles = {3.14159};
  w.delta = 0.25;
  w.lfs = 1.1;
  DegeneratePoint t;
  t.id = 1;
  t.type = DegenerateType::kTrisector;
  t.winding = -1;
  t.position = {1.0 / 3.0, 0.75};
  t.separatrix_angles = {0.1, 2.2, 4.3};
  t.delta = -0.5;
  t.lfs = 0.9;
  t.location = DegeneratePoint::Location::kMinimumNorm;
  t.rays = DegeneratePoint::RaySource::kCircle;
  DegeneratePoint h;
  h.id = 2;
  h.type = DegenerateType::kHigherOrder;
  h.winding = -2;
  h.position = {-1.0, 1.0};
  h.location = DegeneratePoint::Location::kOutlineRoot;
  h.merged = 2;
  g.points = {w, t, h};
  TopoEdge e0;
  e0.id = 0;
  e0.from = 0;
  e0.to = 1;
  e0.end = EdgeEnd::kDegeneratePoint;
  e0.polyline = {w.position, {0.2, 0.1}, t.position};
  e0.length = 1.5;
  TopoEdge e1;
  e1.id = 1;
  e1.from = 1;
  e1.end = EdgeEnd::kUnknown;
  e1.polyline = {t.position, {2.0, 0.75}};
  e1.length = 1.6666666;
  e1.samples = {{1.0, 0.75}, {1.5, 0.75}};
  e1.sample_gain = {0.5, 0.25};
  e1.mean_gain = 0.375;
  e1.cost = 1.0 / 0.375;
  TopoEdge e2;
  e2.id = 2;
  e2.from = 2;
  e2.to = 0;
  e2.end = EdgeEnd::kRepaired;
  e2.polyline = {h.position, w.position};
  e2.length = 2.0;
  g.edges = {e0, e1, e2};
  g.medial_axis = {{{0.025, 0.025}, 0.5}, {{0.075, 0.025}, 0.55}};
  return g;
}

std::string text(const TopologyGraph& g) {
  std::ostringstream out;
  write_topology_json(out, g);
  return out.str();
}

TopologyGraph parse(const std::string& s) {
  std::istringstream in(s);
  return read_topology_json(in, "topo.json");
}

TEST(TopologyJson, RoundTripIsExactAndBytesAreStable) {
  const TopologyGraph g = sample_graph();
  const std::string a = text(g);
  const TopologyGraph r = parse(a);
  EXPECT_EQ(text(r), a);
  EXPECT_TRUE(r.grid.same_as(g.grid));
  EXPECT_EQ(r.time, g.time);
  EXPECT_EQ(r.frame, 6);
  EXPECT_EQ(r.provenance, g.provenance);
  EXPECT_EQ(r.excluded_occupied, 3);
  EXPECT_EQ(r.excluded_unknown, 1);
  ASSERT_EQ(r.points.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(r.points[k].position, g.points[k].position);  // exact
    EXPECT_EQ(r.points[k].type, g.points[k].type);
    EXPECT_EQ(r.points[k].winding, g.points[k].winding);
    EXPECT_EQ(r.points[k].separatrix_angles, g.points[k].separatrix_angles);
    EXPECT_EQ(r.points[k].delta, g.points[k].delta);
    EXPECT_EQ(r.points[k].lfs, g.points[k].lfs);
    EXPECT_EQ(r.points[k].location, g.points[k].location);
    EXPECT_EQ(r.points[k].rays, g.points[k].rays);
    EXPECT_EQ(r.points[k].merged, g.points[k].merged);
  }
  ASSERT_EQ(r.edges.size(), 3u);
  EXPECT_EQ(r.edges[1].to, -1);
  EXPECT_TRUE(r.edges[1].open());
  EXPECT_EQ(r.edges[1].sample_gain, g.edges[1].sample_gain);
  EXPECT_EQ(r.edges[1].mean_gain, 0.375);
  EXPECT_EQ(r.edges[1].cost, g.edges[1].cost);
  EXPECT_TRUE(r.edges[0].samples.empty());
  EXPECT_EQ(r.edges[0].mean_gain, -1.0);
  EXPECT_EQ(r.edges[2].end, EdgeEnd::kRepaired);
  for (std::size_t k = 0; k < 3; ++k) {
    ASSERT_EQ(r.edges[k].polyline.size(), g.edges[k].polyline.size());
    for (std::size_t q = 0; q < g.edges[k].polyline.size(); ++q)
      EXPECT_LT((r.edges[k].polyline[q] - g.edges[k].polyline[q]).norm(), 1e-6);
    EXPECT_EQ(r.edges[k].length, g.edges[k].length);
  }
  ASSERT_EQ(r.medial_axis.size(), 2u);
  EXPECT_EQ(r.medial_axis[1].radius, 0.55);
  // One node and one edge per line; the tag first.
  EXPECT_EQ(a.rfind("{\n\"format\": \"tensorscan-topology\",\n", 0), 0u);
  EXPECT_NE(a.find("\n  {\"id\":1,\"type\":\"trisector\""), std::string::npos);
}

TEST(TopologyJson, EmptyGraphRoundTrips) {
  TopologyGraph g;
  g.grid = {10, 10, 0.05, {0, 0}};
  const std::string a = text(g);
  const TopologyGraph r = parse(a);
  EXPECT_TRUE(r.points.empty());
  EXPECT_TRUE(r.edges.empty());
  EXPECT_EQ(text(r), a);
  EXPECT_EQ(nlohmann::json::parse(a)["nodes"], nlohmann::json::array());
  EXPECT_FALSE(nlohmann::json::parse(a).contains("medial_axis"));
}

// Reads `doc` after `edit`, expecting an error whose message contains
// `what`.
void expect_error(const std::function<void(nlohmann::json&)>& edit,
                  const std::string& what) {
  nlohmann::json doc = nlohmann::json::parse(text(sample_graph()));
  edit(doc);
  try {
    parse(doc.dump());
    ADD_FAILURE() << "no error for " << what;
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "topo.json");
    EXPECT_NE(e.message().find(what), std::string::npos) << e.message();
  }
}

TEST(TopologyJson, ReaderChecksNameTheKey) {
  expect_error([](nlohmann::json& d) { d["format"] = "something"; },
               "not a topology graph");
  expect_error([](nlohmann::json& d) { d.erase("format"); },
               "not a topology graph");
  expect_error([](nlohmann::json& d) { d["version"] = 2; }, "version");
  expect_error([](nlohmann::json& d) { d["grid"]["resolution"] = -1; }, "grid");
  expect_error([](nlohmann::json& d) { d.erase("edges"); }, "edges");
  expect_error([](nlohmann::json& d) { d["nodes"][1]["id"] = 5; },
               "nodes[1].id");
  expect_error([](nlohmann::json& d) { d["nodes"][0]["type"] = "vortex"; },
               "nodes[0].type");
  // A vector field's type is a known name, but not for a wedge's winding.
  expect_error([](nlohmann::json& d) { d["nodes"][0]["type"] = "saddle"; },
               "nodes[0]: type saddle does not match winding 1");
  expect_error([](nlohmann::json& d) { d["nodes"][0]["winding"] = -1; },
               "does not match winding");
  expect_error([](nlohmann::json& d) { d["nodes"][0]["position"] = {1.0}; },
               "nodes[0].position");
  expect_error([](nlohmann::json& d) { d["edges"][0]["to"] = 7; },
               "edges[0].to");
  expect_error([](nlohmann::json& d) { d["edges"][0]["to"] = nullptr; },
               "edges[0].to");
  expect_error([](nlohmann::json& d) { d["edges"][1]["to"] = 0; },
               "edges[1].to");
  expect_error([](nlohmann::json& d) { d["edges"][1]["open"] = false; },
               "edges[1].open");
  expect_error([](nlohmann::json& d) { d["edges"][0]["end"] = "nowhere"; },
               "edges[0].end");
  expect_error(
      [](nlohmann::json& d) {
        d["edges"][0]["polyline"] = nlohmann::json::array();
      },
      "edges[0].polyline");
  expect_error([](nlohmann::json& d) { d["edges"][1]["sample_gain"] = {0.5}; },
               "samples and sample_gain");
  expect_error([](nlohmann::json& d) { d["edges"][0]["mean_gain"] = 0.5; },
               "edges[0].samples");
  expect_error([](nlohmann::json& d) { d["edges"][0]["colour"] = "red"; },
               "unknown key 'edges[0].colour'");
  expect_error([](nlohmann::json& d) { d["nodez"] = 1; },
               "unknown key 'nodez'");
  std::istringstream broken("{\"format\": \"tensorscan-topology\", ");
  EXPECT_THROW(read_topology_json(broken, "x.json"), Error);
  // The writer refuses what the reader would refuse.
  TopologyGraph bad = sample_graph();
  bad.edges[0].to = 9;
  std::ostringstream out;
  EXPECT_THROW(write_topology_json(out, bad), Error);
}

TEST(TopologyJson, SniffingAndInfoSummary) {
  testing::TempDir dir;
  const std::string topo = dir.file("topo.json");
  write_topology_json(topo, sample_graph());
  EXPECT_TRUE(is_topology_json(topo));
  testing::write_file(dir.file("camera.json"), "{\"width\": 640}");
  EXPECT_FALSE(is_topology_json(dir.file("camera.json")));
  testing::write_file(dir.file("broken.json"), "{");
  EXPECT_FALSE(is_topology_json(dir.file("broken.json")));
  EXPECT_FALSE(is_topology_json(dir.file("missing.json")));
  EXPECT_THROW(read_topology_json(dir.file("missing.json")), Error);
  const nlohmann::json j =
      nlohmann::json::parse(topology_info(read_topology_json(topo), topo));
  EXPECT_EQ(j["path"], topo);
  EXPECT_EQ(j["format"], "json");
  EXPECT_EQ(j["content"], "topology");
  EXPECT_EQ(j["nodes"], 3);
  EXPECT_EQ(j["wedges"], 1);
  EXPECT_EQ(j["trisectors"], 1);
  EXPECT_EQ(j["higher_order"], 1);
  EXPECT_EQ(j["winding_sum"], -2);
  EXPECT_EQ(j["edges"], 3);
  EXPECT_EQ(j["open_edges"], 1);
  EXPECT_EQ(j["edge_ends"]["repaired"], 1);
  EXPECT_EQ(j["edge_ends"]["unknown"], 1);
  EXPECT_EQ(j["components"], 1);  // 0-1 traced, 2-0 repaired
  EXPECT_EQ(j["has_gain"], true);
  EXPECT_EQ(j["medial_axis_points"], 2);
  EXPECT_DOUBLE_EQ(j["total_length_m"].get<double>(), 1.5 + 1.6666666 + 2.0);
  // The atomic writer leaves nothing else behind.
  EXPECT_EQ(
      testing::list_dir(dir.path()),
      std::vector<std::string>({"broken.json", "camera.json", "topo.json"}));
}

}  // namespace
}  // namespace ts
