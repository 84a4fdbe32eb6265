#pragma once
// HouseExpo floor plans (JSON; docs/formats.md "HouseExpo plans"): the input
// of `scene-gen --house-expo`. A plan is one closed contour polygon `verts`
// (metres) bounding the free floor of a house, with its interior walls
// drawn as narrow slits of the contour, and optional labelled room boxes.

#include <Eigen/Core>
#include <istream>
#include <string>
#include <vector>

namespace ts {

struct HouseExpoRoom {
  std::string category;  // the room_category key ("Bedroom", ...)
  Eigen::Vector4d box;   // x_min, y_min, x_max, y_max in metres
};

struct HouseExpoPlan {
  std::string id;  // "id" ("" when absent)
  // The contour, counter-clockwise (reordered if the file runs clockwise),
  // without a repeated closing vertex or repeated consecutive vertices.
  // Metres, in the plan's frame (used as the floor frame).
  std::vector<Eigen::Vector2d> contour;
  // Every box of every category, categories in file order.
  std::vector<HouseExpoRoom> rooms;
  int room_num = -1;  // "room_num" as stored (-1 when absent); informative
};

// Parses a plan. `verts` is required: an array of at least three [x, y]
// pairs of finite numbers forming a simple polygon (no two edges cross or
// touch except neighbours at their shared vertex) with non-zero area.
// `room_category` (optional) maps names to arrays of [x1, y1, x2, y2] boxes
// with x1 < x2 and y1 < y2; `id` (optional) is a string; `room_num`
// (optional) a whole number >= 0. Other keys (bbox, ...) are ignored. Throws
// ts::Error(source, ...) naming the key and what is wrong.
HouseExpoPlan read_house_expo(std::istream& in, const std::string& source);
HouseExpoPlan read_house_expo(const std::string& path);

// Signed area of a polygon (shoelace), positive when counter-clockwise.
// Square metres for a contour in metres.
double polygon_signed_area(const std::vector<Eigen::Vector2d>& polygon);

}  // namespace ts
