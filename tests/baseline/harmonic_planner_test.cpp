// The harmonic baseline (baseline/harmonic_planner.h) on the room with two
// doorways into unseen rooms: phi is 0 at the goal cells near the
// frontiers, 1 off the drivable domain, strictly between inside and
// discretely harmonic there (each value the mean of its 4 neighbours); the
// path descends phi to the nearer doorway and keeps the disc clear;
// nothing is left once both rooms are known; the same input, the same
// path.

#include <gtest/gtest.h>

#include <cmath>

#include "baseline/baseline_scenes.h"
#include "baseline/harmonic_planner.h"
#include "support/ground_truth_clearance.h"

namespace ts {
namespace {

using testing::input_at;
using testing::kRadius;
using testing::three_rooms;

TEST(HarmonicPlanner, PotentialIsHarmonicBetweenFrontierAndWalls) {
  const FloorMap map = three_rooms(false);
  const Eigen::Vector2d robot(2.5, 1.5);
  const ContactTest contact(map, kRadius);
  const ReachableSpace reach(map, contact, robot);
  HarmonicPlanner planner;
  const PlannerStep step = planner.plan(input_at(map, reach, robot));
  ASSERT_FALSE(step.done);
  const std::vector<double>& phi = planner.potential();
  const GridGeometry& g = map.cells.geometry();
  ASSERT_EQ(phi.size(), static_cast<std::size_t>(g.width) * g.height);
  int zeros = 0, inside = 0, checked = 0;
  double worst = 0.0;
  for (int j = 1; j + 1 < g.height; ++j)
    for (int i = 1; i + 1 < g.width; ++i) {
      const double v = phi[static_cast<std::size_t>(j) * g.width + i];
      ASSERT_GE(v, 0.0);
      ASSERT_LE(v, 1.0);
      if (v == 0.0) ++zeros;
      if (v > 0.0 && v < 1.0) {
        ++inside;
        auto at = [&](int a, int b) {
          return phi[static_cast<std::size_t>(b) * g.width + a];
        };
        const double mean =
            0.25 * (at(i + 1, j) + at(i - 1, j) + at(i, j + 1) + at(i, j - 1));
        worst = std::max(worst, std::abs(v - mean));
        ++checked;
      }
    }
  EXPECT_GT(zeros, 5);
  EXPECT_GT(inside, 500);
  EXPECT_LT(worst, 1e-9) << "over " << checked << " cells";
  // Both doorways hold goal cells: phi is 0 where the disc stops short of
  // the unknown (x = 3.6 - 0.28 and -0.6 + 0.28), 0.4 m from the frontier.
  auto phi_at = [&](double x, double y) {
    const Eigen::Vector2i c = g.world_to_cell({x, y});
    return phi[static_cast<std::size_t>(c.y()) * g.width + c.x()];
  };
  EXPECT_EQ(phi_at(3.2, 1.5), 0.0);
  EXPECT_EQ(phi_at(-0.2, 1.5), 0.0);
  // Room A's middle lies between.
  EXPECT_GT(phi_at(1.5, 1.5), 0.0);
  EXPECT_LT(phi_at(1.5, 1.5), 1.0);
}

// Plans one sub-step from `robot` and returns the path's end.
Eigen::Vector2d descends_to(const Eigen::Vector2d& robot) {
  const FloorMap map = three_rooms(false);
  const ContactTest contact(map, kRadius);
  const ReachableSpace reach(map, contact, robot);
  HarmonicPlanner planner;
  const PlannerStep step = planner.plan(input_at(map, reach, robot));
  EXPECT_FALSE(step.done);
  EXPECT_EQ(step.mode, MotionMode::kField);
  EXPECT_GT(step.path.length, 0.5);
  const testing::PathClearance worst =
      testing::path_clearance(map, step.path.poses);
  EXPECT_GE(worst.metres, kRadius - 1e-9);
  // Times increase along the path.
  for (std::size_t k = 1; k < step.path.poses.size(); ++k)
    EXPECT_GT(step.path.poses[k].time, step.path.poses[k - 1].time - 1e-12);
  return step.path.poses.back().pose.translation.head<2>();
}

TEST(HarmonicPlanner, DescendsToTheNearerDoorway) {
  EXPECT_GT(descends_to({2.3, 1.5}).x(), 2.7);
  EXPECT_LT(descends_to({0.7, 1.5}).x(), 0.3);
}

TEST(HarmonicPlanner, DoneWhenNothingIsUnknownAndDeterministic) {
  const Eigen::Vector2d robot(1.5, 1.5);
  const FloorMap seen = three_rooms(true);
  const ContactTest contact(seen, kRadius);
  const ReachableSpace reach(seen, contact, robot);
  HarmonicPlanner planner;
  const PlannerStep done = planner.plan(input_at(seen, reach, robot));
  EXPECT_TRUE(done.done);
  EXPECT_FALSE(done.given_up_left);

  const FloorMap map = three_rooms(false);
  const ContactTest c2(map, kRadius);
  const ReachableSpace r2(map, c2, robot);
  HarmonicPlanner a, b;
  const PlannerStep pa = a.plan(input_at(map, r2, robot));
  const PlannerStep pb = b.plan(input_at(map, r2, robot));
  ASSERT_EQ(pa.path.poses.size(), pb.path.poses.size());
  ASSERT_GT(pa.path.poses.size(), 2u);
  for (std::size_t k = 0; k < pa.path.poses.size(); ++k) {
    EXPECT_EQ(pa.path.poses[k].time, pb.path.poses[k].time);
    EXPECT_EQ(pa.path.poses[k].pose.translation,
              pb.path.poses[k].pose.translation);
  }
}

}  // namespace
}  // namespace ts
