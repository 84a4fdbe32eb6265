// Simulated scanning as a library: frame times and interpolated poses of
// --rate, the written folder against ScanLog and against DepthSimulator
// itself, byte-identical re-runs, and bad input (nothing written).

#include "sim/scan_sim.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/camera_profile.h"
#include "io/depth_image.h"
#include "io/mesh.h"
#include "io/robot_profile.h"
#include "io/scan_log.h"
#include "sim/depth_sim.h"
#include "sim_scenes.h"
#include "support/test_support.h"

namespace ts {
namespace {

using testing::kPi;
using testing::list_dir;
using testing::TempDir;
using testing::tum_line;
using testing::write_file;

StampedPose stamped(double t, const Eigen::Vector3d& p, double yaw,
                    double pitch = 0.0) {
  return {t, optical_pose(p, yaw, pitch)};
}

TEST(FramePoses, RateInterpolatesLerpAndSlerp) {
  const std::vector<StampedPose> traj = {stamped(10.0, {0, 0, 1}, 0.0),
                                         stamped(12.0, {2, 4, 1}, kPi / 2),
                                         stamped(12.1, {2, 4, 1.5}, kPi / 2)};
  const auto frames = frame_poses(traj, 2.0, "t.tum");
  // 10.0, 10.5, ..., 12.0: 12.5 would be past the end (12.1).
  ASSERT_EQ(frames.size(), 5u);
  for (std::size_t k = 0; k < frames.size(); ++k)
    EXPECT_DOUBLE_EQ(frames[k].time, 10.0 + 0.5 * k);
  // t = 10.5: a quarter of the way, position (0.5, 1, 1), yaw 22.5 degrees.
  const Pose3D& p = frames[1].pose;
  EXPECT_LT((p.translation - Eigen::Vector3d(0.5, 1.0, 1.0)).norm(), 1e-12);
  const Eigen::Vector3d axis = p.rotation * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(std::atan2(axis.y(), axis.x()), kPi / 8, 1e-12);
  EXPECT_NEAR(axis.z(), 0.0, 1e-12);
  // The end points are the trajectory's own poses.
  EXPECT_LT(frames[4].pose.rotation.angularDistance(traj[1].pose.rotation),
            1e-12);
  // The sign of a quaternion does not change the path (shortest arc).
  std::vector<StampedPose> flipped = traj;
  flipped[1].pose.rotation.coeffs() *= -1.0;
  EXPECT_LT(frame_poses(flipped, 2.0, "t.tum")[1].pose.rotation.angularDistance(
                p.rotation),
            1e-12);
  // Rate 0: every pose, timestamps rounded to microseconds.
  std::vector<StampedPose> fine = traj;
  fine[0].time = 10.00000049;
  const auto all = frame_poses(fine, 0.0, "t.tum");
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].time, 10.0);
  EXPECT_EQ(all[2].time, 12.1);
  // 30 Hz over one second: 31 frames, no drift at the end.
  const auto thirty = frame_poses(
      {stamped(0.0, {0, 0, 1}, 0.0), stamped(1.0, {1, 0, 1}, 0.0)}, 30.0, "t");
  ASSERT_EQ(thirty.size(), 31u);
  EXPECT_EQ(thirty.back().time, 1.0);
  EXPECT_NEAR(thirty[10].pose.translation.x(), 10.0 / 30.0, 1e-6);
}

TEST(FramePoses, BadTrajectories) {
  EXPECT_THROW(frame_poses({}, 0.0, "t.tum"), Error);
  const std::vector<StampedPose> back = {stamped(1.0, {0, 0, 1}, 0.0),
                                         stamped(0.5, {1, 0, 1}, 0.0)};
  try {
    frame_poses(back, 0.0, "t.tum");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "t.tum");
    EXPECT_NE(std::string(e.what()).find("pose 2"), std::string::npos)
        << e.what();
  }
  const std::vector<StampedPose> same = {stamped(1.0, {0, 0, 1}, 0.0),
                                         stamped(1.0, {1, 0, 1}, 0.0)};
  EXPECT_THROW(frame_poses(same, 0.0, "t.tum"), Error);
  EXPECT_THROW(frame_poses(back, -1.0, "t.tum"), Error);
  EXPECT_THROW(frame_poses(back, 5000.0, "t.tum"), Error);
}

// A scene folder with scene.obj (a 6 x 5 m box room) and a camera circling
// at 1 m height in its middle.
struct Fixture {
  TempDir dir;
  std::string scene = dir.file("scene");
  std::string trajectory = dir.file("camera.tum");
  std::vector<StampedPose> poses;

  Fixture() {
    std::filesystem::create_directory(scene);
    write_file(scene + "/scene.obj",
               testing::obj_text(testing::box_room(6, 5, 2.5, 2)));
    std::string tum = "# timestamp tx ty tz qx qy qz qw\n";
    for (int k = 0; k <= 8; ++k) {
      poses.push_back(
          stamped(100.0 + 0.5 * k, {3.0, 2.5, 1.0}, k * kPi / 4, 0.1));
      tum += tum_line(poses.back().time, poses.back().pose);
    }
    write_file(trajectory, tum);
  }
  ScanSimOptions options(const std::string& out) const {
    ScanSimOptions o;
    o.scene = scene;
    o.trajectory = trajectory;
    o.output = out;
    o.seed = 5;
    o.provenance = "scan-sim test";
    return o;
  }
};

