#pragma once
// The arm workspace Psi(p) of §5 (io/robot_profile.h ArmWorkspace, an
// annular sector around the base) as traj-opt uses it: a fixed,
// deterministic pattern of candidate camera positions inside it, the
// position-only membership test and the projection of a point into it.
//
// Frames: base frame = x forward (heading), y left, z up, origin on the
// floor below the base centre; world = floor frame. Metres, radians.

#include <Eigen/Core>
#include <vector>

#include "core/pose.h"
#include "io/robot_profile.h"

namespace ts {

// `count` base-frame positions in Psi: first the ready pose's position
// (`ready`, which the profile guarantees to lie in Psi), then the Halton
// points 1, 2, ... of bases (2, 3, 5) mapped to (radius, bearing, height)
// with the radius drawn uniform in area, r = sqrt(r0^2 + u (r1^2 - r0^2)).
// The same pattern at every path sample keeps candidate i of neighbouring
// samples at the same place relative to the base, so a base moving within
// the speed limits always leaves a feasible chain.
std::vector<Eigen::Vector3d> workspace_pattern(const ArmWorkspace& workspace,
                                               const Eigen::Vector3d& ready,
                                               int count);

// True when the base-frame position lies in Psi's radius, bearing and
// height bounds (the orientation is not checked), within `tolerance`
// metres / radians.
bool workspace_contains_position(const ArmWorkspace& workspace,
                                 const Eigen::Vector3d& position,
                                 double tolerance = 1e-9);

// The point of Psi nearest in (radius, bearing, height) coordinates: each
// clamped to its bounds (base frame in, base frame out). A point on the
// base axis (radius 0) takes the bearing nearest to 0.
Eigen::Vector3d project_into_workspace(const ArmWorkspace& workspace,
                                       const Eigen::Vector3d& position);

// The floor pose of a base from its 3D pose (a TUM robot path line): x, y
// and the heading of its x axis.
Pose2D base_pose_2d(const Pose3D& base);

// Base-frame <-> world positions for a base standing at `base`.
Eigen::Vector3d base_to_world(const Pose2D& base, const Eigen::Vector3d& p);
Eigen::Vector3d world_to_base(const Pose2D& base, const Eigen::Vector3d& p);

}  // namespace ts
