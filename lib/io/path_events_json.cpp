#include "io/path_events_json.h"

#include <cmath>
#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "io/json_fields.h"
#include "io/open_input.h"

namespace ts {
namespace {

using Json = nlohmann::ordered_json;
constexpr const char* kFormatTag = "tensorscan-path-events";
constexpr int kVersion = 1;

// The checks shared by the writer and the reader.
void validate_events(const PathEvents& events, const std::string& source) {
  double previous = -INFINITY;
  for (std::size_t k = 0; k < events.events.size(); ++k) {
    const PathEvent& e = events.events[k];
    const std::string at = "events[" + std::to_string(k) + "]";
    if (!std::isfinite(e.time) || !e.position.allFinite() ||
        !e.target.allFinite())
      throw Error(source, at + ": time, position and target must be finite");
    if (e.time < previous)
      throw Error(source, at + ".time: events must be in time order");
    if (e.point < -1)
      throw Error(source, at + ".point: must be a point id or null");
    previous = e.time;
  }
}

Json event_json(const PathEvent& e) {
  Json j;
  j["type"] = to_string(e.type);
  j["time"] = e.time;
  j["position"] = Json::array({e.position.x(), e.position.y()});
  j["target"] = Json::array({e.target.x(), e.target.y()});
  j["point"] = e.point >= 0 ? Json(e.point) : Json(nullptr);
  j["detail"] = e.detail;
  return j;
}

PathEvent read_event(const nlohmann::json& v, const std::string& source,
                     const std::string& at) {
  if (!v.is_object()) throw Error(source, at + ": must be an object");
  const JsonFields f(v, source, at + ".");
  f.reject_unknown({"type", "time", "position", "target", "point", "detail"});
  PathEvent e;
  const std::string type = f.string("type");
  if (!parse_path_event_type(type, &e.type))
    throw Error(source, at + ".type: unknown event type '" + type + "'");
  e.time = f.number("time");
  const std::vector<double> p = f.numbers("position", 2);
  e.position = Eigen::Vector2d(p[0], p[1]);
  const std::vector<double> t = f.numbers("target", 2);
  e.target = Eigen::Vector2d(t[0], t[1]);
  const nlohmann::json& point = f.at("point");
  if (point.is_null()) {
    e.point = -1;
  } else if (point.is_number_integer() && point.get<long long>() >= 0 &&
             point.get<long long>() <= 2147483647LL) {
    e.point = point.get<int>();
  } else {
    throw Error(source, at + ".point: must be a point id >= 0 or null, got " +
                            point.dump());
  }
  const nlohmann::json& detail = f.at("detail");
  if (!detail.is_string())
    throw Error(source, at + ".detail: must be a string, got " + detail.dump());
  e.detail = detail.get<std::string>();
  return e;
}

}  // namespace

void write_path_events_json(std::ostream& out, const PathEvents& events) {
  validate_events(events, "");
  out << "{\n";
  out << "\"format\": " << Json(kFormatTag).dump() << ",\n";
  out << "\"version\": " << kVersion << ",\n";
  out << "\"provenance\": "
      << (events.provenance.empty() ? Json(nullptr) : Json(events.provenance))
             .dump()
      << ",\n";
  out << "\"events\": [";
  for (std::size_t k = 0; k < events.events.size(); ++k)
    out << (k ? ",\n  " : "\n  ") << event_json(events.events[k]).dump();
  out << (events.events.empty() ? "]" : "\n]") << "\n}\n";
}

void write_path_events_json(const std::string& path, const PathEvents& events) {
  write_atomic(path,
               [&](std::ostream& out) { write_path_events_json(out, events); });
}

PathEvents read_path_events_json(std::istream& in, const std::string& source) {
  const nlohmann::json doc = parse_json_object(in, source, "path events");
  const JsonFields f(doc, source);
  if (!f.has("format") || f.at("format") != kFormatTag)
    throw Error(source,
                std::string("not a path events file: expected \"format\": \"") +
                    kFormatTag + "\"");
  f.reject_unknown({"format", "version", "provenance", "events"});
  const nlohmann::json& version = f.at("version");
  if (!version.is_number_integer() || version.get<int>() != kVersion)
    throw Error(source, "version: expected " + std::to_string(kVersion) +
                            ", got " + version.dump());
  PathEvents events;
  const nlohmann::json& prov = f.at("provenance");
  if (!prov.is_null() && !prov.is_string())
    throw Error(source, "provenance: must be a string or null");
  events.provenance = prov.is_string() ? prov.get<std::string>() : "";
  const nlohmann::json& list = f.at("events");
  if (!list.is_array()) throw Error(source, "events: must be an array");
  for (std::size_t k = 0; k < list.size(); ++k)
    events.events.push_back(
        read_event(list[k], source, "events[" + std::to_string(k) + "]"));
  validate_events(events, source);
  return events;
}

PathEvents read_path_events_json(const std::string& path) {
  std::ifstream in = open_input(path);
  return read_path_events_json(in, path);
}

}  // namespace ts
