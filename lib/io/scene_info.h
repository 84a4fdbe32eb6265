#pragma once
// scene.json: the description of a simulated scene folder written by
// scene-gen (docs/formats.md "Scenes (scene-gen folders)"). It names the
// mesh and the ground-truth floor map beside it, and lists the geometry the
// mesh was built from: the floor outline, rooms, doors, walls and furniture,
// plus a valid start pose for exploration. Frame: the floor frame (+z up,
// floor at z = 0), metres, radians.

#include <Eigen/Core>
#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "core/pose.h"

namespace ts {

// A vertical prism: a convex footprint polygon (counter-clockwise, metres)
// extruded from z_min to z_max (metres). Walls are prisms; a furniture part
// is a prism with a rectangular footprint (a box).
struct ScenePrism {
  std::string kind;  // "outer_wall", "inner_wall", "lintel", or a part name
  std::vector<Eigen::Vector2d> footprint;
  double z_min = 0.0;
  double z_max = 0.0;
};

struct SceneRoom {
  std::string name;  // unique ("bedroom_2")
  std::string type;  // "living_room", "bedroom", "office", "corridor", ...
  // Axis-aligned boxes x_min, y_min, x_max, y_max (metres) whose union is
  // the room, measured to the wall centre lines (procedural scenes) or as
  // given by a HouseExpo plan.
  std::vector<Eigen::Vector4d> boxes;
  double area_m2 = 0.0;  // floor cells of the room not under a wall
};

// A door: an opening in an interior wall between two rooms.
struct SceneDoor {
  int room_a = 0, room_b = 0;                         // indices into rooms
  Eigen::Vector4d opening = Eigen::Vector4d::Zero();  // footprint box, metres
  double width = 0.0;   // clear width of the opening, metres
  double height = 0.0;  // metres; the lintel above it runs to the wall top
};

struct SceneFurniture {
  std::string type;  // "table", "bed", "wardrobe", ...
  int room = -1;     // index into rooms
  Eigen::Vector4d footprint = Eigen::Vector4d::Zero();  // bounding box, m
  std::vector<ScenePrism> parts;                        // boxes
};

struct SceneInfo {
  std::string provenance;  // tool, version, options
  std::string source;      // "preset", "house_expo" or "floor_map"
  std::string preset;      // small / medium / large / office, or ""
  std::string plan;  // HouseExpo plan or floor map YAML path as given, or ""
  std::string plan_id;     // HouseExpo "id", or ""
  std::uint64_t seed = 0;
  bool furnished = false;
  bool ceiling = false;
  std::string mesh_file = "scene.obj";        // beside scene.json
  std::string floor_map_file = "floor.yaml";  // beside scene.json
  // The ground-truth floor map's band (floor_z + epsilon, floor_z +
  // robot_height] with floor_z = 0, and its cell size; metres.
  double robot_height = 1.5;
  double epsilon = 0.05;
  double resolution = 0.05;
  double wall_height = 0.0;           // metres
  double outer_wall_thickness = 0.0;  // metres
  double inner_wall_thickness = 0.0;  // metres (0: none)
  double area_m2 = 0.0;       // floor inside the walls (furniture included)
  double free_area_m2 = 0.0;  // free cells of the floor map x resolution^2
  Eigen::Vector3d bbox_min = Eigen::Vector3d::Zero();  // of the mesh
  Eigen::Vector3d bbox_max = Eigen::Vector3d::Zero();
  Pose2D start;                  // a free start pose of the robot base
  double start_clearance = 0.0;  // metres to the nearest obstacle footprint
  std::vector<Eigen::Vector2d> outline;  // floor polygon, counter-clockwise
  std::vector<SceneRoom> rooms;
  std::vector<SceneDoor> doors;
  std::vector<ScenePrism> walls;
  std::vector<SceneFurniture> furniture;
};

// Writes the JSON document: keys in a fixed order, one room, door, wall or
// furniture item a line, numbers in their shortest exact form, so that the
// same scene always gives the same bytes.
void write_scene_info(std::ostream& out, const SceneInfo& scene);
void write_scene_info(const std::string& path, const SceneInfo& scene);

// Reads and validates a scene.json. Every key the writer writes is required
// ("format" must be "tensorscan-scene", "version" 1); room and door indices
// must be in range, footprints need >= 3 points, z_min <= z_max, and every
// number must be finite. Throws ts::Error(source, ...) naming the key.
SceneInfo read_scene_info(std::istream& in, const std::string& source);
SceneInfo read_scene_info(const std::string& path);

// True when `path` holds a JSON object whose "format" is
// "tensorscan-scene" (how `info` tells scene.json from other JSON files).
// Never throws.
bool is_scene_info(const std::string& path);

}  // namespace ts
