// field-build: the key-frame tensor field of a floor map (§4.1 of the paper,
// design.md §5): boundary constraints by farthest-point sampling, tangents
// from the local boundary geometry, Gaussian blend (eq. 3) stored normalised
// by the total weight (lib/field/key_frame.h). Writes a
// one-frame .tfield (and optionally the constraints as CSV) and prints its
// JSON summary.
//
//   field-build floor.yaml -o key.tfield [--constraints c.csv]

#include <iostream>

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
  cli.add_option("--resolution", o.key.resolution,
                 "Field cell size (m); 0: the map's resolution");
  cli.add_option("--ds", o.key.ds,
                 "Paper's sampling distance d_s of the farthest-point "
                 "sampling of the boundary (m)");
  cli.add_option("--sigma", o.key.sigma,
                 "Paper's Gaussian band width sigma of eq. 3 (m); 0: 2.5 d_s");
  cli.add_option("--margin", o.key.margin,
                 "Field grid margin around the map on every side (m, rounded "
                 "up to whole cells)");
  cli.add_option("--tangent-radius", o.key.tangent_radius,
                 "Radius of the boundary neighbourhood the tangent is fitted "
                 "to (m); 0: 2 d_s");
  cli.add_option("--cutoff", o.key.cutoff,
                 "Skip terms whose squared distance exceeds the nearest "
                 "constraint's by more than this many sigma^2");
  cli.add_option("--min-coherence", o.key.min_coherence,
                 "A boundary sample becomes a constraint only if its tangent "
                 "fit has at least this coherence (lambda1 - lambda2) / "
                 "(lambda1 + lambda2) in [0, 1] (isolated specks have 0)");
  cli.add_flag("--corner-own-wall", o.key.corner_own_wall,
               "At a corner, give each boundary sample the tangent of its own "
               "wall instead of the local fit that turns through the corner "
               "(the default keeps the field generic at corners)");
  cli.add_option("--snap-tolerance", o.key.snap_tolerance_deg,
                 "Give line tangents within this many degrees (mod 90) of a "
                 "dominant wall orientation of the map exactly that "
                 "orientation, so perpendicular walls get exactly "
                 "perpendicular tangents and the field turns with the room "
                 "(degrees, at most 10; 0: no snap)");
  cli.add_option("--snap-min-length", o.key.snap_min_length,
                 "Wall length (m) of line samples a dominant orientation "
                 "needs at least");
  cli.add_option("--time", o.key.time, "Time of the key frame (s)");
  return tool.main(
      argc, argv, [&] { o.validate(); },
      [&] {
        std::cout << ts::build_key_frame_file(o.input, o.output, o.constraints,
                                              o.key, tool.provenance())
                  << '\n';
      });
}
