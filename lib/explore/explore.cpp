#include "explore/explore.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "baseline/planner.h"
#include "camera/blind_zone.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "core/parse.h"
#include "eval/metrics.h"
#include "explore/explore_pictures.h"
#include "explore/explore_stages.h"
#include "explore/run_folder.h"
#include "explore/step_log.h"
#include "io/camera_intrinsics.h"
#include "io/camera_profile.h"
#include "io/mesh.h"
#include "io/octomap_io.h"
#include "io/robot_profile.h"
#include "io/scan_log.h"
#include "io/scan_log_write.h"
#include "io/scene_info.h"
#include "io/tfield.h"
#include "io/timeline_csv.h"
#include "io/topology_json.h"
#include "io/tum_trajectory.h"
#include "plan/frontier.h"
#include "plan/path_advect.h"
#include "plan/route_plan.h"
#include "plan/transit.h"
#include "plan/turn_rate.h"
#include "sim/depth_sim.h"
#include "sim/mesh_floor.h"
#include "sim/scan_sim.h"
#include "sim/scene_gen.h"

namespace ts {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start)
      .count();
}

// Charges the wall clock to one part of a step's compute time at a time
// (TimelineRow::parts, io/timeline_csv.h): a Part scope switches the clock
// to its part and back to the part it interrupted when it ends, so nested
// scopes charge disjoint time (a reachable space built inside the frontier
// search counts as contact_ms, not also as frontier_ms).
class PartClock {
 public:
  class Part {
   public:
    Part(PartClock& clock, double StepParts::*part)
        : clock_(clock), outer_(clock.enter(part)) {}
    ~Part() { clock_.enter(outer_); }
    Part(const Part&) = delete;
    Part& operator=(const Part&) = delete;

   private:
    PartClock& clock_;
    double StepParts::*outer_;
  };
  // The parts the clock charges to (a step's row); null: none.
  void charge(StepParts* parts) {
    enter(nullptr);
    parts_ = parts;
  }

 private:
  // Charges the time since the last switch to the running part; returns it.
  double StepParts::*enter(double StepParts::*part) {
    const Clock::time_point now = Clock::now();
    if (parts_ && running_)
      parts_->*running_ +=
          std::chrono::duration<double, std::milli>(now - since_).count();
    since_ = now;
    double StepParts::*outer = running_;
    running_ = part;
    return outer;
  }
  StepParts* parts_ = nullptr;
  double StepParts::*running_ = nullptr;
  Clock::time_point since_ = Clock::now();
};
using Part = PartClock::Part;

void require(bool ok, const std::string& option, const std::string& what) {
  if (!ok) throw Error(option, what);
}

constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------------------
// The scene.

struct SceneData {
  std::string description;  // for the summary
  std::string source;       // the file errors about the scene name
  TriangleMesh mesh;
  std::optional<FloorMap> ground_truth;  // floor map (scene folders)
  std::optional<Scene> generated;        // the built-in scene, to be saved
  bool has_folder = false;               // a scene folder with scene.json
  Pose2D start;
};

bool is_folder(const std::string& path) {
  std::error_code ec;
  return fs::is_directory(path, ec);
}

// A bare mesh without --start (sim/mesh_floor.h): the floor plane, the
// ground-truth map by ray casting and the start in its largest free area.
// A floor away from z = 0 is moved there (the floor frame of every tool
// has the floor at z = 0).
void find_floor_and_start(SceneData* s, double robot_height,
                          double base_radius) {
  MeshFloorOptions mo;
  mo.robot_height = robot_height;
  mo.robot_radius = base_radius;
  const MeshFloor f = mesh_floor(s->mesh, mo, s->source);
  if (f.floor_z != 0.0) {
    const float dz = static_cast<float>(f.floor_z);
    for (Eigen::Vector3f& v : s->mesh.vertices) v.z() -= dz;
  }
  s->ground_truth = f.map;
  s->start = f.start;
  s->description += " (floor found at z = " + format_double(f.floor_z) +
                    " m, tilt " + format_double(f.tilt_deg) +
                    " deg; start from the mesh: " + format_double(f.start.x) +
                    ", " + format_double(f.start.y) + ", " +
                    format_double(f.start.yaw) + ", clearance " +
                    format_double(f.start_clearance) + " m)";
}

SceneData load_scene(const ExploreOptions& o, double robot_height,
                     double base_radius) {
  SceneData s;
  if (o.scene.empty()) {
    SceneOptions so;
    so.seed = o.scene_seed;
    so.robot_height = robot_height;
    Scene scene = generate_scene(parse_preset(o.preset), so);
    s.description =
        "built-in " + o.preset + " seed " + std::to_string(o.scene_seed);
    s.source = "--preset";
    s.mesh = scene.mesh;
    s.ground_truth = scene.floor_map;
    s.start = scene.info.start;
    s.generated = std::move(scene);
  } else if (!fs::exists(o.scene)) {
    throw Error(o.scene, "no such scene folder or mesh file");
  } else if (is_folder(o.scene)) {
    const std::string info_path = o.scene + "/scene.json";
    s.description = o.scene;
    if (fs::exists(info_path)) {
      const SceneInfo info = read_scene_info(info_path);
      s.source = info_path;
      s.mesh = read_mesh(o.scene + "/" + info.mesh_file);
      s.ground_truth = read_floor_map(o.scene + "/" + info.floor_map_file);
      s.start = info.start;
      s.has_folder = true;
    } else {
      s.source = o.scene;
      s.mesh = read_mesh(scene_mesh_path(o.scene));
      if (!o.has_start) find_floor_and_start(&s, robot_height, base_radius);
    }
  } else {
    s.source = o.scene;
    s.description = o.scene;
    s.mesh = read_mesh(o.scene);
    if (!o.has_start) find_floor_and_start(&s, robot_height, base_radius);
  }
  if (o.has_start) {
    s.start = o.start;
    s.source = "--start";
  }
  return s;
}

// The start must be a free cell of the ground truth with the base disc
// clear of every occupied cell centre.
void check_start(const SceneData& s, double base_radius) {
  if (!s.ground_truth) return;
  const Grid2D<std::int8_t>& cells = s.ground_truth->cells;
  const Eigen::Vector2d p = s.start.position();
  const Eigen::Vector2i c = cells.world_to_cell(p);
  std::ostringstream where;
  where << "the start pose (" << format_double(s.start.x) << ", "
        << format_double(s.start.y) << ")";
  if (!cells.inside(c.x(), c.y()) || cells.at(c.x(), c.y()) == kCellUnknown)
    throw Error(s.source, where.str() + " lies outside the scene's floor");
  const int r = static_cast<int>(std::ceil(base_radius / cells.resolution()));
  for (int j = c.y() - r; j <= c.y() + r; ++j)
    for (int i = c.x() - r; i <= c.x() + r; ++i) {
      if (!cells.inside(i, j) || cells.at(i, j) != kCellOccupied) continue;
      if ((cells.cell_center(i, j) - p).norm() < base_radius)
        throw Error(
            s.source,
            where.str() + " lies in an obstacle: the robot base (radius " +
                format_double(base_radius) + " m) overlaps an occupied cell");
    }
}

// A pose as it reads back from a TUM file (9 decimals, normalised
// quaternion): what map-build and the other tools see of it.
StampedPose tum_round_trip(const StampedPose& pose) {
  std::stringstream s;
  write_tum(s, {pose});
  return read_tum(s, "pose").front();
}
Pose3D tum_round_trip(const Pose3D& pose) {
  return tum_round_trip(StampedPose{0.0, pose}).pose;
}

// The graph as topo.json holds it (polylines and samples rounded to
// 1e-6 m): what info-gain, route-plan and topo-simplify read of it.
TopologyGraph json_round_trip(const TopologyGraph& graph) {
  std::stringstream s;
  write_topology_json(s, graph);
  return read_topology_json(s, "topology");
}

CameraIntrinsics intrinsics_round_trip(const CameraIntrinsics& cam) {
  std::stringstream s;
  write_intrinsics(s, cam);
  return read_intrinsics(s, "intrinsics");
}

// path-advect's RK4 step: the largest length <= 0.05 m that divides the
// robot's run of one sub-step, so that a pathline pose falls on every
// sub-step's end (the robot runs whole sub-steps, Algorithm 1).
double advect_step_length(const ExploreOptions& o) {
  const double run = o.robot_speed * o.time_step / o.sub_steps;  // metres
  return run / std::ceil(run / 0.05 - 1e-9);
}

// Appends the poses of `more` later than the last of `to` (a segment starts
// where the one before ended).
void append_after(std::vector<StampedPose>& to,
                  const std::vector<StampedPose>& more) {
  for (const StampedPose& p : more)
    if (to.empty() || p.time >= to.back().time + 1e-6) to.push_back(p);
}

double path_length(const std::vector<StampedPose>& path) {
  double l = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k)
    l += (path[k].pose.translation - path[k - 1].pose.translation).norm();
  return l;
}

// ---------------------------------------------------------------------------
// The loop.

class Explorer {
 public:
  Explorer(const ExploreOptions& o, const std::string& provenance)
      : o_(o), provenance_(provenance) {}

  ExploreSummary run(const std::atomic<bool>* stop);

 private:
  void prepare();
  void scan_segment(const std::vector<StampedPose>& camera, double t0,
                    double t1, std::vector<StampedPose>* frames);
  double frame_time(std::uint64_t k) const {
    return std::round(static_cast<double>(k) * (1e6 / o_.scan_rate)) / 1e6;
  }
  void initial_turn();
  bool time_step(int t);  // false: stop (reason set)
  // time_step's stages (see each definition).
  struct StepFields {
    KeyFrame key_frame;   // the raw key frame (the step log's key_raw)
    TensorField key;      // after topological control
    TensorField seq;      // frames 0..K, T^{t-1} -> T^t
    TopologyGraph graph;  // of frame K, without gains
  };
  StepFields build_fields(int t, double tau_next, StepFiles* files);
  bool aim_safety_net(int t, int s);
  void start_routing(int t, int s, const TopologyGraph& graph,
                     const RoutePlan& route, bool too_near);
  bool stop_checks(bool terminate);
  void refresh_measures();
  void write_outputs();

