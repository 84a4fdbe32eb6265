// floor_blind_radius (camera/blind_zone.h): the floor a base-fixed camera
// cannot see, checked against the closed-form geometry of a pinhole whose
// lowest ray makes a known angle with the horizon.

#include "camera/blind_zone.h"

#include <gtest/gtest.h>

#include <cmath>

#include "io/robot_profile.h"

namespace ts {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A 480-row image whose lowest ray (v = 479.5) lies `half_deg` below the
// optical axis.
CameraIntrinsics lens(double half_deg, double min_range = 0.0) {
  CameraIntrinsics k;
  k.height = 480;
  k.cy = 239.5;
  k.fy = 240.0 / std::tan(half_deg * kPi / 180.0);
  k.min_range = min_range;
  return k;
}

CameraMount mount(double x, double z, double pitch_deg, double yaw_deg = 0) {
  CameraMount m;
  m.position = {x, 0.0, z};
  m.pitch = pitch_deg * kPi / 180.0;
  m.yaw = yaw_deg * kPi / 180.0;
  return m;
}

TEST(FloorBlindRadius, LevelCameraSeesFloorFromHeightOverTanOfHalfFov) {
  // Level camera 1 m up, lowest ray 30 degrees down: floor from
  // 1 / tan(30) = 1.732 m ahead of the lens, which is 0.5 m ahead of the
  // base centre.
  EXPECT_NEAR(floor_blind_radius(mount(0.5, 1.0, 0.0), lens(30.0)),
              0.5 + std::sqrt(3.0), 1e-9);
  // Looking sideways: the same reach, at right angles to the offset.
  EXPECT_NEAR(floor_blind_radius(mount(0.5, 1.0, 0.0, 90.0), lens(30.0)),
              std::hypot(0.5, std::sqrt(3.0)), 1e-9);
}

TEST(FloorBlindRadius, TiltAddsToTheLowestRay) {
  // 15 degrees down plus a 30-degree half field: the lowest ray is 45
  // degrees down, so the floor starts one camera height ahead.
  EXPECT_NEAR(floor_blind_radius(mount(0.0, 1.2, 15.0), lens(30.0)), 1.2, 1e-9);
  // Lowest ray at or past the vertical: the camera sees the floor below it.
  EXPECT_NEAR(floor_blind_radius(mount(0.3, 1.0, 70.0), lens(30.0)), 0.3, 1e-9);
}

TEST(FloorBlindRadius, MinimumRangeHidesTheNearFloor) {
  // Level camera 1 m up: a floor point at horizontal distance d has z-depth
  // d (the axis is horizontal), so a 2 m minimum range hides the floor
  // nearer than 2 m, beyond the 1.732 m the field of view allows.
  EXPECT_NEAR(floor_blind_radius(mount(0.0, 1.0, 0.0), lens(30.0, 2.0)), 2.0,
              1e-9);
  // A minimum range the lowest ray already clears changes nothing.
  EXPECT_NEAR(floor_blind_radius(mount(0.0, 1.0, 0.0), lens(30.0, 1.0)),
              std::sqrt(3.0), 1e-9);
}

TEST(FloorBlindRadius, CameraLookingAboveTheHorizonSeesNoFloor) {
  EXPECT_TRUE(std::isinf(floor_blind_radius(mount(0, 1, -40.0), lens(30))));
}

TEST(FloorBlindRadius, FetchReadyPoseWithKinect) {
  // The built-in Fetch mount (0.5 m ahead, 1.1 m up, 15 degrees down) and
  // the Kinect v1 (fy 525 px, 480 rows): lowest ray 15 + atan(240 / 525) =
  // 39.57 degrees down, floor from 1.1 / tan(39.57) = 1.331 m past the
  // lens, 1.831 m from the base centre.
  const RobotProfile fetch = load_robot_profile("fetch");
  CameraIntrinsics kinect;
  kinect.height = 480;
  kinect.cy = 239.5;
  kinect.fy = 525.0;
  kinect.min_range = 0.5;
  const double lowest = fetch.mount.pitch + std::atan(240.0 / 525.0);
  EXPECT_NEAR(floor_blind_radius(fetch.mount, kinect),
              0.5 + 1.1 / std::tan(lowest), 1e-9);
  EXPECT_NEAR(floor_blind_radius(fetch.mount, kinect), 1.831, 1e-3);
}

}  // namespace
}  // namespace ts
