// field-build: the key-frame tensor field of a floor map (§4.1 of the paper,
// design.md §5): boundary constraints by farthest-point sampling, tangents
// from the local boundary geometry, Gaussian blend (eq. 3) stored normalised
// by the total weight (lib/field/key_frame.h). Writes a
// one-frame .tfield (and optionally the constraints as CSV) and prints its
// JSON summary.
//
//   field-build floor.yaml -o key.tfield [--constraints c.csv]

#include <iostream>

#include "common/stage_options.h"
#include "common/tool.h"
#include "field/key_frame.h"

namespace {

struct Options {
  std::string input;        // floor map .yaml (map_server)
  std::string output;       // .tfield
  std::string constraints;  // .csv; empty: not written
  ts::KeyFrameOptions key;

  void validate() const { key.validate(); }
};

}  // namespace

int main(int argc, char** argv) {
  ts::app::Tool tool(
      "field-build",
      "Build the key-frame tensor field of a floor map (paper §4.1): occupied "
      "cells sharing an edge with free cells are the boundary; farthest-point "
      "samples of their centres at d_s are the constraints, each with the "
      "boundary tangent fitted around it; the field is the Gaussian blend of "
      "their basis tensors (eq. 3), stored divided by the total weight so "
      "that it stays defined far from every wall (|T| in [0, 1]). "
      "Writes a one-frame .tfield and prints its JSON summary.");
  Options o;
  CLI::App& cli = tool.cli();
  cli.option_defaults()->always_capture_default();
  cli.add_option("input", o.input, "Floor map .yaml (ROS map_server)")
      ->required();
  cli.add_option("-o,--output", o.output, "Key-frame tensor field (.tfield)")
      ->required();
  cli.add_option("--constraints", o.constraints,
                 "Also write the constraints (x,y,theta per line) to this "
                 ".csv");
  ts::app::add_key_frame_options(cli, o.key);
  cli.add_option("--time", o.key.time, "Time of the key frame (s)");
  return tool.main(
      argc, argv, [&] { o.validate(); },
      [&] {
        std::cout << ts::build_key_frame_file(o.input, o.output, o.constraints,
                                              o.key, tool.provenance())
                  << '\n';
      });
}
