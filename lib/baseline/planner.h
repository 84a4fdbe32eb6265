#pragma once
// The planner interface of explore --planner (issue 16; design.md §7): the
// paper's tensor-field loop is one planner, the baselines of the
// comparison are the others. A baseline replaces only the choice of the
// robot's path: explore still runs the same robot, sensor, scans, OctoMap,
// floor projection, camera optimisation (traj-opt) and budgets, and calls
// the baseline once per sub-step where the tensor loop would route or
// advect. Each baseline has a header of its own stating its algorithm and
// source:
//   frontier  frontier_planner.h  (Yamauchi 1997; ROS explore_lite)
//   harmonic  harmonic_planner.h  (Shade & Newman 2011)
//   potential potential_planner.h (Khatib 1986, random-walk escapes)
//   nbv       nbv_planner.h       (Bircher et al. 2016; nbvplanner)
// Positions in metres, floor frame; times in seconds of the field clock.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/camera.h"
#include "core/plan_types.h"
#include "core/pose.h"
#include "io/floor_map.h"
#include "io/robot_profile.h"
#include "plan/frontier.h"
#include "plan/path_advect.h"
#include "plan/route_plan.h"
#include "plan/transit.h"

namespace octomap {
class OcTree;
}

namespace ts {

enum class PlannerKind {
  kTensor,     // the paper's loop (explore's own code, no baseline object)
  kFrontier,   // frontier_planner.h
  kHarmonic,   // harmonic_planner.h
  kPotential,  // potential_planner.h
  kNbv,        // nbv_planner.h
};
const char* to_string(PlannerKind kind);
// "tensor", "frontier", "harmonic", "potential", "nbv"; false for any
// other name.
bool parse_planner(const std::string& name, PlannerKind* kind);
// Every planner name, in the order above (help texts, the workflow).
std::vector<std::string> planner_names();

// What a baseline sees at the start of one sub-step. The references are
// valid for the call only.
struct PlannerInput {
  const FloorMap* map = nullptr;          // the step's floor projection
  const ReachableSpace* reach = nullptr;  // the robot disc's floor, from
                                          // the robot (route_plan.h)
  const octomap::OcTree* tree = nullptr;  // the loop's OctoMap (floor frame)
  // The floor band of the projection (metres): floor_z, epsilon and the
  // robot's height, as the loop projected `map`.
  double floor_z = 0.0, epsilon = 0.05, robot_height = 1.5;
  Pose2D pose;  // the robot now
  // The scene's extent (frontier.h rule 2): false outside the building.
  std::function<bool(const Eigen::Vector2d&)> inside_scene;
  int step = 0;                 // planning time step t
  int sub_step = 0;             // s, in [m, K)
  bool first_sub_step = false;  // s == m: the map is new
  double start_time = 0.0;      // s, the sub-step's start on the field clock
  double sub_step_length = 0;   // s, dt = time_step / K
  // Speed, radius, turn-rate limit, arrive distance and pose spacing of
  // the robot, and whether unknown space blocks it (the loop's own).
  TransitOptions transit;
};

// A baseline's decision for one sub-step: the path (its part up to the
// sub-step's end is executed, as for the tensor loop), or the end of the
// exploration.
struct PlannerStep {
  // Nothing left to explore: the run stops here. `given_up_left`: only
  // targets the planner gave up on are left (they could not be observed).
  bool done = false;
  bool given_up_left = false;
  AdvectedPath path;  // no poses: the robot stands for the sub-step
  MotionMode mode = MotionMode::kFrontier;  // how the motion is counted
  std::string note;  // one line for the debug log ("" : nothing)
};

class BaselinePlanner {
 public:
  virtual ~BaselinePlanner() = default;
  virtual PlannerKind kind() const = 0;
  virtual PlannerStep plan(const PlannerInput& in) = 0;
  // Named counters of the run so far, for the summary ("given_up", ...),
  // in a fixed order.
  virtual std::vector<std::pair<std::string, int>> counters() const = 0;
};

// Settings every baseline may use (each planner's own parameters are its
// header's defaults).
struct PlannerSettings {
  std::uint64_t seed = 0;  // random choices (deterministic per seed)
  // The robot's depth camera with its valid range (metres; view gains of
  // nbv) and its mount (ready) pose on the base. Defaults: fetch's Kinect
  // v1 (data/robots/fetch.json, data/cameras/kinect-v1.json); explore
  // passes the run's own.
  CameraIntrinsics camera{640,   480,    525.0, 525.0, 319.5,
                          239.5, 5000.0, 0.5,   4.0};
  CameraMount mount{Eigen::Vector3d(0.5, 0.0, 1.1), 0.0,
                    15.0 * 3.14159265358979323846 / 180.0};
};

// The floor map with the robot's own floor: a copy of `map` in which the
// unknown cells whose square the disc of `radius` at `robot` overlaps are
// free. The robot stands there, and its camera (depth from 0.5 m on) never
// sees the floor under and right around the base: pass the base radius
// plus that blind margin. Without it the robot's start would be an island
// in unknown space (no reachable floor, no drivable path).
FloorMap with_robot_floor(const FloorMap& map, const Eigen::Vector2d& robot,
                          double radius);

// The floor map as far as the robot has seen its whole height: a copy of
// `map` in which a free cell becomes unknown when a voxel of its column in
// the band (floor_z + epsilon, floor_z + robot_height] (voxel centres at
// the tree's resolution) is unknown to `tree` (the 3D frontier of the
// robot's band, seen from above).
FloorMap column_known_floor(const FloorMap& map, const octomap::OcTree& tree,
                            double floor_z, double epsilon,
                            double robot_height);

// The maps a baseline plans on, rebuilt at every new time step (update):
//  - `view`: the loop's floor map with the robot's own floor (with_robot_
//    floor, radius base + blind_margin): paths are planned on it;
//  - `column`: the column-known map (column_known_floor, or `view` without
//    a tree) with the robot's floor of radius base + column_blind_margin:
//    its frontier is what is left to see (frontier_planner.h rule 1 says
//    why), with its contact test.
// clusters() gives its frontier clusters (plan/frontier.h
// frontier_clusters) from the robot, without the unknown cells within
// give_up_radius of a given-up point and outside the scene.
class ExplorationMaps {
 public:
  // `remember`: a cell that was once inside the robot's column floor disc
  // stays free in `column` at later steps (the robot stood next to it: a
  // planner that heads for the nearest unseen column would otherwise
  // chase the unseen ring around itself, which moves with it).
  ExplorationMaps(double blind_margin, double column_blind_margin,
                  bool remember = false)
      : blind_margin_(blind_margin),
        column_blind_margin_(column_blind_margin),
        remember_(remember) {}
  // True when the maps were rebuilt (a new time step).
  bool update(const PlannerInput& in);
  const FloorMap& view() const { return view_; }
  const FloorMap& column() const { return column_; }
  std::vector<FrontierCluster> clusters(
      const PlannerInput& in, const std::vector<Eigen::Vector2d>& given_up,
      double give_up_radius, int min_cells) const;

 private:
  double blind_margin_, column_blind_margin_;
  bool remember_ = false;
  std::set<std::pair<long, long>> visited_;  // lattice cells (remember)
  int step_ = -1;
  FloorMap view_, column_;
  std::unique_ptr<ContactTest> column_contact_;
};

// A base path through `points` (metres; points[0] the robot's position,
// spaced at most a few centimetres) as explore executes it, the way
// plan_transit (plan/transit.h rule 6) times its paths: one pose per point,
// yaw the direction of the segment leaving it (the last: the one reaching
// it; a single point keeps start.yaw), time start_time + arc / speed, plus
// a pose exactly at start_time + sub_step_length (sub_step_end) when the
// path is that long; then re-timed by limit_turn_rate (plan/turn_rate.h)
// from start.yaw at transit.angular_speed.
AdvectedPath timed_path(const std::vector<Eigen::Vector2d>& points,
                        const Pose2D& start, double start_time,
                        double sub_step_length, int start_frame,
                        const TransitOptions& transit);

// A new planner of `kind` (not kTensor: explore runs that itself; throws
// ts::Error("--planner", ...)).
std::unique_ptr<BaselinePlanner> make_planner(PlannerKind kind,
                                              const PlannerSettings& settings);

}  // namespace ts
