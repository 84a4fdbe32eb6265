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

#include "common/stage_options.h"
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
  ts::app::add_simplify_options(cli, s);
  ts::app::add_detection_options(cli, s.topology.detection);
  return tool.main(
      argc, argv, [&] { o.validate(); },
      [&] {
        std::cout << ts::simplify_topology_file(o.files, o.simplify,
                                                tool.provenance())
                  << '\n';
      });
}
