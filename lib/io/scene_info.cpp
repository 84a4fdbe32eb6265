#include "io/scene_info.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <utility>

#include "core/atomic_file.h"
#include "core/error.h"
#include "io/json_fields.h"
#include "io/open_input.h"

namespace ts {

namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kFormat = "tensorscan-scene";
constexpr int kVersion = 1;

Json optional_string(const std::string& s) {
  return s.empty() ? Json(nullptr) : Json(s);
}

Json point_json(const Eigen::Vector2d& p) {
  return Json::array({p.x(), p.y()});
}

Json polygon_json(const std::vector<Eigen::Vector2d>& polygon) {
  Json a = Json::array();
  for (const Eigen::Vector2d& p : polygon) a.push_back(point_json(p));
  return a;
}

Json box_json(const Eigen::Vector4d& b) {
  return Json::array({b[0], b[1], b[2], b[3]});
}

// x_min, y_min, x_max, y_max of a footprint.
Eigen::Vector4d footprint_box(const std::vector<Eigen::Vector2d>& footprint) {
  Eigen::Vector2d lo = footprint.front(), hi = footprint.front();
  for (const Eigen::Vector2d& p : footprint) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {lo.x(), lo.y(), hi.x(), hi.y()};
}

// ---- reading: typed access that names the key path in its errors ----
// (io/json_object.h covers flat profiles; scene.json also needs arrays of
// objects, booleans and nulls.)

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& where,
                         const std::string& what) const {
    throw Error(source_, "key '" + where + "' " + what);
  }
  static std::string join(const std::string& where, const char* key) {
    return where.empty() ? key : where + "." + key;
  }
  const Json& at(const Json& obj, const char* key,
                 const std::string& where) const {
    if (!obj.is_object()) fail(where, "must be an object");
    const auto it = obj.find(key);
    if (it == obj.end())
      throw Error(source_, "missing required key '" + join(where, key) + "'");
    return *it;
  }
  double number(const Json& v, const std::string& where, double min = -1e300,
                double max = 1e300) const {
    if (!v.is_number()) fail(where, "must be a number, got " + v.dump());
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(where, "must be finite");
    if (d < min) fail(where, "must be >= " + Json(min).dump());
    if (d > max) fail(where, "must be <= " + Json(max).dump());
    return d;
  }
  double number(const Json& obj, const char* key, const std::string& where,
                double min = -1e300, double max = 1e300) const {
    return number(at(obj, key, where), join(where, key), min, max);
  }
  std::string text(const Json& obj, const char* key, const std::string& where,
                   bool nullable) const {
    const Json& v = at(obj, key, where);
    if (nullable && v.is_null()) return "";
    if (!v.is_string())
      fail(join(where, key),
           nullable ? "must be a string or null" : "must be a string");
    return v.get<std::string>();
  }
  bool flag(const Json& obj, const char* key, const std::string& where) const {
    const Json& v = at(obj, key, where);
    if (!v.is_boolean()) fail(join(where, key), "must be true or false");
    return v.get<bool>();
  }
  const Json& list(const Json& obj, const char* key,
                   const std::string& where) const {
    const Json& v = at(obj, key, where);
    if (!v.is_array()) fail(join(where, key), "must be an array");
    return v;
  }
  // A whole number in [0, count).
  int index(const Json& v, const std::string& where, std::size_t count) const {
    if (!v.is_number_integer() || v.get<long long>() < 0 ||
        v.get<unsigned long long>() >= count)
      fail(where, "must be an index below " + std::to_string(count) + ", got " +
                      v.dump());
    return v.get<int>();
  }
  std::vector<double> numbers(const Json& v, const std::string& where,
                              std::size_t n) const {
    if (!v.is_array() || v.size() != n)
      fail(where, "must be an array of " + std::to_string(n) + " numbers");
    std::vector<double> out;
    for (std::size_t k = 0; k < n; ++k)
      out.push_back(number(v[k], where + "[" + std::to_string(k) + "]"));
    return out;
  }
  // [x_min, y_min, x_max, y_max] with min <= max.
  Eigen::Vector4d box(const Json& v, const std::string& where) const {
    const std::vector<double> b = numbers(v, where, 4);
    if (b[0] > b[2] || b[1] > b[3])
      fail(where, "must be [x_min, y_min, x_max, y_max] with min <= max");
    return {b[0], b[1], b[2], b[3]};
  }
  std::vector<Eigen::Vector2d> polygon(const Json& v,
                                       const std::string& where) const {
    if (!v.is_array() || v.size() < 3)
      fail(where, "must be an array of at least 3 [x, y] points");
    std::vector<Eigen::Vector2d> out;
    for (std::size_t k = 0; k < v.size(); ++k) {
      const std::vector<double> p =
          numbers(v[k], where + "[" + std::to_string(k) + "]", 2);
      out.emplace_back(p[0], p[1]);
    }
    return out;
  }

 private:
  std::string source_;
};

