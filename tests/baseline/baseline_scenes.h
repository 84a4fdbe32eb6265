#pragma once
// Floor maps and planner inputs shared by the baseline tests: a room with
// two doorways into unseen rooms (tests/baseline/*_planner_test.cpp).

#include <Eigen/Core>

#include "baseline/planner.h"
#include "plan/advect_scenes.h"

namespace ts {
namespace testing {

constexpr double kRadius = 0.28;  // fetch

// Room A: [0, 3] x [0, 3]. East doorway x in [3, 3.6], y in [1, 2] (1 m)
// to room B, x in [3.6, 6.6]; west doorway x in [-0.6, 0], y in [1.1, 1.9]
// (0.8 m) to room C, x in [-3.6, -0.6]. `seen`: B and C known free, else
// unknown (their walls too).
inline FloorMap three_rooms(bool seen) {
  FloorMap map = testing::corridor_map({{0, 0, 3, 3},
                                        {3, 1.0, 3.6, 2.0},
                                        {3.6, 0, 6.6, 3},
                                        {-0.6, 1.1, 0, 1.9},
                                        {-3.6, 0, -0.6, 3}},
                                       {-3.6, 0}, {6.6, 3});
  if (seen) return map;
  Grid2D<std::int8_t>& c = map.cells;
  for (int j = 0; j < c.height(); ++j)
    for (int i = 0; i < c.width(); ++i) {
      const double x = c.cell_center(i, j).x();
      if (x > 3.6 || x < -0.6) c.at(i, j) = kCellUnknown;
    }
  return map;
}

inline PlannerInput input_at(const FloorMap& map, const ReachableSpace& reach,
                      const Eigen::Vector2d& robot) {
  PlannerInput in;
  in.map = &map;
  in.reach = &reach;
  in.pose = Pose2D{robot.x(), robot.y(), 0.0};
  in.step = 0;
  in.sub_step = 5;
  in.first_sub_step = true;
  in.start_time = 10.0;
  in.sub_step_length = 0.4;
  return in;
}

}  // namespace testing
}  // namespace ts