  const ExploreOptions& o_;
  std::string provenance_;
  Clock::time_point wall_start_ = Clock::now();

  RobotProfile robot_;
  CameraProfile camera_;
  CameraIntrinsics intrinsics_;  // as the scan folder's intrinsics.json
  bool fixed_camera_ = false;
  StartZone start_zone_;  // radius 0: none
  SceneData scene_;
  std::unique_ptr<DepthSimulator> sim_;
  std::unique_ptr<octomap::OcTree> tree_;
  double max_range_ = -1.0;
  Eigen::Isometry3d world_to_floor_ = Eigen::Isometry3d::Identity();

  std::unique_ptr<RunFolder> run_;
  std::unique_ptr<StepLog> log_;
  std::unique_ptr<TumRgbdWriter> scans_;  // run's scans/ or the log's

  // State.
  Pose2D pose_;
  double tau_ = 0.0;  // robot time at the start of the current step
  std::uint64_t next_frame_ = 0;
  std::vector<StampedPose> path_, camera_path_;
  std::vector<MotionMode> path_modes_;  // per pose of path_ (summary.png)
  TensorField prev_key_;
  bool has_prev_key_ = false;
  TopologyGraph gains_;  // the last step's graph with gains (rule (b))
  bool has_gains_ = false;
  FloorMap floor_;
  TensorField last_key_;
  TopologyGraph last_graph_;
  std::vector<TimelineRow> rows_;
  std::vector<Eigen::Vector2d> step_positions_;  // at the end of every step
  StageContext stages_;
  // Stage options with the robot profile's height and radius.
  ProjectionOptions projection_;
  SimplifyOptions simplify_;
  InterpOptions interp_;
  PathAdvectOptions advect_;
  TransitOptions transit_;
  // Coverage of the map as it is now: strict and with the normal tolerance
  // (-1: not measured).
  double coverage_ = 0.0, coverage_normal_ = -1.0;
  double entropy_ = 0.0;
  // How the last sub-step ended (the routing rule of time_step).
  bool moved_ = true;
  bool last_routed_ = false;
  PathEventType last_end_ = PathEventType::kEnd;
  // An in-place turn the last sub-step began but did not finish (its
  // executed part ended before the robot faced its path): the next sub-step
  // keeps the same reference direction and routing, so that the turn goes
  // on instead of swinging back (explore.h, 2., motion a base can execute).
  bool turning_ = false;
  bool turning_routed_ = false;
  // The direction of travel (radians): the direction of the last path's
  // first moving segment at or after its executed end (its last moving
  // segment when it moves no further); NaN before the first path.
  double heading_ = std::numeric_limits<double>::quiet_NaN();
  // Travel (explore.h, 2.): skeleton routing, geodesic transit or the
  // frontier net, with its target and the step it began; the last step
  // that ended one.
  bool travelling_ = false;
  MotionMode travel_mode_ = MotionMode::kSkeleton;
  Eigen::Vector2d travel_target_ = Eigen::Vector2d::Zero();
  int travel_started_step_ = 0;
  int travel_ended_step_ = -1000000;
  std::vector<Eigen::Vector2d> visited_;  // targets of ended travels
  // Targets a travel arrived at (within arrive_distance): their remaining
  // gain is harvested (route-plan --harvested, radius arrive_distance).
  std::vector<Eigen::Vector2d> harvested_;
  bool frontier_left_ = false;  // the stop rule fired with frontier
  // Frontier targets given up: the robot stood within arrive_distance of
  // one for kFrontierPatience sub-steps and it still bordered unknown space
  // (floor its camera cannot see from there). Unknown cells within
  // kFrontierGiveUpRadius of one no longer count as frontier; a run that
  // ends with only those left is not `terminated`.
  std::vector<Eigen::Vector2d> frontier_given_up_;
  std::vector<std::pair<Eigen::Vector2d, int>> frontier_waits_;
  bool frontier_unobservable_ = false;
  // The view net (explore.h, 2.): the candidate points and their gains of
  // time step view_step_ (computed on the step's entropy volume at the
  // first call of the step), the targets given up, and the target being
  // driven to with the step the robot first stood within arrive_distance of
  // it (-1: not yet).
  int view_step_ = -1;
  std::vector<Eigen::Vector2d> view_points_;
  std::vector<double> view_gains_;
  std::vector<Eigen::Vector2d> view_given_up_;
  bool view_travel_ = false;  // the frontier-mode travel aims at a view
  bool has_view_target_ = false;
  Eigen::Vector2d view_target_ = Eigen::Vector2d::Zero();
  int view_arrived_step_ = -1;
  bool view_target(int t, Eigen::Vector2d* target);
  // One contact test per step (the floor map of the step) and the robot's
  // reachable space, rebuilt only when the robot stands in a cell outside
  // the cached one (from a cell inside it, the flood fill gives the same
  // component: the cache is exact).
  std::unique_ptr<ContactTest> contact_;
  // The baseline that chooses the path instead of the field (--planner;
  // null: the tensor loop).
  std::unique_ptr<BaselinePlanner> baseline_;
  mutable std::unique_ptr<ReachableSpace> reach_;
  mutable bool reach_whole_ = false;
  const ReachableSpace& reachable() const;
  bool locally_exhausted(const TopologyGraph& graph) const;
  bool entropy_stalled(int t) const;
  bool no_progress_at(int t) const;
  bool transit_goal(const TopologyGraph& graph, int* edge,
                    Eigen::Vector2d* target) const;
  bool inside_scene(const Eigen::Vector2d& p) const;
  FrontierReport frontier(bool skip_given_up) const;
  bool give_up_frontier(const Eigen::Vector2d& target);
  void end_travel(int t, bool nearest = false);
  // One sub-step's plan, executed by execute().
  struct SubPlan {
    MotionMode mode = MotionMode::kField;
    AdvectedPath path;  // no poses: the robot waits
  };
  bool plan_baseline(int t, int s, const TensorField& seq, double dt,
                     SubStepFiles* sub, SubPlan* plan);
  bool plan_travel(int t, int s, const TopologyGraph& graph,
                   const TensorField& seq, double dt, SubStepFiles* sub,
                   SubPlan* plan);
  void plan_field(int t, int s, const PathAdvector& advector,
                  const TensorField& seq, bool too_near, SubStepFiles* sub,
                  SubPlan* plan);
  // `base` receives the executed poses as TUM readers see them (for the
  // camera stage), `written` the same poses as planned, whose TUM lines
  // they are (path.tum: the replay copies those lines).
  void execute(const SubPlan& plan, double t_end, SubStepFiles* sub,
               std::vector<StampedPose>* base,
               std::vector<StampedPose>* written,
               std::vector<MotionMode>* modes, PathEvents* events,
               MotionTally* tally);
  // The parts of the current step's compute time (null between steps).
  mutable PartClock parts_;
  // Wall-clock totals of the parts of "other" (logged with -v).
  double render_ms_ = 0, insert_ms_ = 0, tsdf_ms_ = 0, write_ms_ = 0,
         volume_ms_ = 0, coverage_ms_ = 0;
  ExploreSummary summary_;
  // Mesh extent in the floor plane (the scene without a floor map).
  Eigen::Vector2d mesh_min_ = Eigen::Vector2d::Zero(),
                  mesh_max_ = Eigen::Vector2d::Zero();
};

const ReachableSpace& Explorer::reachable() const {
  // Reused only when it was built from a cell of its own (a clear start:
  // the set is that cell's component, the same from any of its cells).
  if (!reach_ || !reach_whole_ || !reach_->reachable(pose_.position())) {
    Part part(parts_, &StepParts::contact_ms);
    reach_ =
        std::make_unique<ReachableSpace>(floor_, *contact_, pose_.position());
    reach_whole_ = reach_->reachable(pose_.position());
  }
  return *reach_;
}

// Local exhaustion (explore.h, 2.): no accessible edge with mean gain >=
// stop_gain has a sample within transit_radius of the robot.
bool Explorer::locally_exhausted(const TopologyGraph& graph) const {
  Part part(parts_, &StepParts::frontier_ms);
  const ReachableSpace& reach = reachable();
  const Eigen::Vector2d p = pose_.position();
  for (const TopoEdge& e : graph.edges) {
    if (e.mean_gain < stages_.stop_gain) continue;
    const std::vector<Eigen::Vector2d>& pts =
        e.samples.empty() ? e.polyline : e.samples;
    bool near = false;
    for (const Eigen::Vector2d& q : pts)
      if ((q - p).norm() <= o_.transit_radius) {
        near = true;
        break;
      }
    if (near && reach.accessible(e)) return false;
  }
  return true;
}

// The map's entropy fell by less than transit_stall_fraction of its value
// over the last transit_stall_steps time steps (or grew: new space only
// lowers it, noise on known surfaces raises it), counted after the last
// travel ended.
bool Explorer::entropy_stalled(int t) const {
  const int n = o_.transit_stall_steps;
  if (n <= 0 || static_cast<int>(rows_.size()) < n ||
      t - n <= travel_ended_step_)
    return false;
  const double before =
      rows_[rows_.size() - static_cast<std::size_t>(n)].entropy_bits;
  const double now = rows_.back().entropy_bits;
  return before - now < o_.transit_stall_fraction * before;
}

// No progress (trigger (e)): over the last kProgressSteps time steps, all
// after the last travel ended, the robot stayed within stuck_distance of
// where it is (it turns back and forth between stops: every turn round
// costs an in-place turn, so the field alone does not get it out).
constexpr int kProgressSteps = 3;
bool Explorer::no_progress_at(int t) const {
  if (static_cast<int>(step_positions_.size()) < kProgressSteps ||
      t - kProgressSteps <= travel_ended_step_)
    return false;
  for (std::size_t k = step_positions_.size() - kProgressSteps;
       k < step_positions_.size(); ++k)
    if ((step_positions_[k] - pose_.position()).norm() >= o_.stuck_distance)
      return false;
  return true;
}