std::string item(const std::string& key, std::size_t k) {
  return key + "[" + std::to_string(k) + "]";
}

}  // namespace

void write_scene_info(std::ostream& out, const SceneInfo& s) {
  std::vector<std::pair<std::string, Json>> doc;
  doc.emplace_back("format", kFormat);
  doc.emplace_back("version", kVersion);
  doc.emplace_back("provenance", s.provenance);
  doc.emplace_back("source", s.source);
  doc.emplace_back("preset", optional_string(s.preset));
  doc.emplace_back("plan", optional_string(s.plan));
  doc.emplace_back("plan_id", optional_string(s.plan_id));
  doc.emplace_back("seed", s.seed);
  doc.emplace_back("furnished", s.furnished);
  doc.emplace_back("ceiling", s.ceiling);
  Json files;
  files["mesh"] = s.mesh_file;
  files["floor_map"] = s.floor_map_file;
  doc.emplace_back("files", files);
  doc.emplace_back("frame", "floor");
  doc.emplace_back("robot_height", s.robot_height);
  doc.emplace_back("epsilon", s.epsilon);
  doc.emplace_back("resolution", s.resolution);
  doc.emplace_back("wall_height", s.wall_height);
  Json thickness;
  thickness["outer"] = s.outer_wall_thickness;
  thickness["inner"] = s.inner_wall_thickness;
  doc.emplace_back("wall_thickness", thickness);
  doc.emplace_back("area_m2", s.area_m2);
  doc.emplace_back("free_area_m2", s.free_area_m2);
  Json bbox;
  bbox["min"] = Json::array({s.bbox_min.x(), s.bbox_min.y(), s.bbox_min.z()});
  bbox["max"] = Json::array({s.bbox_max.x(), s.bbox_max.y(), s.bbox_max.z()});
  doc.emplace_back("bbox", bbox);
  Json start;
  start["x"] = s.start.x;
  start["y"] = s.start.y;
  start["yaw"] = s.start.yaw;
  start["clearance"] = s.start_clearance;
  doc.emplace_back("start", start);
  doc.emplace_back("outline", polygon_json(s.outline));

  Json rooms = Json::array();
  for (const SceneRoom& r : s.rooms) {
    Json j;
    j["name"] = r.name;
    j["type"] = r.type;
    j["boxes"] = Json::array();
    for (const Eigen::Vector4d& b : r.boxes) j["boxes"].push_back(box_json(b));
    j["area_m2"] = r.area_m2;
    rooms.push_back(j);
  }
  doc.emplace_back("rooms", rooms);

  Json doors = Json::array();
  for (const SceneDoor& d : s.doors) {
    Json j;
    j["rooms"] = Json::array({d.room_a, d.room_b});
    j["opening"] = box_json(d.opening);
    j["width"] = d.width;
    j["height"] = d.height;
    doors.push_back(j);
  }
  doc.emplace_back("doors", doors);

  Json walls = Json::array();
  for (const ScenePrism& w : s.walls) {
    Json j;
    j["kind"] = w.kind;
    j["footprint"] = polygon_json(w.footprint);
    j["z"] = Json::array({w.z_min, w.z_max});
    walls.push_back(j);
  }
  doc.emplace_back("walls", walls);

  Json furniture = Json::array();
  for (const SceneFurniture& f : s.furniture) {
    Json j;
    j["type"] = f.type;
    j["room"] = f.room;
    j["footprint"] = box_json(f.footprint);
    j["parts"] = Json::array();
    for (const ScenePrism& p : f.parts) {
      const Eigen::Vector4d b = footprint_box(p.footprint);
      Json part;
      part["kind"] = p.kind;
      part["box"] = Json::array({b[0], b[1], p.z_min, b[2], b[3], p.z_max});
      j["parts"].push_back(part);
    }
    furniture.push_back(j);
  }
  doc.emplace_back("furniture", furniture);

  // One key a line; lists of objects or points one element a line, so the
  // file is readable and diffs stay local.
  out << "{\n";
  for (std::size_t k = 0; k < doc.size(); ++k) {
    const Json& v = doc[k].second;
    out << "  " << Json(doc[k].first).dump() << ": ";
    if (v.is_array() && !v.empty() && (v[0].is_object() || v[0].is_array())) {
      out << "[\n";
      for (std::size_t e = 0; e < v.size(); ++e)
        out << "    " << v[e].dump() << (e + 1 < v.size() ? ",\n" : "\n");
      out << "  ]";
    } else {
      out << v.dump();
    }
    out << (k + 1 < doc.size() ? ",\n" : "\n");
  }
  out << "}\n";
}

