// topo-extract: the topological skeleton of one frame of a tensor field
// (§4.2, §6; design.md §5): degenerate points (wedges, trisectors) as nodes,
// separatrices traced over the major eigenvector field as edges, open edges
// into unknown space, missed connections repaired by free-space shortest
// paths (lib/topo/topo_graph.h). Writes topo.json and prints its summary.
//
//   topo-extract seq.tfield [--frame N] --map floor.yaml -o topo.json

#include <iostream>

#include "common/stage_options.h"
#include "common/tool.h"
#include "core/error.h"
#include "core/parse.h"
#include "topo/topo_graph.h"
#include "topo/vector_topology.h"

namespace {

struct Options {
  std::string input;   // .tfield (key frame or sequence)
  std::string map;     // floor map .yaml (map_server)
  std::string output;  // topo.json
  int frame = -1;      // -1: the last frame
  ts::TopologyOptions topo;

  void validate() const {
    if (frame < -1) throw ts::Error("--frame", "must be >= 0 (or -1: last)");
    topo.validate();
  }
};

}  // namespace

int main(int argc, char** argv) {
  ts::app::Tool tool(
      "topo-extract",
      "Extract the topology graph of one frame of a tensor field (paper "
      "§4.2, §6): degenerate points from the winding of the doubled angle "
      "and the bilinear solve on every dual cell (robust to exact zeros by "
      "simulation of simplicity), classified from the Jacobian; separatrices "
      "traced by RK4 over the major eigenvectors, ending at a degenerate "
      "point, an obstacle, unknown space (open edges), the border, a loop or "
      "the length limit; components joined by free-space shortest paths. "
      "Writes topo.json and prints its JSON summary.");
  Options o;
  CLI::App& cli = tool.cli();
  cli.option_defaults()->always_capture_default();
  cli.add_option("input", o.input,
                 "Tensor field (.tfield), or a vector field (.vfield of "
                 "field-build --kind potential|gradient: its critical points "
                 "and the separatrices of its saddles)")
      ->required();
  cli.add_option("--map", o.map,
                 "Floor map .yaml (ROS map_server): free, occupied and "
                 "unknown space")
      ->required();
  cli.add_option("-o,--output", o.output, "Topology graph (.json)")->required();
  cli.add_option("--frame", o.frame,
                 "Frame of the field to analyse (0-based; -1: the last, the "
                 "current key frame)");
  ts::app::add_detection_options(cli, o.topo.detection);
  ts::app::add_topology_options(cli, o.topo);
  cli.add_flag("--medial-axis", o.topo.medial_axis,
               "Also write the medial axis of the free space (thinning of the "
               "free cells, with the distance to the nearest obstacle)");
  return tool.main(
      argc, argv, [&] { o.validate(); },
      [&] {
        if (ts::file_extension(o.input) == ".vfield")
          std::cout << ts::extract_vector_topology_file(o.input, o.map,
                                                        o.output, o.topo.trace,
                                                        tool.provenance())
                    << '\n';
        else
          std::cout << ts::extract_topology_file(o.input, o.frame, o.map,
                                                 o.output, o.topo,
                                                 tool.provenance())
                    << '\n';
      });
}
