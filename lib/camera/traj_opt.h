#pragma once
// traj-opt (§5, §6; DESIGN.md §5): the 6-DoF camera trajectory under the
// constraint of the robot path of the next interval.
//
// Eye-in-hand robot (fetch):
//  1. S path samples at equal time steps dt = T / (S - 1) over the path's
//     time span T (base poses by sim/scan_sim.h interpolate_pose).
//  2. At each, C candidate camera positions of a fixed pattern in the arm
//     workspace Psi(p_s) (camera/workspace.h), skipping positions inside
//     occupied voxels (EntropyVolume::occupied) until C are free; each gets
//     its best viewing angle (map/view_quality.h best_view over yaw_samples
//     x pitch_samples angles at the bin centres of Psi's yaw and pitch ranges,
//     listed nearest-to-the-ready-pose first). Candidate 0 is the ready
//     pose itself (the profile's mount: position and orientation) when it
//     is free: a chain of ready poses moves rigidly with the base, so a
//     base moving within the limits always leaves a feasible chain.
//  3. Look first (§6): at samples within look_radius of the unknown point of
//     an enters_unknown event of path-advect, every candidate instead looks
//     at that point (at half the robot's height), yaw and pitch clamped to
//     Psi; its quality is that view's. The rule is by distance only: an
//     event's time is not used, so events the path reaches after this
//     path's end (those path-advect's look-ahead probe finds beyond the
//     executed part) trigger look-first exactly like the others, at every
//     sample whose base lies within look_radius of the target. Of several
//     events a sample takes the nearest target.
//  4. One candidate per sample by the exact DP of eq. 8
//     (camera/view_selection.h). No feasible chain: both limits are scaled
//     by the smallest common factor that leaves one (reported).
//  5. Positions: cubic Hermite segments between the selected positions;
//     orientations: between two selected views, the rotation-minimising
//     frame of the optical axis along its great circle with both views as
//     boundary conditions (camera/rmf.h rmf_orientations).
//     Hermite tangent at sample s (tangents = "paper", §5.2). The paper
//     gives the tangent's direction only: the cross product of the optical
//     axis and the up axis (+z; the paper's y-axis in its y-up convention),
//     i.e. the camera's horizontal right axis u, which is the direction of
//     travel of a camera looking sideways at the surface it passes. Its
//     length, and what to do when the camera looks along its motion (u
//     then lies across the path: a tangent along u, or the velocity's
//     component along it, would stall the camera at every view and rush
//     it between them), it leaves open. Our rule: with the central-
//     difference velocity d = (q_{s+1} - q_{s-1}) / (t_{s+1} - t_{s-1})
//     (one-sided at the two ends) and c = |cos(d, u)|, the tangent is
//     |d| normalise(c sign(d.u) u + (1 - c) d / |d|): the paper's
//     direction as far as the motion runs along it, the motion's own
//     direction as far as it does not, and always the motion's speed. A
//     sideways-looking camera (c = 1) gets the paper's tangent, a forward-
//     looking one (c = 0) the velocity; |m_s| = |d| never stalls it. Where
//     the optical axis is vertical or the views do not move: d itself.
//     tangents = "central": the central-difference velocity (Catmull-Rom).
//  6. Output poses at `rate` Hz from the path's first time (scan_sim.h
//     frame_poses); each position is projected into Psi of its base pose.
//     Where a step between output poses exceeds v_m (a_m), the segments it
//     touches blend their tangents (RMF orientations) towards the straight
//     chord at constant speed (the geodesic slerp) by halving a weight
//     until the limits hold; the straight, constant-speed fallback always
//     meets the limits the DP enforced between samples.
// Fixed camera (turtlebot, or fixed_camera): the camera-to-world pose is
// the base pose composed with the profile's mount at every output time; no
// optimisation.
//
// Frames and units: world = floor frame (+z up), metres, seconds; camera
// poses are camera-to-world with the optical frame of core/camera.h.

#include <string>
#include <vector>

#include "camera/view_selection.h"
#include "core/plan_types.h"
#include "core/pose.h"
#include "io/camera_profile.h"
#include "io/robot_profile.h"
#include "io/traj_opt_report.h"
#include "map/view_quality.h"