// The geodesic transit target: the target point (sample of largest gain,
// ties the lower index; the middle polyline point without samples) of the
// accessible edge of largest mean gain >= stop_gain (ties: lower id) whose
// target point is farther than transit_visited_radius from every place a
// transit ended before. False when there is none.
bool Explorer::transit_goal(const TopologyGraph& graph, int* edge,
                            Eigen::Vector2d* target) const {
  Part part(parts_, &StepParts::frontier_ms);
  const ReachableSpace& reach = reachable();
  double best = -1.0;
  for (const TopoEdge& e : graph.edges) {
    if (e.mean_gain < stages_.stop_gain || !(e.mean_gain > best)) continue;
    Eigen::Vector2d q;
    if (!e.samples.empty()) {
      std::size_t k = 0;
      for (std::size_t i = 1; i < e.samples.size(); ++i)
        if (e.sample_gain[i] > e.sample_gain[k]) k = i;
      q = e.samples[k];
    } else if (!e.polyline.empty()) {
      q = e.polyline[e.polyline.size() / 2];
    } else {
      continue;
    }
    bool seen = false;
    for (const Eigen::Vector2d& v : visited_)
      if ((v - q).norm() <= o_.transit_visited_radius) seen = true;
    if (seen || (q - pose_.position()).norm() <= o_.arrive_distance ||
        !reach.accessible(e))
      continue;
    best = e.mean_gain;
    *edge = e.id;
    *target = q;
  }
  return best >= 0.0;
}

// The scene's extent (frontier.h rule 2): a cell of the ground-truth floor
// map that is not unknown; without one, the mesh's bounding box in the
// floor plane.
bool Explorer::inside_scene(const Eigen::Vector2d& p) const {
  if (scene_.ground_truth) {
    const Grid2D<std::int8_t>& cells = scene_.ground_truth->cells;
    const Eigen::Vector2i c = cells.world_to_cell(p);
    return cells.inside(c.x(), c.y()) && cells.at(c.x(), c.y()) != kCellUnknown;
  }
  return p.x() >= mesh_min_.x() && p.y() >= mesh_min_.y() &&
         p.x() <= mesh_max_.x() && p.y() <= mesh_max_.y();
}

constexpr int kFrontierPatience = 5;           // sub-steps
constexpr double kFrontierGiveUpRadius = 0.5;  // m

FrontierReport Explorer::frontier(bool skip_given_up) const {
  Part part(parts_, &StepParts::frontier_ms);
  const ReachableSpace& reach = reachable();
  return find_frontier(
      floor_, reach, pose_.position(),
      [&](const Eigen::Vector2d& p) {
        if (!inside_scene(p)) return false;
        if (skip_given_up)
          for (const Eigen::Vector2d& q : frontier_given_up_)
            if ((p - q).norm() <= kFrontierGiveUpRadius) return false;
        return true;
      },
      o_.frontier_min_cells);
}

// Counts a sub-step the robot starts within arrive_distance of the frontier
// `target`; true (and the target given up) after kFrontierPatience.
bool Explorer::give_up_frontier(const Eigen::Vector2d& target) {
  if ((pose_.position() - target).norm() > o_.arrive_distance) return false;
  for (auto& [q, n] : frontier_waits_)
    if ((q - target).norm() < 1e-9) {
      if (++n < kFrontierPatience) return false;
      frontier_given_up_.push_back(target);
      ++summary_.frontier_given_up;
      return true;
    }
  frontier_waits_.push_back({target, 1});
  return false;
}

constexpr double kViewGiveUpRadius = 0.5;  // m

// The view net's target at step t (explore.h, 2.): false when no point of
// the lattice has gain >= view_gain.
bool Explorer::view_target(int t, Eigen::Vector2d* target) {
  Part part(parts_, &StepParts::views_ms);
  // Give up the current target when the robot has stood at it since an
  // earlier step (its scans of a whole step were taken there) and the
  // gain stayed: what is left cannot be seen from there.
  if (has_view_target_ && view_arrived_step_ < 0 &&
      (pose_.position() - view_target_).norm() <= o_.arrive_distance)
    view_arrived_step_ = t;
  if (view_step_ != t) {
    view_step_ = t;
    view_points_.clear();
    // The world lattice (not the map's grid, whose origin moves as the
    // map grows), so that the candidates stay put.
    for (const Eigen::Vector2d& p : reachable().lattice_points(o_.view_spacing))
      if (inside_scene(p)) view_points_.push_back(p);
    view_gains_ = view_gains(*stages_.gain, intrinsics_, view_points_);
  }
  if (has_view_target_ && view_arrived_step_ >= 0 && t > view_arrived_step_) {
    double left = 0.0;
    for (std::size_t q = 0; q < view_points_.size(); ++q)
      if ((view_points_[q] - view_target_).norm() <= kViewGiveUpRadius)
        left = std::max(left, view_gains_[q]);
    if (left >= o_.view_gain) {
      view_given_up_.push_back(view_target_);
      ++summary_.view_given_up;
    }
    has_view_target_ = false;
    view_arrived_step_ = -1;
  }
  double best = -1.0, best_gain = 0.0;
  Eigen::Vector2d best_p = Eigen::Vector2d::Zero();
  for (std::size_t q = 0; q < view_points_.size(); ++q) {
    if (view_gains_[q] < o_.view_gain) continue;
    bool given_up = false;
    for (const Eigen::Vector2d& g : view_given_up_)
      if ((view_points_[q] - g).norm() <= kViewGiveUpRadius) given_up = true;
    if (given_up) continue;
    const double score =
        view_gains_[q] / (1.0 + (view_points_[q] - pose_.position()).norm());
    if (score > best) {  // ties: the first in lattice order
      best = score;
      best_gain = view_gains_[q];
      best_p = view_points_[q];
    }
  }
  if (best < 0.0) {
    has_view_target_ = false;
    return false;
  }
  if (!has_view_target_ || (best_p - view_target_).norm() > 1e-9) {
    has_view_target_ = true;
    view_target_ = best_p;
    view_arrived_step_ = -1;
    ++summary_.view_targets;
    log_debug("step " + std::to_string(t) + ": view target (" +
              format_double(best_p.x()) + ", " + format_double(best_p.y()) +
              "), point gain " + format_double(best_gain) + " of " +
              std::to_string(view_points_.size()) + " candidates");
  }
  *target = view_target_;
  return true;
}

// A travel's target counts as visited (transit_goal, the skeleton target
// rule) when the robot ended within transit_visited_radius of it, or
// `nearest`: it got as near as it can (no path, or a path of no length).
// A travel cut off by transit_max_steps farther away may be tried again.
void Explorer::end_travel(int t, bool nearest) {
  if (!travelling_) return;
  travelling_ = false;
  travel_ended_step_ = t;
  if (travel_mode_ == MotionMode::kFrontier) return;
  const double d = (pose_.position() - travel_target_).norm();
  if (nearest || d <= o_.transit_visited_radius)
    visited_.push_back(travel_target_);
  if (d <= o_.arrive_distance + 1e-9) harvested_.push_back(travel_target_);
}

// The baseline's path of sub-step s (--planner other than tensor): the one
// point where a baseline replaces the field's choice. False: the baseline
// has nothing left to explore (the run terminates).
bool Explorer::plan_baseline(int t, int s, const TensorField& seq, double dt,
                             SubStepFiles* sub, SubPlan* plan) {
  Part part(parts_, &StepParts::motion_ms);
  PlannerInput in;
  in.map = &floor_;
  in.reach = &reachable();
  in.tree = tree_.get();
  in.floor_z = projection_.floor_z;
  in.epsilon = projection_.epsilon;
  in.robot_height = projection_.robot_height;
  in.pose = pose_;
  in.inside_scene = [this](const Eigen::Vector2d& p) {
    return inside_scene(p);
  };
  in.step = t;
  in.sub_step = s;
  in.first_sub_step = s == o_.effective_start_frame();
  in.start_time = seq.times[static_cast<std::size_t>(s)];
  in.sub_step_length = dt;
  in.transit = transit_;
  PlannerStep step = baseline_->plan(in);
  if (!step.note.empty())
    log_debug("step " + std::to_string(t) + " sub-step " + std::to_string(s) +
              ": " + to_string(baseline_->kind()) + ": " + step.note);
  if (step.done) {
    frontier_unobservable_ = step.given_up_left;
    return false;
  }
  plan->mode = step.mode;
  plan->path = std::move(step.path);
  if (plan->path.poses.empty()) {
    plan->path.poses = {{in.start_time, Pose3D::from_2d(pose_)}};
    plan->mode = MotionMode::kWait;
  }
  sub->mode = plan->mode;
  sub->routed = false;
  turning_ = false;
  last_routed_ = false;
  return true;
}

// The travel path of sub-step s from the robot's pose: skeleton routing
// along the current route's tree to the fixed target, or the geodesic
// (transit and frontier net). False (and the travel ended) when there is no
// path or it has no length: the field leads again.
bool Explorer::plan_travel(int t, int s, const TopologyGraph& graph,
                           const TensorField& seq, double dt, SubStepFiles* sub,
                           SubPlan* plan) {
  Part part(parts_, &StepParts::motion_ms);
  const double t0 = seq.times[static_cast<std::size_t>(s)];
  AdvectedPath a;
  try {
    if (travel_mode_ == MotionMode::kSkeleton) {
      const SkeletonCorridor corridor =
          skeleton_corridor(graph, sub->route, travel_target_,
                            o_.skeleton_weight, o_.skeleton_band);
      if (corridor.polylines.empty())
        throw Error("skeleton", "the topology graph has no edges");
      a = plan_skeleton_path(floor_, pose_, travel_target_, corridor, t0, dt, s,
                             transit_);
    } else {
      a = plan_transit(floor_, pose_, travel_target_, t0, dt, s, transit_);
    }
  } catch (const Error& e) {
    log_debug("step " + std::to_string(t) + " sub-step " + std::to_string(s) +
              ": no " + to_string(travel_mode_) + " path: " + e.message());
    end_travel(t, true);
    return false;
  }
  if (a.length <= 1e-6 && travel_mode_ == MotionMode::kFrontier &&
      view_travel_ &&
      (pose_.position() - travel_target_).norm() <= o_.arrive_distance) {
    // At a view target: the robot waits there (the transit path of no
    // length), so that traj-opt turns the camera to what is left.
    sub->mode = MotionMode::kWait;
    sub->transit = true;
    sub->skeleton = false;
    sub->transit_target = travel_target_;
    sub->routed = false;
    plan->mode = MotionMode::kWait;
    plan->path = std::move(a);
    return true;
  }
  if (a.length <= 1e-6) {
    // Already at the drivable point nearest to the target.
    end_travel(t, true);
    return false;
  }
  sub->mode = travel_mode_;
  sub->transit = travel_mode_ != MotionMode::kSkeleton;
  sub->skeleton = travel_mode_ == MotionMode::kSkeleton;
  sub->transit_target = travel_target_;
  sub->routed = false;
  plan->mode = travel_mode_;
  plan->path = std::move(a);
  return true;
}

