#pragma once
// The steps that procedural scenes and extruded HouseExpo plans share:
// furnishing rooms and turning the geometry into a Scene (mesh, ground-truth
// floor map, areas, start pose). Used by scene_gen.cpp and house_expo.cpp.
//
// Furniture coordinates are whole centimetres (the layouts' lattice), so
// item faces never pass through a cell centre of a 0.05 m grid (centres sit
// at odd multiples of 2.5 cm) and the rasterisation has no ties.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/random.h"
#include "sim/scene_gen.h"
#include "sim/scene_geometry.h"

namespace ts {

// Everything of a scene before meshing and rasterising.
struct SceneDraft {
  Polygon2 outline;               // free floor polygon, counter-clockwise
  std::vector<ScenePrism> walls;  // wall pieces and door lintels
  std::vector<SceneRoom> rooms;   // area_m2 is filled by finish_scene
  std::vector<SceneDoor> doors;
  std::vector<SceneFurniture> furniture;
  // Boxes (x_min, y_min, x_max, y_max, metres) no furniture may cover: the
  // clearance in front of and behind each door.
  std::vector<Eigen::Vector4d> keep_clear;
  double area_m2 = 0.0;  // exact floor area inside the walls
  double wall_height = 0.0;
  double outer_wall_thickness = 0.0;
  double inner_wall_thickness = 0.0;
};

// A straight piece of wall furniture may stand against: the segment a-b
// (metres, axis-aligned, on the centimetre lattice) and the unit normal
// pointing into the room.
struct WallSide {
  Eigen::Vector2d a, b;
  Eigen::Vector2i inward;
};

// Where the furniture of one room goes.
struct FurnishRegion {
  int room = 0;     // index into SceneDraft::rooms
  std::string set;  // furniture set: "living_room", "bedroom", "office" ...
  // Each item lies inside one of these boxes (metres, centimetre lattice).
  std::vector<Eigen::Vector4d> boxes;
  std::vector<WallSide> sides;  // candidate walls to stand against
};

// Places the furniture sets of `regions` (in order) into the draft. Items
// are tried at random positions (against a wall side, backed by wall over
// their whole back, or free-standing) and kept when they (1) lie inside a
// region box and the outline, (2) overlap no wall, door clearance or other
// item, (3) keep an access zone of 0.6 m free on every side not flush with
// a wall and (4) after each room, the free space (cells inside the outline
// not covered by floor-standing walls or any furniture part above 0.02 m) and
// the space a robot of radius 0.28 m can reach still keep every part of the
// unfurnished scene's components in one component (else the room's items
// are dropped from the last until they do).
void furnish(SceneDraft& draft, const std::vector<FurnishRegion>& regions,
             Rng& rng);

// The furniture set for a HouseExpo room category ("Bedroom" -> "bedroom",
// unknown -> "room").
std::string furniture_set_for_category(const std::string& category);

// Meshes, rasterises and describes the draft: the floor (and ceiling), the
// walls and furniture parts in that order; the ground-truth map on
// scene_grid(bounding box, options.resolution, 0.25 m); free area; room
// areas (cells of the floor not under a floor-standing wall whose centre
// lies in the room's boxes, first room first); the start pose: the free
// cell with the largest clearance in room 0 (any room if room 0 has none
// with 0.5 m + one cell), facing the axis direction with the longest free
// run. `info` carries the fields the caller knows (source, preset, seed...).
// Throws ts::Error(source_name, ...) when no cell has 0.5 m of clearance.
Scene finish_scene(SceneDraft draft, const SceneOptions& options,
                   SceneInfo info, const std::string& source_name);

// 4-connected components of the cells where mask != 0, labelled 0, 1, ...
// in the row-major order of their first cell; -1 elsewhere.
std::vector<int> label_components(const Grid2D<std::int8_t>& mask);

// Distance (in cells, centre to centre) from every cell with mask != 0 to
// the nearest cell with mask == 0: OpenCV's exact Euclidean transform.
// Cells beyond the grid do not count (pad the mask to make them count).
std::vector<float> distance_cells(const Grid2D<std::int8_t>& mask);

// The axis direction (0 = +x, 1 = +y, 2 = -x, 3 = -y) with the longest run
// of cells with free_mask != 0 from cell (i0, j0); the first on ties. The
// start yaw of a scene is this times pi/2.
int longest_free_axis(const Grid2D<std::int8_t>& free_mask, int i0, int j0);

// The start cell of a map: in the 4-connected free component (free_mask !=
// 0) holding the most cells (the first in row-major order on ties), its
// cell whose centre is farthest from every non-free cell and from the
// grid's edge (the first in row-major order on ties), facing the axis
// direction with the longest free run. clearance: the exact distance
// (metres) from that centre to the nearest non-free cell's square or the
// grid's edge. cells: the component's size; [lo, hi] its bounding cells.
// Used by extrude_floor_map and mesh_floor (sim/mesh_floor.h). Throws
// ts::Error("", ...) when the mask holds no free cell.
struct FreeStart {
  int i = 0, j = 0;  // the start cell
  double yaw = 0.0;  // radians: 0, pi/2, pi or 3 pi / 2
  double clearance = 0.0;
  long cells = 0;
  Eigen::Vector2i lo = Eigen::Vector2i::Zero(), hi = Eigen::Vector2i::Zero();
};
FreeStart largest_free_start(const Grid2D<std::int8_t>& free_mask);

}  // namespace ts
