// topo-simplify: topological control of a key frame (§4.3; design.md §5),
// run before interpolation: cancel close wedge-trisector pairs, move sharp
// corner wedges into their corners, dead-end wedges without information
// left (with --gain) inward, and trisectors away from obstacles; every edit
// on (t11, t12) verified and undone if it fails (lib/topo/topo_simplify.h).
// Writes the edited key frame, optionally a report, and prints a summary.
//
//   topo-simplify key.tfield --map floor.yaml [--gain topo_gain.json]
//       [--robot fetch|profile.json] [--report report.json]
//       -o key_simplified.tfield

#include <iostream>

#include "common/tool.h"
#include "core/error.h"
#include "topo/topo_simplify.h"

namespace {

struct Options {
  ts::SimplifyFiles files;
  ts::SimplifyOptions simplify;

  Options() { files.robot = "fetch"; }

  void validate() const {
    if (files.robot.empty()) throw ts::Error("--robot", "must not be empty");
    simplify.validate();
  }
};

}  // namespace

int main(int argc, char** argv) {
  ts::app::Tool tool(
      "topo-simplify",
      "Topological control of a key-frame tensor field (paper §4.3), on "
      "V = (t11, t12): cancel wedge-trisector pairs with d_skel < lfs(W) + "
      "lfs(T) by Laplacian smoothing of a region grown until regular; move "
      "wedges whose separatrices meet at less than --corner-angle into their "
      "corner; with --gain, move dead-end wedges without information left "
      "inward along their separatrix; move trisectors away from obstacles "
      "until they and their separatrices are collision-free for the robot. "
      "Every edit is verified by detecting the degenerate points again and "
      "undone if it fails. Writes the edited field, a JSON report of every "
      "candidate (--report) and prints a JSON summary.");
  Options o;
  ts::SimplifyOptions& s = o.simplify;
  CLI::App& cli = tool.cli();
  cli.option_defaults()->always_capture_default();
  cli.add_option("input", o.files.input, "Key frame (.tfield, one frame)")
      ->required();
  cli.add_option("--map", o.files.map,
                 "Floor map .yaml (ROS map_server) on the field's lattice: "
                 "free, occupied and unknown space, lfs")
      ->required();
  cli.add_option("-o,--output", o.files.output, "Edited key frame (.tfield)")
      ->required();
  cli.add_option("--gain", o.files.gain,
                 "Topology graph with information gains (topo.json written by "
                 "info-gain); without it the dead-end rule is off");
  cli.add_option("--robot", o.files.robot,
                 "Robot profile (name in data/robots or a .json path): its "
                 "base radius is the trisector rule's collision radius");
  cli.add_option("--report", o.files.report,
                 "Report (.json): every candidate, its rule, numbers, region "
                 "and why it was done or refused");
  cli.add_flag("!--no-cancel", s.cancel, "Do not cancel pairs (rule d)");
  cli.add_flag("!--no-corner", s.corner, "Do not move corner wedges (rule a)");
  cli.add_flag("!--no-trisector", s.trisector,
               "Do not move trisectors away from obstacles (rule c)");
  cli.add_option("--corner-angle", s.corner_angle,
                 "A wedge whose two separatrices meet at less than this "
                 "(degrees) sits in a sharp corner (paper: 90)");
  cli.add_option("--corner-margin", s.corner_margin,
                 "The walls at the corner's apex must also meet at less than "
                 "--corner-angle minus this (degrees), so rasterised right "
                 "angles never count as sharp");
  cli.add_option("--corner-clearance", s.corner_clearance,
                 "A corner wedge stops this far (cells) from the nearest "
                 "occupied cell centre");
  cli.add_option("--gain-threshold", s.gain_threshold,
                 "Gain below which no information is left (the paper's "
                 "termination threshold)");
  cli.add_option("--gain-radius", s.gain_radius,
                 "Gain samples within this distance (m) of a dead-end wedge "
                 "count as its surroundings");
  cli.add_option("--dead-end-keep", s.dead_end_keep,
                 "A dead-end wedge stops this far (cells of arc) short of "
                 "its neighbour");
  cli.add_option("--trisector-reach", s.trisector_reach,
                 "Arc length (m) of a trisector's separatrices that must be "
                 "collision-free (the paper's docking distance 0.5 m)");
  cli.add_option("--trisector-attempts", s.trisector_attempts,
                 "Target positions tried per trisector at most");
  cli.add_option("--max-move", s.max_move,
                 "Longest move of a degenerate point (m)");
  cli.add_option("--max-rounds", s.max_rounds,
                 "Rounds of graph extraction and edits at most");
  cli.add_option("--initial-margin", s.edit.initial_margin,
                 "Margin (cells) of the first edit region around the points");
  cli.add_option("--margin-step", s.edit.margin_step,
                 "Cells added to the region's margin per retry");
  cli.add_option("--max-iterations", s.edit.max_iterations,
                 "Regions tried per edit at most (growing the region)");
  cli.add_option("--landing-tolerance", s.edit.landing_tolerance,
                 "A moved point must land this close (cells) to its target");
  cli.add_option("--warp-front", s.edit.warp_front,
                 "Ramp (cells) of the move warp ahead of the target");
  cli.add_option("--warp-side", s.edit.warp_side,
                 "Smallest ramp (cells) of the move warp across the move");
  cli.add_option("--zero-tolerance", s.topology.detection.zero_tolerance,
                 "Values below this fraction of the frame's largest |T| are "
                 "exact zeros (detection)");
  cli.add_option("--merge-radius", s.topology.detection.merge_radius,
                 "Same-type points closer than this (cells) merge into one "
                 "higher-order point (detection)");
  return tool.main(
      argc, argv, [&] { o.validate(); },
      [&] {
        std::cout << ts::simplify_topology_file(o.files, o.simplify,
                                                tool.provenance())
                  << '\n';
      });
}
