#include "io/house_expo.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/json_fields.h"
#include "io/open_input.h"

namespace ts {

namespace {

// ordered_json keeps the categories in file order.
using Json = nlohmann::ordered_json;

Eigen::Vector2d point_at(const Json& j, const std::string& where,
                         const std::string& source) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
    throw Error(source,
                where + " must be an [x, y] pair of numbers, got " + j.dump());
  const Eigen::Vector2d p(j[0].get<double>(), j[1].get<double>());
  if (!p.allFinite()) throw Error(source, where + " must be finite");
  return p;
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Orientation of c relative to the line a -> b: +1 left, -1 right, 0 on it.
int orientation(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                const Eigen::Vector2d& c) {
  const double v = cross(b - a, c - a);
  return (v > 0) - (v < 0);
}

bool on_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                const Eigen::Vector2d& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

// Closed segments a-b and c-d share at least one point.
bool segments_meet(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                   const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 != o2 && o3 != o4) return true;
  return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) ||
         (o3 == 0 && on_segment(c, d, a)) || (o4 == 0 && on_segment(c, d, b));
}

// Throws unless the closed polygon is simple: non-neighbouring edges share
// no point and neighbouring edges do not fold back onto each other.
void check_simple(const std::vector<Eigen::Vector2d>& p,
                  const std::string& source) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = p[i];
    const Eigen::Vector2d& b = p[(i + 1) % n];
    const Eigen::Vector2d& c = p[(i + 2) % n];
    if (cross(b - a, c - b) == 0.0 && (b - a).dot(c - b) < 0.0)
      throw Error(source, "verts: the contour folds back on itself at vertex " +
                              std::to_string((i + 1) % n));
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closure
      if (segments_meet(a, b, p[j], p[(j + 1) % n]))
        throw Error(source, "verts: contour edges " + std::to_string(i) +
                                " and " + std::to_string(j) +
                                " cross or touch (the contour must be one "
                                "simple polygon)");
    }
  }
}

}  // namespace

double polygon_signed_area(const std::vector<Eigen::Vector2d>& polygon) {
  double twice = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i)
    twice += cross(polygon[i], polygon[(i + 1) % n]);
  return 0.5 * twice;
}

HouseExpoPlan read_house_expo(std::istream& in, const std::string& source) {
  const Json doc = parse_json_object<Json>(in, source, "a HouseExpo plan");

  HouseExpoPlan plan;
  if (doc.contains("id")) {
    if (!doc["id"].is_string())
      throw Error(source, "key 'id' must be a string");
    plan.id = doc["id"].get<std::string>();
  }

  const auto verts = doc.find("verts");
  if (verts == doc.end())
    throw Error(source, "missing required key 'verts' (the contour polygon)");
  if (!verts->is_array())
    throw Error(source, "key 'verts' must be an array of [x, y] points");
  if (!verts->empty() && verts->front().is_array() && !verts->front().empty() &&
      verts->front().front().is_array())
    throw Error(source,
                "key 'verts' holds several polygons; expected one contour "
                "of [x, y] points");
  std::vector<Eigen::Vector2d> pts;
  for (std::size_t k = 0; k < verts->size(); ++k) {
    const Eigen::Vector2d p =
        point_at((*verts)[k], "verts[" + std::to_string(k) + "]", source);
    if (pts.empty() || p != pts.back()) pts.push_back(p);
  }
  if (pts.size() > 1 && pts.front() == pts.back()) pts.pop_back();
  if (pts.size() < 3)
    throw Error(source,
                "key 'verts' must hold at least 3 distinct points, got " +
                    std::to_string(pts.size()));
  check_simple(pts, source);
  const double area = polygon_signed_area(pts);
  if (!(std::abs(area) > 0.0))
    throw Error(source, "verts: the contour encloses no area");
  if (area < 0) std::reverse(pts.begin(), pts.end());
  plan.contour = std::move(pts);

  if (doc.contains("room_category")) {
    const Json& cats = doc["room_category"];
    if (!cats.is_object())
      throw Error(source, "key 'room_category' must be an object of boxes");
    for (auto it = cats.begin(); it != cats.end(); ++it) {
      const std::string where = "room_category." + it.key();
      if (!it->is_array())
        throw Error(source, where + " must be an array of [x1, y1, x2, y2]");
      for (std::size_t k = 0; k < it->size(); ++k) {
        const Json& b = (*it)[k];
        const std::string at = where + "[" + std::to_string(k) + "]";
        if (!b.is_array() || b.size() != 4 ||
            !std::all_of(b.begin(), b.end(),
                         [](const Json& v) { return v.is_number(); }))
          throw Error(source,
                      at + " must be [x1, y1, x2, y2], got " + b.dump());
        HouseExpoRoom room;
        room.category = it.key();
        room.box = Eigen::Vector4d(b[0].get<double>(), b[1].get<double>(),
                                   b[2].get<double>(), b[3].get<double>());
        if (!room.box.allFinite() || !(room.box[0] < room.box[2]) ||
            !(room.box[1] < room.box[3]))
          throw Error(source, at + " must be finite with x1 < x2 and y1 < y2");
        plan.rooms.push_back(room);
      }
    }
  }

  if (doc.contains("room_num")) {
    const Json& r = doc["room_num"];
    if (!r.is_number_integer() || r.get<long>() < 0)
      throw Error(source, "key 'room_num' must be a whole number >= 0");
    plan.room_num = r.get<int>();
  }
  return plan;
}

HouseExpoPlan read_house_expo(const std::string& path) {
  std::ifstream in = open_input(path);
  return read_house_expo(in, path);
}

}  // namespace ts
