// map-project: projects an OctoMap onto the floor as a 2D occupancy map
// (ROS map_server YAML + PGM), design.md §5. Prints the map's JSON summary.
//
//   map-project map.ot [--floor auto | --floor-z Z] -o floor.yaml

#include <iostream>

#include "common/tool.h"
#include "core/error.h"
#include "core/parse.h"
#include "map/floor_projection.h"

namespace {

struct Options {
  std::string input;   // .ot / .bt in the floor frame (z up, floor at floor_z)
  std::string output;  // .yaml; the .pgm goes beside it
  std::string bounds;  // "min_x,min_y,max_x,max_y" metres; empty: tree bbox
  std::string floor = "given";  // "given" (--floor-z) or "auto"
  ts::ProjectionOptions projection;

  void validate() {
    if (floor != "given" && floor != "auto")
      throw ts::Error("--floor",
                      "must be 'given' or 'auto', got '" + floor + "'");
    projection.floor_auto = floor == "auto";
    projection.floor_estimate.validate();
    if (!bounds.empty()) {
      const auto b = ts::parse_double_list(bounds, "--bounds",
                                           "min_x,min_y,max_x,max_y", 4);
      projection.bounds = Eigen::Vector4d(b[0], b[1], b[2], b[3]);
    }
    projection.validate();
  }
};

}  // namespace

int main(int argc, char** argv) {
  ts::app::Tool tool("map-project",
                     "Project an OctoMap (floor frame) onto the floor: a cell "
                     "is occupied if an occupied voxel overlaps the band "
                     "(floor-z + epsilon, robot-height], free if the band of "
                     "its column was observed free, unknown otherwise. Writes "
                     "a ROS map_server map (YAML + PGM) and prints its JSON "
                     "summary, whose \"floor\" object says which floor and "
                     "epsilon were used. --floor auto fits the floor plane "
                     "(RANSAC on the occupied voxel centres: the lowest "
                     "large near-horizontal plane) and takes epsilon from "
                     "its spread; with a given floor the tool warns when "
                     "most occupied cells are only low obstacles.");
  Options o;
  CLI::App& cli = tool.cli();
  cli.option_defaults()->always_capture_default();
  cli.add_option("input", o.input, "OctoMap .ot or .bt (floor frame, metres)")
      ->required();
  cli.add_option("-o,--output", o.output,
                 "Floor map .yaml (the .pgm is written beside it)")
      ->required();
  cli.add_option("--floor-z", o.projection.floor_z,
                 "Height of the floor in the map frame (m)");
  CLI::Option* floor = cli.add_option(
      "--floor", o.floor,
      "given: the floor is at --floor-z; auto: estimate it instead (height, "
      "tilt, inlier spread in the summary; --floor-z is then not used) and "
      "raise epsilon to the floor's spread + one voxel unless --epsilon is "
      "given");
  floor->check(CLI::IsMember({"given", "auto"}));
  CLI::Option* epsilon = cli.add_option(
      "--epsilon", o.projection.epsilon,
      "Paper's floor tolerance epsilon: voxels up to floor-z + "
      "epsilon are floor, not obstacles (m; default one voxel of "
      "the default 0.05 m octree; with --floor auto the lower bound of the "
      "estimated one)");
  cli.add_option("--floor-max-tilt", o.projection.floor_estimate.max_tilt_deg,
                 "--floor auto: steepest plane that counts as a floor (deg)");
  cli.add_option("--floor-band", o.projection.floor_estimate.distance_threshold,
                 "--floor auto: RANSAC inlier band, +- metres around the "
                 "plane (0: two voxels)");
  cli.add_option("--robot-height", o.projection.robot_height,
                 "Top of the height band, metres above --floor-z; voxels above "
                 "it are ignored. "
                 "1.5 = the Fetch robot with its torso raised (about 1.1 m "
                 "lowered), so table and counter tops (0.7-1.0 m) and shelves "
                 "the robot could hit are obstacles");
  cli.add_option("--resolution", o.projection.resolution,
                 "2D cell size (m), the paper's grid resolution");
  cli.add_option("--bounds", o.bounds,
                 "min_x,min_y,max_x,max_y of the map (m); default: the "
                 "octree's bounding box grown by --margin. Snapped outwards "
                 "to multiples of the resolution");
  cli.add_option("--margin", o.projection.margin,
                 "Added around the default bounds (m)");
  return tool.main(
      argc, argv,
      [&] {
        o.projection.epsilon_given = epsilon->count() > 0;
        o.validate();
      },
      [&] {
        std::cout << ts::project_floor_file(o.input, o.output, o.projection,
                                            tool.provenance())
                  << '\n';
      });
}
