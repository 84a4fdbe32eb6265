// Information gain of topology edges (lib/map/info_gain.h): edge sampling,
// the candidate views of the robot profiles, the trapezoidal mean and the
// capped cost, and the gains of a hand-made graph over a half-known OctoMap
// (an edge in unknown space gains 1, one deep in known space 0, one
// crossing over in between), through the library and the file-level call.

#include "map/info_gain.h"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/octomap_io.h"
#include "io/topology_json.h"
#include "sim/scene_gen.h"
#include "support/test_support.h"

namespace ts {
namespace {

using ts::testing::TempDir;

constexpr double kRes = 0.1;

TEST(EdgeSamples, EvenlySpacedInArcLength) {
  const std::vector<Eigen::Vector2d> straight = {{0, 0}, {2, 0}};
  const std::vector<Eigen::Vector2d> s = edge_samples(straight, 0.5);
  ASSERT_EQ(s.size(), 5u);
  for (int k = 0; k < 5; ++k)
    EXPECT_NEAR((s[k] - Eigen::Vector2d(0.5 * k, 0)).norm(), 0.0, 1e-12);
  // An L of length 1 + 0.6 = 1.6 m at 0.5 m: n = 4 segments of 0.4 m.
  const std::vector<Eigen::Vector2d> ell = {{0, 0}, {1, 0}, {1, 0.6}};
  const std::vector<Eigen::Vector2d> l = edge_samples(ell, 0.5);
  ASSERT_EQ(l.size(), 5u);
  EXPECT_NEAR((l[2] - Eigen::Vector2d(0.8, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((l[3] - Eigen::Vector2d(1.0, 0.2)).norm(), 0, 1e-12);
  EXPECT_NEAR((l[4] - Eigen::Vector2d(1.0, 0.6)).norm(), 0, 1e-12);
  // Shorter than the spacing: both ends; zero length: one point.
  EXPECT_EQ(edge_samples({{0, 0}, {0.1, 0}}, 0.5).size(), 2u);
  EXPECT_EQ(edge_samples({{3, 4}}, 0.5).size(), 1u);
  EXPECT_EQ(edge_samples({{3, 4}, {3, 4}}, 0.5).size(), 1u);
  EXPECT_THROW(edge_samples(straight, 0.0), Error);
}

TEST(EdgeGain, TrapezoidalMeanAndCappedCost) {
  EXPECT_DOUBLE_EQ(mean_edge_gain({0.4}), 0.4);
  EXPECT_DOUBLE_EQ(mean_edge_gain({0.0, 1.0}), 0.5);
  // (0.5 * 0 + 1 + 1 + 0.5 * 0) / 3
  EXPECT_DOUBLE_EQ(mean_edge_gain({0.0, 1.0, 1.0, 0.0}), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(mean_edge_gain({}), 0.0);
  EXPECT_DOUBLE_EQ(edge_cost(0.25), 4.0);
  EXPECT_DOUBLE_EQ(edge_cost(0.0), kMaxEdgeCost);
  EXPECT_DOUBLE_EQ(edge_cost(1e-9), kMaxEdgeCost);
}

TEST(CandidateViews, FromTheRobotProfiles) {
  InfoGainOptions o;
  const RobotProfile turtle = load_robot_profile("turtlebot");
  const std::vector<GainView> t = candidate_views(turtle, o);
  ASSERT_EQ(t.size(), 8u);
  for (int k = 0; k < 8; ++k) {
    EXPECT_DOUBLE_EQ(t[k].height, 0.30);
    EXPECT_DOUBLE_EQ(t[k].pitch, 0.0);
    EXPECT_DOUBLE_EQ(t[k].yaw, 2 * M_PI * k / 8);
  }
  const RobotProfile fetch = load_robot_profile("fetch");
  EXPECT_EQ(candidate_views(fetch, o).size(), 8u * 1 * 3);  // the default
  o.heights = 2;
  const std::vector<GainView> f = candidate_views(fetch, o);
  ASSERT_EQ(f.size(), 8u * 2 * 3);
  // Heights 0.4 and 1.5 m; pitches -30, 15 and 60 degrees; yaw outermost.
  EXPECT_NEAR(f[0].height, 0.4, 1e-12);
  EXPECT_NEAR(f[3].height, 1.5, 1e-12);
  EXPECT_NEAR(f[0].pitch, -M_PI / 6, 1e-12);
  EXPECT_NEAR(f[1].pitch, M_PI / 12, 1e-12);
  EXPECT_NEAR(f[2].pitch, M_PI / 3, 1e-12);
  EXPECT_DOUBLE_EQ(f[6].yaw, 2 * M_PI / 8);
  o.heights = 1;
  o.pitches = 1;
  o.yaws = 4;
  const std::vector<GainView> one = candidate_views(fetch, o);
  ASSERT_EQ(one.size(), 4u);
  EXPECT_NEAR(one[0].height, 0.95, 1e-12);
  EXPECT_NEAR(one[0].pitch, M_PI / 12, 1e-12);
  o.yaws = 0;
  EXPECT_THROW(candidate_views(fetch, o), Error);
}

// Known free space for x < 0 (a 14 m x 10 m block below the robot's
// height), unknown elsewhere.
octomap::OcTree half_known_tree() {
  octomap::OcTree tree(kRes);
  const float known = tree.getClampingThresMinLog();
  for (double z = 0.05; z < 1.5; z += kRes)
    for (double y = -4.95; y < 5; y += kRes)
      for (double x = -13.95; x < 0; x += kRes)
        tree.setNodeValue(octomap::point3d(x, y, z), known, true);
  tree.updateInnerOccupancy();
  return tree;
}

TopologyGraph hand_graph() {
  TopologyGraph g;
  g.grid.width = 400;
  g.grid.height = 200;
  g.grid.resolution = 0.05;
  g.grid.origin = Eigen::Vector2d(-10, -5);
  g.provenance = "topo-extract test";
  for (int k = 0; k < 4; ++k) {
    DegeneratePoint p;
    p.id = k;
    p.type = k % 2 ? DegenerateType::kTrisector : DegenerateType::kWedge;
    p.winding = k % 2 ? -1 : 1;
    g.points.push_back(p);
  }
  g.points[0].position = {6, 0};
  g.points[1].position = {8, 0};
  g.points[2].position = {-7, 0};
  g.points[3].position = {-5, 0};
  const auto edge = [&](int id, int from, int to,
                        std::vector<Eigen::Vector2d> line) {
    TopoEdge e;
    e.id = id;
    e.from = from;
    e.to = to;
    e.end = EdgeEnd::kDegeneratePoint;
    e.polyline = std::move(line);
    for (std::size_t k = 1; k < e.polyline.size(); ++k)
      e.length += (e.polyline[k] - e.polyline[k - 1]).norm();
    g.edges.push_back(e);
  };
  edge(0, 0, 1, {{6, 0}, {8, 0}});     // deep in unknown space
  edge(1, 2, 3, {{-7, 0}, {-5, 0}});   // deep in known space
  edge(2, 3, 0, {{-5, 0}, {6, 0.0}});  // from known to unknown
  return g;
}

TEST(InfoGain, HalfKnownGraph) {
  const octomap::OcTree tree = half_known_tree();
  InfoGainOptions o;
  o.view.robot_height = 1.5;
  const EntropyVolume volume(tree, o.view);
  const RobotProfile turtle = load_robot_profile("turtlebot");
  CameraIntrinsics cam;
  cam.min_range = 0.5;
  cam.max_range = 4.0;
  const std::vector<GainView> views = candidate_views(turtle, o);
  TopologyGraph g = hand_graph();
  const InfoGainSummary s = compute_info_gain(volume, cam, views, 0.5, &g);
  EXPECT_EQ(s.edges, 3);
  EXPECT_EQ(s.samples, 5 + 5 + 23);
  EXPECT_EQ(s.unique_points, 5 + 5 + 23 - 2);  // (-5, 0) and (6, 0) shared
  EXPECT_EQ(s.views_per_point, 8);
  // Unknown everywhere within 4 m: every view scores 1.
  ASSERT_EQ(g.edges[0].sample_gain.size(), 5u);
  for (double v : g.edges[0].sample_gain) EXPECT_NEAR(v, 1.0, 1e-9);
  EXPECT_NEAR(g.edges[0].mean_gain, 1.0, 1e-9);
  EXPECT_NEAR(g.edges[0].cost, 1.0, 1e-9);
  // Known everywhere within 4 m (x <= -1, |y| <= 4.9).
  for (double v : g.edges[1].sample_gain) EXPECT_NEAR(v, 0.0, 1e-7);
  EXPECT_LT(g.edges[1].mean_gain, kMinEdgeGain);
  EXPECT_DOUBLE_EQ(g.edges[1].cost, kMaxEdgeCost);
  EXPECT_EQ(s.zero_gain_edges, 1);
  // Crossing: 0 while x <= -4.5 (views reach x < -0.5 at most), rising
  // towards the boundary, 1 from x >= 4.5 on; non-decreasing in x here
  // since the best view looks towards +x.
  const TopoEdge& c = g.edges[2];
  ASSERT_EQ(c.samples.size(), 23u);
  for (std::size_t k = 0; k < c.samples.size(); ++k) {
    const double x = c.samples[k].x();
    if (x < -4.1) {
      EXPECT_NEAR(c.sample_gain[k], 0.0, 1e-7) << x;
    }
    if (x > 4.1) {
      EXPECT_NEAR(c.sample_gain[k], 1.0, 1e-9) << x;
    }
    if (k) {
      EXPECT_GE(c.sample_gain[k], c.sample_gain[k - 1] - 1e-12) << x;
    }
  }
  // At x = -0.5 the camera looks at the boundary from 0.5 m: strictly
  // between; at the boundary itself (x = 0) the +x view is all unknown.
  EXPECT_GT(c.sample_gain[9], 0.2);
  EXPECT_LT(c.sample_gain[9], 1.0);
  EXPECT_NEAR(c.mean_gain, mean_edge_gain(c.sample_gain), 1e-15);
  EXPECT_NEAR(c.cost, 1.0 / c.mean_gain, 1e-12);
  EXPECT_NEAR(s.max_gain, 1.0, 1e-9);
  EXPECT_NEAR(s.mean_gain,
              (g.edges[0].mean_gain + g.edges[1].mean_gain + c.mean_gain) / 3,
              1e-12);

  // Point gain = the best of the views; deterministic.
  EXPECT_NEAR(point_gain(volume, cam, views, {7, 0}), 1.0, 1e-9);
  TopologyGraph again = hand_graph();
  compute_info_gain(volume, cam, views, 0.5, &again);
  for (std::size_t e = 0; e < g.edges.size(); ++e)
    EXPECT_EQ(g.edges[e].sample_gain, again.edges[e].sample_gain);
}

TEST(InfoGain, FileRoundTripAndDeterminism) {
  TempDir dir;
  const std::string map = dir.file("map.ot"), topo = dir.file("topo.json");
  write_octree(map, half_known_tree(), "test map");
  write_topology_json(topo, hand_graph());
  InfoGainOptions o;
  o.yaws = 4;
  const std::string out = dir.file("gain.json");
  const nlohmann::json summary = nlohmann::json::parse(
      info_gain_file(map, topo, out, "fetch", o, "info-gain test"));
  EXPECT_EQ(summary["edges"], 3);
  EXPECT_EQ(summary["views_per_point"], 4 * 1 * 3);
  EXPECT_EQ(summary["robot"], "fetch");
  EXPECT_EQ(summary["camera"], "kinect-v1");
  EXPECT_EQ(summary["zero_gain_edges"], 1);
  EXPECT_FALSE(summary.contains("seconds"));
  const TopologyGraph g = read_topology_json(out);
  ASSERT_EQ(g.edges.size(), 3u);
  EXPECT_EQ(g.provenance, "info-gain test | topo-extract test");
  EXPECT_NEAR(g.edges[0].mean_gain, 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(g.edges[1].cost, kMaxEdgeCost);
  EXPECT_EQ(g.edges[2].samples.size(), 23u);
  EXPECT_NEAR(g.edges[2].mean_gain, mean_edge_gain(g.edges[2].sample_gain),
              1e-12);
  // Same inputs, same bytes.
  const std::string out2 = dir.file("gain2.json");
  info_gain_file(map, topo, out2, "fetch", o, "info-gain test");
  EXPECT_EQ(ts::testing::read_file(out), ts::testing::read_file(out2));
  // Never over an input; a .json output only; bad robot.
  EXPECT_THROW(info_gain_file(map, topo, topo, "fetch", o, "x"), Error);
  EXPECT_THROW(info_gain_file(map, topo, dir.file("g.txt"), "fetch", o, "x"),
               Error);
  EXPECT_THROW(info_gain_file(map, topo, dir.file("g.json"), "nobot", o, "x"),
               Error);
  EXPECT_FALSE(ts::testing::file_exists(dir.file("g.json")));
}

// A generated `small` scene (scene-gen, seed 5) observed through its
// ground-truth floor map: free cells as free voxel columns up to the robot
// height, occupied cells as occupied columns. Edges: 0.5 m segments on a
// 0.5 m lattice of free cells.
std::unique_ptr<octomap::OcTree> observed_tree(const FloorMap& m,
                                               const Eigen::Vector2d& centre,
                                               double radius) {
  auto tree = std::make_unique<octomap::OcTree>(0.05);
  const float free = tree->getClampingThresMinLog(),
              occ = tree->getClampingThresMaxLog();
  for (int j = 0; j < m.cells.height(); ++j)
    for (int i = 0; i < m.cells.width(); ++i) {
      const Eigen::Vector2d c = m.cells.cell_center(i, j);
      const int v = m.cells.at(i, j);
      if (v < 0 || (c - centre).norm() > radius) continue;
      for (double z = 0.025; z < 1.5; z += 0.05)
        tree->setNodeValue(octomap::point3d(c.x(), c.y(), z),
                           v == 0 ? free : occ, true);
    }
  tree->updateInnerOccupancy();
  return tree;
}

TEST(InfoGain, GeneratedSceneObservedAndNot) {
  SceneOptions so;
  so.seed = 5;
  const Scene scene = generate_scene(ScenePreset::kSmall, so);
  const FloorMap& m = scene.floor_map;
  const Eigen::Vector2d start = scene.info.start.position();
  const auto free_at = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2i c = m.cells.world_to_cell(p);
    return m.cells.inside(c.x(), c.y()) && m.cells.at(c.x(), c.y()) == 0;
  };
  TopologyGraph g;
  g.grid = m.cells.geometry();
  const Eigen::Vector2d lo = m.cells.origin(), hi = g.grid.max_corner();
  for (double y = lo.y() + 0.25; y < hi.y(); y += 0.5)
    for (double x = lo.x() + 0.25; x < hi.x(); x += 0.5) {
      const Eigen::Vector2d a(x, y), b(x + 0.5, y);
      if (!free_at(a) || !free_at(b)) continue;
      for (const Eigen::Vector2d& p : {a, b}) {
        DegeneratePoint d;
        d.id = static_cast<int>(g.points.size());
        d.position = p;
        d.winding = 1;
        g.points.push_back(d);
      }
      TopoEdge e;
      e.id = static_cast<int>(g.edges.size());
      e.from = e.id * 2;
      e.to = e.id * 2 + 1;
      e.end = EdgeEnd::kDegeneratePoint;
      e.polyline = {a, b};
      e.length = 0.5;
      g.edges.push_back(e);
    }
  ASSERT_GT(g.edges.size(), 20u);
  InfoGainOptions o;
  o.view.robot_height = 1.5;
  const std::vector<GainView> views =
      candidate_views(load_robot_profile("turtlebot"), o);
  CameraIntrinsics cam;
  cam.min_range = 0.5;
  cam.max_range = 4.0;

  // Everything observed: the walls close the building, nothing to gain
  // anywhere (route-plan's termination case).
  TopologyGraph full = g;
  const EntropyVolume all(*observed_tree(m, start, 1e9), o.view);
  const InfoGainSummary sf = compute_info_gain(all, cam, views, 0.5, &full);
  EXPECT_LT(sf.max_gain, 0.01);
  EXPECT_EQ(sf.zero_gain_edges, sf.edges);

  // Only a 2 m disc around the start observed: gains rise away from it.
  TopologyGraph part = g;
  const EntropyVolume disc(*observed_tree(m, start, 2.0), o.view);
  const InfoGainSummary sp = compute_info_gain(disc, cam, views, 0.5, &part);
  EXPECT_GT(sp.max_gain, 0.9);
  double near = 0, far = 0;
  int n_near = 0, n_far = 0;
  for (const TopoEdge& e : part.edges) {
    const double d = (0.5 * (e.polyline[0] + e.polyline[1]) - start).norm();
    if (d < 1.0) {
      near += e.mean_gain;
      ++n_near;
    }
    if (d > 3.0) {
      far += e.mean_gain;
      ++n_far;
    }
    EXPECT_GE(e.mean_gain, full.edges[e.id].mean_gain);
  }
  ASSERT_GT(n_near, 0);
  ASSERT_GT(n_far, 0);
  EXPECT_LT(near / n_near, far / n_far);
  RecordProperty("near_gain", std::to_string(near / n_near));
  RecordProperty("far_gain", std::to_string(far / n_far));
  EXPECT_GT(far / n_far, 0.5);
}

}  // namespace
}  // namespace ts
