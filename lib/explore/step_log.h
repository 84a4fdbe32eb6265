#pragma once
// explore --log-steps DIR: the inputs and outputs of every stage of every
// time step, laid out for the replay Makefile (examples/replay/Makefile,
// docs/formats.md "explore step logs"):
//
//   DIR/steps.mk          the clock and parameters of the run (Make syntax)
//   DIR/scans/            every scan of the run (TUM RGB-D), for map-build
//   DIR/initial/          the initial turn: path.tum, camera.tum, scans.tum
//   DIR/step_NNN/         time step NNN (from 000):
//       map.ot            the OctoMap at the step's start (scans < tau_t)
//       floor.yaml/.pgm   its floor projection
//       key_raw.tfield    the key frame (field-build)
//       key.tfield        after topological control (topo-simplify)
//       seq.tfield        the sequence T^{t-1} -> T^t (field-interp)
//       topo_raw.json     the topology of its frame K (topo-extract)
//       topo.json         with the edges' gains (info-gain)
//       route_S.json      per sub-step S = m..K-1: the route plan at the
//                         robot's pose then (route-plan)
//       path_S.tum        the pathline advected from frame S (path-advect)
//       events_S.json     its events
//       path.tum          the path the robot ran: the parts of the
//                         pathlines up to frame S + 1, one after the other
//       events.json       the events of those parts
//       camera.tum        the camera trajectory along it (traj-opt)
//       scans.tum         the poses of the step's new scans (their images
//                         are DIR/scans/depth/<time>.png)
//
// The folder is written as a whole (RunFolder): it appears when the run
// ends, complete.

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/plan_types.h"
#include "core/pose.h"
#include "core/tensor_field.h"
#include "core/topology.h"
#include "explore/explore.h"
#include "explore/run_folder.h"
#include "io/floor_map.h"

namespace octomap {
class OcTree;
}

namespace ts {

// One sub-step s of a time step: the route planned at the robot's pose and
// the pathline advected from frame s (of which the robot ran the part up
// to end_time, the time of frame s + 1).
struct SubStepFiles {
  int sub_step = 0;
  Pose2D pose;  // at the sub-step's start (TUM-rounded)
  RoutePlan route;
  bool routed = false;    // the route was given to path-advect
  bool transit = false;   // a geodesic path (transit or frontier net;
                          // path-advect --transit), not an advected one
  bool skeleton = false;  // a skeleton-routing path (path-advect
                          // --skeleton --topology --route)
  Eigen::Vector2d transit_target = Eigen::Vector2d::Zero();  // their target
  // The field's reference direction given to path-advect (radians; NaN:
  // the pose's yaw, --reference-yaw not given).
  double reference_yaw = std::numeric_limits<double>::quiet_NaN();
  MotionMode mode = MotionMode::kField;  // how the sub-step was planned
  // route-plan --harvested: the travel targets the robot arrived at
  // (metres) the route was planned with.
  std::vector<Eigen::Vector2d> harvested;
  std::vector<StampedPose> path;
  PathEvents events;
  double end_time = 0.0;
};

struct StepFiles {
  int step = 0;
  double tau = 0.0;       // robot time at the step's start, s
  double tau_next = 0.0;  // ... at its end
  Pose2D pose;            // robot pose at the start (TUM-rounded)
  double key_time = 0.0;  // the key frame's time stamp, s
  // Step 0 only: the time the key frame is restamped to as T^{t-1}.
  double first_prev_time = 0.0;
  const FloorMap* floor = nullptr;
  const TensorField* key_raw = nullptr;
  const TensorField* key = nullptr;
  const TensorField* seq = nullptr;
  const TopologyGraph* graph_raw = nullptr;  // before info-gain
  const TopologyGraph* graph = nullptr;
  const std::vector<SubStepFiles>* subs = nullptr;
  bool terminated = false;  // the last sub-step's route said stop
  const std::vector<StampedPose>* path = nullptr;
  const PathEvents* events = nullptr;
  const std::vector<StampedPose>* camera = nullptr;
  const std::vector<StampedPose>* frames = nullptr;
};

// The run parameters steps.mk records (the replay's tool options).
struct StepLogParams {
  int sub_steps = 10;
  int start_frame = 5;
  double time_step = 4.0;
  int map_stride = 4;
  double advect_step = 0.04;  // path-advect --step
  std::string robot;          // profile name or path
  double robot_height = 1.5;
  double robot_speed = 0.3;
  std::string interp = "spacetime";
  bool topo_control = true;
  bool global_routing = true;
  bool fixed_camera = false;
  bool smoothing = true;
  double stop_gain = 0.01;        // route-plan --stop-gain
  double skeleton_weight = 10.0;  // path-advect --skeleton-weight
  double skeleton_band = 0.3;     // path-advect --skeleton-band
  double arrive_distance = 0.5;   // path-advect --arrive-distance
  bool unknown_blocks = true;     // false: path-advect --drive-into-unknown
  StartZone start_zone;           // path-advect --start-zone (radius 0: none)
  double harvested_radius = 0.5;  // route-plan --harvested-radius
  int traj_samples = 10;
  int traj_candidates = 10;
  // The run was stopped by a signal (stop_reason "interrupted"): steps.mk
  // says INTERRUPTED := 1 and the replay Makefile refuses the log.
  bool interrupted = false;
  // The stage flags given on explore's command line, per replay tool
  // (ExploreOptions::ReplayFlags), written as *_STAGE_FLAGS.
  ExploreOptions::ReplayFlags replay_flags;
};

class StepLog {
 public:
  // Throws ts::Error(folder, ...) as RunFolder does (marker steps.mk).
  StepLog(const std::string& folder, bool force, std::string provenance);

  const std::string& folder() const { return folder_.folder(); }
  std::string file(const std::string& name) const { return folder_.file(name); }
  void initial_scan(const std::vector<StampedPose>& base,
                    const std::vector<StampedPose>& camera,
                    const std::vector<StampedPose>& frames, double tau0);
  // The map at the start of step `step`.
  void write_map(int step, const octomap::OcTree& tree);
  void write_step(const StepFiles& files);
  // steps.mk, then the folder into place.
  void commit(const StepLogParams& params);

 private:
  std::string step_dir(int step);
  RunFolder folder_;
  std::string provenance_;
  double tau0_ = 0.0;
  struct SubClock {
    int sub_step;
    Pose2D pose;
    double end_time;
    bool routed;
    bool transit;
    bool skeleton;
    Eigen::Vector2d transit_target;
    double reference_yaw;
    MotionMode mode;
    std::vector<Eigen::Vector2d> harvested;
  };
  struct StepClock {
    double tau, tau_next, key_time, first_prev_time;
    Pose2D pose;
    bool terminated;
    std::vector<SubClock> subs;
  };
  std::vector<StepClock> clocks_;
};

// "step_007"
std::string step_name(int step);

}  // namespace ts
