// Robot profiles: the built-in fetch and turtlebot, the camera mount
// geometry (optical frame conventions), the arm workspace test, and one
// error per required key.

#include "io/robot_profile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "io/camera_profile.h"
#include "support/test_support.h"

namespace ts {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

const std::string kFetch = testing::source_path("data/robots/fetch.json");
const std::string kTurtlebot =
    testing::source_path("data/robots/turtlebot.json");

TEST(RobotProfile, Fetch) {
  const RobotProfile r = load_robot_profile("fetch");
  EXPECT_EQ(r.name, "fetch");
  EXPECT_EQ(r.mounting, CameraMounting::kEyeInHand);
  EXPECT_EQ(r.base_radius, 0.28);
  EXPECT_EQ(r.height, 1.5);
  EXPECT_EQ(load_camera_profile(r.camera).name, "kinect-v1");
  ASSERT_TRUE(r.workspace.has_value());
  const ArmWorkspace& w = *r.workspace;
  EXPECT_EQ(w.min_radius, 0.35);
  EXPECT_EQ(w.max_radius, 0.95);
  EXPECT_DOUBLE_EQ(w.min_bearing, -90 * kDeg);
  EXPECT_DOUBLE_EQ(w.max_bearing, 90 * kDeg);
  EXPECT_EQ(w.min_height, 0.4);
  EXPECT_EQ(w.max_height, 1.5);
  EXPECT_DOUBLE_EQ(w.min_pitch, -30 * kDeg);
  EXPECT_DOUBLE_EQ(w.max_pitch, 60 * kDeg);
  EXPECT_TRUE(w.contains(r.mount));
  EXPECT_EQ(r.mount.position, Eigen::Vector3d(0.5, 0.0, 1.1));
  EXPECT_DOUBLE_EQ(r.mount.pitch, 15 * kDeg);
  // The workspace test, one bound at a time.
  const Eigen::Vector3d p(0.6, 0.2, 1.0);
  EXPECT_TRUE(w.contains(p, 0.3, 0.2));
  EXPECT_FALSE(w.contains({0.2, 0.0, 1.0}, 0, 0));   // inside the base
  EXPECT_FALSE(w.contains({1.0, 0.0, 1.0}, 0, 0));   // beyond the reach
  EXPECT_FALSE(w.contains({-0.5, 0.0, 1.0}, 0, 0));  // behind the robot
  EXPECT_FALSE(w.contains({0.6, 0.0, 0.3}, 0, 0));   // too low
  EXPECT_FALSE(w.contains({0.6, 0.0, 1.6}, 0, 0));   // too high
  EXPECT_FALSE(w.contains(p, 100 * kDeg, 0));        // turned too far
  EXPECT_FALSE(w.contains(p, 0, 70 * kDeg));         // looking too far down
  EXPECT_FALSE(w.contains(p, 0, -40 * kDeg));        // looking too far up
  EXPECT_TRUE(w.contains(p, 2 * 3.14159265358979 + 0.1, 0));  // yaw wraps
}

TEST(RobotProfile, Turtlebot) {
  const RobotProfile r = load_robot_profile(kTurtlebot);
  EXPECT_EQ(r.name, "turtlebot");
  EXPECT_EQ(r.mounting, CameraMounting::kFixed);
  EXPECT_EQ(r.base_radius, 0.18);
  EXPECT_EQ(r.height, 0.42);
  EXPECT_FALSE(r.workspace.has_value());
  EXPECT_EQ(r.mount.position, Eigen::Vector3d(-0.09, 0.0, 0.30));
  EXPECT_EQ(r.mount.yaw, 0.0);
  EXPECT_EQ(r.mount.pitch, 0.0);
  // Forward-looking: the optical axis is the base's heading, image x is
  // the base's right (-y), image y is down (-z).
  const Eigen::Matrix3d R =
      r.mount.camera_to_base().rotation.toRotationMatrix();
  EXPECT_LT((R.col(2) - Eigen::Vector3d::UnitX()).norm(), 1e-12);
  EXPECT_LT((R.col(0) + Eigen::Vector3d::UnitY()).norm(), 1e-12);
  EXPECT_LT((R.col(1) + Eigen::Vector3d::UnitZ()).norm(), 1e-12);
}

TEST(RobotProfile, MountGeometry) {
  // A camera 0.5 m ahead, 1 m up, turned 90 degrees left, looking 30
  // degrees down, on a base at (2, 3) heading +y (yaw 90 degrees).
  CameraMount m;
  m.position = {0.5, 0.0, 1.0};
  m.yaw = 90 * kDeg;
  m.pitch = 30 * kDeg;
  const Pose3D w = camera_to_world({2.0, 3.0, 90 * kDeg}, m);
  // The optical centre: 0.5 m along the heading +y.
  EXPECT_LT((w.translation - Eigen::Vector3d(2.0, 3.5, 1.0)).norm(), 1e-12);
  // The optical axis: heading +y turned 90 degrees left = -x, 30 degrees
  // down.
  const Eigen::Vector3d axis = w.rotation * Eigen::Vector3d::UnitZ();
  EXPECT_LT(
      (axis - Eigen::Vector3d(-std::cos(30 * kDeg), 0.0, -std::sin(30 * kDeg)))
          .norm(),
      1e-12);
  // The image is not rolled: its x axis stays horizontal.
  EXPECT_NEAR((w.rotation * Eigen::Vector3d::UnitX()).z(), 0.0, 1e-12);
  // A point 2 m straight ahead of the camera.
  const Eigen::Vector3d p = w.isometry() * Eigen::Vector3d(0, 0, 2.0);
  EXPECT_NEAR(p.z(), 1.0 - 2.0 * std::sin(30 * kDeg), 1e-12);
}

std::string error_after(const std::string& file,
                        const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json doc = nlohmann::json::parse(testing::read_file(file));
  edit(doc);
  std::istringstream in(doc.dump());
  try {
    read_robot_profile(in, "robot.json");
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "robot.json");
    return e.what();
  }
  ADD_FAILURE() << "accepted " << doc.dump();
  return "";
}

