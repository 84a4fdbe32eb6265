#include "common/stage_options.h"

#include <cctype>

#include "core/error.h"

namespace ts::app {

namespace {

// A word make and the shell pass through unquoted.
bool plain_word(const std::string& value) {
  if (value.empty()) return false;
  for (char c : value)
    if (!std::isalnum(static_cast<unsigned char>(c)) &&
        std::string(".+-,:_").find(c) == std::string::npos)
      return false;
  return true;
}

// Adds the options of one prefixed group: name "--x" is "--x,--<prefix>x"
// for the stage tool and "--<prefix>x" for explore (plus `older`, an
// earlier explore name, when given).
class PrefixedAdder {
 public:
  PrefixedAdder(CLI::App& cli, std::string prefix, Spelling spelling)
      : cli_(cli), prefix_(std::move(prefix)), spelling_(spelling) {}
  template <typename T>
  void option(const std::string& name, T& value, const std::string& help,
              const std::string& older = "") {
    flags_.add(cli_.add_option(names(name, older), value, help));
  }
  StageFlags& flags() { return flags_; }

 private:
  std::string names(const std::string& name, const std::string& older) const {
    std::string n = spelling_ == Spelling::kStage
                        ? "--" + name + ",--" + prefix_ + name
                        : "--" + prefix_ + name;
    if (spelling_ == Spelling::kExplore && !older.empty()) n += ",--" + older;
    return n;
  }
  CLI::App& cli_;
  std::string prefix_;
  Spelling spelling_;
  StageFlags flags_;
};

}  // namespace

void StageFlags::add(CLI::Option* option) {
  // The last of repeated values wins (the replay's user flags come last).
  option->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  options_.push_back(option);
}

void StageFlags::append(const StageFlags& other) {
  options_.insert(options_.end(), other.options_.begin(), other.options_.end());
}

std::string StageFlags::given() const {
  std::string out;
  for (const CLI::Option* opt : options_) {
    if (opt->count() == 0) continue;
    const std::string name = "--" + opt->get_lnames().front();
    if (!out.empty()) out += ' ';
    out += name;
    if (opt->get_expected_max() == 0) continue;  // a flag
    const std::string value = opt->results().back();
    if (!plain_word(value))
      throw Error(name, "value '" + value +
                            "' is not a plain word (letters, digits, . + - , "
                            ": _); the step log cannot carry it");
    out += ' ' + value;
  }
  return out;
}

std::string StageFlags::first_given() const {
  for (const CLI::Option* opt : options_)
    if (opt->count() > 0) return "--" + opt->get_lnames().front();
  return "";
}

StageFlags add_key_frame_options(CLI::App& cli, KeyFrameOptions& key) {
  StageFlags f;
  f.add(cli.add_option("--resolution", key.resolution,
                       "Field cell size (m); 0: the map's resolution"));
  f.add(cli.add_option("--ds", key.ds,
                       "Paper's sampling distance d_s of the farthest-point "
                       "sampling of the boundary (m)"));
  f.add(cli.add_option(
      "--sigma", key.sigma,
      "Paper's Gaussian band width sigma of eq. 3 (m); 0: 2.5 d_s"));
  f.add(cli.add_option(
      "--margin", key.margin,
      "Field grid margin around the map on every side (m, rounded "
      "up to whole cells)"));
  f.add(cli.add_option(
      "--tangent-radius", key.tangent_radius,
      "Radius of the boundary neighbourhood the tangent is fitted "
      "to (m); 0: 2 d_s"));
  f.add(cli.add_option("--cutoff", key.cutoff,
                       "Skip terms whose squared distance exceeds the nearest "
                       "constraint's by more than this many sigma^2"));
  f.add(cli.add_option(
      "--min-coherence", key.min_coherence,
      "A boundary sample becomes a constraint only if its tangent "
      "fit has at least this coherence (lambda1 - lambda2) / "
      "(lambda1 + lambda2) in [0, 1] (isolated specks have 0)"));
  f.add(cli.add_flag(
      "--corner-own-wall", key.corner_own_wall,
      "At a corner, give each boundary sample the tangent of its own "
      "wall instead of the local fit that turns through the corner "
      "(the default keeps the field generic at corners)"));
  f.add(cli.add_option(
      "--snap-tolerance", key.snap_tolerance_deg,
      "Give line tangents within this many degrees (mod 90) of a "
      "dominant wall orientation of the map exactly that "
      "orientation, so perpendicular walls get exactly "
      "perpendicular tangents and the field turns with the room "
      "(degrees at a tangent radius of 8 cells or more, widened as 8 / "
      "radius on coarser maps, at most 10; 0: no snap)"));
  f.add(cli.add_option("--snap-min-length", key.snap_min_length,
                       "Wall length (m) of line samples a dominant orientation "
                       "needs at least"));
  return f;
}

StageFlags add_detection_options(CLI::App& cli, DetectionOptions& detection) {
  StageFlags f;
  f.add(cli.add_option(
      "--zero-tolerance", detection.zero_tolerance,
      "Values below this fraction of the frame's largest |T| are "
      "exact zeros (then decided by the symbolic perturbation)"));
  f.add(cli.add_option(
      "--merge-radius", detection.merge_radius,
      "Same-type degenerate points closer than this (cells) merge "
      "into one higher-order point; 0: never"));
  return f;
}

StageFlags add_topology_options(CLI::App& cli, TopologyOptions& topology) {
  StageFlags f;
  f.add(cli.add_option("--step", topology.trace.step,
                       "RK4 step of separatrix tracing (cells)"));
  f.add(cli.add_option(
      "--capture-radius", topology.trace.capture_radius,
      "A separatrix ends at a degenerate point it comes this close "
      "to (cells)"));
  f.add(cli.add_option(
      "--max-length", topology.trace.max_length,
      "Longest separatrix (m); 0: twice the grid's width + height"));
  f.add(cli.add_option("--polyline-spacing", topology.trace.polyline_spacing,
                       "Arc length between the polyline points kept (cells)"));
  f.add(
      cli.add_option("--duplicate-tolerance", topology.duplicate_tolerance,
                     "Traces between the same two points within this Hausdorff "
                     "distance (cells) are one separatrix"));
  f.add(
      cli.add_flag("!--no-repair", topology.repair,
                   "Do not join graph components by free-space shortest paths "
                   "(§6 repair)"));
  return f;
}

StageFlags add_simplify_options(CLI::App& cli, SimplifyOptions& simplify) {
  StageFlags f;
  f.add(cli.add_flag("!--no-cancel", simplify.cancel,
                     "Do not cancel pairs (rule d)"));
  f.add(cli.add_flag("!--no-corner", simplify.corner,
                     "Do not move corner wedges (rule a)"));
  f.add(cli.add_flag("!--no-trisector", simplify.trisector,
                     "Do not move trisectors away from obstacles (rule c)"));
  f.add(cli.add_option("--corner-angle", simplify.corner_angle,
                       "A wedge whose two separatrices meet at less than this "
                       "(degrees) sits in a sharp corner (paper: 90)"));
  f.add(cli.add_option(
      "--corner-margin", simplify.corner_margin,
      "The walls at the corner's apex must also meet at less than "
      "--corner-angle minus this (degrees), so rasterised right "
      "angles never count as sharp"));
  f.add(cli.add_option("--corner-clearance", simplify.corner_clearance,
                       "A corner wedge stops this far (cells) from the nearest "
                       "occupied cell centre"));
  f.add(cli.add_option("--gain-threshold", simplify.gain_threshold,
                       "Gain below which no information is left (the paper's "
                       "termination threshold)"));
  f.add(cli.add_option(
      "--gain-radius", simplify.gain_radius,
      "Gain samples within this distance (m) of a dead-end wedge "
      "count as its surroundings"));
  f.add(
      cli.add_option("--dead-end-keep", simplify.dead_end_keep,
                     "A dead-end wedge stops this far (cells of arc) short of "
                     "its neighbour"));
  f.add(cli.add_option(
      "--trisector-reach", simplify.trisector_reach,
      "Arc length (m) of a trisector's separatrices that must be "
      "collision-free (the paper's docking distance 0.5 m)"));
  f.add(cli.add_option("--trisector-attempts", simplify.trisector_attempts,
                       "Target positions tried per trisector at most"));
  f.add(cli.add_option("--max-move", simplify.max_move,
                       "Longest move of a degenerate point (m)"));
  f.add(cli.add_option("--max-rounds", simplify.max_rounds,
                       "Rounds of graph extraction and edits at most"));
  f.add(cli.add_option(
      "--initial-margin", simplify.edit.initial_margin,
      "Margin (cells) of the first edit region around the points"));
  f.add(cli.add_option("--margin-step", simplify.edit.margin_step,
                       "Cells added to the region's margin per retry"));
  f.add(cli.add_option("--max-iterations", simplify.edit.max_iterations,
                       "Regions tried per edit at most (growing the region)"));
  f.add(cli.add_option(
      "--landing-tolerance", simplify.edit.landing_tolerance,
      "A moved point must land this close (cells) to its target"));
  f.add(cli.add_option("--warp-front", simplify.edit.warp_front,
                       "Ramp (cells) of the move warp ahead of the target"));
  f.add(
      cli.add_option("--warp-side", simplify.edit.warp_side,
                     "Smallest ramp (cells) of the move warp across the move"));
  return f;
}

StageFlags add_octree_options(CLI::App& cli, OctreeParams& octree,
                              Spelling spelling) {
  PrefixedAdder a(cli, "octree-", spelling);
  a.option("resolution", octree.resolution,
           "OctoMap leaf size, the occupancy resolution (m)", "voxel");
  a.option("max-range", octree.max_range,
           "OctoMap maxrange (m): longer rays only clear free space; < 0: "
           "the camera's max_range, 0: unlimited");
  a.option("prob-hit", octree.prob_hit,
           "OctoMap sensor model P(occupied | hit) (probHit)");
  a.option("prob-miss", octree.prob_miss,
           "OctoMap sensor model P(occupied | miss) (probMiss)");
  a.option("clamp-min", octree.clamp_min,
           "OctoMap lower clamping threshold (clampingThresMin, probability)");
  a.option("clamp-max", octree.clamp_max,
           "OctoMap upper clamping threshold (clampingThresMax, probability)");
  return a.flags();
}

StageFlags add_tsdf_options(CLI::App& cli, TsdfOptions& tsdf,
                            Spelling spelling) {
  PrefixedAdder a(cli, "tsdf-", spelling);
  a.option("voxel-size", tsdf.voxel_size, "TSDF voxel edge (m)", "tsdf-voxel");
  a.option("truncation", tsdf.truncation,
           "Truncation distance of the signed distance (m)");
  a.option("min-depth", tsdf.min_depth,
           "Nearest z-depth fused (m); nearer pixels are ignored");
  a.option("max-depth", tsdf.max_depth,
           "Farthest z-depth fused (m); farther pixels are ignored");
  return a.flags();
}

StageFlags add_interp_options(CLI::App& cli, InterpOptions& interp,
                              std::string& solver, Spelling spelling) {
  PrefixedAdder a(cli, "interp-", spelling);
  a.option("solver", solver,
           "spacetime solver: dct (exact, fast) or cholmod (sparse Cholesky "
           "reference, small grids)");
  a.option("alpha", interp.alpha,
           "Paper's alpha: weight of the key-frame terms (eq. 4)");
  a.option("omega-s", interp.omega_s,
           "Paper's omega_S: spatial Laplacian weight (eq. 5)");
  a.option("omega-t", interp.omega_t,
           "Paper's omega_T: temporal Laplacian weight (eq. 5)");
  return a.flags();
}

void apply_interp_words(const std::string& method, const std::string& solver,
                        const StageFlags& flags, InterpOptions& interp) {
  if (method == "spacetime")
    interp.method = InterpMethod::kSpaceTime;
  else if (method == "linear")
    interp.method = InterpMethod::kLinear;
  else
    throw Error("--interp",
                "must be spacetime or linear, got '" + method + "'");
  const std::string solver_flag =
      flags.options().empty()
          ? "--solver"
          : "--" + flags.options().front()->get_lnames().front();
  if (solver == "dct")
    interp.solver = SpaceTimeSolver::kDct;
  else if (solver == "cholmod")
    interp.solver = SpaceTimeSolver::kCholmod;
  else
    throw Error(solver_flag, "must be dct or cholmod, got '" + solver + "'");
  // An option that would be silently ignored is a usage error.
  const std::string given = flags.first_given();
  if (interp.method == InterpMethod::kLinear && !given.empty())
    throw Error(given, "only applies to --interp spacetime");
  interp.validate();
}

StageFlags add_advect_options(CLI::App& cli, PathAdvectOptions& advect,
                              Spelling spelling) {
  PrefixedAdder a(cli, "advect-", spelling);
  a.option("dock-distance", advect.dock_distance,
           "Trisector docking distance (m; paper: 0.5)");
  a.option("wedge-distance", advect.wedge_distance,
           "A wedge the pathline passes this close to ends the path (m)");
  a.option("slow-down-distance", advect.slow_down_distance,
           "Arc length over which the robot decelerates uniformly before a "
           "stop (m)");
  a.option("wall-clearance", advect.wall_clearance,
           "Nearer than this to a known wall, first move away along its "
           "normal (m; paper: 0.3)");
  a.option("look-ahead-unknown", advect.look_ahead_unknown,
           "Flag unknown space the pathline reaches within this arc length "
           "(m; paper's look-at radius: 2)");
  a.option("retreat-deadband", advect.retreat_deadband,
           "No wall retreat when the clearance is within this of the wall "
           "clearance (m)");
  a.option("branch-leave-distance", advect.branch_leave_distance,
           "Straight move along the routed branch out of a trisector (m)");
  return a.flags();
}

StageFlags add_traj_options(CLI::App& cli, TrajOptOptions& traj,
                            Spelling spelling) {
  PrefixedAdder a(cli, "traj-", spelling);
  a.option("samples", traj.samples, "S, path samples (§5.1)");
  a.option("candidates", traj.candidates,
           "C, candidate views per path sample (§6)");
  a.option("omega-v", traj.omega_v,
           "omega_V, weight of the view quality in eq. 8");
  a.option("omega-l", traj.omega_l,
           "omega_L, weight of the position second differences (1/m^2)");
  a.option("omega-a", traj.omega_a,
           "omega_A, weight of the angle second differences (1/rad^2)");
  a.option("max-speed", traj.max_speed, "v_m, maximal camera speed (m/s, §6)");
  a.option("max-angular-speed", traj.max_angular_speed_deg,
           "a_m, maximal camera angular speed (degrees/s, §6)");
  a.option("rate", traj.rate, "Camera trajectory poses per second");
  a.option("yaw-samples", traj.yaw_samples,
           "Viewing yaws tried per candidate across the workspace's yaw "
           "range");
  a.option("pitch-samples", traj.pitch_samples,
           "Viewing pitches tried per candidate across the workspace's "
           "pitch range");
  a.option("look-radius", traj.look_radius,
           "Samples within this distance (m) of unknown space the path "
           "enters look at it (§6)");
  a.option("tangents", traj.tangents,
           "Hermite tangents: paper (§5.2: along the look-at x up cross "
           "product as far as the motion runs along it, else along the "
           "motion; always the motion's speed) or central (Catmull-Rom)");
  a.flags().options().back()->check(CLI::IsMember({"paper", "central"}));
  return a.flags();
}

}  // namespace ts::app