TEST(SimulateScans, WritesWhatTheSimulatorSees) {
  Fixture f;
  ScanSimOptions o = f.options(f.dir.file("scans"));
  o.rate = 4.0;  // 100.0 .. 104.0: 17 frames
  const ScanSimSummary s = simulate_scans(o);
  EXPECT_EQ(s.frames, 17u);
  EXPECT_EQ(s.trajectory_poses, 9u);
  EXPECT_EQ(s.triangles, 40u);
  EXPECT_EQ(s.camera, "kinect-v1");
  EXPECT_EQ(s.mesh, f.scene + "/scene.obj");
  EXPECT_GT(s.valid_pixels, s.pixels * 9 / 10);  // all within 0.5..4 m
  const auto j = nlohmann::json::parse(s.to_json());
  EXPECT_EQ(j["frames"], 17);
  EXPECT_EQ(j["time"]["last"], 104.0);

  const ScanLog log = ScanLog::open(o.output);
  ASSERT_EQ(log.entries().size(), 17u);
  EXPECT_EQ(log.intrinsics().fx, 525.0);
  EXPECT_EQ(log.intrinsics().max_range, 4.0);
  const DepthSimulator sim(read_mesh(f.scene + "/scene.obj"),
                           load_camera_profile("kinect-v1"));
  const auto frames = frame_poses(f.poses, 4.0, "");
  for (std::size_t k : {0u, 5u, 16u}) {
    const ScanEntry& e = log.entries()[k];
    ASSERT_TRUE(e.has_pose);
    EXPECT_NEAR(e.time, 100.0 + 0.25 * k, 1e-9);
    EXPECT_LT(
        (e.camera_to_world.translation - frames[k].pose.translation).norm(),
        1e-8);
    EXPECT_LT(
        e.camera_to_world.rotation.angularDistance(frames[k].pose.rotation),
        1e-8);
    // Frame k carries the noise of (seed, k).
    EXPECT_EQ(read_depth_png(e.file).raw,
              sim.render(frames[k].pose, {true, 5, k}).raw)
        << "frame " << k;
  }
  EXPECT_NE(testing::read_file(o.output + "/depth.txt")
                .find("# provenance: scan-sim test"),
            std::string::npos);
}

// Every file of a folder (relative name -> bytes).
std::map<std::string, std::string> folder_bytes(const std::string& folder) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(folder))
    if (e.is_regular_file())
      files[std::filesystem::relative(e.path(), folder).string()] =
          testing::read_file(e.path().string());
  return files;
}

TEST(SimulateScans, SameSeedSameBytes) {
  Fixture f;
  const std::string out = f.dir.file("scans");
  simulate_scans(f.options(out));
  const auto first = folder_bytes(out);
  EXPECT_EQ(first.size(), 9u + 3u);
  std::filesystem::rename(out, f.dir.file("first"));
  simulate_scans(f.options(out));
  EXPECT_EQ(folder_bytes(out), first);

  // Another seed: every depth image differs; without noise as well.
  ScanSimOptions o = f.options(out);
  o.seed = 6;
  o.force = true;
  simulate_scans(o);
  const auto other = folder_bytes(out);
  o.noise = false;
  simulate_scans(o);
  const auto exact = folder_bytes(out);
  for (const auto& [name, bytes] : first) {
    if (name.rfind("depth/", 0) != 0) continue;
    EXPECT_NE(other.at(name), bytes) << name;
    EXPECT_NE(exact.at(name), bytes) << name;
  }
}

// Runs simulate_scans expecting ts::Error about `file`; checks that neither
// the output nor a temporary folder was left.
void expect_error(const ScanSimOptions& o, const std::string& file,
                  const std::string& text) {
  const std::string parent =
      std::filesystem::path(o.output).parent_path().string();
  const auto before = list_dir(parent);
  try {
    simulate_scans(o);
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), file) << e.what();
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
  EXPECT_EQ(list_dir(parent), before);
}

TEST(SimulateScans, BadInputWritesNothing) {
  Fixture f;
  const std::string out = f.dir.file("scans");
  ScanSimOptions o = f.options(out);

  o.scene = f.dir.file("missing.obj");
  expect_error(o, o.scene, "cannot open");
  o.scene = f.dir.path();  // a folder without scene.obj
  expect_error(o, o.scene, "scene.obj");

  o = f.options(out);
  write_file(f.dir.file("flat.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\n");
  o.scene = f.dir.file("flat.obj");
  expect_error(o, o.scene, "no triangles");

  o = f.options(out);
  write_file(f.dir.file("empty.tum"), "# nothing\n");
  o.trajectory = f.dir.file("empty.tum");
  expect_error(o, o.trajectory, "no poses");
  write_file(f.dir.file("bad.tum"), "1.0 0 0 1 0 0 0\n");
  o.trajectory = f.dir.file("bad.tum");
  expect_error(o, o.trajectory, "line 1");
  o.trajectory = f.dir.file("none.tum");
  expect_error(o, o.trajectory, "cannot open");

  o = f.options(out);
  nlohmann::json cam = nlohmann::json::parse(
      testing::read_file(profile_path("cameras", "kinect-v1")));
  cam.erase("fy");
  write_file(f.dir.file("cam.json"), cam.dump());
  o.camera = f.dir.file("cam.json");
  expect_error(o, o.camera, "'fy'");
  o.camera = "no-such-camera";
  expect_error(o, "no-such-camera", "kinect-v1");

  // The output may not hold an input (--force would delete it).
  o = f.options(f.scene);
  o.force = true;
  expect_error(o, f.scene, "holds the input");

  // An existing non-empty output needs --force.
  o = f.options(out);
  simulate_scans(o);
  const auto bytes = folder_bytes(out);
  expect_error(o, out, "not empty");
  EXPECT_EQ(folder_bytes(out), bytes);
}

}  // namespace
}  // namespace ts
