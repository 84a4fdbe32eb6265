#pragma once
// Extruding a HouseExpo floor plan (io/house_expo.h) into a scene.
//
// The plan's contour is the free floor: walls of options.wall_thickness
// (0: drawn from the seed in [0.14, 0.2] m) stand OUTSIDE it
// (walls_outside of sim/scene_geometry.h), from the floor to the wall
// height, so the free area of the ground-truth map is the contour's area up
// to the rasterisation of its boundary. Interior walls are the contour's own
// slits (HouseExpo draws them that way); no walls are added from the room
// boxes, which overlap each other and the walls. Rooms are the plan's boxes
// (name = category + index); a floor cell belongs to the first box holding
// its centre. Doors are not modelled (the plan has none). With
// options.furnish, furniture is placed per room box by the room's category,
// inside the contour, by the rules of generate_scene.

#include <string>

#include "io/house_expo.h"
#include "sim/scene_gen.h"

namespace ts {

// `plan_path` is recorded in scene.json and names the plan in errors.
// Throws ts::Error(plan_path, ...) when the contour cannot be triangulated
// or holds no free pose with 0.5 m clearance, and on invalid options
// (options.inner_wall_thickness must be 0: the plan has its own).
Scene extrude_house_expo(const HouseExpoPlan& plan, const SceneOptions& options,
                         const std::string& plan_path);

}  // namespace ts