// Field advection of sub-step s (§4.2): routed where the robot must
// choose, else oriented by the heading; turning round after a stop.
void Explorer::plan_field(int t, int s, const PathAdvector& advector,
                          const TensorField& seq, bool too_near,
                          SubStepFiles* sub, SubPlan* plan) {
  Part part(parts_, &StepParts::motion_ms);
  // The route steers where the robot must choose: at a trisector (§4.2)
  // and where the last pathline ended it (a wedge stop, a dock, a block,
  // or no motion at all); elsewhere the field alone leads, oriented by the
  // heading. Without global routing, a robot stopped at a wedge or a block
  // turns round and follows the field the other way. When the route itself
  // led nowhere (the robot stood still although it was routed: the branch
  // runs straight into a wedge stop), the next sub-step turns round
  // without it, out of the deadlock. An unfinished in-place turn goes on
  // with the routing it began with. The field is oriented by the direction
  // of travel (heading_, the way the last path moved), not by the base's
  // yaw, which lags behind it during an in-place turn: turning round
  // reverses the direction of travel.
  double reference = heading_;
  bool routed = false;
  if (turning_) {
    routed = turning_routed_ && sub->route.branch >= 0;
  } else {
    const bool stopped = !moved_ && last_end_ != PathEventType::kEnd;
    const bool deadlock = stopped && last_routed_;
    routed = o_.global_routing && sub->route.branch >= 0 && !deadlock &&
             (sub->route.trisector >= 0 || stopped);
    if (!routed && stopped &&
        (deadlock || last_end_ != PathEventType::kTrisectorDock))
      reference = std::remainder(
          (std::isnan(heading_) ? pose_.yaw : heading_) + kPi, 2.0 * kPi);
  }
  sub->routed = routed;
  sub->reference_yaw = reference;
  sub->mode = routed ? MotionMode::kRouted : MotionMode::kField;
  last_routed_ = routed;
  plan->mode = sub->mode;
  try {
    plan->path =
        advector.advect(pose_, routed ? &sub->route : nullptr, s, reference);
  } catch (const Error& e) {
    // The pose admits no pathline (too near an obstacle the newest scans
    // revealed): the robot waits for this sub-step.
    log_debug("step " + std::to_string(t) + " sub-step " + std::to_string(s) +
              ": no path: " + e.message() + " (too near " +
              std::to_string(too_near) + ", target edge " +
              std::to_string(sub->route.target_edge) + ")");
    plan->path = AdvectedPath();
    plan->path.poses = {
        {seq.times[static_cast<std::size_t>(s)], Pose3D::from_2d(pose_)}};
    plan->mode = MotionMode::kWait;
    sub->mode = MotionMode::kWait;
  }
  // Turning continuation: the executed part ends before the robot faces
  // its path (the leading in-place turn lasts beyond the sub-step).
  turning_ = false;
  const std::vector<StampedPose>& p = plan->path.poses;
  const double t_end = seq.times[static_cast<std::size_t>(s) + 1];
  if (plan->mode != MotionMode::kWait && p.size() > 1) {
    std::size_t k = 0;
    while (k + 1 < p.size() && p[k + 1].time <= t_end + 1e-9) ++k;
    const bool still =
        (p[k].pose.translation - p[0].pose.translation).norm() < 1e-6;
    const Pose2D end = p[k].pose.to_2d();
    const Pose2D last = p.back().pose.to_2d();
    if (still && k + 1 < p.size() &&
        std::abs(std::remainder(last.yaw - end.yaw, 2.0 * kPi)) > 1e-3 &&
        (p.back().pose.translation - p[0].pose.translation).norm() > 1e-6) {
      turning_ = true;
      turning_routed_ = routed;
    }
  }
}

// The executed part of a sub-step's plan: its poses up to the next frame's
// time `t_end`, TUM-rounded, appended to the step's path; its events up to
// then, and every enters_unknown event (traj-opt looks there first, also
// when the path reaches it later); the motion counted by mode.
void Explorer::execute(const SubPlan& plan, double t_end, SubStepFiles* sub,
                       std::vector<StampedPose>* base,
                       std::vector<StampedPose>* written,
                       std::vector<MotionMode>* modes, PathEvents* events,
                       MotionTally* tally) {
  Part part(parts_, &StepParts::motion_ms);
  sub->end_time = t_end;
  sub->path = plan.path.poses;
  sub->events = plan.path.events;
  const Eigen::Vector2d before = pose_.position();
  double metres = 0.0;
  Eigen::Vector2d last = before;
  for (const StampedPose& p : plan.path.poses) {
    if (p.time > t_end + 1e-9) break;
    const StampedPose q = tum_round_trip(p);
    if (!base->empty() && q.time < base->back().time + 1e-6) continue;
    const Eigen::Vector2d xy = q.pose.translation.head<2>();
    metres += (xy - last).norm();
    last = xy;
    base->push_back(q);
    written->push_back(p);
    modes->push_back(plan.mode);
  }
  // How the pathline ended (a wedge stop, a dock or a block, also beyond
  // the part run, where it slows the robot down; else kEnd; no pathline at
  // all counts as blocked).
  last_end_ = plan.path.poses.size() > 1 ? PathEventType::kEnd
                                         : PathEventType::kBlocked;
  for (const PathEvent& e : plan.path.events.events) {
    if (e.time <= t_end + 1e-9 || e.type == PathEventType::kEntersUnknown)
      events->events.push_back(e);
    if (e.type == PathEventType::kWedgeStop ||
        e.type == PathEventType::kTrisectorDock ||
        e.type == PathEventType::kBlocked)
      last_end_ = e.type;
  }
  // Cut before unknown space (path_advect.h rule 13): no wall, so no stop
  // to turn round or route at; the robot goes on the same way once the
  // map has grown.
  if (plan.path.unknown_stop) last_end_ = PathEventType::kEnd;
  if (plan.mode == MotionMode::kSkeleton ||
      plan.mode == MotionMode::kGeodesic || plan.mode == MotionMode::kFrontier)
    last_end_ = PathEventType::kEnd;
  pose_ = base->back().pose.to_2d();
  {
    const std::vector<StampedPose>& q = plan.path.poses;
    std::size_t k = 0;  // the executed end
    while (k + 1 < q.size() && q[k + 1].time <= t_end + 1e-9) ++k;
    auto direction = [&](std::size_t a) {
      const Eigen::Vector3d d =
          q[a + 1].pose.translation - q[a].pose.translation;
      return std::atan2(d.y(), d.x());
    };
    auto moves = [&](std::size_t a) {
      return (q[a + 1].pose.translation - q[a].pose.translation).norm() > 1e-6;
    };
    bool found = false;
    for (std::size_t a = k; a + 1 < q.size() && !found; ++a)
      if (moves(a)) heading_ = direction(a), found = true;
    for (std::size_t a = std::min(k, q.size() - 1); a-- > 0 && !found;)
      if (moves(a)) heading_ = direction(a), found = true;
  }
  MotionShare& share = (*tally)[plan.mode];
  ++share.sub_steps;
  share.metres += metres;
  // Less than half the nominal run of a sub-step: the robot has come to
  // (or near) a halt, where the route must steer (an in-place turn that
  // goes on is not a halt: plan_field continues it, turning_).
  const double dt = o_.time_step / o_.sub_steps;
  moved_ = (pose_.position() - before).norm() > 0.5 * o_.robot_speed * dt;
}

