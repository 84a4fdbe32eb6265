// The paper's loop explores on its own (issue 13): explore with its default
// options (skeleton routing, no geodesic transit) on the test scenes, each
// a ctest of its own with the label `loop` (ctest -L loop):
//   small seeds 1, 2, 3; medium seed 7; large seed 3; the repo's HouseExpo
//   plan (tests/data/real/house_expo, extruded by scene-gen).
// Each run must
//  - stop by `terminated` (the §4.2 rule fired and no reachable floor
//    borders unknown space) with strict coverage >= 95 % (metrics.json
//    "coverage", tolerance 0);
//  - drive no geodesic transit (the default has none) and report every
//    motion mode's share;
//  - keep the robot disc clear: the distance from the base centre to every
//    ground-truth occupied cell (the whole square) is >= the base radius,
//    at every pose and every 1 cm between poses;
//  - turn no faster than the robot profile's limit (+10 %) over any 0.5 s
//    window of path.tum.
// The scene is chosen by the test's name (gtest filter), see CMakeLists.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "io/floor_map.h"
#include "io/tum_trajectory.h"
#include "support/ground_truth_clearance.h"
#include "support/test_support.h"

namespace ts {
namespace {

using testing::quote;
using testing::read_file;
using testing::run_tool;
using testing::TempDir;

constexpr double kPi = 3.14159265358979323846;
constexpr double kFetchRadius = 0.28;  // data/robots/fetch.json
constexpr double kFetchTurn = 40.0 * kPi / 180.0;

struct LoopRun {
  testing::CommandResult result;
  nlohmann::json summary, metrics;
  FloorMap truth;
  std::vector<StampedPose> path;
};

// Runs explore with the defaults on `scene_args` into a temporary folder.
LoopRun explore(const TempDir& dir, const std::string& scene_args) {
  LoopRun r;
  r.result = run_tool("explore", "-q " + scene_args + " -o " +
                                     quote(dir.file("run")));
  if (r.result.status != 0) return r;
  r.summary = nlohmann::json::parse(r.result.out);
  r.metrics = nlohmann::json::parse(read_file(dir.file("run/metrics.json")));
  const std::string scene =
      r.metrics["scene"].get<std::string>() + "/floor.yaml";
  r.truth = read_floor_map(scene);
  r.path = read_tum(dir.file("run/path.tum"));
  return r;
}

void check_run(const LoopRun& r) {
  ASSERT_EQ(r.result.status, 0) << r.result.err;
  EXPECT_EQ(r.summary["stop_reason"], "terminated") << r.result.out;
  EXPECT_TRUE(r.summary["terminated"].get<bool>());
  const double coverage = r.metrics["coverage"]["rate"].get<double>();
  EXPECT_GE(coverage, 0.95) << r.result.out;
  // No geodesic transit by default; every mode reported.
  const nlohmann::json& modes = r.summary["motion"]["modes"];
  for (const char* m :
       {"field", "routed", "skeleton", "geodesic", "frontier", "wait"})
    ASSERT_TRUE(modes.contains(m)) << m;
  EXPECT_EQ(modes["geodesic"]["sub_steps"].get<int>(), 0);
  EXPECT_EQ(r.summary["motion"]["geodesic_transits"].get<int>(), 0);
  // The safety nets' counters: a view target is driven to only after the
  // rule fired with it left, and given up at most once.
  const nlohmann::json& motion = r.summary["motion"];
  EXPECT_LE(motion["view_targets"].get<int>(), motion["view_fires"].get<int>());
  EXPECT_LE(motion["view_given_up"].get<int>(),
            motion["view_targets"].get<int>());
  EXPECT_GE(motion["seen_harvests"].get<int>(), 0);
  // The robot disc keeps clear of the ground truth's occupied cells.
  ASSERT_GT(r.path.size(), 10u);
  const testing::PathClearance worst = testing::path_clearance(r.truth, r.path);
  EXPECT_GE(worst.metres, kFetchRadius)
      << "at pose " << worst.pose << " t = " << r.path[worst.pose].time;
  // Yaw rate over every 0.5 s window (yaw unwrapped along the path,
  // linear between poses as TUM readers interpolate).
  std::vector<double> yaw(r.path.size());
  for (std::size_t k = 0; k < r.path.size(); ++k) {
    const double y = r.path[k].pose.to_2d().yaw;
    yaw[k] = k == 0 ? y
                    : yaw[k - 1] + std::remainder(y - yaw[k - 1], 2.0 * kPi);
  }
  const auto yaw_at = [&](double t) {
    std::size_t k = 0;
    while (k + 1 < r.path.size() && r.path[k + 1].time < t) ++k;
    if (k + 1 >= r.path.size()) return yaw.back();
    const double u = (t - r.path[k].time) /
                     std::max(1e-12, r.path[k + 1].time - r.path[k].time);
    return yaw[k] + std::clamp(u, 0.0, 1.0) * (yaw[k + 1] - yaw[k]);
  };
  double fastest = 0.0, at = 0.0;
  for (std::size_t k = 0; k < r.path.size(); ++k) {
    const double t = r.path[k].time;
    if (t + 0.5 > r.path.back().time) break;
    const double rate = std::abs(yaw_at(t + 0.5) - yaw[k]) / 0.5;
    if (rate > fastest) {
      fastest = rate;
      at = t;
    }
  }
  EXPECT_LE(fastest, 1.1 * kFetchTurn) << "window from t = " << at;
  std::cerr << "loop: " << r.result.out << "\nclearance " << worst.metres
            << " m, fastest turn " << fastest * 180 / kPi << " deg/s\n";
}

TEST(Loop, Small1) {
  TempDir dir;
  check_run(explore(dir, "--preset small --scene-seed 1"));
}
TEST(Loop, Small2) {
  TempDir dir;
  check_run(explore(dir, "--preset small --scene-seed 2"));
}
TEST(Loop, Small3) {
  TempDir dir;
  check_run(explore(dir, "--preset small --scene-seed 3"));
}
TEST(Loop, Medium7) {
  TempDir dir;
  check_run(explore(dir, "--preset medium --scene-seed 7"));
}
TEST(Loop, Large3) {
  TempDir dir;
  check_run(explore(dir, "--preset large --scene-seed 3"));
}
TEST(Loop, HouseExpo) {
  TempDir dir;
  const testing::CommandResult gen = run_tool(
      "scene-gen",
      "-q --house-expo " +
          quote(testing::data_path("real/house_expo/0004d52d.json")) +
          " -o " + quote(dir.file("scene")));
  ASSERT_EQ(gen.status, 0) << gen.err;
  check_run(explore(dir, "--scene " + quote(dir.file("scene"))));
}

}  // namespace
}  // namespace ts
