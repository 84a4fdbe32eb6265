#pragma once
// The state the explore loop keeps for the planning, camera,
// reconstruction and evaluation modules between time steps (entropy
// volumes, candidate views, the TSDF volume, the ground-truth surface), and
// the calls into them. Internal to lib/explore. Split over three files by
// module: explore_gain.cpp (info gain, routing), explore_camera.cpp
// (traj-opt) and explore_stages.cpp (TSDF, coverage, outputs). Frames: floor
// frame (+z up, floor z = 0), metres, radians, seconds of simulated robot time.

#include <memory>
#include <string>
#include <vector>

#include "core/camera.h"
#include "core/mesh.h"
#include "core/plan_types.h"
#include "core/pose.h"
#include "core/topology.h"
#include "eval/coverage.h"
#include "explore/explore.h"
#include "io/camera_profile.h"
#include "io/depth_image.h"
#include "io/floor_map.h"
#include "io/robot_profile.h"
#include "io/timeline_csv.h"

namespace octomap {
class OcTree;
}

namespace ts {

class ContactTest;     // plan/route_plan.h
class EntropyVolume;   // map/view_quality.h
class ReachableSpace;  // plan/route_plan.h
struct GainState;      // explore_gain.cpp
struct CameraState;    // explore_camera.cpp
struct MeasureState;   // explore_stages.cpp

struct StageContext {
  RobotProfile robot;
  CameraProfile camera;
  CameraIntrinsics intrinsics;  // with the range (view quality, TSDF)
  double stop_gain = 0.01;
  bool fixed_camera = false;
  bool smoothing = true;
  std::shared_ptr<GainState> gain;
  std::shared_ptr<CameraState> cam;
  std::shared_ptr<MeasureState> measure;
};

// --- explore_gain.cpp ------------------------------------------------------
std::shared_ptr<GainState> make_gain_state(const RobotProfile& robot,
                                           double stop_gain);
// Rebuilds the entropy volume of info-gain from `tree`; returns its total
// entropy (bits below the robot height).
double refresh_gain_volume(GainState& state, const octomap::OcTree& tree);
// The volume of the last refresh_gain_volume.
const EntropyVolume& gain_volume(const GainState& state);
// info-gain on every edge of `graph` (in place).
void score_graph(GainState& state, const CameraIntrinsics& camera,
                 TopologyGraph& graph);
// route-plan at `pose` (the termination rule included). A graph without
// edges gives an empty plan (no branch, no termination).
// `harvested` / `harvested_radius`: RoutePlanOptions::harvested (explore's
// visited travel targets, metres). `contact`, `reach`: the step's contact
// test of `floor` and the reachable space from `pose` (plan_route's own).
RoutePlan route_at(GainState& state, const TopologyGraph& graph,
                   const FloorMap& floor, const Pose2D& pose,
                   const std::vector<Eigen::Vector2d>& harvested,
                   double harvested_radius, const ContactTest& contact,
                   const ReachableSpace& reach);
bool graph_has_gains(const TopologyGraph& graph);
// info-gain's point gain (the best view quality over the candidate views,
// in [0, 1]) of every floor point (metres, same order), on the volume of
// the last refresh_gain_volume.
std::vector<double> view_gains(GainState& state, const CameraIntrinsics& camera,
                               const std::vector<Eigen::Vector2d>& points);

// --- explore_camera.cpp ----------------------------------------------------
std::shared_ptr<CameraState> make_camera_state(const RobotProfile& robot,
                                               bool fixed_camera,
                                               bool smoothing,
                                               const TrajOptOptions& traj);
// Rebuilds traj-opt's entropy volume (not needed with a fixed camera);
// `same_map` (may be null): a volume of `tree` already built, copied when
// it differs in its ray grid only.
void refresh_camera_volume(CameraState& state, const octomap::OcTree& tree,
                           const EntropyVolume* same_map = nullptr);
// The camera-to-world trajectory under `base` (>= 2 poses): traj-opt, or
// the base composed with the mount (fixed camera). When the optimisation
// finds no feasible view, falls back to the fixed camera and says so in
// `note`.
std::vector<StampedPose> camera_trajectory(CameraState& state,
                                           const RobotProfile& robot,
                                           const CameraProfile& camera,
                                           const std::vector<StampedPose>& base,
                                           const PathEvents& events,
                                           std::string* note);
// Output rate of the camera trajectory (Hz).
double camera_rate(const CameraState& state);

// --- explore_stages.cpp ----------------------------------------------------
// The TSDF volume and the ground-truth surface voxels of `mesh` seen from
// `start` (coverage, lib/eval/coverage.h); band (epsilon, robot height].
std::shared_ptr<MeasureState> make_measure_state(
    const TriangleMesh& mesh, const Pose2D& start, double resolution,
    double epsilon, double robot_height, const TsdfOptions& tsdf);
void integrate_frame(MeasureState& state, const DepthImage& depth,
                     const CameraIntrinsics& intrinsics,
                     const Pose3D& camera_to_world);
// Coverage of the ground-truth surface by `tree`: the strict and the
// normal-tolerance counts (rates in [0, 1] by .rate(); lib/eval/coverage.h).
CoverageRates coverage(const MeasureState& state, const octomap::OcTree& tree);
// mesh.ply (marching cubes of the TSDF) into `path`.
void write_fused_mesh(const MeasureState& state, const std::string& path,
                      const std::string& provenance);

}  // namespace ts
