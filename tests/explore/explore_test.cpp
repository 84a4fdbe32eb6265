// explore end to end with the real binary on a built-in small scene
// (scene-gen's small preset, seed 5, with its ground truth written into the
// run folder): the run ends by the termination rule of §4.2 with high
// coverage, the robot never enters an occupied ground-truth cell, the run
// folder holds every output, and the run is deterministic (a shorter run
// with the same options reproduces the first steps exactly).

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/floor_map.h"
#include "io/timeline_csv.h"
#include "io/tum_trajectory.h"
#include "support/ground_truth_clearance.h"
#include "support/test_support.h"

namespace ts {
namespace {

using testing::file_exists;
using testing::quote;
using testing::read_file;
using testing::run_tool;
using testing::TempDir;

// The test's budget: a lighter scan and camera load than the defaults (2
// frames per second, every 8th depth pixel into the OctoMap, every 4th frame
// into the TSDF, traj-opt with 5 samples x 5 candidates) keeps the run
// short; field, topology, gains, routing (skeleton) and advection are the
// defaults. The robot is Fetch with a turn-rate limit of 720 deg/s
// (tests/data/robots/fetch_fast_turn.json), i.e. the near-instant turns the
// loop had before issue 13: with the real 40 deg/s the local loop turns
// back and forth between stops and this run ends `stuck` at 0.918 strict
// coverage after 70 steps (the issue-13 loop tests, label loop, hold that
// case; they do not pass yet).
std::string options() {
  return "--preset small --scene-seed 5 --scan-rate 2 --map-stride 8 "
         "--fuse-every 4 --traj-samples 5 --traj-candidates 5 --robot " +
         quote(testing::data_path("robots/fetch_fast_turn.json"));
}

// Measured with options() after the known-space rule (path_advect.h rule
// 13; before it the disc came within 0.025 m of a sofa the robot had not
// seen, and the run ended after 63 steps at 0.926): terminated after 80
// time steps, 39.7 m of travel, strict coverage 0.878 (a ground-truth voxel
// counts only when it is itself occupied in the map; eval/coverage.h; it
// falls a little while the robot drives on, as rays grazing a scanned
// surface clear some of its voxels again), 0.991 with the normal
// tolerance. The asserts keep a margin below the measured values.
constexpr double kMinCoverage = 0.85;
constexpr double kMinCoverageNormal = 0.98;

class ExploreSmall : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    result_ = new testing::CommandResult(
        run_tool("explore",
                 options() + " --max-steps 150 -o " + quote(dir_->file("run"))));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete dir_;
  }
  static std::string run(const std::string& name) {
    return dir_->file("run/" + name);
  }
  static TempDir* dir_;
  static testing::CommandResult* result_;
};

TempDir* ExploreSmall::dir_ = nullptr;
testing::CommandResult* ExploreSmall::result_ = nullptr;

TEST_F(ExploreSmall, TerminatesByTheStopRuleWithHighCoverage) {
  ASSERT_EQ(result_->status, 0) << result_->err;
  const nlohmann::json summary = nlohmann::json::parse(result_->out);
  EXPECT_EQ(summary["stop_reason"], "terminated") << result_->out;
  EXPECT_TRUE(summary["terminated"].get<bool>());
  const nlohmann::json metrics =
      nlohmann::json::parse(read_file(run("metrics.json")));
  const double coverage = metrics["coverage"]["rate"].get<double>();
  EXPECT_GE(coverage, kMinCoverage) << metrics.dump();
  EXPECT_GE(metrics["coverage_normal_tolerance"]["rate"].get<double>(),
            kMinCoverageNormal);
  // The summary, the timeline and eval's metrics agree on the final state.
  EXPECT_DOUBLE_EQ(summary["coverage"].get<double>(), coverage);
  const Timeline timeline = read_timeline(run("timeline.csv"));
  ASSERT_EQ(static_cast<int>(timeline.rows.size()),
            summary["steps"].get<int>());
  EXPECT_DOUBLE_EQ(timeline.rows.back().coverage, coverage);
  EXPECT_NEAR(timeline.rows.back().travel_m,
              metrics["path"]["travel_m"].get<double>(), 1e-6);
  // The initial turn alone does not see everything: exploring adds to it.
  EXPECT_GT(coverage, timeline.rows.front().coverage + 0.05);
  // Simulated time runs at (K - m) sub-steps of 0.4 s per time step after
  // the 9 s turn (the last, terminating step does not move).
  EXPECT_NEAR(summary["robot_time_s"].get<double>(),
              9.0 + 2.0 * (timeline.rows.size() - 1), 1e-9);
}

// The robot disc, not only its centre, keeps clear of the ground truth's
// occupied cells at every pose and every 1 cm between poses (the known-space
// rule of path_advect.h keeps the disc off walls the robot has not seen).
TEST_F(ExploreSmall, TheDiscNeverTouchesAnOccupiedGroundTruthCell) {
  ASSERT_EQ(result_->status, 0) << result_->err;
  const FloorMap truth = read_floor_map(run("scene/floor.yaml"));
  const std::vector<StampedPose> path = read_tum(run("path.tum"));
  ASSERT_GT(path.size(), 10u);
  const testing::PathClearance worst = testing::path_clearance(truth, path);
  EXPECT_GE(worst.metres, 0.28 - 1e-6)
      << "pose " << worst.pose << " t = " << path[worst.pose].time;
}

