// The potential-field baseline (baseline/potential_planner.h) on the room
// with two doorways into unseen rooms: far from walls the force is the
// unit attraction to the nearest frontier cell, near a wall it is pushed
// away along the wall's normal; the path heads for the nearer doorway and
// keeps the disc clear; a robot that stays put is sent on a counted random
// walk (the same walk for the same seed); nothing is left once both rooms
// are known.

#include <gtest/gtest.h>

#include <cmath>

#include "baseline/baseline_scenes.h"
#include "baseline/potential_planner.h"
#include "support/ground_truth_clearance.h"

namespace ts {
namespace {

using testing::input_at;
using testing::kRadius;
using testing::three_rooms;

struct Rooms {
  FloorMap map = three_rooms(false);
  ContactTest contact{map, kRadius};
};

TEST(PotentialPlanner, AttractionAndRepulsionAlongTheWallNormal) {
  Rooms s;
  const Eigen::Vector2d robot(2.3, 1.5);
  const ReachableSpace reach(s.map, s.contact, robot);
  PotentialPlanner planner;
  const PlannerStep step = planner.plan(input_at(s.map, reach, robot));
  ASSERT_FALSE(step.done);
  // Mid-room (clearance 1.2 m > rho0): the unit pull to the east doorway
  // (1.3 m away against 2.9 m to the west one).
  const Eigen::Vector2d far = planner.force({2.3, 1.5});
  EXPECT_NEAR(far.norm(), 1.0, 1e-9);
  EXPECT_GT(far.x(), 0.99);
  // 0.4 m above the south wall (clearance 0.15 m): pushed north.
  const Eigen::Vector2d near = planner.force({2.3, 0.4});
  EXPECT_GT(near.y(), 0.5);
  // The path: east, clear of the walls.
  EXPECT_GT(step.path.poses.back().pose.translation.x(), 2.9);
  const testing::PathClearance worst =
      testing::path_clearance(s.map, step.path.poses);
  EXPECT_GE(worst.metres, kRadius - 1e-9);
  EXPECT_EQ(step.mode, MotionMode::kField);
}

TEST(PotentialPlanner, StayingPutStartsACountedRandomWalk) {
  Rooms s;
  const Eigen::Vector2d robot(1.0, 1.5);
  const ReachableSpace reach(s.map, s.contact, robot);
  auto walk = [&](std::uint64_t seed, int* escapes) {
    PotentialPlanner planner({}, seed);
    PlannerInput in = input_at(s.map, reach, robot);
    PlannerStep step;
    // The robot does not move (its paths are not executed): after
    // stall_substeps sub-steps it is in a "local minimum".
    for (int k = 0; k < 6; ++k) {
      step = planner.plan(in);
      in.first_sub_step = false;
    }
    *escapes = planner.counters()[0].second;
    EXPECT_EQ(planner.counters()[0].first, "escapes");
    return step;
  };
  int e1 = 0, e2 = 0, e3 = 0;
  const PlannerStep a = walk(1, &e1), b = walk(1, &e2), c = walk(2, &e3);
  EXPECT_EQ(e1, 1);
  EXPECT_EQ(e2, 1);
  ASSERT_EQ(a.path.poses.size(), b.path.poses.size());
  for (std::size_t k = 0; k < a.path.poses.size(); ++k)
    EXPECT_EQ(a.path.poses[k].pose.translation,
              b.path.poses[k].pose.translation);
  // Another seed, another walk.
  EXPECT_NE(a.path.poses.back().pose.translation,
            c.path.poses.back().pose.translation);
  // 30 steps of 5 cm, clear of the walls.
  EXPECT_NEAR(a.path.length, 1.5, 1e-6);
  EXPECT_GE(testing::path_clearance(s.map, a.path.poses).metres,
            kRadius - 1e-9);
}

TEST(PotentialPlanner, DoneWhenNothingIsUnknown) {
  const FloorMap seen = three_rooms(true);
  const Eigen::Vector2d robot(1.5, 1.5);
  const ContactTest contact(seen, kRadius);
  const ReachableSpace reach(seen, contact, robot);
  PotentialPlanner planner;
  const PlannerStep done = planner.plan(input_at(seen, reach, robot));
  EXPECT_TRUE(done.done);
  EXPECT_FALSE(done.given_up_left);
}

}  // namespace
}  // namespace ts
