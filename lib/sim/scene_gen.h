#pragma once
// scene-gen: procedural indoor scenes and extruded HouseExpo plans for the
// simulator, with exact ground truth (docs/formats.md "Scenes"). Extruded
// map_server maps follow their own rule (sim/floor_map_scene.h).
//
// A scene is geometry in the floor frame (+z up, floor at z = 0, metres):
// the floor polygon (a mesh, so depth sensors see it), walls of 0.1-0.2 m
// standing outside the floor polygon or on the wall lines between rooms,
// doors (openings 0.8-1.0 m wide with a lintel above), no ceiling unless
// asked, and furniture made of boxes. Its ground-truth floor map marks
//  - occupied: every cell whose centre lies in the footprint of a wall or
//    furniture part overlapping the band (epsilon, robot_height] with
//    positive length (map-project's band rule with floor_z = 0), so a table
//    top at 0.75 m is an obstacle for a 1.5 m robot and only its legs are
//    for a 0.6 m one, and a shelf hung at 1.6 m is none;
//  - free: every other cell whose centre lies inside the floor polygon;
//  - unknown: outside the building.
// Same preset/plan, seed and options -> byte-identical files.

#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh.h"
#include "io/floor_map.h"
#include "io/scene_info.h"

namespace ts {

enum class ScenePreset { kSmall, kMedium, kLarge, kOffice };

// "small" | "medium" | "large" | "office"; throws ts::Error("--preset", ...)
// for anything else.
ScenePreset parse_preset(const std::string& name);
const char* preset_name(ScenePreset preset);

// What a preset promises: floor area inside the walls (m^2, furniture
// included) and the number of rooms (the office counts its corridor).
struct PresetLimits {
  double min_area_m2, max_area_m2;
  int min_rooms, max_rooms;
};
PresetLimits preset_limits(ScenePreset preset);

struct SceneOptions {
  std::uint64_t seed = 0;
  bool furnish = true;   // place furniture
  bool ceiling = false;  // add a ceiling (downward-facing) at the wall top
  // Metres; 0 = drawn from the seed: wall height in [2.5, 3.0], outer walls
  // in [0.14, 0.2], interior walls in [0.1, 0.14] (presets only; HouseExpo
  // interior walls are the plan's own). Presets round thicknesses to 2 cm
  // so that wall faces stay on the centimetre lattice.
  double wall_height = 0.0;
  double wall_thickness = 0.0;
  double inner_wall_thickness = 0.0;
  // The ground-truth floor map: band (epsilon, robot_height] above the
  // floor and cell size, metres. They change the map only, never the
  // geometry. Flat floor items (rugs, 0.015 m) are below any valid epsilon.
  double robot_height = 1.5;
  double epsilon = 0.05;
  double resolution = 0.05;

  // Throws ts::Error(option, ...) unless wall_height is 0 or in [2.2, 10]
  // (doors are 2.0-2.1 m high), thicknesses are 0 or in [0.02, 1],
  // epsilon in [0.02, robot_height), robot_height <= 1.95 (below every
  // door lintel) and resolution in [0.01, 0.5].
  void validate() const;
};

// A generated scene: its description (scene.json), mesh and ground truth.
struct Scene {
  SceneInfo info;
  TriangleMesh mesh;  // floor frame, metres
  FloorMap floor_map;
};

// A procedural scene: the outline (a rectangle or an L) is cut into rooms
// by recursive splits (apartments; some pairs of rooms merged into
// L-shaped ones) or into a corridor spine with rooms on both sides and a
// cross corridor on long floors (office). Doors sit on a random spanning
// tree of the room adjacency (plus a few more), so every room is
// reachable; furniture never covers a door's clearance (1 m each side) and
// never disconnects the free space, nor the space a robot of radius
// 0.28 m can reach. Throws ts::Error on invalid options.
Scene generate_scene(ScenePreset preset, const SceneOptions& options);

// The scene-gen tool in one call.
struct SceneGenRequest {
  std::string preset;      // one of preset / house_expo / floor_map is set
  std::string house_expo;  // plan .json path
  std::string floor_map;   // map_server .yaml path (sim/floor_map_scene.h)
  double robot_radius = 0.28;  // floor_map: the start's clearance, metres
  std::string output;               // the scene folder
  bool force = false;               // replace the files of an existing folder
  std::string mesh_format = "obj";  // "obj" or "ply"
  SceneOptions options;
  std::string provenance;  // tool, version, options (written into outputs)
};

// Writes `scene` into the folder `dir`: the mesh (scene.obj or scene.ply),
// floor.yaml + floor.pgm and scene.json, with `provenance` in each. Without
// `force` the folder must not exist or be empty: everything is written into
// a temporary folder beside it, which is then renamed into place, so a
// failure leaves nothing behind. With `force` an existing folder's files of
// those names are replaced one by one atomically (scene.json last); other
// files are left alone. Throws ts::Error(dir, ...) on an existing non-empty
// folder without force, a missing parent folder, or an output that would
// overwrite one of `inputs`.
void write_scene_folder(Scene scene, const std::string& dir, bool force,
                        const std::string& mesh_format,
                        const std::string& provenance,
                        const std::vector<std::string>& inputs);

// The JSON summary the tool prints: output, source, preset / plan, seed,
// area_m2, free_area_m2, rooms, doors, furniture, triangles, the map's
// width / height and the start pose.
std::string scene_summary(const Scene& scene, const std::string& dir);

// Generates (preset or plan), writes and summarises. Throws ts::Error on
// bad input (unknown preset, unreadable plan, existing folder, ...).
std::string run_scene_gen(const SceneGenRequest& request);

}  // namespace ts