void Explorer::prepare() {
  // Every output folder is checked (and its temporary folder made) before
  // anything else; a later failure removes the temporary folders again.
  if (!o_.log_steps.empty() && fs::absolute(o_.log_steps).lexically_normal() ==
                                   fs::absolute(o_.output).lexically_normal())
    throw Error(o_.log_steps, "--log-steps must differ from the run folder");
  run_ = std::make_unique<RunFolder>(o_.output, o_.force, "run.json");
  if (!o_.log_steps.empty())
    log_ = std::make_unique<StepLog>(o_.log_steps, o_.force, provenance_);
  robot_ = load_robot_profile(o_.robot);
  camera_ = load_camera_profile(o_.camera.empty() ? robot_.camera : o_.camera);
  intrinsics_ = intrinsics_round_trip(camera_.intrinsics);
  fixed_camera_ = o_.fixed_camera || robot_.mounting == CameraMounting::kFixed;
  scene_ = load_scene(o_, robot_.height, robot_.base_radius);
  check_start(scene_, robot_.base_radius);
  const std::vector<std::string> comment = {"provenance: " + provenance_};
  if (log_)
    scans_ = std::make_unique<TumRgbdWriter>(log_->file("scans"), intrinsics_,
                                             false, comment);
  else if (o_.save_scans)
    scans_ = std::make_unique<TumRgbdWriter>(run_->file("scans"), intrinsics_,
                                             false, comment);
  sim_ = std::make_unique<DepthSimulator>(scene_.mesh, camera_);
  tree_ = std::make_unique<octomap::OcTree>(o_.octree.resolution);
  set_sensor_model(*tree_, o_.octree);
  max_range_ = octomap_max_range(o_.octree, intrinsics_.max_range);
  world_to_floor_ = world_to_floor_transform(MapBuildOptions{});
  pose_ = scene_.start;
  projection_ = o_.projection;
  projection_.robot_height = robot_.height;
  simplify_ = o_.simplify;
  simplify_.robot_radius = robot_.base_radius;
  // One degenerate-point detection for the loop: topological control
  // verifies its edits with the topology's (explore.h `topology`).
  simplify_.topology.detection = o_.topology.detection;
  interp_ = o_.interp;
  interp_.sub_steps = o_.sub_steps;
  interp_.time_step = o_.time_step;
  advect_ = o_.advect;
  advect_.speed = o_.robot_speed;
  advect_.robot_radius = robot_.base_radius;
  advect_.step = advect_step_length(o_);
  advect_.angular_speed = robot_.max_angular_speed;
  advect_.unknown_blocks = o_.unknown_blocks;
  advect_.validate();
  transit_.speed = advect_.speed;
  transit_.robot_radius = advect_.robot_radius;
  transit_.arrive_distance = o_.arrive_distance;
  transit_.step = advect_.step;
  transit_.angular_speed = robot_.max_angular_speed;
  transit_.unknown_blocks = o_.unknown_blocks;
  start_zone_.center = scene_.start.position();
  start_zone_.radius = o_.start_zone >= 0.0 ? o_.start_zone
                       : fixed_camera_
                           ? floor_blind_radius(robot_.mount, intrinsics_)
                           : 0.0;
  if (!std::isfinite(start_zone_.radius))
    throw Error(o_.robot,
                "the fixed camera sees no floor (it looks above "
                "the horizon); give --start-zone R");
  advect_.start_zone = start_zone_;
  transit_.start_zone = start_zone_;
  advect_.validate();
  transit_.validate();
  stages_.robot = robot_;
  stages_.camera = camera_;
  stages_.intrinsics = intrinsics_;
  stages_.stop_gain = o_.stop_gain;
  stages_.gain = make_gain_state(robot_, o_.stop_gain);
  stages_.cam = make_camera_state(robot_, fixed_camera_, o_.smoothing, o_.traj);
  stages_.measure =
      make_measure_state(scene_.mesh, scene_.start, o_.octree.resolution,
                         projection_.epsilon, robot_.height, o_.tsdf);
  PlannerKind planner = PlannerKind::kTensor;
  parse_planner(o_.planner, &planner);
  if (planner != PlannerKind::kTensor) {
    PlannerSettings settings;
    settings.seed = o_.seed;
    settings.camera = intrinsics_;  // with its range (nbv's view gains)
    settings.mount = robot_.mount;
    baseline_ = make_planner(planner, settings);
  }
  summary_.planner = o_.planner;
  summary_.output = o_.output;
  summary_.log_steps = o_.log_steps;
  summary_.scene = scene_.description;
  summary_.robot = robot_.name;
  // The mesh's extent in the floor plane (frontier.h rule 2 without a
  // floor map).
  if (!scene_.mesh.vertices.empty()) {
    mesh_min_ = mesh_max_ =
        scene_.mesh.vertices.front().head<2>().cast<double>();
    for (const Eigen::Vector3f& v : scene_.mesh.vertices) {
      mesh_min_ = mesh_min_.cwiseMin(v.head<2>().cast<double>());
      mesh_max_ = mesh_max_.cwiseMax(v.head<2>().cast<double>());
    }
  }
}

// Frames k with frame_time(k) in [t0, t1), at the camera poses of `camera`
// (interpolated), rendered, inserted into the map and logged.
void Explorer::scan_segment(const std::vector<StampedPose>& camera, double t0,
                            double t1, std::vector<StampedPose>* frames) {
  for (;; ++next_frame_) {
    const double t = frame_time(next_frame_);
    if (!(t < t1)) break;
    if (t < t0) continue;
    const Pose3D pose = tum_round_trip(interpolate_pose(camera, t));
    FrameNoise noise;
    noise.enabled = o_.noise;
    noise.seed = o_.seed;
    noise.frame = next_frame_;
    auto c0 = Clock::now();
    DepthImage depth;
    {
      Part part(parts_, &StepParts::render_ms);
      depth = sim_->render(pose, noise);
    }
    render_ms_ += ms_since(c0);
    c0 = Clock::now();
    {
      Part part(parts_, &StepParts::octomap_ms);
      insert_frame(*tree_,
                   depth_points(depth, intrinsics_, o_.map_stride, "scan"),
                   world_to_floor_ * pose.isometry(), max_range_);
    }
    insert_ms_ += ms_since(c0);
    c0 = Clock::now();
    if (next_frame_ % static_cast<std::uint64_t>(o_.fuse_every) == 0) {
      Part part(parts_, &StepParts::tsdf_ms);
      integrate_frame(*stages_.measure, depth, intrinsics_, pose);
    }
    tsdf_ms_ += ms_since(c0);
    c0 = Clock::now();
    if (scans_) {
      Part part(parts_, &StepParts::output_ms);
      scans_->add(t, pose, depth);
    }
    write_ms_ += ms_since(c0);
    if (frames) frames->push_back({t, pose});
    ++summary_.frames;
  }
  Part part(parts_, &StepParts::octomap_ms);
  tree_->updateInnerOccupancy();
  tree_->prune();
}

void Explorer::initial_turn() {
  // A full turn on the spot at the camera's angular speed limit, sampled
  // every 0.1 s for the interpolation of the frames.
  const double omega = o_.turn_speed * kPi / 180.0;  // rad/s
  const double duration = 2.0 * kPi / omega;
  const int n = static_cast<int>(std::ceil(duration / 0.1));
  std::vector<StampedPose> base, camera;
  for (int k = 0; k <= n; ++k) {
    const double t = duration * k / n;
    Pose2D b = scene_.start;
    b.yaw = scene_.start.yaw + omega * t;
    base.push_back({t, Pose3D::from_2d(b)});
    camera.push_back({t, camera_to_world(b, robot_.mount)});
  }
  std::vector<StampedPose> frames;
  scan_segment(camera, 0.0, duration, &frames);
  path_.insert(path_.end(), base.begin(), base.end());
  path_modes_.insert(path_modes_.end(), base.size(), MotionMode::kWait);
  summary_.initial_turn_s = duration;
  camera_path_.insert(camera_path_.end(), camera.begin(), camera.end());
  tau_ = duration;
  pose_ = scene_.start;
  refresh_measures();
  if (log_) log_->initial_scan(base, camera, frames, duration);
}

// The §4.2 rule fired at sub-step s of step t: aims the safety nets
// (explore.h, 2.; not in the paper) at the nearest reachable frontier, else
// at a view target. Returns false when neither is left or the nets are off
// (the run ends; frontier_left_ / frontier_unobservable_ say why).
bool Explorer::aim_safety_net(int t, int s) {
  FrontierReport fr = frontier(true);
  if (fr.has_nearest && o_.frontier_net && give_up_frontier(fr.nearest))
    fr = frontier(true);
  Eigen::Vector2d view = Eigen::Vector2d::Zero();
  const bool has_view = !fr.has_nearest && o_.frontier_net && o_.view_net &&
                        view_target(t, &view);
  if (has_view) {
    ++summary_.view_fires;
    fr.nearest = view;
  }
  if ((!fr.has_nearest && !has_view) || !o_.frontier_net) {
    frontier_left_ = fr.has_nearest;
    frontier_unobservable_ = !fr.has_nearest && !frontier_given_up_.empty() &&
                             frontier(false).has_nearest;
    return false;
  }
  if (!has_view) ++summary_.frontier_fires;
  view_travel_ = has_view;
  if (!travelling_ || travel_mode_ != MotionMode::kFrontier)
    log_debug("step " + std::to_string(t) + " sub-step " + std::to_string(s) +
              ": the stop rule fired with " +
              std::to_string(fr.frontier_cells) +
              " reachable frontier cells left" +
              (has_view ? std::string(", a view target") : "") + ": to (" +
              format_double(fr.nearest.x()) + ", " +
              format_double(fr.nearest.y()) + ")");
  travelling_ = true;
  travel_mode_ = MotionMode::kFrontier;
  travel_target_ = fr.nearest;
  travel_started_step_ = t;
  return true;
}