void write_scene_info(const std::string& path, const SceneInfo& scene) {
  write_atomic(path, [&](std::ostream& out) { write_scene_info(out, scene); });
}

SceneInfo read_scene_info(std::istream& in, const std::string& source) {
  const Json doc = parse_json_object<Json>(in, source, "a scene description");
  const Reader r(source);
  if (r.text(doc, "format", "", false) != kFormat)
    throw Error(source, std::string("key 'format' must be \"") + kFormat +
                            "\" (not a scene-gen scene.json)");
  const Json& version = r.at(doc, "version", "");
  if (!version.is_number_integer() || version.get<long long>() != kVersion)
    throw Error(source, "unsupported scene.json version " + version.dump() +
                            " (this reader knows version 1)");

  SceneInfo s;
  s.provenance = r.text(doc, "provenance", "", false);
  s.source = r.text(doc, "source", "", false);
  if (s.source != "preset" && s.source != "house_expo" &&
      s.source != "floor_map")
    r.fail("source", "must be \"preset\", \"house_expo\" or \"floor_map\"");
  s.preset = r.text(doc, "preset", "", true);
  s.plan = r.text(doc, "plan", "", true);
  s.plan_id = r.text(doc, "plan_id", "", true);
  const Json& seed = r.at(doc, "seed", "");
  if (!seed.is_number_unsigned()) r.fail("seed", "must be a whole number >= 0");
  s.seed = seed.get<std::uint64_t>();
  s.furnished = r.flag(doc, "furnished", "");
  s.ceiling = r.flag(doc, "ceiling", "");
  const Json& files = r.at(doc, "files", "");
  s.mesh_file = r.text(files, "mesh", "files", false);
  s.floor_map_file = r.text(files, "floor_map", "files", false);
  if (r.text(doc, "frame", "", false) != "floor")
    r.fail("frame", "must be \"floor\"");
  s.robot_height = r.number(doc, "robot_height", "", 1e-9);
  s.epsilon = r.number(doc, "epsilon", "", 0, s.robot_height);
  s.resolution = r.number(doc, "resolution", "", 1e-9);
  s.wall_height = r.number(doc, "wall_height", "", 1e-9);
  const Json& th = r.at(doc, "wall_thickness", "");
  s.outer_wall_thickness = r.number(th, "outer", "wall_thickness", 0);
  s.inner_wall_thickness = r.number(th, "inner", "wall_thickness", 0);
  s.area_m2 = r.number(doc, "area_m2", "", 0);
  s.free_area_m2 = r.number(doc, "free_area_m2", "", 0);
  const Json& bbox = r.at(doc, "bbox", "");
  const std::vector<double> lo =
      r.numbers(r.at(bbox, "min", "bbox"), "bbox.min", 3);
  const std::vector<double> hi =
      r.numbers(r.at(bbox, "max", "bbox"), "bbox.max", 3);
  s.bbox_min = Eigen::Vector3d(lo[0], lo[1], lo[2]);
  s.bbox_max = Eigen::Vector3d(hi[0], hi[1], hi[2]);
  if ((s.bbox_min.array() > s.bbox_max.array()).any())
    r.fail("bbox", "must have min <= max");
  const Json& start = r.at(doc, "start", "");
  s.start.x = r.number(start, "x", "start");
  s.start.y = r.number(start, "y", "start");
  s.start.yaw = r.number(start, "yaw", "start");
  s.start_clearance = r.number(start, "clearance", "start", 0);
  s.outline = r.polygon(r.at(doc, "outline", ""), "outline");

  const Json& rooms = r.list(doc, "rooms", "");
  for (std::size_t k = 0; k < rooms.size(); ++k) {
    const std::string w = item("rooms", k);
    SceneRoom room;
    room.name = r.text(rooms[k], "name", w, false);
    room.type = r.text(rooms[k], "type", w, false);
    const Json& boxes = r.list(rooms[k], "boxes", w);
    for (std::size_t b = 0; b < boxes.size(); ++b)
      room.boxes.push_back(r.box(boxes[b], item(w + ".boxes", b)));
    room.area_m2 = r.number(rooms[k], "area_m2", w, 0);
    s.rooms.push_back(room);
  }

  const Json& doors = r.list(doc, "doors", "");
  for (std::size_t k = 0; k < doors.size(); ++k) {
    const std::string w = item("doors", k);
    SceneDoor door;
    const Json& pair = r.list(doors[k], "rooms", w);
    if (pair.size() != 2) r.fail(w + ".rooms", "must name two rooms");
    door.room_a = r.index(pair[0], w + ".rooms[0]", s.rooms.size());
    door.room_b = r.index(pair[1], w + ".rooms[1]", s.rooms.size());
    door.opening = r.box(r.at(doors[k], "opening", w), w + ".opening");
    door.width = r.number(doors[k], "width", w, 1e-9);
    door.height = r.number(doors[k], "height", w, 1e-9);
    s.doors.push_back(door);
  }

  const Json& walls = r.list(doc, "walls", "");
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const std::string w = item("walls", k);
    ScenePrism p;
    p.kind = r.text(walls[k], "kind", w, false);
    p.footprint = r.polygon(r.at(walls[k], "footprint", w), w + ".footprint");
    const std::vector<double> z =
        r.numbers(r.at(walls[k], "z", w), w + ".z", 2);
    if (z[0] > z[1]) r.fail(w + ".z", "must be [z_min, z_max] with min <= max");
    p.z_min = z[0];
    p.z_max = z[1];
    s.walls.push_back(p);
  }

  const Json& furniture = r.list(doc, "furniture", "");
  for (std::size_t k = 0; k < furniture.size(); ++k) {
    const std::string w = item("furniture", k);
    SceneFurniture f;
    f.type = r.text(furniture[k], "type", w, false);
    f.room =
        r.index(r.at(furniture[k], "room", w), w + ".room", s.rooms.size());
    f.footprint = r.box(r.at(furniture[k], "footprint", w), w + ".footprint");
    const Json& parts = r.list(furniture[k], "parts", w);
    for (std::size_t p = 0; p < parts.size(); ++p) {
      const std::string pw = item(w + ".parts", p);
      ScenePrism part;
      part.kind = r.text(parts[p], "kind", pw, false);
      const std::vector<double> b =
          r.numbers(r.at(parts[p], "box", pw), pw + ".box", 6);
      if (b[0] > b[3] || b[1] > b[4] || b[2] > b[5])
        r.fail(pw + ".box", "must be [x0, y0, z0, x1, y1, z1] with min <= max");
      part.footprint = {{b[0], b[1]}, {b[3], b[1]}, {b[3], b[4]}, {b[0], b[4]}};
      part.z_min = b[2];
      part.z_max = b[5];
      f.parts.push_back(part);
    }
    s.furniture.push_back(f);
  }
  return s;
}

SceneInfo read_scene_info(const std::string& path) {
  std::ifstream in = open_input(path);
  return read_scene_info(in, path);
}

bool is_scene_info(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  const Json doc = Json::parse(in, nullptr, false);
  return doc.is_object() && doc.contains("format") && doc["format"] == kFormat;
}

}  // namespace ts
