// Honest termination's frontier test (plan/frontier.h): two rooms joined by
// a doorway, the second room not yet seen (unknown). The reachable floor
// borders unknown space exactly at the doorway's far end: one cluster as
// wide as the doorway, the nearest frontier cell the one the breadth-first
// search meets first, and nothing when the unknown side lies outside the
// scene, when the cluster is smaller than min_cells or once the second room
// is known.

#include <gtest/gtest.h>

#include <cmath>

#include "plan/advect_scenes.h"
#include "plan/frontier.h"

namespace ts {
namespace {

// Room A: x in [0, 3], y in [0, 3]; doorway: x in [3, 3.6], |y - 1.5| <
// 0.5; room B: x in [3.6, 6.6], y in [0, 3]. `seen_b`: room B known free,
// else unknown (walls of B too).
FloorMap two_rooms(bool seen_b) {
  FloorMap map = testing::corridor_map(
      {{0, 0, 3, 3}, {3, 1.0, 3.6, 2.0}, {3.6, 0, 6.6, 3}}, {0, 0}, {6.6, 3});
  if (seen_b) return map;
  Grid2D<std::int8_t>& c = map.cells;
  for (int j = 0; j < c.height(); ++j)
    for (int i = 0; i < c.width(); ++i)
      if (c.cell_center(i, j).x() > 3.6) c.at(i, j) = kCellUnknown;
  return map;
}

TEST(Frontier, DoorwayToAnUnseenRoom) {
  const FloorMap map = two_rooms(false);
  const Eigen::Vector2d robot(1.0, 1.5);
  const ContactTest contact(map, 0.28);
  const ReachableSpace reach(map, contact, robot);
  const FrontierReport r = find_frontier(map, reach, robot, nullptr);
  // The doorway is 1 m wide (y in (1.0, 2.0)); the disc of radius 0.28
  // fits where it keeps 0.28 m from the walls' cell centres: y in
  // [1.0 + 0.28, 2.0 - 0.28] up to the lattice, 9 to 11 cells of 0.05 m.
  EXPECT_EQ(r.clusters, 1u);
  EXPECT_GE(r.frontier_cells, 8u);
  EXPECT_LE(r.frontier_cells, 11u);
  ASSERT_TRUE(r.has_nearest);
  // The frontier cells are the last free column before x = 3.6.
  EXPECT_NEAR(r.nearest.x(), 3.575, 1e-9);
  EXPECT_GT(r.nearest.y(), 1.25);
  EXPECT_LT(r.nearest.y(), 1.75);
  // 8-connected BFS from (1.0, 1.5): max(|di|, |dj|) steps at least.
  const int di = static_cast<int>(std::lround((r.nearest.x() - 1.025) / 0.05));
  EXPECT_GE(r.nearest_steps, di);
  EXPECT_LE(r.nearest_steps, di + 12);
}

TEST(Frontier, OutsideTheSceneSmallClustersAndSeenRoomsCountNot) {
  const FloorMap map = two_rooms(false);
  const Eigen::Vector2d robot(1.0, 1.5);
  const ContactTest contact(map, 0.28);
  const ReachableSpace reach(map, contact, robot);
  // The scene ends at x = 3.6: the unknown beyond is not floor to find.
  const FrontierReport outside = find_frontier(
      map, reach, robot, [](const Eigen::Vector2d& p) { return p.x() < 3.6; });
  EXPECT_EQ(outside.frontier_cells, 0u);
  EXPECT_FALSE(outside.has_nearest);
  const FrontierReport small = find_frontier(map, reach, robot, nullptr, 50);
  EXPECT_EQ(small.clusters, 0u);
  EXPECT_FALSE(small.has_nearest);
  // Room B seen: the walls close everything, no frontier (the map's own
  // border is unknown but no reachable cell touches it).
  const FloorMap seen = two_rooms(true);
  const ContactTest c2(seen, 0.28);
  const ReachableSpace r2(seen, c2, robot);
  const FrontierReport none = find_frontier(seen, r2, robot, nullptr);
  EXPECT_EQ(none.frontier_cells, 0u);
  EXPECT_FALSE(none.has_nearest);
}

}  // namespace
}  // namespace ts
