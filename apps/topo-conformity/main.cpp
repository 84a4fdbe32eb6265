// topo-conformity: the topological conformity of a field's skeleton (a
// topo.json of topo-extract, of a .tfield or a .vfield) to the medial axis
// of the ground-truth free floor, by skeleton path similarity (Bai &
// Latecki 2008; lib/eval/skeleton_similarity.h, design.md §6). Prints a
// JSON summary (and writes it with -o).
//
//   topo-conformity topo.json --map truth.yaml [-o conformity.json]

#include <iostream>

#include "common/tool.h"
#include "core/error.h"
#include "eval/skeleton_similarity.h"

namespace {

struct Options {
  std::string topology;
  std::string map;
  std::string output;
  ts::MedialAxisOptions axis;
  ts::PathSimilarityOptions similarity;
  void validate() const {
    if (similarity.samples < 2) throw ts::Error("--samples", "must be >= 2");
    if (!(similarity.alpha >= 0.0)) throw ts::Error("--alpha", "must be >= 0");
    if (!(axis.prune_factor >= 0.0)) throw ts::Error("--prune", "must be >= 0");
  }
};

}  // namespace

int main(int argc, char** argv) {
  ts::app::Tool tool(
      "topo-conformity",
      "Topological conformity of a topology graph (topo.json) to the medial "
      "axis of a ground-truth floor map: both as pixel skeletons on the "
      "map's grid with the maximal-disc radii, the medial axis pruned of "
      "branches shorter than --prune times their junction's radius; the "
      "shortest skeleton paths between end points sampled at --samples "
      "points (radii and length) are matched by optimal assignment, per "
      "end point and then between end points (Bai & Latecki 2008); "
      "similarity = 1 / (1 + dissimilarity), 1 for identical skeletons.");
  Options o;
  CLI::App& cli = tool.cli();
  cli.option_defaults()->always_capture_default();
  cli.add_option("topology", o.topology, "Topology graph (.json)")->required();
  cli.add_option("--map", o.map, "Ground-truth floor map .yaml")->required();
  cli.add_option("-o,--output", o.output,
                 "Also write the summary to this .json");
  cli.add_option("--samples", o.similarity.samples,
                 "M: samples along each skeleton path");
  cli.add_option("--alpha", o.similarity.alpha,
                 "Weight of the path-length term of the path distance");
  cli.add_option("--prune", o.axis.prune_factor,
                 "Medial-axis branches shorter than this times the radius "
                 "at their junction are pruned");
  return tool.main(
      argc, argv, [&] { o.validate(); },
      [&] {
        std::cout << ts::topo_conformity_file(o.topology, o.map, o.output,
                                              o.axis, o.similarity,
                                              tool.provenance())
                  << '\n';
      });
}
