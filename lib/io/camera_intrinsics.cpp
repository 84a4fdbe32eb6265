#include "io/camera_intrinsics.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "io/json_fields.h"
#include "io/open_input.h"

namespace ts {

namespace {

using Json = nlohmann::json;

// The number under `key`, or `fallback` when the key is absent and optional.
double number_at(const Json& doc, const char* key, const std::string& source,
                 const double* fallback) {
  const auto it = doc.find(key);
  if (it == doc.end()) {
    if (fallback) return *fallback;
    throw Error(source, std::string("missing required key '") + key + "'");
  }
  if (!it->is_number())
    throw Error(source, std::string("key '") + key +
                            "' must be a number, got " + it->dump());
  const double v = it->get<double>();
  if (!std::isfinite(v))
    throw Error(source, std::string("key '") + key + "' must be finite");
  return v;
}

int pixels_at(const Json& doc, const char* key, const std::string& source) {
  const double v = number_at(doc, key, source, nullptr);
  if (v != std::floor(v) || v <= 0 || v > 1e6)
    throw Error(source,
                std::string("key '") + key +
                    "' must be a positive whole number of pixels, got " +
                    doc.at(key).dump());
  return static_cast<int>(v);
}

}  // namespace

CameraIntrinsics read_intrinsics(std::istream& in, const std::string& source) {
  const Json doc = parse_json_object<Json>(in, source, "the camera intrinsics");

  const double default_scale = 5000.0, default_min = 0.0, default_max = 0.0;
  CameraIntrinsics c;
  c.width = pixels_at(doc, "width", source);
  c.height = pixels_at(doc, "height", source);
  c.fx = number_at(doc, "fx", source, nullptr);
  c.fy = number_at(doc, "fy", source, nullptr);
  c.cx = number_at(doc, "cx", source, nullptr);
  c.cy = number_at(doc, "cy", source, nullptr);
  c.depth_scale = number_at(doc, "depth_scale", source, &default_scale);
  c.min_range = number_at(doc, "min_range", source, &default_min);
  c.max_range = number_at(doc, "max_range", source, &default_max);

  // A focal length of 0 would divide by zero in the back-projection; a
  // negative one only flips an axis (ICL-NUIM uses fy < 0) and is kept.
  if (c.fx == 0.0) throw Error(source, "key 'fx' must not be 0");
  if (c.fy == 0.0) throw Error(source, "key 'fy' must not be 0");
  if (!(c.depth_scale > 0.0))
    throw Error(source,
                "key 'depth_scale' must be > 0 (stored units per "
                "metre), got " +
                    doc.at("depth_scale").dump());
  if (c.min_range < 0.0)
    throw Error(source, "key 'min_range' must be >= 0 metres");
  if (c.max_range < 0.0)
    throw Error(source, "key 'max_range' must be >= 0 metres (0 = unlimited)");
  if (c.max_range != 0.0 && c.max_range <= c.min_range)
    throw Error(source,
                "key 'max_range' must be greater than 'min_range' "
                "(or 0 for unlimited)");
  return c;
}

CameraIntrinsics read_intrinsics(const std::string& path) {
  std::ifstream in = open_input(path);
  return read_intrinsics(in, path);
}

void write_intrinsics(std::ostream& out, const CameraIntrinsics& c) {
  // ordered_json keeps the keys in this order, so the file is stable.
  nlohmann::ordered_json doc;
  doc["width"] = c.width;
  doc["height"] = c.height;
  doc["fx"] = c.fx;
  doc["fy"] = c.fy;
  doc["cx"] = c.cx;
  doc["cy"] = c.cy;
  doc["depth_scale"] = c.depth_scale;
  doc["min_range"] = c.min_range;
  doc["max_range"] = c.max_range;
  out << doc.dump(2) << '\n';
}

void write_intrinsics(const std::string& path, const CameraIntrinsics& c) {
  write_atomic(path, [&](std::ostream& out) { write_intrinsics(out, c); });
}

}  // namespace ts
