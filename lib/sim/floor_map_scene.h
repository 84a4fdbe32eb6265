#pragma once
// Extruding a ROS map_server floor map (io/floor_map.h) into a scene: the
// map is taken as the ground truth, and the mesh is built so that the
// band rule of the scene (docs/formats.md "Scenes") gives the map back.
//
// The rule, cell by cell (the map's own grid, resolution and origin; a
// non-zero origin yaw is ignored with a warning, as read_floor_map does):
//  - occupied (value >= 100 * occupied_thresh): a wall, a box of the cell's
//    footprint from the floor to options.wall_height (0: 2.5 m). Runs of
//    occupied cells are merged into rectangles (a run in a row, extended
//    upwards while the next row has the same run), one closed prism each;
//  - free (0 <= value <= 100 * free_thresh): floor, an upward-facing
//    rectangle at z = 0 (merged the same way);
//  - unknown (-1, and the undecided values in between): nothing, no floor
//    and no wall: it stays outside the scene, as beyond the map's edge.
// The ground-truth map is the input with those three classes (0 / 100 /
// -1). The start pose lies in the free component (4-connected) holding the
// most cells (the first in row-major order on ties): its cell whose centre
// is farthest from every non-free cell and from the map's edge (the first
// in row-major order on ties), facing the axis direction with the longest
// free run. Its clearance, the exact distance from that centre to the
// nearest non-free cell's square or the map's edge, must be at least
// `robot_radius` plus one cell (a margin for the rasterised walls). The
// outline and the one room ("floor_map") are the bounding box of that
// component; area_m2 is its area. Same map and options -> same bytes.

#include <string>

#include "io/floor_map.h"
#include "sim/scene_gen.h"

namespace ts {

// `map_path` is recorded in scene.json ("plan") and names the map in
// errors. Uses options.wall_height (0: 2.5 m), robot_height and epsilon
// (recorded; walls span the whole band, so the map does not depend on
// them); the resolution is the map's own. Throws ts::Error(map_path, ...)
// when the map holds no free cell or no start pose with the clearance,
// ts::Error("--robot-radius", ...) unless robot_radius is in (0, 2] m.
Scene extrude_floor_map(const FloorMap& map, const SceneOptions& options,
                        double robot_radius, const std::string& map_path);

}  // namespace ts
