// The next-best-view baseline (baseline/nbv_planner.h) on a straight
// corridor whose OctoMap is known up to x = 2 (or from x = -2 on): the
// first edge of the best branch points to the unknown end; with the whole
// corridor known every view gains 0 and the planner is done after growing
// the tree to max_nodes; every edge of the tree keeps the robot disc off
// the blocked (occupied or unknown) cells, checked by brute force; the best
// branch seeds the next tree; the same seed gives the same tree and path.

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <limits>

#include "baseline/baseline_scenes.h"
#include "baseline/nbv_planner.h"
#include "core/error.h"
#include "plan/advect_scenes.h"

namespace ts {
namespace {

using testing::input_at;
using testing::kRadius;

constexpr double kRes = 0.1;  // m, the OctoMap's voxels

// The corridor of advect_scenes.h: free |y| < 0.6 for x in [-5, 5], walls
// 0.1 m thick. `known(x)`: which part the robot has seen; the floor map is
// unknown elsewhere.
template <class Known>
FloorMap corridor(Known known) {
  FloorMap map = testing::straight_corridor();
  Grid2D<std::int8_t>& c = map.cells;
  for (int j = 0; j < c.height(); ++j)
    for (int i = 0; i < c.width(); ++i)
      if (!known(c.cell_center(i, j).x())) c.at(i, j) = kCellUnknown;
  return map;
}

// The OctoMap of the known part of `map`: every voxel of the band z in
// [0, 1.5] above a free cell known free, above an occupied cell known
// occupied; nothing else.
std::unique_ptr<octomap::OcTree> tree_of(const FloorMap& map) {
  auto tree = std::make_unique<octomap::OcTree>(kRes);
  for (double y = -0.75; y < 0.8; y += kRes)
    for (double x = -5.25; x < 5.3; x += kRes) {
      const Eigen::Vector2i c = map.cells.world_to_cell({x, y});
      if (!map.cells.inside(c.x(), c.y())) continue;
      const std::int8_t v = map.cells.at(c.x(), c.y());
      if (v == kCellUnknown) continue;
      const float value = v == kCellOccupied ? tree->getClampingThresMaxLog()
                                             : tree->getClampingThresMinLog();
      for (double z = 0.5 * kRes; z < 1.5; z += kRes)
        tree->setNodeValue(octomap::point3d(x, y, z), value, true);
    }
  tree->updateInnerOccupancy();
  return tree;
}

struct Corridor {
  template <class Known>
  Corridor(Known known, const Eigen::Vector2d& robot)
      : map(corridor(known)),
        tree(tree_of(map)),
        contact(map, kRadius),
        reach(map, contact, robot) {
    in = input_at(map, reach, robot);
    in.tree = tree.get();
  }
  FloorMap map;
  std::unique_ptr<octomap::OcTree> tree;
  ContactTest contact;
  ReachableSpace reach;
  PlannerInput in;
};

PlannerSettings seeded(std::uint64_t seed) {
  PlannerSettings s;
  s.seed = seed;
  return s;
}

Eigen::Vector2d path_end(const PlannerStep& step) {
  return step.path.poses.back().pose.translation.head<2>();
}

TEST(NbvPlanner, FirstEdgePointsToTheUnknownEnd) {
  for (const int side : {+1, -1}) {
    // Known: x < 2 (side +1) or x > -2 (side -1); the robot at x = 0.
    Corridor s([side](double x) { return side * x < 2.0; }, {0.0, 0.0});
    NbvPlanner planner({}, seeded(1));
    const PlannerStep step = planner.plan(s.in);
    ASSERT_FALSE(step.done) << step.note;
    EXPECT_EQ(step.mode, MotionMode::kFrontier);
    const std::vector<NbvNode>& tree = planner.tree();
    const NbvNode& best = tree[static_cast<std::size_t>(planner.best())];
    // The best view is near the unknown end and looks at it.
    EXPECT_GT(side * best.position.x(), 0.5) << side;
    EXPECT_GT(side * std::cos(best.yaw), 0.0) << side;
    EXPECT_GT(best.view_gain, 0.1);
    // Nodes that look away from the unknown end (|yaw| within 45 degrees
    // of the known end) gain nothing: walls and mapped voxels only.
    for (const NbvNode& n : tree) {
      if (n.parent >= 0 && -side * std::cos(n.yaw) > std::sqrt(0.5) &&
          side * n.position.x() < 1.0) {
        EXPECT_LT(n.view_gain, 1e-9);
      }
    }
    // The first edge: straight from the robot towards the unknown end, at
    // most 1 m.
    const Eigen::Vector2d end = path_end(step);
    EXPECT_GT(side * end.x(), 0.2) << side;
    EXPECT_LE(end.norm(), 1.0 + 1e-9);
    for (const StampedPose& p : step.path.poses)
      EXPECT_NEAR(
          p.pose.translation.y() * end.x() - p.pose.translation.x() * end.y(),
          0.0, 1e-9);
    EXPECT_EQ(planner.counters()[0].first, "trees");
    EXPECT_EQ(planner.counters()[0].second, 1);
  }
}

TEST(NbvPlanner, DoneWhenEveryViewGainsNothing) {
  Corridor s([](double) { return true; }, {0.0, 0.0});
  NbvPlannerOptions o;
  NbvPlanner planner(o, seeded(1));
  const PlannerStep step = planner.plan(s.in);
  EXPECT_TRUE(step.done);
  EXPECT_FALSE(step.given_up_left);  // no frontier either
  EXPECT_TRUE(step.path.poses.empty());
  // Grown to the cutoff in batches of `nodes` before giving up.
  EXPECT_EQ(planner.tree().size(), static_cast<std::size_t>(o.max_nodes) + 1);
  for (const NbvNode& n : planner.tree()) EXPECT_EQ(n.view_gain, 0.0);
  const auto c = planner.counters();
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[1].first, "nodes");
  EXPECT_EQ(c[1].second, o.max_nodes);
  EXPECT_EQ(c[2].first, "extensions");
  EXPECT_EQ(c[2].second, (o.max_nodes - o.nodes) / o.nodes);
}

// Brute force: the distance from p to the nearest blocked cell square.
double blocked_clearance(const FloorMap& map, const Eigen::Vector2d& p) {
  const Grid2D<std::int8_t>& c = map.cells;
  const double h = 0.5 * c.resolution();
  double best = std::numeric_limits<double>::infinity();
  for (int j = 0; j < c.height(); ++j)
    for (int i = 0; i < c.width(); ++i) {
      if (c.at(i, j) == kCellFree) continue;
      const Eigen::Vector2d d =
          ((c.cell_center(i, j) - p).cwiseAbs().array() - h).max(0.0);
      best = std::min(best, d.norm());
    }
  return best;
}

TEST(NbvPlanner, EveryEdgeKeepsTheDiscInKnownFreeSpace) {
  // The room with two doorways into unseen rooms, no OctoMap (no gain:
  // the tree grows to the cutoff).
  const FloorMap map = testing::three_rooms(false);
  const Eigen::Vector2d robot(2.0, 1.5);
  const ContactTest contact(map, kRadius);
  const ReachableSpace reach(map, contact, robot);
  NbvPlannerOptions o;
  NbvPlanner planner(o, seeded(3));
  EXPECT_TRUE(planner.plan(input_at(map, reach, robot)).done);
  const std::vector<NbvNode>& tree = planner.tree();
  ASSERT_EQ(tree.size(), static_cast<std::size_t>(o.max_nodes) + 1);
  // What the planner sees: the robot's own floor (base + 0.4 m) is free.
  const FloorMap view = with_robot_floor(map, robot, kRadius + 0.4);
  double worst = std::numeric_limits<double>::infinity();
  double longest = 0.0, farthest_x = 0.0;
  for (std::size_t k = 1; k < tree.size(); ++k) {
    const NbvNode& n = tree[k];
    ASSERT_GE(n.parent, 0);
    ASSERT_LT(static_cast<std::size_t>(n.parent), k);
    const NbvNode& p = tree[static_cast<std::size_t>(n.parent)];
    const double length = (n.position - p.position).norm();
    EXPECT_NEAR(n.cost, p.cost + length, 1e-9);
    EXPECT_GE(length, 0.01);
    longest = std::max(longest, length);
    farthest_x = std::max(farthest_x, n.position.x());
    const int samples = static_cast<int>(std::ceil(length / 0.01));
    for (int i = 0; i <= samples; ++i)
      worst = std::min(
          worst,
          blocked_clearance(view, p.position + (n.position - p.position) *
                                                   (double(i) / samples)));
  }
  EXPECT_GE(worst, kRadius - 1e-9);
  EXPECT_LE(longest, o.extension + 1e-9);
  // The tree explores room A and reaches into the east doorway (its free
  // cells end at x = 3.6, the disc's centre at 3.6 - 0.28 at most).
  EXPECT_GT(farthest_x, 3.0);
  EXPECT_LT(farthest_x, 3.6 - kRadius + 1e-9);
}

TEST(NbvPlanner, DrivesTheEdgeThenSeedsTheNextTreeWithTheBranch) {
  Corridor s([](double x) { return x < 2.0; }, {-2.0, 0.0});
  NbvPlanner planner({}, seeded(5));
  const PlannerStep first = planner.plan(s.in);
  ASSERT_FALSE(first.done) << first.note;
  std::vector<int> branch;
  for (int k = planner.best(); k > 0;
       k = planner.tree()[static_cast<std::size_t>(k)].parent)
    branch.push_back(k);
  const Eigen::Vector2d end = path_end(first);
  EXPECT_EQ(end,
            planner.tree()[static_cast<std::size_t>(branch.back())].position);
  // Half-way along the edge, in the same time step: it drives on to the
  // edge's end, no new tree.
  PlannerInput in = s.in;
  in.first_sub_step = false;
  const Eigen::Vector2d half = 0.5 * (s.in.pose.position() + end);
  in.pose = Pose2D{half.x(), half.y(), 0.0};
  const PlannerStep on = planner.plan(in);
  ASSERT_FALSE(on.done);
  EXPECT_LT((path_end(on) - end).norm(), 1e-12);
  EXPECT_EQ(planner.counters()[0].second, 1);
  // At the edge's end: a new tree, the rest of the branch first.
  in.pose = Pose2D{end.x(), end.y(), 0.0};
  const PlannerStep next = planner.plan(in);
  ASSERT_FALSE(next.done);
  EXPECT_EQ(planner.counters()[0].second, 2);
  int seeded_nodes = 0;
  for (const NbvNode& n : planner.tree()) seeded_nodes += n.seeded;
  if (branch.size() > 1) {
    EXPECT_GE(seeded_nodes, 1);
    EXPECT_TRUE(planner.tree()[1].seeded);
  }
  // The branch's first node was where the robot stands now: not re-added.
  EXPECT_LE(seeded_nodes, static_cast<int>(branch.size()) - 1);
}

TEST(NbvPlanner, SameSeedSameTreeAndPath) {
  Corridor s([](double x) { return x < 2.0; }, {0.0, 0.0});
  NbvPlanner a({}, seeded(7)), b({}, seeded(7)), c({}, seeded(8));
  const PlannerStep pa = a.plan(s.in), pb = b.plan(s.in), pc = c.plan(s.in);
  ASSERT_EQ(a.tree().size(), b.tree().size());
  for (std::size_t k = 0; k < a.tree().size(); ++k) {
    EXPECT_EQ(a.tree()[k].position, b.tree()[k].position);
    EXPECT_EQ(a.tree()[k].yaw, b.tree()[k].yaw);
    EXPECT_EQ(a.tree()[k].branch_gain, b.tree()[k].branch_gain);
  }
  ASSERT_EQ(pa.path.poses.size(), pb.path.poses.size());
  for (std::size_t k = 0; k < pa.path.poses.size(); ++k) {
    EXPECT_EQ(pa.path.poses[k].time, pb.path.poses[k].time);
    EXPECT_EQ(pa.path.poses[k].pose.translation,
              pb.path.poses[k].pose.translation);
  }
  // Another seed, another tree.
  EXPECT_NE(a.tree()[1].position, c.tree()[1].position);
  (void)pc;
}

TEST(Planner, NbvIsListedAndMade) {
  PlannerKind k;
  ASSERT_TRUE(parse_planner("nbv", &k));
  EXPECT_EQ(k, PlannerKind::kNbv);
  EXPECT_EQ(make_planner(k, {})->kind(), PlannerKind::kNbv);
  PlannerSettings bad;
  bad.camera.max_range = 0.0;
  EXPECT_THROW(make_planner(k, bad), Error);
}

}  // namespace
}  // namespace ts
