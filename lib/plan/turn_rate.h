#pragma once
// Robot motion a base can execute: the heading of a planned base path never
// turns faster than the robot's angular speed limit (issue 13 item 4). The
// planners (path advection, skeleton routing, transit) produce paths whose
// yaw is the direction of travel; where that direction jumps (the start of
// a path that leaves in another direction than the robot faces, a wedge
// stop followed by a U-turn, the start of a routed branch, the kinks of a
// cell path) the robot turns on the spot first, and along a curve it slows
// down until the turn rate is within the limit. Only timestamps change (and
// in-place turn poses are added); the geometry stays the planner's.
//
// The rule, exactly (angles in radians, times in seconds):
//  1. In-place turn. With y0 the robot's yaw at the start and y the yaw of
//     the first pose (the direction of the first segment), the robot first
//     turns on the spot by d = wrap(y - y0) (the shorter way, wrap into
//     (-pi, pi]) at `angular_speed`, taking |d| / angular_speed seconds.
//     The turn is written as poses at the start position every 0.1 s (and
//     at its end); every later pose moves by that duration.
//  2. Curves. Between consecutive poses k - 1 and k (yaws y_{k-1}, y_k) the
//     duration becomes max(original, |wrap(y_k - y_{k-1})| / angular_speed),
//     so the yaw interpolated linearly between poses (as TUM readers do)
//     never turns faster than the limit.
//  3. Events keep their place on the path: an event's time is mapped
//     through the piecewise-linear map from old pose times to new ones
//     (events at the start stay at the start time; events after the last
//     pose keep their offset from it).
//  4. The executed part (§4.2): sub_step_end is the index of the pose at
//     start_time + sub_step, inserted by linear interpolation (position and
//     yaw) on the segment the new timing puts there; the last pose when the
//     path ends sooner. A pose already at that time is reused.
//  5. angular_speed <= 0 or not finite: nothing changes.
// A path of one pose has no direction: its yaw is the start yaw already.

#include "plan/path_advect.h"

namespace ts {

// Re-times `path` (its poses, events, duration and sub_step_end) by the
// rule above. `start_yaw` is the robot's yaw before the path (radians,
// floor frame); `sub_step` the duration of the executed part (s), counted
// from the first pose's time.
void limit_turn_rate(AdvectedPath* path, double start_yaw,
                     double angular_speed, double sub_step);

// The seconds the robot spends turning on the spot in `poses` between
// times t0 and t1 (segments that change the yaw but move less than 1e-6 m),
// and the seconds it stands still (neither moves nor turns). Used by the
// motion accounting of explore.
struct StandingTime {
  double turning_s = 0.0;
  double waiting_s = 0.0;
};
StandingTime standing_time(const std::vector<StampedPose>& poses);

}  // namespace ts
