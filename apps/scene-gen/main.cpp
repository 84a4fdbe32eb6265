// scene-gen: procedural indoor scenes, extruded HouseExpo plans and
// extruded ROS map_server maps for the simulator, with a ground-truth floor
// map and a start pose (design.md §1, docs/formats.md "Scenes"). Prints
// the scene's JSON summary.
//
//   scene-gen --preset medium --seed 7 -o scenes/medium_7
//   scene-gen --house-expo plan.json --furnish --seed 3 -o scenes/plan
//   scene-gen --floor-map map.yaml --wall-height 2.5 -o scenes/map

#include <iostream>
#include <vector>

#include "common/tool.h"
#include "core/error.h"
#include "sim/scene_gen.h"

namespace {

struct Options {
  ts::SceneGenRequest request;
  bool furnish = false;     // --furnish (house-expo: off by default)
  bool no_furnish = false;  // --no-furnish (presets: on by default)
  // Options a floor map does not take (its grid and walls are its own).
  std::vector<CLI::Option*> not_for_maps;

  void validate() {
    if (request.preset.empty() + request.house_expo.empty() +
            request.floor_map.empty() !=
        2)
      throw ts::Error(
          "", "give exactly one of --preset, --house-expo and --floor-map");
    if (!request.floor_map.empty())
      for (const CLI::Option* opt : not_for_maps)
        if (opt->count() > 0)
          throw ts::Error(opt->get_name(),
                          "does not apply to --floor-map (the map's cells, "
                          "resolution and walls are its own)");
    if (!request.preset.empty()) ts::parse_preset(request.preset);
    if (!request.house_expo.empty() && request.options.inner_wall_thickness > 0)
      throw ts::Error("--inner-wall-thickness",
                      "applies to presets only (a HouseExpo plan's interior "
                      "walls are its own)");
    if (furnish && no_furnish)
      throw ts::Error("--furnish", "cannot be combined with --no-furnish");
    request.options.furnish = request.preset.empty() ? furnish : !no_furnish;
    if (!(request.robot_radius > 0 && request.robot_radius <= 2.0))
      throw ts::Error("--robot-radius", "must be in (0, 2] m");
    if (request.mesh_format != "obj" && request.mesh_format != "ply")
      throw ts::Error("--mesh-format", "must be obj or ply");
    request.options.validate();
  }
};

}  // namespace

int main(int argc, char** argv) {
  ts::app::Tool tool(
      "scene-gen",
      "Generate a simulated indoor scene: a procedural apartment or office "
      "(--preset), an extruded HouseExpo floor plan (--house-expo) or an "
      "extruded ROS map_server map (--floor-map). Writes "
      "SCENE_DIR with scene.obj (or .ply), the ground-truth floor map "
      "floor.yaml + floor.pgm and scene.json (rooms, doors, walls, "
      "furniture, start pose), and prints a JSON summary. Same seed and "
      "options, same bytes.");
  Options o;
  ts::SceneOptions& s = o.request.options;
  CLI::App& cli = tool.cli();
  cli.option_defaults()->always_capture_default();
  cli.add_option("--preset", o.request.preset,
                 "small (20-30 m^2, 1-2 rooms), medium (50-70 m^2, 3-5 rooms, "
                 "like the paper's scenes), large (100-200 m^2, 6-9 rooms) or "
                 "office (500-1000 m^2, corridors and many rooms)");
  cli.add_option("--house-expo", o.request.house_expo,
                 "HouseExpo plan .json to extrude (its contour is the free "
                 "floor; walls stand outside it)");
  cli.add_option("--floor-map", o.request.floor_map,
                 "ROS map_server map .yaml to extrude: occupied cells become "
                 "walls of --wall-height (0: 2.5 m), free cells floor, "
                 "unknown cells stay outside; the start pose is the cell "
                 "farthest from any non-free cell in the free component "
                 "holding the most area");
  cli.add_option("--robot-radius", o.request.robot_radius,
                 "--floor-map: the start pose needs this clearance (m) plus "
                 "one cell (0.28 = Fetch)");
  cli.add_option("-o,--output", o.request.output,
                 "Scene folder to create (must not exist or be empty)")
      ->required();
  cli.add_option("--seed", s.seed,
                 "Random seed of the layout, wall dimensions and furniture "
                 "(0 to 2^64 - 1)")
      ->check(CLI::NonNegativeNumber);
  o.not_for_maps.push_back(
      cli.add_flag("--furnish", o.furnish,
                   "Place furniture (the default for presets; off for "
                   "--house-expo unless given)"));
  o.not_for_maps.push_back(
      cli.add_flag("--no-furnish", o.no_furnish, "No furniture (presets)"));
  o.not_for_maps.push_back(cli.add_flag(
      "--ceiling", s.ceiling,
      "Add a ceiling at the wall top (the paper's scenes have none)"));
  cli.add_option("--wall-height", s.wall_height,
                 "Wall height (m); 0 = drawn from the seed in [2.5, 3.0] "
                 "(--floor-map: 2.5)");
  o.not_for_maps.push_back(
      cli.add_option("--wall-thickness", s.wall_thickness,
                     "Outer wall thickness (m); 0 = drawn in [0.14, 0.2]"));
  o.not_for_maps.push_back(
      cli.add_option("--inner-wall-thickness", s.inner_wall_thickness,
                     "Interior wall thickness of presets (m); 0 = drawn in "
                     "[0.1, 0.14]"));
  cli.add_option("--robot-height", s.robot_height,
                 "Top of the ground-truth map's band above the floor (m), as "
                 "map-project's --robot-height: 1.5 = Fetch with its torso "
                 "raised, so table tops are obstacles");
  cli.add_option("--epsilon", s.epsilon,
                 "Floor tolerance of the band (m), as map-project's "
                 "--epsilon; at least 0.02 so rugs stay floor");
  o.not_for_maps.push_back(
      cli.add_option("--resolution", s.resolution,
                     "Cell size of the ground-truth floor map (m); "
                     "--floor-map keeps the map's own"));
  cli.add_option("--mesh-format", o.request.mesh_format,
                 "Mesh file: obj (scene.obj, text) or ply (scene.ply, "
                 "binary)");
  cli.add_flag("--force", o.request.force,
               "Replace the scene files of an existing folder (other files "
               "are kept)");
  return tool.main(
      argc, argv, [&] { o.validate(); },
      [&] {
        o.request.provenance = tool.provenance();
        std::cout << ts::run_scene_gen(o.request) << '\n';
      });
}
