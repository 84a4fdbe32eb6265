#pragma once
// Poses. Frames: "world" is the frame of the logged data or the simulator;
// "floor" is the world rotated so that +z is up and z = 0 is the floor (the
// frame of every 2D map and field). Units: metres and radians.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace ts {

// A robot base pose on the floor: position (m) and heading yaw (rad,
// counter-clockwise from +x).
struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  Eigen::Vector2d position() const { return {x, y}; }
};

// A rigid 3D pose mapping points of a child frame (e.g. the camera) into a
// parent frame (e.g. the world): p_parent = rotation * p_child + translation.
struct Pose3D {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();

  Eigen::Isometry3d isometry() const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = rotation.normalized().toRotationMatrix();
    T.translation() = translation;
    return T;
  }
  static Pose3D from_isometry(const Eigen::Isometry3d& T) {
    Pose3D p;
    p.translation = T.translation();
    p.rotation = Eigen::Quaterniond(T.linear()).normalized();
    return p;
  }
  // A floor-frame pose of a base: z = 0, rotation about +z by yaw.
  static Pose3D from_2d(const Pose2D& p) {
    Pose3D q;
    q.translation = Eigen::Vector3d(p.x, p.y, 0.0);
    q.rotation =
        Eigen::Quaterniond(Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()));
    return q;
  }
  // The base pose under this pose: x, y of the translation and the heading
  // of the rotated +x axis projected onto the floor (radians in (-pi, pi]).
  Pose2D to_2d() const {
    const Eigen::Vector3d x = rotation * Eigen::Vector3d::UnitX();
    return {translation.x(), translation.y(), std::atan2(x.y(), x.x())};
  }
};

// A pose with a timestamp in seconds (TUM trajectories, camera frames).
struct StampedPose {
  double time = 0.0;
  Pose3D pose;
};

}  // namespace ts