// The routing triggers (explore.h, 2.) at sub-step s of step t, with the
// route at the robot's pose: (a) the map's entropy stalled, (b) local
// exhaustion, (c) too near a wall, (d) a wedge stop far from the target,
// (e) no progress. One that fires starts a travel (skeleton routing or
// geodesic transit, o_.transit) to the route's target or the best target
// elsewhere; a target already seen with nothing else left is harvested.
void Explorer::start_routing(int t, int s, const TopologyGraph& graph,
                             const RoutePlan& route, bool too_near) {
  const int m = o_.effective_start_frame();
  // The triggers (explore.h, 2.): (a) stall, (b) local exhaustion,
  // (c) too near a wall, (d) a wedge stop far from the target, (e) no
  // progress.
  const bool wedge_stop =
      !moved_ && last_end_ == PathEventType::kWedgeStop &&
      (route.target - pose_.position()).norm() > o_.transit_radius;
  const bool stall = !too_near && s == m && entropy_stalled(t);
  const bool no_progress = !too_near && s == m && no_progress_at(t);
  const char* why = too_near      ? "too near a wall"
                    : stall       ? "the map's entropy stalled"
                    : wedge_stop  ? "a wedge stop far from the target"
                    : no_progress ? "no progress"
                                  : "nothing to gain nearby";
  if (too_near || stall || wedge_stop || no_progress ||
      locally_exhausted(graph)) {
    bool found = false;
    int edge = route.target_edge;
    if (o_.transit == "skeleton") {
      // The route's target, unless the robot is near it already or a
      // travel ended near it before (it was there and the gain stayed:
      // what is left cannot be seen from there); then the target
      // point of the best accessible edge elsewhere (transit_goal).
      travel_mode_ = MotionMode::kSkeleton;
      travel_target_ = route.target;
      bool seen =
          (travel_target_ - pose_.position()).norm() <= o_.transit_radius;
      for (const Eigen::Vector2d& v : visited_)
        if ((v - travel_target_).norm() <= o_.transit_visited_radius)
          seen = true;
      found = !seen || transit_goal(graph, &edge, &travel_target_);
    } else {
      travel_mode_ = MotionMode::kGeodesic;
      found = transit_goal(graph, &edge, &travel_target_);
    }
    if (!found && !too_near && o_.transit == "skeleton") {
      // The best edge's target was seen (the robot was near it, or a
      // travel ended near it) and no other target is left: its gain
      // stayed while the robot was there, so it cannot be scanned from
      // the skeleton (§4.3's round trip that gains nothing). It is
      // harvested, as a target arrived at is; without this the field
      // circles for good while that gain keeps the stop rule off.
      bool known = false;
      for (const Eigen::Vector2d& h : harvested_)
        if ((h - route.target).norm() <= 1e-9) known = true;
      if (!known) {
        harvested_.push_back(route.target);
        ++summary_.seen_harvests;
        log_debug("step " + std::to_string(t) + " sub-step " +
                  std::to_string(s) + ": " + why +
                  ", nowhere new to go: the gain at (" +
                  format_double(route.target.x()) + ", " +
                  format_double(route.target.y()) + ") is harvested");
      }
    }
    if (!found && too_near) {
      // Nowhere new to go: just get clear of the wall, by the routing
      // in use, to the robot's own position (the drivable point nearest
      // to it, transit.h rule 5).
      travel_target_ = pose_.position();
      found = true;
    }
    if (found) {
      travelling_ = true;
      travel_started_step_ = t;
      if (travel_mode_ == MotionMode::kSkeleton)
        ++summary_.skeleton_routes;
      else
        ++summary_.geodesic_transits;
      log_debug("step " + std::to_string(t) + " sub-step " + std::to_string(s) +
                ": " + why + ": " + to_string(travel_mode_) + " to edge " +
                std::to_string(edge) + " at (" +
                format_double(travel_target_.x()) + ", " +
                format_double(travel_target_.y()) + ")");
    }
  }
}

// After a step: the stop reason when the step ended the run (`terminate`:
// the stop rule fired with no safety-net target left), or "stuck" when the
// robot stayed within stuck_distance of where it was stuck_steps steps ago.
// Returns false to stop.
bool Explorer::stop_checks(bool terminate) {
  if (terminate) {
    if (frontier_left_) {
      summary_.stop_reason = "stop rule with frontier left";
    } else if (frontier_unobservable_) {
      summary_.stop_reason = "stop rule with unobservable frontier left";
    } else {
      summary_.stop_reason = "terminated";
      summary_.terminated = true;
    }
    return false;
  }
  // Stuck: over the last stuck_steps steps the robot stayed within
  // stuck_distance of where it was (it may jitter on the spot).
  step_positions_.push_back(pose_.position());
  if (o_.stuck_steps > 0 &&
      static_cast<int>(step_positions_.size()) > o_.stuck_steps) {
    const Eigen::Vector2d from =
        step_positions_[step_positions_.size() - 1 - o_.stuck_steps];
    double farthest = 0.0;
    for (std::size_t k = step_positions_.size() - o_.stuck_steps;
         k < step_positions_.size(); ++k)
      farthest = std::max(farthest, (step_positions_[k] - from).norm());
    if (farthest < o_.stuck_distance) {
      summary_.stop_reason = "stuck";
      return false;
    }
  }
  return true;
}

// The field stage of step t: floor projection, the step's contact test,
// key frame, topological control, the sequence T^{t-1} -> T^t and the
// topology of frame K (map-project .. topo-extract). Sets floor_ and
// contact_, resets reach_; files gets the key frame's times.
Explorer::StepFields Explorer::build_fields(int t, double tau_next,
                                            StepFiles* files) {
  const int K = o_.sub_steps, m = o_.effective_start_frame();
  const double dt = o_.time_step / K;
  {
    Part part(parts_, &StepParts::floor_ms);
    floor_ = project_floor(*tree_, projection_);
  }
  {
    Part part(parts_, &StepParts::contact_ms);
    contact_ = std::make_unique<ContactTest>(floor_, robot_.base_radius);
  }
  reach_.reset();
  std::optional<Part> key_part;
  key_part.emplace(parts_, &StepParts::key_ms);
  KeyFrameOptions key_options = o_.key;
  key_options.time = tau_next - m * dt;
  files->key_time = key_options.time;
  StepFields f;
  f.key_frame = build_key_frame(floor_, key_options, provenance_,
                                "the map of step " + std::to_string(t));
  f.key = f.key_frame.field;
  if (o_.topo_control) {
    SimplifyResult simplified = simplify_topology(
        f.key_frame.field, floor_, has_gains_ ? &gains_ : nullptr, simplify_);
    f.key = std::move(simplified.field);
    f.key.provenance = provenance_;
  }
  TensorField prev = has_prev_key_ ? prev_key_ : f.key;
  if (!has_prev_key_) {
    prev.times[0] = tau_ - m * dt;
    files->first_prev_time = prev.times[0];
  }
  f.seq = interpolate_key_frames(prev, f.key, interp_);
  f.seq.provenance = provenance_;
  key_part.reset();
  std::optional<Part> topology_part;
  topology_part.emplace(parts_, &StepParts::topology_ms);
  f.graph = extract_topology(f.seq, K, &floor_, o_.topology);
  topology_part.reset();
  f.graph.provenance = provenance_;
  f.graph = json_round_trip(f.graph);
  return f;
}

bool Explorer::time_step(int t) {
  const int K = o_.sub_steps, m = o_.effective_start_frame();
  const double dt = o_.time_step / K;
  const double tau_next = tau_ + (K - m) * dt;
  TimelineRow row;
  row.step = t;
  StepFiles files;  // what the step log keeps
  files.step = t;
  files.tau = tau_;
  files.tau_next = tau_next;
  files.pose = pose_;
  parts_.charge(&row.parts);
  // The step log's files count as "other" (output_ms).
  const Clock::time_point log_start = Clock::now();
  if (log_) {
    Part part(parts_, &StepParts::output_ms);
    log_->write_map(t, *tree_);
  }
  const double log_map_ms = ms_since(log_start);

  // Field: floor projection, key frame, topological control, sequence,
  // topology (DESIGN.md §1, map-project .. topo-extract).
  auto start = Clock::now();
  StepFields fields = build_fields(t, tau_next, &files);
  KeyFrame& key_frame = fields.key_frame;
  TensorField& key = fields.key;
  const TensorField& seq = fields.seq;
  TopologyGraph& graph = fields.graph;
  row.field_ms = ms_since(start);

  // Path: gains of the graph's edges, then for every sub-step s = m..K-1
  // the route at the robot's pose (termination rule), then the sub-step's
  // plan: travel (skeleton routing, geodesic transit, frontier net) or the
  // pathline from frame s; the robot runs the part up to frame s + 1
  // (Algorithm 1, lines 3-7).
  start = Clock::now();
  TopologyGraph graph_raw;  // before info-gain, for the step log
  if (log_) graph_raw = graph;
  if (!baseline_) {  // the gains steer the tensor loop only
    {
      Part part(parts_, &StepParts::gain_ms);
      score_graph(*stages_.gain, intrinsics_, graph);
    }
    graph = json_round_trip(graph);
  }
  std::optional<Part> advector_part;
  advector_part.emplace(parts_, &StepParts::motion_ms);
  PathAdvector advector(seq, floor_, advect_);
  advector_part.reset();
  std::vector<StampedPose> base;          // the executed path of the step
  std::vector<StampedPose> base_written;  // as planned (path.tum's lines)
  std::vector<MotionMode> base_modes;
  PathEvents events;  // the events of the executed parts
  bool terminate = false;
  std::vector<SubStepFiles> subs;
  const bool routing =
      o_.global_routing && o_.transit != "none" && o_.transit_max_steps > 0;
  for (int s = m; s < K; ++s) {
    SubStepFiles sub;
    sub.sub_step = s;
    sub.pose = pose_;
    sub.harvested = harvested_;
    if (baseline_) {  // --planner: the baseline chooses the path
      const double t_end = seq.times[static_cast<std::size_t>(s) + 1];
      SubPlan plan;
      if (!plan_baseline(t, s, seq, dt, &sub, &plan)) {
        terminate = true;
        subs.push_back(std::move(sub));
        break;
      }
      execute(plan, t_end, &sub, &base, &base_written, &base_modes, &events,
              &row.motion);
      subs.push_back(std::move(sub));
      continue;
    }
    {
      Part part(parts_, &StepParts::routing_ms);
      // The step's contact test and the reachable space from the pose,
      // shared with the exhaustion test, transit goals and the nets.
      sub.route = route_at(*stages_.gain, graph, floor_, pose_, harvested_,
                           o_.arrive_distance, *contact_, reachable());
    }
    const double t_end = seq.times[static_cast<std::size_t>(s) + 1];
    // Honest termination (explore.h, 2.): the §4.2 rule stops the run only
    // when no reachable floor borders unknown space; else the frontier net
    // (re-aimed at the nearest frontier every sub-step).
    if (sub.route.terminate) {
      if (!aim_safety_net(t, s)) {
        terminate = true;
        subs.push_back(std::move(sub));
        break;
      }
    } else if (travelling_ && travel_mode_ == MotionMode::kFrontier) {
      end_travel(t);  // the graph has gain again: the paper's loop leads
    }
    // A travel ends near its target or after transit_max_steps.
    if (travelling_ && travel_mode_ != MotionMode::kFrontier &&
        ((pose_.position() - travel_target_).norm() <= o_.arrive_distance ||
         t - travel_started_step_ >= o_.transit_max_steps))
      end_travel(t);
    // Nearer than its radius to a wall the newest scans revealed, the robot
    // admits no pathline (path_advect.h): routing takes it out.
    const bool too_near = routing && contact_->touches(pose_.position());
    if (!travelling_ && routing && sub.route.target_edge >= 0 &&
        (too_near || t - travel_ended_step_ > o_.transit_cooldown))
      start_routing(t, s, graph, sub.route, too_near);
    SubPlan plan;
    if (!(travelling_ && plan_travel(t, s, graph, seq, dt, &sub, &plan))) {
      plan_field(t, s, advector, seq, too_near, &sub, &plan);
    } else {
      turning_ = false;
      last_routed_ = false;
    }
    execute(plan, t_end, &sub, &base, &base_written, &base_modes, &events,
            &row.motion);
    subs.push_back(std::move(sub));
  }
  if (!terminate && base.back().time < tau_next - 1e-6) {
    base.push_back({tau_next, base.back().pose});  // waits to the step's end
    base_written.push_back({tau_next, base_written.back().pose});
    base_modes.push_back(base_modes.back());
  }
  if (!base.empty()) {
    // Turning on the spot and standing, from the step's start pose on.
    std::vector<StampedPose> from = base;
    if (!path_.empty() && path_.back().time < from.front().time - 1e-6)
      from.insert(from.begin(), path_.back());
    const StandingTime st = standing_time(from);
    row.motion.turn_s = st.turning_s;
    row.motion.wait_s = st.waiting_s;
  }
  // In time order (an enters_unknown event of a sub-step's pathline may lie
  // beyond the next sub-steps' events); stable, as the replay's jq sort_by.
  std::stable_sort(
      events.events.begin(), events.events.end(),
      [](const PathEvent& a, const PathEvent& b) { return a.time < b.time; });
  row.path_ms = ms_since(start);

  // Camera trajectory under the path, scans along it into the map and the
  // TSDF.
  std::vector<StampedPose> camera, frames;
  if (!terminate) {
    start = Clock::now();
    std::string note;
    camera =
        camera_trajectory(*stages_.cam, robot_, camera_, base, events, &note);
    if (!note.empty())
      log_warning("step " + std::to_string(t) + ": camera at its ready pose (" +
                  note + ")");
    row.trajectory_ms = ms_since(start);
    start = Clock::now();
    scan_segment(camera, tau_, tau_next, &frames);
    for (std::size_t k = 0; k < base_written.size(); ++k)
      if (path_.empty() || base_written[k].time >= path_.back().time + 1e-6) {
        path_.push_back(base_written[k]);
        path_modes_.push_back(base_modes[k]);
      }
    append_after(camera_path_, camera);
    tau_ = tau_next;
  } else {
    start = Clock::now();
  }
  summary_.motion.add(row.motion);
  row.time_s = tau_;
  row.travel_m = path_length(path_);
  for (const DegeneratePoint& p : graph.points) {
    if (p.type == DegenerateType::kWedge) ++row.wedges;
    if (p.type == DegenerateType::kTrisector) ++row.trisectors;
  }
  row.degenerate_points = row.wedges + row.trisectors;
  if (!terminate) refresh_measures();
  row.coverage = coverage_;
  row.coverage_normal = coverage_normal_;
  row.entropy_bits = entropy_;

  if (log_) {
    Part part(parts_, &StepParts::output_ms);
    files.floor = &floor_;
    files.key_raw = &key_frame.field;
    files.key = &key;
    files.seq = &seq;
    files.graph_raw = &graph_raw;
    files.graph = &graph;
    files.subs = &subs;
    files.path = &base_written;
    files.events = &events;
    files.camera = &camera;
    files.frames = &frames;
    files.terminated = terminate;
    log_->write_step(files);
  }
  row.other_ms = ms_since(start) + log_map_ms;
  parts_.charge(nullptr);
  rows_.push_back(row);
  prev_key_ = std::move(key);
  has_prev_key_ = true;
  gains_ = graph;
  has_gains_ = graph_has_gains(graph);
  last_key_ = prev_key_;
  last_graph_ = std::move(graph);
  summary_.steps = t + 1;
  return stop_checks(terminate);
}