TEST_F(ExploreSmall, WritesTheWholeRunFolder) {
  ASSERT_EQ(result_->status, 0) << result_->err;
  for (const char* f : {"map.ot", "mesh.ply", "path.tum", "camera.tum",
                        "metrics.json", "timeline.csv", "summary.png",
                        "coverage.png", "run.json", "scene/scene.json"})
    EXPECT_TRUE(file_exists(run(f))) << f;
  for (const char* png : {"summary.png", "coverage.png"})
    EXPECT_EQ(read_file(run(png)).substr(1, 3), "PNG") << png;
  const nlohmann::json metrics =
      nlohmann::json::parse(read_file(run("metrics.json")));
  // The fused mesh lies on the scene: most of it within 5 cm.
  EXPECT_GT(
      metrics["reconstruction"]["accuracy"]["within_fraction"].get<double>(),
      0.9);
  EXPECT_EQ(metrics["run"], dir_->file("run"));
  // No temporary folder is left beside the run folder.
  for (const std::string& name : testing::list_dir(dir_->path()))
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << name;
}

TEST_F(ExploreSmall, IsDeterministic) {
  ASSERT_EQ(result_->status, 0) << result_->err;
  // The same options with a budget of 4 steps: the same first steps, pose
  // for pose (TUM text, 9 decimals).
  const testing::CommandResult short_run = run_tool(
      "explore", options() + " --max-steps 4 -o " + quote(dir_->file("short")));
  ASSERT_EQ(short_run.status, 0) << short_run.err;
  EXPECT_NE(short_run.out.find("\"stop_reason\": \"step budget\""),
            std::string::npos)
      << short_run.out;
  const auto poses = [](const std::string& file) {
    std::vector<std::string> lines;
    std::istringstream in(read_file(file));
    for (std::string line; std::getline(in, line);)
      if (!line.empty() && line[0] != '#') lines.push_back(line);
    return lines;
  };
  for (const char* f : {"path.tum", "camera.tum"}) {
    const std::vector<std::string> full = poses(run(f));
    const std::vector<std::string> part = poses(dir_->file("short/") + f);
    ASSERT_GT(part.size(), 10u) << f;
    ASSERT_LT(part.size(), full.size()) << f;
    for (std::size_t k = 0; k < part.size(); ++k)
      ASSERT_EQ(part[k], full[k]) << f << " line " << k;
  }
  const Timeline a = read_timeline(run("timeline.csv"));
  const Timeline b = read_timeline(dir_->file("short/timeline.csv"));
  ASSERT_EQ(b.rows.size(), 4u);
  for (std::size_t k = 0; k < b.rows.size(); ++k) {
    EXPECT_EQ(a.rows[k].coverage, b.rows[k].coverage) << k;
    EXPECT_EQ(a.rows[k].entropy_bits, b.rows[k].entropy_bits) << k;
    EXPECT_EQ(a.rows[k].degenerate_points, b.rows[k].degenerate_points) << k;
  }
}

// A camera fixed on the base (Fetch's ready pose, --fixed-camera) sees the
// floor only from 1.83 m out (camera/blind_zone.h): the start zone lets
// the robot leave the ring it cannot see, and the step log hands the zone
// to the replay. Before the zone the run stood still (0.005 m in 10
// steps, stuck); with --start-zone 0 it still does.
TEST(ExploreFixedCamera, LeavesTheUnseenRingRoundTheStart) {
  TempDir dir;
  const testing::CommandResult r = run_tool(
      "explore", options() + " --fixed-camera --max-steps 6 --log-steps " +
                     quote(dir.file("log")) + " -o " + quote(dir.file("run")));
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(r.out);
  EXPECT_GT(summary["travel_m"].get<double>(), 1.0) << r.out;
  const std::string mk = read_file(dir.file("log/steps.mk"));
  const std::size_t at = mk.find("START_ZONE := ");
  ASSERT_NE(at, std::string::npos);
  const std::string zone = mk.substr(at + 14, mk.find('\n', at) - at - 14);
  const double radius = std::stod(zone.substr(zone.rfind(',') + 1));
  EXPECT_NEAR(radius, 1.831, 1e-3) << zone;
  // The zone is floor the camera has not seen: the disc must still keep
  // clear of the ground truth's obstacles.
  const FloorMap truth = read_floor_map(dir.file("run/scene/floor.yaml"));
  const testing::PathClearance worst =
      testing::path_clearance(truth, read_tum(dir.file("run/path.tum")));
  EXPECT_GE(worst.metres, 0.28 - 1e-6) << "pose " << worst.pose;

  const testing::CommandResult none = run_tool(
      "explore", options() + " --fixed-camera --start-zone 0 --max-steps 3 -o " +
                     quote(dir.file("none")));
  ASSERT_EQ(none.status, 0) << none.err;
  EXPECT_LT(nlohmann::json::parse(none.out)["travel_m"].get<double>(), 0.05)
      << none.out;
}

}  // namespace
}  // namespace ts
