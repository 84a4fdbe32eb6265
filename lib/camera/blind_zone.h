#pragma once
// The floor a camera fixed on the base cannot see from where the robot
// stands: a camera mounted high and tilted little sees the floor only from
// some distance ahead, so the ring of floor around the base stays unknown
// however the base turns on the spot. explore takes this disc as drivable
// at the start pose (StartZone, core/plan_types.h), or the known-space rule
// would keep a robot with such a camera (Fetch's 15-degree ready pose with
// --fixed-camera) on the spot for ever. The price: inside the zone an
// obstacle lower than the camera's line of sight there is not seen before
// the robot reaches it, so the zone assumes clear floor round the start
// (scene-gen's starts keep >= 0.5 m from every obstacle; a zone wider than
// that is an assumption about the scene, not a measurement).

#include "core/camera.h"
#include "io/robot_profile.h"

namespace ts {

// The radius (metres, from the base centre, floor frame) of the disc of
// floor that the camera at `mount` (base frame) with `intrinsics` does not
// see while the base turns on the spot: the horizontal distance from the
// base centre to the nearest floor point that a pixel of the image's
// central column sees with a valid depth (>= intrinsics.min_range, z-depth
// along the optical axis). That column holds the nearest floor point of
// the image: off-centre pixels of the same row meet the floor farther out.
// Returns +infinity when no pixel of the column looks below the horizon.
// The lens is the pinhole of `intrinsics` (rows 0..height-1, principal
// point cy, focal length |fy| in pixels); the bottom row's lower edge
// (v = height - 0.5) bounds the view.
double floor_blind_radius(const CameraMount& mount,
                          const CameraIntrinsics& intrinsics);

}  // namespace ts