// The entropy volumes of the next step's planning and the measures of the
// map as it is now.
void Explorer::refresh_measures() {
  auto c0 = Clock::now();
  {
    Part part(parts_, &StepParts::volumes_ms);
    entropy_ = refresh_gain_volume(*stages_.gain, *tree_);
    refresh_camera_volume(*stages_.cam, *tree_, &gain_volume(*stages_.gain));
  }
  volume_ms_ += ms_since(c0);
  c0 = Clock::now();
  Part part(parts_, &StepParts::coverage_ms);
  const CoverageRates rates = coverage(*stages_.measure, *tree_);
  coverage_ = rates.strict.rate();
  coverage_normal_ = rates.normal.rate();
  coverage_ms_ += ms_since(c0);
  log_debug("totals: render " + format_double(std::round(render_ms_)) +
            " ms, octomap " + format_double(std::round(insert_ms_)) +
            " ms, tsdf " + format_double(std::round(tsdf_ms_)) +
            " ms, scan files " + format_double(std::round(write_ms_)) +
            " ms, volumes " + format_double(std::round(volume_ms_)) +
            " ms, coverage " + format_double(std::round(coverage_ms_)) + " ms");
}

void Explorer::write_outputs() {
  const std::string comment = "provenance: " + provenance_;
  write_octree(run_->file("map.ot"), *tree_, provenance_);
  write_tum(run_->file("path.tum"), path_, {comment});
  write_tum(run_->file("camera.tum"), camera_path_, {comment});
  write_timeline(run_->file("timeline.csv"), rows_, provenance_);
  write_fused_mesh(*stages_.measure, run_->file("mesh.ply"), provenance_);
  if (!last_key_.frames.empty()) {
    const std::vector<std::uint8_t> png =
        summary_picture(floor_, last_key_, last_graph_, path_, path_modes_);
    write_atomic(run_->file("summary.png"), [&](std::ostream& out) {
      out.write(reinterpret_cast<const char*>(png.data()),
                static_cast<std::streamsize>(png.size()));
    });
  }
  const std::vector<std::uint8_t> png = coverage_picture(rows_);
  write_atomic(run_->file("coverage.png"), [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(png.data()),
              static_cast<std::streamsize>(png.size()));
  });
  if (scene_.generated)
    write_scene_folder(*scene_.generated, run_->file("scene"), false, "obj",
                       provenance_, {});
  if (scans_) scans_->commit();
  // metrics.json: eval's metrics of the run folder as it stands (needs a
  // scene folder for the ground truth: none for a bare mesh).
  const std::string scene_dir =
      scene_.generated ? run_->file("scene")
                       : (scene_.has_folder ? o_.scene : std::string());
  if (!scene_dir.empty()) {
    EvalOptions e;
    e.scene = scene_dir;
    e.run = run_->temp();
    e.output = run_->file("metrics.json");
    e.robot = o_.robot;
    e.provenance = provenance_;
    // The metrics name the folders as they will be, not the temporary ones.
    nlohmann::json metrics = nlohmann::json::parse(evaluate_run(e));
    metrics["run"] = o_.output;
    metrics["scene"] = scene_.generated ? o_.output + "/scene" : o_.scene;
    write_atomic(e.output,
                 [&](std::ostream& out) { out << metrics.dump() << '\n'; });
  }
  summary_.wall_time_s = ms_since(wall_start_) / 1000.0;
  nlohmann::json run = nlohmann::json::parse(summary_.to_json());
  run["provenance"] = provenance_;
  run["wall_time_s"] = summary_.wall_time_s;
  // The parts under their column names without "_ms" (timeline.csv).
  nlohmann::json parts = nlohmann::json::object();
  for (const StepPartColumn& c : step_part_columns()) {
    const std::string name = c.name;
    parts[name.substr(0, name.size() - 3)] = summary_.parts.*c.member;
  }
  run["mean_step_ms"] = {{"field", summary_.field_ms},
                         {"path", summary_.path_ms},
                         {"trajectory", summary_.trajectory_ms},
                         {"other", summary_.other_ms},
                         {"planning", summary_.planning_ms},
                         {"simulation", summary_.simulation_ms},
                         {"parts", parts}};
  run["realtime_factor"] = summary_.wall_time_s > 0
                               ? summary_.robot_time_s / summary_.wall_time_s
                               : 0.0;
  write_atomic(run_->file("run.json"),
               [&](std::ostream& out) { out << run.dump(2) << '\n'; });
  if (log_) {
    StepLogParams p;
    p.sub_steps = o_.sub_steps;
    p.start_frame = o_.effective_start_frame();
    p.time_step = o_.time_step;
    p.map_stride = o_.map_stride;
    p.advect_step = advect_.step;
    p.robot = o_.robot;
    p.robot_height = robot_.height;
    p.robot_speed = o_.robot_speed;
    p.interp =
        o_.interp.method == InterpMethod::kLinear ? "linear" : "spacetime";
    p.topo_control = o_.topo_control;
    p.global_routing = o_.global_routing;
    p.stop_gain = o_.stop_gain;
    p.skeleton_weight = o_.skeleton_weight;
    p.skeleton_band = o_.skeleton_band;
    p.unknown_blocks = o_.unknown_blocks;
    p.start_zone = start_zone_;
    p.harvested_radius = o_.arrive_distance;
    p.arrive_distance = o_.arrive_distance;
    p.fixed_camera = fixed_camera_;
    p.smoothing = o_.smoothing;
    p.traj_samples = o_.traj.samples;
    p.traj_candidates = o_.traj.candidates;
    p.interrupted = summary_.stop_reason == "interrupted";
    p.replay_flags = o_.replay_flags;
    log_->commit(p);
  }
  run_->commit();
}

