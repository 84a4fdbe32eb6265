// info-gain: the information gain of the topology graph's edges (§4.2,
// docs/design.md §5): the entropy of the OctoMap's voxels (unknown = 1 bit,
// known = 0, voxels above the robot's height known), the quality of the
// views a robot has at points along each edge (rays marched through a
// dense voxel copy, weighted by scanning distance and slope, normalised by
// a fully unknown world), the point gain as the best view, the edge gain
// as the mean along the edge and its cost 1 / gain (lib/map/info_gain.h).
// Writes the graph with gains and prints a JSON summary.
//
//   info-gain map.ot topo.json [--robot fetch] -o topo_gain.json

#include <iostream>

#include "common/tool.h"
#include "core/error.h"
#include "map/info_gain.h"

namespace {

struct Options {
  std::string map;     // OctoMap .ot / .bt (floor frame)
  std::string topo;    // topo.json
  std::string output;  // topo.json with gains
  std::string robot = "fetch";
  ts::InfoGainOptions gain;

  void validate() const {
    if (robot.empty()) throw ts::Error("--robot", "must not be empty");
    gain.validate();
  }
};

}  // namespace

int main(int argc, char** argv) {
  ts::app::Tool tool(
      "info-gain",
      "Information gain of the topology graph's edges (paper §4.2): per "
      "sample along each edge the best view quality over the robot's "
      "candidate views (yaws all around; heights and pitches across the "
      "arm workspace for an eye-in-hand robot), the edge's mean gain and "
      "its cost c(e) = 1 / mean gain (capped at 1e6 for zero gain). Writes "
      "the graph with gains and prints its JSON summary.");
  Options o;
  CLI::App& cli = tool.cli();
  cli.option_defaults()->always_capture_default();
  cli.add_option("map", o.map, "OctoMap (.ot or .bt), floor frame")->required();
  cli.add_option("topo", o.topo, "Topology graph (topo.json)")->required();
  cli.add_option("-o,--output", o.output, "Topology graph with gains (.json)")
      ->required();
  cli.add_option("--robot", o.robot,
                 "Robot profile: a built-in name (fetch, turtlebot) or a "
                 "profile .json; its camera profile gives intrinsics and "
                 "range");
  cli.add_option("--camera", o.gain.camera,
                 "Camera profile (kinect-v1, tum-fr1, tum-fr2, tum-fr3, "
                 "icl-nuim or a .json file) instead of the robot's");
  cli.add_option("--robot-height", o.gain.robot_height,
                 "Voxels above this height (m over the floor) are known "
                 "(paper: parts above the robot); 0: the profile's height");
  cli.add_option("--floor-z", o.gain.view.floor_z,
                 "Height of the floor in the map's frame (m)");
  cli.add_option("--margin", o.gain.view.margin,
                 "Unknown space around the map's bounding box that views see "
                 "into (m)");
  cli.add_option("--ray-columns", o.gain.view.ray_columns,
                 "Rays per view across the image (reduced ray grid)");
  cli.add_option("--ray-rows", o.gain.view.ray_rows,
                 "Rays per view down the image (reduced ray grid)");
  cli.add_option("--sample-spacing", o.gain.sample_spacing,
                 "Arc length between gain samples along an edge (m)");
  cli.add_option("--yaws", o.gain.yaws,
                 "Yaw samples all around at each point (the base can turn)");
  cli.add_option("--heights", o.gain.heights,
                 "Camera heights across the arm workspace (eye-in-hand only)");
  cli.add_option("--pitches", o.gain.pitches,
                 "Camera pitches across the arm workspace (eye-in-hand only)");
  return tool.main(
      argc, argv, [&] { o.validate(); },
      [&] {
        std::cout << ts::info_gain_file(o.map, o.topo, o.output, o.robot,
                                        o.gain, tool.provenance())
                  << '\n';
      });
}
