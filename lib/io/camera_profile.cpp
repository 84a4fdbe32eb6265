#include "io/camera_profile.h"

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <sstream>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "io/camera_intrinsics.h"
#include "io/json_fields.h"
#include "io/open_input.h"

#ifndef TS_DATA_DIR
#error "TS_DATA_DIR (the source tree's data/ folder) must be defined"
#endif

namespace ts {

namespace {

DepthNoise read_noise(const JsonFields& noise) {
  DepthNoise n;
  const std::string type = noise.string("type");
  if (type == "none") {
    noise.reject_unknown({"type"});
    n.type = DepthNoise::Type::kNone;
  } else if (type == "axial_quadratic") {
    noise.reject_unknown({"type", "a", "b", "z0"});
    n.type = DepthNoise::Type::kAxialQuadratic;
    n.a = noise.number("a", 0.0);
    n.b = noise.number("b", 0.0);
    n.z0 = noise.number("z0");
  } else {
    throw Error(noise.source(), "key '" + noise.name("type") +
                                    "' must be \"none\" or "
                                    "\"axial_quadratic\", got \"" +
                                    type + "\"");
  }
  return n;
}

}  // namespace

CameraProfile read_camera_profile(std::istream& in, const std::string& source) {
  const std::string text((std::istreambuf_iterator<char>(in)),
                         std::istreambuf_iterator<char>());
  if (in.bad()) throw Error(source, "read error");
  std::istringstream json_in(text);
  const nlohmann::json doc =
      parse_json_object(json_in, source, "a camera profile");
  const JsonFields fields(doc, source);

  CameraProfile p;
  p.name = fields.string("name");
  // Optional for plain intrinsics files, required for a profile: a
  // simulated camera must state its range and storage scale.
  for (const char* key : {"depth_scale", "min_range", "max_range"})
    fields.at(key);
  std::istringstream intrinsics_in(text);
  p.intrinsics = read_intrinsics(intrinsics_in, source);
  p.noise = read_noise(fields.object("noise"));
  return p;
}

CameraProfile read_camera_profile(const std::string& path) {
  std::ifstream in = open_input(path);
  return read_camera_profile(in, path);
}

void write_camera_profile(std::ostream& out, const CameraProfile& p) {
  std::stringstream intrinsics;
  write_intrinsics(intrinsics, p.intrinsics);
  nlohmann::ordered_json doc;
  doc["name"] = p.name;
  const nlohmann::ordered_json keys = nlohmann::ordered_json::parse(intrinsics);
  for (const auto& item : keys.items()) doc[item.key()] = item.value();
  nlohmann::ordered_json noise;
  if (p.noise.type == DepthNoise::Type::kNone) {
    noise["type"] = "none";
  } else {
    noise["type"] = "axial_quadratic";
    noise["a"] = p.noise.a;
    noise["b"] = p.noise.b;
    noise["z0"] = p.noise.z0;
  }
  doc["noise"] = noise;
  out << doc.dump(2) << '\n';
}

void write_camera_profile(const std::string& path, const CameraProfile& p) {
  write_atomic(path, [&](std::ostream& out) { write_camera_profile(out, p); });
}

std::string profile_path(const std::string& kind,
                         const std::string& name_or_path) {
  if (name_or_path.empty()) throw Error("", "empty profile name");
  const bool is_path =
      name_or_path.find('/') != std::string::npos ||
      (name_or_path.size() > 5 &&
       name_or_path.compare(name_or_path.size() - 5, 5, ".json") == 0);
  if (is_path) return name_or_path;
  const std::string folder = std::string(TS_DATA_DIR) + "/" + kind;
  const std::string path = folder + "/" + name_or_path + ".json";
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) return path;
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    const std::string file = entry.path().filename().string();
    if (file.size() > 5 && file.compare(file.size() - 5, 5, ".json") == 0)
      names.push_back(file.substr(0, file.size() - 5));
  }
  std::sort(names.begin(), names.end());
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
  throw Error(name_or_path, "no built-in profile of that name in " + folder +
                                " (known: " + (known.empty() ? "none" : known) +
                                "); give a path to a .json file instead");
}

CameraProfile load_camera_profile(const std::string& name_or_path) {
  return read_camera_profile(profile_path("cameras", name_or_path));
}

CameraIntrinsics load_camera_intrinsics(const std::string& name_or_path) {
  return read_intrinsics(profile_path("cameras", name_or_path));
}

}  // namespace ts
