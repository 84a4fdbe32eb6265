// The camera looks where the paper says (issue 13 item 5, §6 "look at
// unknown space first"), at loop level: explore with its default options
// on a scene built for it, an L-shaped corridor whose far leg the robot
// cannot see from its start, so that its paths run up to unknown floor.
// For every enters_unknown event of the step log whose unknown point lies
// 0.3-2 m from where the path meets it (the point ahead, not the robot's
// own cell), the camera's optical axis must point within 30 degrees of
// that point (at half the robot's height, where traj-opt aims) at some
// camera pose of the step before the path gets there.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "io/floor_map.h"
#include "io/tum_trajectory.h"
#include "support/test_support.h"

namespace ts {
namespace {

using testing::file_exists;
using testing::quote;
using testing::read_file;
using testing::run_tool;
using testing::TempDir;

constexpr double kPi = 3.14159265358979323846;
constexpr double kLookHeight = 0.75;  // m, half of Fetch's 1.5 m

// An L corridor, 1.5 m wide, at 0.05 m: the leg along +x from x = 0 to 6 m
// (y in [0, 1.5]) and the leg along +y from y = 0 to 5 m (x in [4.5, 6]),
// walls one cell thick around it, unknown outside.
FloorMap l_corridor() {
  GridGeometry g;
  g.resolution = 0.05;
  g.width = 130;
  g.height = 110;
  g.origin = Eigen::Vector2d(-0.2, -0.2);
  FloorMap map = make_floor_map(g, kCellUnknown);
  auto inside = [](const Eigen::Vector2d& p) {
    const bool leg_x = p.x() > 0 && p.x() < 6.0 && p.y() > 0 && p.y() < 1.5;
    const bool leg_y = p.x() > 4.5 && p.x() < 6.0 && p.y() > 0 && p.y() < 5.0;
    return leg_x || leg_y;
  };
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      const Eigen::Vector2d c = map.cells.cell_center(i, j);
      if (inside(c)) {
        map.cells.at(i, j) = kCellFree;
        continue;
      }
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di)
          if (inside(c + Eigen::Vector2d(di, dj) * g.resolution))
            map.cells.at(i, j) = kCellOccupied;
    }
  return map;
}

TEST(ExploreLook, TheCameraLooksAtUnknownFloorBeforeThePathGetsThere) {
  TempDir dir;
  write_floor_map(dir.file("l.yaml"), l_corridor());
  ASSERT_EQ(run_tool("scene-gen", "--floor-map " + quote(dir.file("l.yaml")) +
                                      " -q -o " + quote(dir.file("scene")))
                .status,
            0);
  // Start at the closed end of the x leg, facing along it; light scan
  // options as in explore_test, the paper's camera optimisation.
  const testing::CommandResult r = run_tool(
      "explore", "-q --scene " + quote(dir.file("scene")) +
                     " --start 0.8,0.75,0 --scan-rate 2 --map-stride 8 "
                     "--fuse-every 4 --max-steps 12 --log-steps " +
                     quote(dir.file("log")) + " -o " + quote(dir.file("run")));
  ASSERT_EQ(r.status, 0) << r.err;
  int events = 0, looked = 0;
  double worst = 0.0;
  for (int t = 0; t < 12; ++t) {
    char name[32];
    std::snprintf(name, sizeof name, "log/step_%03d", t);
    const std::string step = dir.file(name);
    if (!file_exists(step + "/events.json") ||
        !file_exists(step + "/camera.tum"))
      continue;
    const nlohmann::json ev =
        nlohmann::json::parse(read_file(step + "/events.json"));
    const std::vector<StampedPose> camera = read_tum(step + "/camera.tum");
    for (const nlohmann::json& e : ev["events"]) {
      if (e["type"] != "enters_unknown") continue;
      const Eigen::Vector2d at(e["position"][0], e["position"][1]);
      const Eigen::Vector2d unknown(e["target"][0], e["target"][1]);
      const double d = (unknown - at).norm();
      if (d < 0.3 || d > 2.0) continue;
      const double time = e["time"];
      const Eigen::Vector3d target(unknown.x(), unknown.y(), kLookHeight);
      double best = kPi;
      for (const StampedPose& c : camera) {
        if (c.time > time + 1e-9) break;  // before the path gets there
        const Eigen::Vector3d axis =
            c.pose.rotation * Eigen::Vector3d::UnitZ();
        const Eigen::Vector3d to = (target - c.pose.translation).normalized();
        best = std::min(best, std::acos(std::clamp(axis.dot(to), -1.0, 1.0)));
      }
      ++events;
      looked += best <= 30.0 * kPi / 180.0;
      worst = std::max(worst, best);
      EXPECT_LE(best * 180.0 / kPi, 30.0)
          << name << " event at t = " << time << " towards ("
          << unknown.transpose() << ")";
    }
  }
  // The far leg is unknown from the start: the paths do reach unknown
  // floor ahead, several times.
  EXPECT_GE(events, 3);
  std::cerr << "look: " << looked << " of " << events
            << " events looked at within 30 deg; worst "
            << worst * 180.0 / kPi << " deg\n";
}

}  // namespace
}  // namespace ts
