// The frontier baseline (baseline/frontier_planner.h) and the frontier
// clusters it ranks (plan/frontier.h frontier_clusters), on a room with
// two doorways into unseen rooms: the cluster of least cost distance_weight
// d - size_weight L wins (the near one, or the big one when size counts
// alone), the path heads there and keeps the robot disc clear, nothing is
// left to do once both rooms are known, and the same input gives the same
// path.

#include <gtest/gtest.h>

#include <cmath>

#include "baseline/frontier_planner.h"
#include "baseline/planner.h"
#include "baseline/baseline_scenes.h"
#include "plan/advect_scenes.h"
#include "plan/frontier.h"
#include "support/ground_truth_clearance.h"

namespace ts {
namespace {

using testing::input_at;
using testing::kRadius;
using testing::three_rooms;

TEST(FrontierClusters, OneClusterPerDoorwayWithGeodesicDistance) {
  const FloorMap map = three_rooms(false);
  const Eigen::Vector2d robot(2.5, 1.5);
  const ContactTest contact(map, kRadius);
  const ReachableSpace reach(map, contact, robot);
  const std::vector<FrontierCluster> cs =
      frontier_clusters(map, reach, robot, nullptr);
  ASSERT_EQ(cs.size(), 2u);
  // Row-major order of the first cell: the wider east doorway's cells
  // start in a lower row.
  const FrontierCluster& east = cs[0];
  const FrontierCluster& west = cs[1];
  EXPECT_LT(west.middle.x(), 0.0);
  EXPECT_GT(east.middle.x(), 3.0);
  // The east frontier is the last free column before x = 3.6: straight
  // ahead, d = 3.575 - 2.525 (the robot's cell centre) up to a diagonal.
  EXPECT_NEAR(east.nearest.x(), 3.575, 1e-9);
  EXPECT_NEAR(east.distance, 1.05, 0.03);
  EXPECT_NEAR(west.nearest.x(), -0.575, 1e-9);
  EXPECT_NEAR(west.distance, 3.1, 0.03);
  // The disc fits a 1 m doorway over more cells than a 0.8 m one.
  EXPECT_GT(east.cells.size(), west.cells.size());
  EXPECT_NEAR(east.middle.y(), 1.5, 0.051);
  EXPECT_NEAR(east.centroid.y(), 1.5, 0.051);
  // find_frontier sees the same cells.
  const FrontierReport r = find_frontier(map, reach, robot, nullptr);
  EXPECT_EQ(r.clusters, 2u);
  EXPECT_EQ(r.frontier_cells, east.cells.size() + west.cells.size());
}

// Plans one sub-step from `robot` and returns the path's end.
Eigen::Vector2d heads_to(const FloorMap& map, const Eigen::Vector2d& robot,
                         const FrontierPlannerOptions& o = {}) {
  const ContactTest contact(map, kRadius);
  const ReachableSpace reach(map, contact, robot);
  FrontierPlanner planner(o);
  const PlannerStep step = planner.plan(input_at(map, reach, robot));
  EXPECT_FALSE(step.done);
  EXPECT_EQ(step.mode, MotionMode::kFrontier);
  // It ends within arrive_distance (0.5 m) of the goal.
  EXPECT_GT(step.path.length, 0.3);
  // The robot disc stays clear of every occupied cell.
  const testing::PathClearance worst =
      testing::path_clearance(map, step.path.poses);
  EXPECT_GE(worst.metres, kRadius - 1e-9);
  return step.path.poses.back().pose.translation.head<2>();
}

TEST(FrontierPlanner, DrivesToTheClusterOfLeastCost) {
  const FloorMap map = three_rooms(false);
  // From x = 2.5 the east doorway is near: cost 3 * 1.05 - 0.5 against
  // 3 * 3.1 - 0.25.
  EXPECT_GT(heads_to(map, {2.5, 1.5}).x(), 2.9);
  // From x = 0.8 the west one is: 3 * 1.4 - 0.25 against 3 * 2.8 - 0.5.
  EXPECT_LT(heads_to(map, {0.8, 1.5}).x(), 0.3);
  // Size alone: the wider east doorway from anywhere.
  FrontierPlannerOptions size_only;
  size_only.distance_weight = 0.0;
  EXPECT_GT(heads_to(map, {0.8, 1.5}, size_only).x(), 2.9);
}

TEST(FrontierPlanner, DoneWhenNothingIsUnknownAndDeterministic) {
  const FloorMap seen = three_rooms(true);
  const Eigen::Vector2d robot(1.5, 1.5);
  const ContactTest contact(seen, kRadius);
  const ReachableSpace reach(seen, contact, robot);
  FrontierPlanner planner;
  const PlannerStep done = planner.plan(input_at(seen, reach, robot));
  EXPECT_TRUE(done.done);
  EXPECT_FALSE(done.given_up_left);
  EXPECT_TRUE(done.path.poses.empty());

  const FloorMap map = three_rooms(false);
  const ContactTest c2(map, kRadius);
  const ReachableSpace r2(map, c2, robot);
  FrontierPlanner a, b;
  const PlannerStep pa = a.plan(input_at(map, r2, robot));
  const PlannerStep pb = b.plan(input_at(map, r2, robot));
  ASSERT_EQ(pa.path.poses.size(), pb.path.poses.size());
  for (std::size_t k = 0; k < pa.path.poses.size(); ++k) {
    EXPECT_EQ(pa.path.poses[k].time, pb.path.poses[k].time);
    EXPECT_EQ(pa.path.poses[k].pose.translation,
              pb.path.poses[k].pose.translation);
  }
}

TEST(FrontierPlanner, GivesUpAGoalItStandsAtAndStopsWithGivenUpLeft) {
  // One unseen room only (C seen): the robot drives to the east frontier
  // and stands there without seeing it.
  FloorMap map = three_rooms(false);
  Grid2D<std::int8_t>& c = map.cells;
  const FloorMap seen = three_rooms(true);
  for (int j = 0; j < c.height(); ++j)
    for (int i = 0; i < c.width(); ++i)
      if (c.cell_center(i, j).x() < 0.0) c.at(i, j) = seen.cells.at(i, j);
  // The robot's own floor (base + 0.4 m blind margin) reaches x = 3.58
  // from x = 2.9: the frontier stays the last column before x = 3.6.
  const Eigen::Vector2d robot(2.9, 1.5);
  const ContactTest contact(map, kRadius);
  const ReachableSpace reach(map, contact, robot);
  FrontierPlannerOptions o;
  o.patience = 3;
  FrontierPlanner planner(o);
  PlannerInput in = input_at(map, reach, robot);
  PlannerStep step;
  int calls = 0;
  for (; calls < 10; ++calls) {
    step = planner.plan(in);
    if (step.done) break;
    // Then it stands within arrive_distance of the goal, in the same time
    // step (the planner keeps its map).
    in.first_sub_step = false;
    in.pose = Pose2D{3.2, 1.5, 0.0};
  }
  // Patience 3: the third sub-step started at the goal gives it up;
  // nothing else is left, but the given-up frontier is.
  EXPECT_EQ(calls, 3);
  EXPECT_TRUE(step.done);
  EXPECT_TRUE(step.given_up_left);
  ASSERT_EQ(planner.counters().size(), 2u);
  EXPECT_EQ(planner.counters()[1].first, "given_up");
  EXPECT_EQ(planner.counters()[1].second, 1);
}

TEST(Planner, NamesRoundTrip) {
  for (const std::string& n : planner_names()) {
    PlannerKind k;
    ASSERT_TRUE(parse_planner(n, &k)) << n;
    EXPECT_EQ(n, to_string(k));
  }
  PlannerKind k;
  EXPECT_FALSE(parse_planner("nope", &k));
  EXPECT_EQ(planner_names().front(), "tensor");
}

}  // namespace
}  // namespace ts
