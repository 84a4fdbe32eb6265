// The path-advect tool end to end (build/bin/path-advect): on a T-junction
// written as real files (floor map, key frame sequence, route.json), its
// TUM path and events equal the library's (plan/path_advect.h) on the
// same inputs; with a route it leaves the trisector along the branch.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "io/floor_map.h"
#include "io/path_events_json.h"
#include "io/route_json.h"
#include "io/tfield.h"
#include "io/tum_trajectory.h"
#include "plan/advect_scenes.h"
#include "plan/path_advect.h"
#include "support/test_support.h"
#include "topo/degenerate.h"

namespace ts {
namespace {

using testing::quote;

TEST(PathAdvectTool, EqualsTheLibraryAndFollowsTheRoute) {
  testing::TempDir dir;
  const FloorMap map0 = testing::t_junction();
  write_floor_map(dir.file("floor.yaml"), map0);
  const TensorField key = testing::key_frame_of(map0);
  write_tfield(dir.file("seq.tfield"), testing::constant_sequence(key));
  // What the tool reads back (the PGM / float32 round trip included).
  const FloorMap map = read_floor_map(dir.file("floor.yaml"));
  const TensorField seq = read_tfield(dir.file("seq.tfield"));
  Eigen::Vector2d tri(0, 0);
  int trisectors = 0;
  for (const DegeneratePoint& p :
       detect_degenerate_points(seq.frames[5], seq.grid))
    if (p.winding == -1) tri = p.position, ++trisectors;
  ASSERT_EQ(trisectors, 1);

  RoutePlan route;
  route.trisector = 2;
  route.branch = 0;
  route.branch_edge = 4;
  route.branch_angle = M_PI / 2;  // up the stem
  route.target_edge = 4;
  route.target = tri + Eigen::Vector2d(0, 2);
  route.reason = "hand-made: the stem";
  RouteBranch b;
  b.edge = 4;
  b.angle = M_PI / 2;
  b.target_edge = 4;
  b.in_tree = true;
  route.branches.push_back(b);
  write_route_json(dir.file("route.json"), route);

  struct Run {
    std::string args;
    const RoutePlan* route;
    Pose2D start;
  };
  for (const Run& r : {Run{"", nullptr, {-3.0, -0.1, 0.0}},
                       Run{"--route " + quote(dir.file("route.json")),
                           &route,
                           {tri.x(), tri.y(), 0.0}}}) {
    char pose[96];
    std::snprintf(pose, sizeof pose, "%.17g,%.17g,%.17g", r.start.x, r.start.y,
                  r.start.yaw);
    const testing::CommandResult res = testing::run_tool(
        "path-advect", "-q " + quote(dir.file("seq.tfield")) + " --map " +
                           quote(dir.file("floor.yaml")) + " --pose " + pose +
                           " --sub-steps 30 --events " +
                           quote(dir.file("ev.json")) + " -o " +
                           quote(dir.file("path.tum")) + " " + r.args);
    ASSERT_EQ(res.status, 0) << res.err;
    const nlohmann::json summary = nlohmann::json::parse(res.out);
    PathAdvectOptions o;
    o.sub_steps = 30;
    const AdvectedPath lib = advect_path(seq, map, r.start, r.route, o);
    const std::vector<StampedPose> tum = read_tum(dir.file("path.tum"));
    ASSERT_EQ(tum.size(), lib.poses.size());
    for (std::size_t k = 0; k < tum.size(); ++k) {
      EXPECT_NEAR(tum[k].time, lib.poses[k].time, 1e-9);
      EXPECT_LT(
          (tum[k].pose.translation - lib.poses[k].pose.translation).norm(),
          2e-9);
      EXPECT_LT(
          tum[k].pose.rotation.angularDistance(lib.poses[k].pose.rotation),
          1e-8);
    }
    const PathEvents ev = read_path_events_json(dir.file("ev.json"));
    ASSERT_EQ(ev.events.size(), lib.events.events.size());
    for (std::size_t k = 0; k < ev.events.size(); ++k) {
      EXPECT_EQ(ev.events[k].type, lib.events.events[k].type);
      EXPECT_EQ(ev.events[k].detail, lib.events.events[k].detail);
    }
    EXPECT_NE(ev.provenance.find("path-advect"), std::string::npos);
    EXPECT_EQ(summary["poses"].get<std::size_t>(), lib.poses.size());
    EXPECT_EQ(summary["sub_step_end"].get<std::size_t>(), lib.sub_step_end);
    EXPECT_NEAR(tum[lib.sub_step_end].time, 2.0 + 0.4, 1e-9);
    EXPECT_EQ(summary["end"].get<std::string>(),
              to_string(lib.events.events.back().type));
    if (r.route) {
      EXPECT_EQ(ev.events.front().type, PathEventType::kRouteBranch);
      EXPECT_EQ(ev.events.front().point, 2);
      EXPECT_GT(tum.back().pose.translation.y() - tri.y(), 1.0);
    } else {
      EXPECT_EQ(ev.events.back().type, PathEventType::kTrisectorDock);
      EXPECT_LT((ev.events.back().target - tri).norm(), 1e-9);
    }
  }
}

}  // namespace
}  // namespace ts
