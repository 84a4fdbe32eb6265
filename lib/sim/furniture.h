#pragma once
// The furniture catalogue of scene-gen: every item is a set of boxes in the
// item's own frame, in whole centimetres. u runs along the wall the item
// stands against (0..w), v away from it into the room (0..d), z up from the
// floor. Free-standing items use the same frame with any of the four
// orientations.
//
// Heights are those of real furniture, so some items stand taller than a
// 1.5 m robot (wardrobes, bookshelves, fridges, pillars), most are lower
// (beds, sofas, tables at 0.72-0.78 m on legs, cabinets), a rug lies flat
// (0.01 m, below the floor tolerance) and a shelf hung over a desk floats
// at 1.60-1.63 m (above the robot: not an obstacle in the floor map).

#include <string>
#include <vector>

#include "sim/random.h"

namespace ts {

struct ItemPart {
  std::string kind;            // "leg", "top", "seat", "body", "board", ...
  int u0, v0, z0, u1, v1, z1;  // centimetres, item frame, u0 < u1 ...
};

struct ItemSpec {
  std::string type;
  int w = 0;  // extent along u, centimetres (the bounding box of the parts)
  int d = 0;  // extent along v, centimetres
  bool against_wall = true;  // its v = 0 side must stand against a wall
  std::vector<ItemPart> parts;
};

// A random instance of `type` ("table", "desk", "lounge", "sofa", "bed",
// "single_bed", "wardrobe", "bookshelf", "cabinet", "tv_stand", "counter",
// "fridge", "bathtub", "vanity", "pillar", "plant", "table_small",
// "desk_pair", "meeting_table"). `wall_height_cm` bounds pillars and wall
// cabinets. Throws ts::Error("", ...) for an unknown type.
ItemSpec make_item(const std::string& type, Rng& rng, int wall_height_cm);

// The items to try in a room of furniture set `set` ("living_room",
// "bedroom", "kitchen", "bathroom", "study", "dining_room", "studio",
// "office", "open_office", "meeting_room", "toilet", "storage", "corridor",
// "room") with `area_m2` of floor, most important first. An entry "a|b"
// means: try a, and b if a does not fit.
std::vector<std::string> furniture_list(const std::string& set, double area_m2,
                                        Rng& rng);

}  // namespace ts
