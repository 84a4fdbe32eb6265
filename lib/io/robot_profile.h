#pragma once
// Robot profiles (docs/formats.md "Camera and robot profiles"): the body of
// the mobile robot and how it holds its depth camera, as one JSON object.
// Built-in profiles: data/robots/fetch.json (eye-in-hand: the camera is held
// by the arm anywhere in its workspace Psi, §5 of the paper) and
// data/robots/turtlebot.json (a fixed forward-looking camera).
//
// Frames. Base frame: origin on the floor below the robot's centre, x
// forward (the heading), y left, z up, metres. Camera (optical) frame:
// x right, y down, z along the optical axis, as in core/camera.h.

#include <Eigen/Core>
#include <istream>
#include <optional>
#include <string>

#include "core/pose.h"

namespace ts {

// A camera pose relative to the base given the way people measure it: the
// optical centre's position in the base frame and the direction of the
// optical axis as yaw (rad, counter-clockwise about +z from the heading) and
// pitch (rad, positive = looking down). The image is never rolled.
struct CameraMount {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // metres, base frame
  double yaw = 0.0;                                    // radians
  double pitch = 0.0;                                  // radians, + = down

  // The camera-to-base pose: p_base = camera_to_base() * p_camera.
  Pose3D camera_to_base() const;
};

// The camera-to-parent pose of an optical frame at `position` whose axis
// points along yaw/pitch (as in CameraMount) in the parent frame (z up).
Pose3D optical_pose(const Eigen::Vector3d& position, double yaw, double pitch);

// The camera-to-world pose of a camera mounted at `mount` on a base
// standing at `base` (floor frame): Pose3D::from_2d(base) * mount.
Pose3D camera_to_world(const Pose2D& base, const CameraMount& mount);

// The region Psi of camera poses the arm can reach around the base (the
// eye-in-hand setting of §5), as an annular sector in the base frame: the
// optical centre lies at horizontal distance [min_radius, max_radius] from
// the base centre, at bearing [min_bearing, max_bearing] from the heading,
// at height [min_height, max_height] above the floor; the optical axis can
// be turned to yaw [min_yaw, max_yaw] relative to the heading and pitched
// by [min_pitch, max_pitch] (positive = down). Metres and radians.
struct ArmWorkspace {
  double min_radius = 0.0, max_radius = 0.0;
  double min_bearing = 0.0, max_bearing = 0.0;
  double min_height = 0.0, max_height = 0.0;
  double min_yaw = 0.0, max_yaw = 0.0;
  double min_pitch = 0.0, max_pitch = 0.0;

  // True when a camera at `position` (base frame) looking along yaw/pitch
  // (radians, relative to the base) is inside Psi (bounds included).
  bool contains(const Eigen::Vector3d& position, double yaw,
                double pitch) const;
  bool contains(const CameraMount& mount) const {
    return contains(mount.position, mount.yaw, mount.pitch);
  }
};

enum class CameraMounting {
  kFixed,      // "fixed": the camera moves with the base (turtlebot)
  kEyeInHand,  // "eye_in_hand": held by the arm anywhere in the workspace
};

struct RobotProfile {
  std::string name;    // e.g. "fetch"
  std::string camera;  // camera profile name or path (camera_profile.h)
  CameraMounting mounting = CameraMounting::kFixed;
  double base_radius = 0.0;  // metres: the base is a disc on the floor
  double height = 0.0;       // metres: top of the robot (the floor
                             // projection's robot height)
  // Radians per second: the fastest the base turns (in place or along a
  // curve). The planners slow the robot down and turn it on the spot so
  // that its heading never turns faster (lib/plan/turn_rate.h).
  double max_angular_speed = 40.0 * 3.14159265358979323846 / 180.0;
  // Fixed: the camera's only pose. Eye-in-hand: the arm's default (ready)
  // pose, which must lie inside the workspace.
  CameraMount mount;
  std::optional<ArmWorkspace> workspace;  // set for kEyeInHand only
};

// Reads a profile. Keys (all required; angles in degrees in the file):
//   name, camera, mounting ("fixed" | "eye_in_hand"), base_radius > 0,
//   height > 0, camera_mount {position [x, y, z], yaw_deg, pitch_deg},
//   workspace {radius, bearing_deg, height, yaw_deg, pitch_deg}, each a
//   [min, max] pair (eye_in_hand only; an error for fixed),
// plus an optional free-text "note" and an optional
// "max_angular_speed_deg" (degrees per second, in (0, 720]; default 40, the
// paper's a_m). Unknown keys are errors (a misspelt
// key must not pass silently). Throws ts::Error(source, ...) naming the key
// ("camera_mount.position", "workspace.radius") when it is missing or
// invalid: min > max, negative radii, |pitch| > 90 degrees, a mount outside
// the workspace, a camera below the floor or above the robot's height.
RobotProfile read_robot_profile(std::istream& in, const std::string& source);
RobotProfile read_robot_profile(const std::string& path);

// read_robot_profile(profile_path("robots", name_or_path)).
RobotProfile load_robot_profile(const std::string& name_or_path);

}  // namespace ts