bool names(const std::string& what, const std::string& key) {
  return what.find("'" + key + "'") != std::string::npos;
}

TEST(RobotProfile, EveryMissingKeyIsNamed) {
  for (const char* key : {"name", "camera", "mounting", "base_radius", "height",
                          "camera_mount", "workspace"}) {
    const std::string what =
        error_after(kFetch, [&](nlohmann::json& d) { d.erase(key); });
    EXPECT_TRUE(names(what, key)) << key << ": " << what;
  }
  for (const char* key : {"position", "yaw_deg", "pitch_deg"}) {
    const std::string what = error_after(
        kTurtlebot, [&](nlohmann::json& d) { d["camera_mount"].erase(key); });
    EXPECT_TRUE(names(what, std::string("camera_mount.") + key))
        << key << ": " << what;
  }
  for (const char* key :
       {"radius", "bearing_deg", "height", "yaw_deg", "pitch_deg"}) {
    const std::string what = error_after(
        kFetch, [&](nlohmann::json& d) { d["workspace"].erase(key); });
    EXPECT_TRUE(names(what, std::string("workspace.") + key))
        << key << ": " << what;
  }
}

TEST(RobotProfile, InvalidValues) {
  using J = nlohmann::json;
  EXPECT_TRUE(names(error_after(kFetch, [](J& d) { d["base_radius"] = -0.2; }),
                    "base_radius"));
  EXPECT_TRUE(names(error_after(kFetch, [](J& d) { d["mounting"] = "arm"; }),
                    "mounting"));
  EXPECT_TRUE(names(error_after(kFetch,
                                [](J& d) {
                                  d["workspace"]["radius"] = {0.9, 0.3};
                                }),
                    "workspace.radius"));
  EXPECT_TRUE(
      names(error_after(kFetch, [](J& d) { d["workspace"]["radius"] = {0.3}; }),
            "workspace.radius"));
  EXPECT_TRUE(names(error_after(kFetch,
                                [](J& d) {
                                  d["workspace"]["pitch_deg"] = {0, 95};
                                }),
                    "workspace.pitch_deg"));
  EXPECT_TRUE(names(error_after(kFetch,
                                [](J& d) {
                                  d["workspace"]["height"] = {0.4, 1.8};
                                }),
                    "workspace.height"));
  // The ready pose must be reachable.
  EXPECT_TRUE(names(error_after(kFetch,
                                [](J& d) {
                                  d["camera_mount"]["position"] = {0.1, 0, 1};
                                }),
                    "camera_mount"));
  EXPECT_TRUE(names(error_after(kTurtlebot,
                                [](J& d) {
                                  d["camera_mount"]["position"] = {0, 0, 0.6};
                                }),
                    "camera_mount.position"));
  EXPECT_TRUE(
      names(error_after(kTurtlebot, [](J& d) { d["workspace"] = J::object(); }),
            "workspace"));
  EXPECT_TRUE(names(error_after(kTurtlebot, [](J& d) { d["base_radus"] = 1; }),
                    "base_radus"));
  EXPECT_TRUE(
      names(error_after(kTurtlebot,
                        [](J& d) { d["camera_mount"]["position"] = "front"; }),
            "camera_mount.position"));
  EXPECT_THROW(load_robot_profile("roomba"), Error);
}

}  // namespace
}  // namespace ts