namespace ts {

struct TrajOptOptions {
  int samples = 10;           // S, path samples (>= 2)
  int candidates = 10;        // C, candidate positions per sample (§6: 10)
  double omega_v = 1.0;       // w_V of eq. 8
  double omega_l = 10.0;      // w_L, 1/m^2
  double omega_a = 1.0;       // w_A, 1/rad^2
  bool no_smoothing = false;  // w_L = w_A = 0 (the paper's Fig. 18 ablation)
  double max_speed = 0.5;     // v_m, m/s (§6)
  double max_angular_speed_deg = 40.0;  // a_m, degrees/s (§6)
  double rate = 10.0;                   // output poses per second
  // Viewing angles tried per candidate: the centres of equal bins of Psi's
  // yaw range (fetch: -72, -36, 0, 36, 72 deg) and pitch range (fetch:
  // -15, 15, 45 deg down).
  int yaw_samples = 5;
  int pitch_samples = 3;
  double look_radius = 2.0;        // m, look-first radius (§6)
  std::string tangents = "paper";  // "paper" | "central"
  bool fixed_camera = false;       // base pose composed with the mount

  // Throws ts::Error("--<option>", ...) for out-of-range values.
  void validate() const;
  // The selection parameters for sample spacing dt (no_smoothing applied).
  SelectionParams selection(double dt) const;
};

struct CameraTrajectory {
  std::vector<StampedPose> poses;  // camera-to-world, at the output rate
  TrajOptReport report;            // mode, energies, samples, measurements
};

// The camera trajectory along `robot_path` (base poses on the floor, TUM,
// times increasing, >= 2 poses). `events`: path-advect's events (only
// kEntersUnknown is used, whatever its time, even after the path's end;
// step 3). Throws ts::Error("robot path", ...) for an empty
// or one-pose path or a pose off the floor, and ts::Error("map", ...) when
// some path sample has no free candidate position in Psi.
CameraTrajectory optimise_camera_trajectory(
    const std::vector<StampedPose>& robot_path, const EntropyVolume& volume,
    const RobotProfile& robot, const CameraProfile& camera,
    const std::vector<PathEvent>& events, const TrajOptOptions& options);

// The fixed-camera trajectory: at every output time, the base pose
// (interpolated) composed with `mount`.
std::vector<StampedPose> fixed_camera_trajectory(
    const std::vector<StampedPose>& robot_path, const CameraMount& mount,
    double rate);

// The continuous stage alone (step 5-6 above): `knot_times` (increasing,
// one per selected view), the selected `views`, the output frames of the
// base (`base_frames`, times within the knots' span). `workspace` may be
// null (no projection). Fills the trajectory part of `report` (measured
// speeds, violations, reduced segments, projections) and returns the
// camera poses at the frames' times.
std::vector<StampedPose> interpolate_views(
    const std::vector<double>& knot_times,
    const std::vector<CandidateView>& views,
    const std::vector<StampedPose>& base_frames, const ArmWorkspace* workspace,
    double max_speed, double max_angular_speed, const std::string& tangents,
    TrajOptReport* report);

// The Hermite tangents (m/s) at the knots for rule "paper" or "central"
// (see above).
std::vector<Eigen::Vector3d> knot_tangents(
    const std::vector<double>& knot_times,
    const std::vector<CandidateView>& views, const std::string& tangents);

// Largest linear (m/s) and angular (rad/s) speed between consecutive poses.
void measure_speeds(const std::vector<StampedPose>& poses, double* max_speed,
                    double* max_angular_speed);

// The traj-opt tool: reads the robot path (TUM), the OctoMap, the robot and
// camera profiles (names or paths; an empty camera = the robot's), the
// events (optional), writes the camera trajectory (TUM, provenance comment)
// and the report (optional, JSON), and returns the JSON summary.
struct TrajOptFiles {
  std::string path;  // robot path, TUM
  std::string map;   // OctoMap .ot / .bt
  std::string robot = "fetch";
  std::string camera;  // empty: the robot profile's camera
  std::string events;  // events.json of path-advect, optional
  std::string report;  // report.json, optional
  std::string output;  // camera trajectory, TUM
};
std::string optimise_camera_trajectory_file(const TrajOptFiles& files,
                                            const TrajOptOptions& options,
                                            const ViewQualityOptions& quality,
                                            const std::string& provenance);

}  // namespace ts
