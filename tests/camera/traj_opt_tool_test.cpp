// The traj-opt tool end to end: real files in (TUM path, .ot map,
// events.json), camera trajectory and report out; byte-identical reruns;
// the error paths (one line on stderr, exit status, no output left).

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "camera/synthetic_map.h"
#include "camera/workspace.h"
#include "io/octomap_io.h"
#include "io/path_events_json.h"
#include "io/robot_profile.h"
#include "io/tum_trajectory.h"
#include "sim/scan_sim.h"
#include "support/test_support.h"

namespace ts {
namespace {

using testing::quote;
using testing::run_tool;

struct Files {
  testing::TempDir dir;
  std::string map = dir.file("map.ot");
  std::string path = dir.file("path.tum");
  std::string events = dir.file("events.json");
  Files() {
    write_octree(map, *testing::half_known_room(), "test half-known room");
    write_tum(path, testing::straight_path(0.0, 1.2, 1.2, 4.0));
    PathEvents ev;
    PathEvent e;
    e.type = PathEventType::kEntersUnknown;
    e.time = 12.0;
    e.position = {0.6, 1.2};
    e.target = {1.2, 0.2};
    ev.events.push_back(e);
    write_path_events_json(events, ev);
  }
  std::string args(const std::string& out,
                   const std::string& extra = "") const {
    return quote(path) + " --map " + quote(map) + " -o " + quote(out) +
           " --ray-columns 16 --ray-rows 12 " + extra;
  }
};

// stderr is exactly one line "traj-opt: error: ...".
void expect_one_error_line(const testing::CommandResult& r) {
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("traj-opt: error: ", 0), 0u) << r.err;
}

TEST(TrajOptTool, WritesTrajectoryAndReportDeterministically) {
  Files f;
  const std::string out = f.dir.file("camera.tum"), rep = f.dir.file("r.json");
  const auto r = run_tool(
      "traj-opt",
      f.args(out, "--events " + quote(f.events) + " --report " + quote(rep)));
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(r.out);
  EXPECT_EQ(summary["mode"], "optimised");
  EXPECT_EQ(summary["frames"], 41);  // 4 s at 10 Hz
  EXPECT_GE(summary["look_at_samples"].get<int>(), 1);
  EXPECT_EQ(summary["speed_violations"], 0);

  const std::vector<StampedPose> cam = read_tum(out);
  ASSERT_EQ(cam.size(), 41u);
  const std::string text = testing::read_file(out);
  EXPECT_NE(text.find("# provenance: traj-opt"), std::string::npos);
  // Camera poses in Psi of the base, speeds within the limits (file
  // rounding: 1e-9 m).
  const RobotProfile fetch = load_robot_profile("fetch");
  const auto path = read_tum(f.path);
  for (std::size_t k = 0; k < cam.size(); ++k) {
    const Pose2D b = base_pose_2d(interpolate_pose(path, cam[k].time));
    EXPECT_TRUE(workspace_contains_position(
        *fetch.workspace, world_to_base(b, cam[k].pose.translation), 1e-6));
    if (k == 0) continue;
    const double dt = cam[k].time - cam[k - 1].time;
    EXPECT_LE(
        (cam[k].pose.translation - cam[k - 1].pose.translation).norm() / dt,
        0.5 + 1e-6);
    EXPECT_LE(
        cam[k].pose.rotation.angularDistance(cam[k - 1].pose.rotation) / dt,
        40.0 * M_PI / 180.0 + 1e-6);
  }

  std::ifstream in(rep);
  const nlohmann::json report = nlohmann::json::parse(in);
  EXPECT_EQ(report["format"], "tensorscan-traj-opt-report");
  EXPECT_EQ(report["samples"].size(), 10u);
  EXPECT_EQ(report["look_at_events"], 1);
  EXPECT_EQ(report["limits"]["relaxed"], false);
  const double e = report["energy"]["energy"];
  EXPECT_NEAR(e,
              -report["energy"]["quality_sum"].get<double>() +
                  10.0 * report["energy"]["linear_m2"].get<double>() +
                  report["energy"]["angular_rad2"].get<double>(),
              1e-9);

  // Same inputs and options: the same bytes.
  const std::string out2 = f.dir.file("camera2.tum"),
                    rep2 = f.dir.file("r2.json");
  const auto r2 = run_tool(
      "traj-opt",
      f.args(out2, "--events " + quote(f.events) + " --report " + quote(rep2)));
  ASSERT_EQ(r2.status, 0) << r2.err;
  // The provenance names the output file; compare the poses and the report
  // without the lines that name files.
  auto strip = [](const std::string& s) {
    std::string o;
    std::size_t a = 0;
    while (a < s.size()) {
      const std::size_t b = s.find('\n', a);
      const std::string line = s.substr(a, b - a);
      if (line.find("camera") == std::string::npos &&
          line.find("r.json") == std::string::npos &&
          line.find("r2.json") == std::string::npos)
        o += line + "\n";
      a = b == std::string::npos ? s.size() : b + 1;
    }
    return o;
  };
  EXPECT_EQ(strip(testing::read_file(out)), strip(testing::read_file(out2)));
  EXPECT_EQ(strip(testing::read_file(rep)), strip(testing::read_file(rep2)));
}

TEST(TrajOptTool, FixedCameraAndNoSmoothing) {
  Files f;
  const std::string out = f.dir.file("camera.tum");
  auto r = run_tool("traj-opt", f.args(out, "--robot turtlebot"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["mode"], "fixed");
  const RobotProfile turtle = load_robot_profile("turtlebot");
  const auto cam = read_tum(out);
  const auto path = read_tum(f.path);
  const Pose3D want = camera_to_world(base_pose_2d(path[0].pose), turtle.mount);
  EXPECT_LT((cam[0].pose.translation - want.translation).norm(), 1e-8);
  r = run_tool("traj-opt", f.args(out, "--no-smoothing --samples 5 --rate 5"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_tum(out).size(), 21u);
}

TEST(TrajOptTool, BadInputFailsCleanly) {
  Files f;
  const std::string out = f.dir.file("camera.tum");
  testing::write_file(f.dir.file("empty.tum"), "# nothing\n");
  testing::write_file(f.dir.file("one.tum"), "1.0 0 0 0 0 0 0 1\n");
  struct Case {
    std::string args;
    int status;
    std::string message;
  };
  const std::vector<Case> cases = {
      {quote(f.dir.file("empty.tum")) + " --map " + quote(f.map) + " -o " +
           quote(out),
       1, "no poses"},
      {quote(f.dir.file("one.tum")) + " --map " + quote(f.map) + " -o " +
           quote(out),
       1, "one pose"},
      {quote(f.path) + " --map " + quote(f.dir.file("missing.ot")) + " -o " +
           quote(out),
       1, "missing.ot"},
      {quote(f.path) + " --map " + quote(f.map) + " -o " + quote(f.path), 1,
       "path.tum"},
      {f.args(out, "--robot nosuchrobot"), 1, "nosuchrobot"},
      {f.args(out, "--samples 1"), 2, "--samples"},
      {f.args(out, "--max-speed 0"), 2, "--max-speed"},
      {f.args(out, "--tangents spline"), 2, "tangents"},
  };
  const std::string before = testing::read_file(f.path);
  for (const Case& c : cases) {
    const auto r = run_tool("traj-opt", c.args);
    EXPECT_EQ(r.status, c.status) << c.args << "\n" << r.err;
    expect_one_error_line(r);
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_FALSE(testing::file_exists(out)) << c.args;
  }
  EXPECT_EQ(testing::read_file(f.path), before);  // never overwritten
  for (const std::string& name : testing::list_dir(f.dir.path()))
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << name;
}

}  // namespace
}  // namespace ts
