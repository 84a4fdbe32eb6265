#pragma once
// One registration per stage options struct (issue 14 item 8, as COLMAP's
// option manager): the stage tool and explore add a stage's flags through
// the same function, so that a flag's help text and the struct field it
// sets are the same wherever it appears, and explore's --print-config lines
// for those flags are valid options of the stage tool.
//
// Each function adds the flags to `cli` bound to the struct's fields (the
// struct's current values are the defaults shown) and returns them as a
// StageFlags, which can say later which were given. Flags a tool adds
// itself (inputs, outputs, --time) are not included.
//
// Spelling. The key-frame, detection, topology and simplification flags
// have one name everywhere (no two of them collide). The OctoMap, TSDF,
// interpolation, advection and traj-opt flags would collide inside explore
// (--resolution, --voxel-size, --step, --samples, ...), so explore takes
// them with the stage's prefix (--octree-, --tsdf-, --interp-, --advect-,
// --traj-) and the stage tool takes both its short name and the prefixed
// one: `map-build --octree-prob-hit 0.8` is `map-build --prob-hit 0.8`,
// which is what explore's --print-config and its step log (steps.mk) say.
//
// Every flag registered here takes its last value when given twice, so the
// replay Makefile can put a user's flags after the logged ones.

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "camera/traj_opt.h"
#include "field/key_frame.h"
#include "field/space_time.h"
#include "map/map_build.h"
#include "plan/path_advect.h"
#include "recon/tsdf_fusion.h"
#include "topo/topo_graph.h"
#include "topo/topo_simplify.h"

namespace ts::app {

// Which names a prefixed group gets (see Spelling above).
enum class Spelling {
  kStage,    // the stage tool: --resolution and --octree-resolution
  kExplore,  // explore: --octree-resolution only
};

// The options one registration added, in registration order.
class StageFlags {
 public:
  void add(CLI::Option* option);
  void append(const StageFlags& other);
  const std::vector<CLI::Option*>& options() const { return options_; }
  // The flags given on the command line as the stage tool takes them,
  // space separated: "--name value" for an option (its last value), "--name"
  // for a flag, with each option's first long name ("--ds 0.35 --no-repair").
  // Empty when none was given. Throws ts::Error("--name", ...) for a value
  // that is not a plain word (letters, digits, . + - , : _), which the step
  // log could not carry through make and the shell unquoted.
  std::string given() const;
  // The first long name of the first option given, or "" (usage checks).
  std::string first_given() const;

 private:
  std::vector<CLI::Option*> options_;
};

// field-build: --resolution, --ds, --sigma, --margin, --tangent-radius,
// --cutoff, --min-coherence, --corner-own-wall, --snap-tolerance,
// --snap-min-length.
StageFlags add_key_frame_options(CLI::App& cli, KeyFrameOptions& key);

// Degenerate-point detection (topo-extract, topo-simplify, path-advect):
// --zero-tolerance, --merge-radius.
StageFlags add_detection_options(CLI::App& cli, DetectionOptions& detection);

// topo-extract, besides detection: --step, --capture-radius, --max-length,
// --polyline-spacing, --duplicate-tolerance, --no-repair.
StageFlags add_topology_options(CLI::App& cli, TopologyOptions& topology);

// topo-simplify's rules and edits (detection not included): --no-cancel,
// --no-corner, --no-trisector, --corner-angle, --corner-margin,
// --corner-clearance, --gain-threshold, --gain-radius, --dead-end-keep,
// --trisector-reach, --trisector-attempts, --max-move, --max-rounds,
// --initial-margin, --margin-step, --max-iterations, --landing-tolerance,
// --warp-front, --warp-side.
StageFlags add_simplify_options(CLI::App& cli, SimplifyOptions& simplify);

// map-build's OctoMap (prefix octree-): --resolution, --max-range,
// --prob-hit, --prob-miss, --clamp-min, --clamp-max. explore also takes
// its older name --voxel for --octree-resolution.
StageFlags add_octree_options(CLI::App& cli, OctreeParams& octree,
                              Spelling spelling);

// recon-fuse's TSDF (prefix tsdf-): --voxel-size, --truncation,
// --min-depth, --max-depth. explore also takes its older name --tsdf-voxel
// for --tsdf-voxel-size. explore's defaults are its own (coarser, see
// ExploreOptions), so only the names and help texts are shared.
StageFlags add_tsdf_options(CLI::App& cli, TsdfOptions& tsdf,
                            Spelling spelling);

// field-interp's space-time solve (prefix interp-): --solver (dct or
// cholmod, into `solver`), --alpha, --omega-s, --omega-t. The method
// (--interp), K and the time step are the caller's.
StageFlags add_interp_options(CLI::App& cli, InterpOptions& interp,
                              std::string& solver, Spelling spelling);
// Sets interp.method and interp.solver from the words given ("spacetime" /
// "linear", "dct" / "cholmod") and validates. Throws ts::Error("--interp" or
// the solver flag, ...) for another word, and for a space-time flag of
// `flags` given with the linear method (it would be ignored).
void apply_interp_words(const std::string& method, const std::string& solver,
                        const StageFlags& flags, InterpOptions& interp);

// path-advect's advection rules (prefix advect-): --dock-distance,
// --wedge-distance, --slow-down-distance, --wall-clearance,
// --look-ahead-unknown, --retreat-deadband, --branch-leave-distance. Speed,
// frames, RK4 step, radius and the known-space rule are the caller's.
StageFlags add_advect_options(CLI::App& cli, PathAdvectOptions& advect,
                              Spelling spelling);

// traj-opt's optimisation (prefix traj-): --samples, --candidates,
// --omega-v, --omega-l, --omega-a, --max-speed, --max-angular-speed,
// --rate, --yaw-samples, --pitch-samples, --look-radius, --tangents. The
// ablations --fixed-camera and --no-smoothing are the caller's (explore's
// also change the start zone and the loop).
StageFlags add_traj_options(CLI::App& cli, TrajOptOptions& traj,
                            Spelling spelling);

}  // namespace ts::app