ExploreSummary Explorer::run(const std::atomic<bool>* stop) {
  prepare();
  log_info("exploring " + scene_.description + " with " + robot_.name +
           (fixed_camera_ ? " (fixed camera)" : "") + " from (" +
           format_double(pose_.x) + ", " + format_double(pose_.y) + ")");
  initial_turn();
  Progress progress("time step", static_cast<std::size_t>(o_.max_steps), 1);
  for (int t = 0;; ++t) {
    if (o_.max_steps > 0 && t >= o_.max_steps) {
      summary_.stop_reason = "step budget";
      break;
    }
    if (o_.max_time > 0 && tau_ >= o_.max_time) {
      summary_.stop_reason = "time budget";
      break;
    }
    if (o_.max_wall > 0 && ms_since(wall_start_) / 1000.0 >= o_.max_wall) {
      summary_.stop_reason = "wall-clock budget";
      break;
    }
    const bool go_on = time_step(t);
    const TimelineRow& r = rows_.back();
    log_debug("step " + std::to_string(t) + ": field " +
              format_double(std::round(r.field_ms)) + " ms, path " +
              format_double(std::round(r.path_ms)) + " ms, trajectory " +
              format_double(std::round(r.trajectory_ms)) + " ms, other " +
              format_double(std::round(r.other_ms)) + " ms");
    std::ostringstream detail;
    detail.precision(3);
    detail << "t=" << r.time_s
           << "s coverage=" << (r.coverage >= 0 ? r.coverage * 100.0 : -1.0)
           << "% entropy=" << r.entropy_bits << " travel=" << r.travel_m
           << "m points=" << r.degenerate_points;
    progress.step(detail.str());
    if (!go_on) break;
    if (stop && stop->load()) {
      summary_.stop_reason = "interrupted";
      break;
    }
  }
  progress.finish();
  summary_.robot_time_s = tau_;
  summary_.travel_m = path_length(path_);
  if (baseline_) summary_.planner_counters = baseline_->counters();
  if (!rows_.empty()) {
    summary_.coverage = rows_.back().coverage;
    summary_.coverage_normal = rows_.back().coverage_normal;
    summary_.entropy_bits = rows_.back().entropy_bits;
    for (const TimelineRow& r : rows_) {
      summary_.field_ms += r.field_ms / rows_.size();
      summary_.path_ms += r.path_ms / rows_.size();
      summary_.trajectory_ms += r.trajectory_ms / rows_.size();
      summary_.other_ms += r.other_ms / rows_.size();
      summary_.planning_ms += r.planning_ms() / rows_.size();
      summary_.simulation_ms += r.simulation_ms() / rows_.size();
      for (const StepPartColumn& c : step_part_columns())
        summary_.parts.*c.member += r.parts.*c.member / rows_.size();
    }
  }
  write_outputs();
  log_info("stopped (" + summary_.stop_reason + ") after " +
           std::to_string(summary_.steps) + " time steps: coverage " +
           format_double(std::round(summary_.coverage * 1000) / 10) +
           "%, travel " +
           format_double(std::round(summary_.travel_m * 100) / 100) +
           " m, robot time " + format_double(summary_.robot_time_s) +
           " s, wall clock " +
           format_double(std::round(summary_.wall_time_s * 10) / 10) +
           " s; outputs in " + summary_.output);
  return summary_;
}

}  // namespace

void ExploreOptions::validate() const {
  require(!output.empty(), "-o", "no run folder given (-o RUN_DIR)");
  require(std::isfinite(time_step) && time_step > 0, "--time-step",
          "must be > 0 seconds");
  require(sub_steps >= 2 && sub_steps <= 1000, "--sub-steps",
          "K must lie in [2, 1000]");
  require(start_frame >= -1 && start_frame < sub_steps, "--start-frame",
          "m must lie in [0, K - 1] (or -1: K / 2)");
  require(std::isfinite(robot_speed) && robot_speed > 0, "--speed",
          "must be > 0 m/s");
  require(std::isfinite(scan_rate) && scan_rate > 0 && scan_rate <= 100,
          "--scan-rate", "must lie in (0, 100] Hz");
  require(map_stride >= 1 && map_stride <= 64, "--map-stride",
          "must lie in [1, 64]");
  require(max_steps >= 0, "--max-steps", "must be >= 0 (0: no limit)");
  require(std::isfinite(max_time) && max_time >= 0, "--max-time",
          "must be >= 0 seconds (0: no limit)");
  require(std::isfinite(max_wall) && max_wall >= 0, "--max-wall",
          "must be >= 0 seconds (0: no limit)");
  require(fuse_every >= 1, "--fuse-every", "must be >= 1");
  require(traj.samples >= 2 && traj.samples <= 1000, "--traj-samples",
          "must lie in [2, 1000]");
  require(traj.candidates >= 1 && traj.candidates <= 1000, "--traj-candidates",
          "must lie in [1, 1000]");
  tsdf.validate();
  require(std::isfinite(transit_radius) && transit_radius >= 0,
          "--transit-radius", "must be >= 0 metres");
  require(start_zone == -1.0 || (std::isfinite(start_zone) && start_zone >= 0 &&
                                 start_zone <= 100),
          "--start-zone", "must lie in [0, 100] metres (or -1: automatic)");
  require(std::isfinite(arrive_distance) && arrive_distance >= 0,
          "--arrive-distance", "must be >= 0 metres");
  require(transit_cooldown >= 0, "--transit-cooldown",
          "must be >= 0 time steps");
  require(transit_stall_steps >= 0, "--transit-stall-steps",
          "must be >= 0 time steps (0: no entropy stall test)");
  require(std::isfinite(transit_stall_fraction) &&
              transit_stall_fraction >= 0 && transit_stall_fraction < 1,
          "--transit-stall-fraction", "must lie in [0, 1)");
  require(transit == "skeleton" || transit == "geodesic" || transit == "none",
          "--transit",
          "must be skeleton, geodesic or none, got '" + transit + "'");
  require(std::isfinite(skeleton_weight) && skeleton_weight >= 0,
          "--skeleton-weight", "must be >= 0 per metre");
  require(std::isfinite(skeleton_band) && skeleton_band >= 0, "--skeleton-band",
          "must be >= 0 metres");
  {
    PlannerKind kind;
    std::string names;
    for (const std::string& n : planner_names())
      names += (names.empty() ? "" : ", ") + n;
    require(parse_planner(planner, &kind), "--planner",
            "must be one of " + names + ", got '" + planner + "'");
  }
  require(frontier_min_cells >= 1, "--frontier-min-cells", "must be >= 1");
  require(std::isfinite(view_spacing) && view_spacing > 0, "--view-spacing",
          "must be > 0 metres");
  require(std::isfinite(view_gain) && view_gain > 0 && view_gain <= 1,
          "--view-gain", "must lie in (0, 1]");
  require(std::isfinite(stop_gain) && stop_gain >= 0, "--stop-gain",
          "must be >= 0");
  require(transit_max_steps >= 1, "--transit-max-steps",
          "must be >= 1 time step");
  require(std::isfinite(transit_visited_radius) && transit_visited_radius >= 0,
          "--transit-visited-radius", "must be >= 0 metres");
  require(stuck_steps >= 0, "--stuck-steps", "must be >= 0 (0: never)");
  require(std::isfinite(stuck_distance) && stuck_distance >= 0,
          "--stuck-distance", "must be >= 0 metres");
  require(std::isfinite(turn_speed) && turn_speed > 0 && turn_speed <= 360,
          "--turn-speed", "must lie in (0, 360] degrees per second");
  require(!(has_start && (!std::isfinite(start.x) || !std::isfinite(start.y) ||
                          !std::isfinite(start.yaw))),
          "--start", "must be three finite numbers x,y,yaw");
  if (scene.empty()) parse_preset(preset);
  projection.validate();
  key.validate();
  simplify.validate();
  topology.validate();
  InterpOptions i = interp;
  i.sub_steps = sub_steps;
  i.time_step = time_step;
  i.validate();
}

std::string ExploreSummary::to_json() const {
  nlohmann::json j;
  j["output"] = output;
  j["log_steps"] =
      log_steps.empty() ? nlohmann::json() : nlohmann::json(log_steps);
  j["scene"] = scene;
  j["robot"] = robot;
  j["planner"] = planner;
  {
    nlohmann::json counters = nlohmann::json::object();
    for (const auto& [name, n] : planner_counters) counters[name] = n;
    j["planner_counters"] = counters;
  }
  j["stop_reason"] = stop_reason;
  j["terminated"] = terminated;
  j["steps"] = steps;
  j["frames"] = frames;
  j["coverage"] = coverage;
  j["entropy_bits"] = entropy_bits;
  j["travel_m"] = travel_m;
  j["robot_time_s"] = robot_time_s;
  j["coverage_normal_tolerance"] =
      coverage_normal >= 0 ? nlohmann::json(coverage_normal) : nlohmann::json();
  // Where the motion came from: sub-steps and metres per mode, with their
  // shares of all executed sub-steps and of the travel (issue 13 item 3).
  nlohmann::json modes = nlohmann::json::object();
  const int subs = motion.sub_steps();
  const double metres = motion.metres();
  for (MotionMode m :
       {MotionMode::kField, MotionMode::kRouted, MotionMode::kSkeleton,
        MotionMode::kGeodesic, MotionMode::kFrontier, MotionMode::kWait}) {
    const MotionShare& share = motion[m];
    modes[to_string(m)] = {
        {"sub_steps", share.sub_steps},
        {"metres", std::round(share.metres * 1e6) / 1e6},
        {"sub_step_share", subs > 0 ? double(share.sub_steps) / subs : 0.0},
        {"metre_share", metres > 0 ? share.metres / metres : 0.0}};
  }
  j["motion"] = {{"modes", modes},
                 {"sub_steps", subs},
                 {"turning_s", std::round(motion.turn_s * 1e6) / 1e6},
                 {"waiting_s", std::round(motion.wait_s * 1e6) / 1e6},
                 {"initial_turn_s", std::round(initial_turn_s * 1e6) / 1e6},
                 {"skeleton_routes", skeleton_routes},
                 {"geodesic_transits", geodesic_transits},
                 {"frontier_fires", frontier_fires},
                 {"frontier_given_up", frontier_given_up},
                 {"seen_harvests", seen_harvests},
                 {"view_fires", view_fires},
                 {"view_targets", view_targets},
                 {"view_given_up", view_given_up}};
  return j.dump(2);
}

ExploreSummary run_explore(const ExploreOptions& options,
                           const std::string& provenance,
                           const std::atomic<bool>* stop) {
  options.validate();
  Explorer explorer(options, provenance);
  return explorer.run(stop);
}

}  // namespace ts
