// route.json (io/route_json.h): exact round trips of every field (awkward
// doubles, infinite branch costs as null, ids -1 as null), byte-identical
// rewrites, the summary, and the reader's and writer's refusals naming the
// key.

#include "io/route_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "support/test_support.h"

namespace ts {
namespace {

RoutePlan sample_plan() {
  RoutePlan p;
  p.terminate = false;
  p.stop_gain = 0.01;
  p.max_remaining_gain = 0.1 + 0.2;  // 0.30000000000000004
  p.max_inaccessible_gain = 1e-300;
  p.accessible_edges = 5;
  p.inaccessible_edges = 2;
  p.trisector = 3;
  p.branch = 1;
  p.branch_edge = 7;
  p.branch_angle = 4.71238898038469;
  p.target_edge = 9;
  p.target = {-0.0, 1.0 / 3.0};
  p.robot = {2.5, -7.125};
  p.root = 3;
  p.root_position = {2.4, -7.0};
  p.root_distance = 0.15206906325745535;
  p.robot_radius = 0.28;
  RouteBranch a;
  a.edge = 2;
  a.neighbour = -1;
  a.angle = 0.1;
  a.accessible = false;
  a.in_tree = false;
  a.edge_gain = 0.9;
  a.edge_cost = 1.0 / 0.9;
  a.cost = std::numeric_limits<double>::infinity();
  a.max_gain = 0.9;
  RouteBranch b;
  b.edge = 7;
  b.neighbour = 4;
  b.angle = 4.71238898038469;
  b.in_tree = true;
  b.edge_gain = 0.005;
  b.edge_cost = 200;
  b.cost = 201.25;
  b.max_gain = 0.8;
  b.target_edge = 9;
  b.targets = 2;
  b.subtree_edges = 3;
  p.branches = {a, b};
  p.tree = {{7, 3, 4, 7, 0.005, 200, 200}, {9, 4, -1, 7, 0.8, 1.25, 201.25}};
  p.reason = "at trisector 3: leave along edge 7 \"quoted\"";
  p.provenance = "route-plan 0.1.0 input=\"g.json\"";
  return p;
}

void expect_same(const RoutePlan& a, const RoutePlan& b) {
  EXPECT_EQ(a.terminate, b.terminate);
  // Bit-exact doubles: compare with ==, and the sign of zero.
  EXPECT_EQ(a.stop_gain, b.stop_gain);
  EXPECT_EQ(a.max_remaining_gain, b.max_remaining_gain);
  EXPECT_EQ(a.max_inaccessible_gain, b.max_inaccessible_gain);
  EXPECT_EQ(a.accessible_edges, b.accessible_edges);
  EXPECT_EQ(a.inaccessible_edges, b.inaccessible_edges);
  EXPECT_EQ(a.trisector, b.trisector);
  EXPECT_EQ(a.branch, b.branch);
  EXPECT_EQ(a.branch_edge, b.branch_edge);
  EXPECT_EQ(a.branch_angle, b.branch_angle);
  EXPECT_EQ(a.target_edge, b.target_edge);
  EXPECT_EQ(a.target, b.target);
  EXPECT_EQ(std::signbit(a.target.x()), std::signbit(b.target.x()));
  EXPECT_EQ(a.robot, b.robot);
  EXPECT_EQ(a.root, b.root);
  EXPECT_EQ(a.root_position, b.root_position);
  EXPECT_EQ(a.root_distance, b.root_distance);
  EXPECT_EQ(a.robot_radius, b.robot_radius);
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_EQ(a.provenance, b.provenance);
  ASSERT_EQ(a.branches.size(), b.branches.size());
  for (std::size_t k = 0; k < a.branches.size(); ++k) {
    const RouteBranch &x = a.branches[k], &y = b.branches[k];
    EXPECT_EQ(x.edge, y.edge);
    EXPECT_EQ(x.neighbour, y.neighbour);
    EXPECT_EQ(x.angle, y.angle);
    EXPECT_EQ(x.accessible, y.accessible);
    EXPECT_EQ(x.in_tree, y.in_tree);
    EXPECT_EQ(x.edge_gain, y.edge_gain);
    EXPECT_EQ(x.edge_cost, y.edge_cost);
    EXPECT_EQ(x.cost, y.cost);
    EXPECT_EQ(x.max_gain, y.max_gain);
    EXPECT_EQ(x.target_edge, y.target_edge);
    EXPECT_EQ(x.targets, y.targets);
    EXPECT_EQ(x.subtree_edges, y.subtree_edges);
  }
  ASSERT_EQ(a.tree.size(), b.tree.size());
  for (std::size_t k = 0; k < a.tree.size(); ++k) {
    const RouteTreeEdge &x = a.tree[k], &y = b.tree[k];
    EXPECT_EQ(x.edge, y.edge);
    EXPECT_EQ(x.parent, y.parent);
    EXPECT_EQ(x.child, y.child);
    EXPECT_EQ(x.branch_edge, y.branch_edge);
    EXPECT_EQ(x.gain, y.gain);
    EXPECT_EQ(x.cost, y.cost);
    EXPECT_EQ(x.path_cost, y.path_cost);
  }
}

std::string to_text(const RoutePlan& p) {
  std::ostringstream out;
  write_route_json(out, p);
  return out.str();
}

RoutePlan from_text(const std::string& text) {
  std::istringstream in(text);
  return read_route_json(in, "route.json");
}

TEST(RouteJson, RoundTripsExactly) {
  const RoutePlan p = sample_plan();
  const std::string text = to_text(p);
  const RoutePlan q = from_text(text);
  expect_same(p, q);
  EXPECT_TRUE(std::isinf(q.branches[0].cost));
  EXPECT_EQ(to_text(q), text);
  // One top-level key, branch or tree edge per line.
  EXPECT_NE(text.find("\n\"format\": \"tensorscan-route\",\n"),
            std::string::npos);
  EXPECT_NE(text.find("\n  {\"edge\":2,\"neighbour\":null,"), std::string::npos)
      << text;
  EXPECT_NE(text.find("\"cost\":null"), std::string::npos);
  EXPECT_NE(text.find("\"child\":null"), std::string::npos);

  // A terminated plan: no trisector, branch or target; empty lists.
  RoutePlan t;
  t.terminate = true;
  t.max_remaining_gain = 0.0042;
  t.reason = "every accessible edge has mean gain below 0.01";
  const std::string tt = to_text(t);
  EXPECT_NE(tt.find("\"trisector\": null"), std::string::npos) << tt;
  EXPECT_NE(tt.find("\"branches\": [],"), std::string::npos) << tt;
  expect_same(t, from_text(tt));
}

TEST(RouteJson, PathOverloadsWriteAtomicallyAndRead) {
  testing::TempDir dir;
  const RoutePlan p = sample_plan();
  write_route_json(dir.file("route.json"), p);
  expect_same(p, read_route_json(dir.file("route.json")));
  EXPECT_EQ(testing::list_dir(dir.path()),
            std::vector<std::string>{"route.json"});
  EXPECT_THROW(write_route_json(dir.file("no/route.json"), p), Error);
  EXPECT_THROW(read_route_json(dir.file("missing.json")), Error);
}

TEST(RouteJson, SummaryNamesTheDecision) {
  const nlohmann::json s =
      nlohmann::json::parse(route_summary(sample_plan(), "r.json"));
  EXPECT_EQ(s["path"], "r.json");
  EXPECT_EQ(s["terminate"], false);
  EXPECT_EQ(s["trisector"], 3);
  EXPECT_EQ(s["branch_edge"], 7);
  EXPECT_EQ(s["target_edge"], 9);
  EXPECT_EQ(s["target_cost"], 201.25);
  EXPECT_EQ(s["max_remaining_gain"], 0.1 + 0.2);
  EXPECT_EQ(s["branches"], 2);
  RoutePlan t;
  t.terminate = true;
  const nlohmann::json u = nlohmann::json::parse(route_summary(t, "t.json"));
  EXPECT_TRUE(u["target"].is_null());
  EXPECT_TRUE(u["target_cost"].is_null());
  EXPECT_TRUE(u["branch"].is_null());
}

// Replaces the first occurrence of `from` (which must exist) in the text.
std::string edit(std::string text, const std::string& from,
                 const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

void expect_error(const std::string& text, const std::string& needle) {
  try {
    from_text(text);
    ADD_FAILURE() << "no error for " << needle;
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "route.json");
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
        << "'" << e.what() << "' lacks '" << needle << "'";
  }
}

TEST(RouteJson, ReaderRejectsBadFilesNamingTheKey) {
  const std::string good = to_text(sample_plan());
  expect_error("", "not valid JSON");
  expect_error("[1, 2]", "expected a JSON object");
  expect_error(edit(good, "tensorscan-route", "tensorscan-topology"),
               "not a route plan");
  expect_error(edit(good, "\"version\": 1", "\"version\": 2"), "version");
  expect_error(edit(good, "\"terminate\": false", "\"terminte\": false"),
               "unknown key 'terminte'");
  expect_error(edit(good, "\"terminate\": false", "\"terminate\": 0"),
               "terminate: must be true or false");
  expect_error(edit(good, "\"stop_gain\": 0.01", "\"stop_gain\": 0.0"),
               "stop_gain");
  expect_error(edit(good, "\"trisector\": 3", "\"trisector\": -1"),
               "trisector: must be an id >= 0 or null");
  expect_error(edit(good, "\"branch\": 1", "\"branch\": 2"),
               "branch: must index branches");
  expect_error(edit(good, "\"branch_edge\": 7", "\"branch_edge\": 2"),
               "branch_edge");
  expect_error(edit(good, "\"target\": [", "\"target\": [1, "), "target");
  expect_error(edit(good, "\"cost\":201.25", "\"cost\":-1"),
               "branches[1].cost");
  expect_error(edit(good, "\"targets\":2", "\"targets\":2.5"),
               "branches[1].targets: must be an integer");
  expect_error(
      edit(good, "\"subtree_edges\":3}", "\"subtree_edges\":3,\"x\":1}"),
      "unknown key 'branches[1].x'");
  expect_error(edit(good, "\"parent\":4", "\"parent\":null"),
               "tree[1].parent: must be an integer");
  expect_error(edit(good, "\"path_cost\":201.25", "\"path_cost\":\"a\""),
               "tree[1].path_cost");
  expect_error(edit(good, "\"reason\": ", "\"reasons\": "), "reasons");
}

TEST(RouteJson, WriterRefusesPlansThatWouldNotReadBack) {
  const auto refuses = [](const RoutePlan& p) {
    std::ostringstream out;
    EXPECT_THROW(write_route_json(out, p), Error);
  };
  RoutePlan p = sample_plan();
  p.max_remaining_gain = NAN;
  refuses(p);
  p = sample_plan();
  p.branches[1].cost = NAN;
  refuses(p);
  p = sample_plan();
  p.branch = 5;
  refuses(p);
  p = sample_plan();
  p.target_edge = -2;
  refuses(p);
  p = sample_plan();
  p.tree[0].path_cost = INFINITY;
  refuses(p);
  p = sample_plan();
  p.target.y() = INFINITY;
  refuses(p);
}

}  // namespace
}  // namespace ts
