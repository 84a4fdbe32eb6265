#include "io/topology_json.h"

#include <cmath>
#include <fstream>
#include <map>

#include "core/atomic_file.h"
#include "core/error.h"
#include "io/json_fields.h"
#include "io/open_input.h"

namespace ts {
namespace {

using Json = nlohmann::ordered_json;
constexpr int kVersion = 1;

double round_um(double v) { return std::round(v * 1e6) / 1e6; }

Json point_json(const Eigen::Vector2d& p) {
  return Json::array({p.x(), p.y()});
}
Json rounded_points(const std::vector<Eigen::Vector2d>& points) {
  Json a = Json::array();
  for (const Eigen::Vector2d& p : points)
    a.push_back(Json::array({round_um(p.x()), round_um(p.y())}));
  return a;
}

bool has_gain(const TopoEdge& e) {
  return !e.samples.empty() || e.mean_gain >= 0.0;
}

// The checks shared by the writer and the reader (the reader's type checks
// come first, in parse_*).
void validate_graph(const TopologyGraph& g, const std::string& source) {
  const GridGeometry& grid = g.grid;
  if (grid.width < 1 || grid.height < 1 || !(grid.resolution > 0.0) ||
      !std::isfinite(grid.resolution) || !grid.origin.allFinite())
    throw Error(source,
                "grid: needs width, height >= 1, a positive "
                "resolution and a finite origin");
  if (!std::isfinite(g.time)) throw Error(source, "time: must be finite");
  if (g.frame < 0) throw Error(source, "frame: must be >= 0");
  if (g.excluded_occupied < 0 || g.excluded_unknown < 0)
    throw Error(source, "excluded_points: counts must be >= 0");
  const int n = static_cast<int>(g.points.size());
  for (int k = 0; k < n; ++k) {
    const DegeneratePoint& p = g.points[k];
    const std::string at = "nodes[" + std::to_string(k) + "]";
    if (p.id != k)
      throw Error(source, at + ".id: expected " + std::to_string(k) +
                              " (ids are the node indices), got " +
                              std::to_string(p.id));
    const bool ok =
        (p.type == DegenerateType::kWedge && p.winding == 1) ||
        (p.type == DegenerateType::kTrisector && p.winding == -1) ||
        (p.type == DegenerateType::kHigherOrder && std::abs(p.winding) >= 2) ||
        ((p.type == DegenerateType::kSource ||
          p.type == DegenerateType::kSink) &&
         p.winding == 1) ||
        (p.type == DegenerateType::kSaddle && p.winding == -1);
    if (!ok)
      throw Error(source, at + ": type " + to_string(p.type) +
                              " does not match winding " +
                              std::to_string(p.winding));
    if (!p.position.allFinite() || !std::isfinite(p.delta) ||
        !std::isfinite(p.lfs))
      throw Error(source, at + ": position, delta and lfs must be finite");
    for (double a : p.separatrix_angles)
      if (!std::isfinite(a))
        throw Error(source, at + ".separatrix_angles: must be finite");
  }
  for (std::size_t k = 0; k < g.edges.size(); ++k) {
    const TopoEdge& e = g.edges[k];
    const std::string at = "edges[" + std::to_string(k) + "]";
    if (e.id != static_cast<int>(k))
      throw Error(source, at + ".id: expected " + std::to_string(k) +
                              " (ids are the edge indices), got " +
                              std::to_string(e.id));
    if (e.from < 0 || e.from >= n)
      throw Error(source, at + ".from: " + std::to_string(e.from) +
                              " is not a node id");
    const bool to_node =
        e.end == EdgeEnd::kDegeneratePoint || e.end == EdgeEnd::kRepaired;
    if (to_node && (e.to < 0 || e.to >= n))
      throw Error(source, at + ".to: a " + to_string(e.end) +
                              " edge must end at a node id, got " +
                              std::to_string(e.to));
    if (!to_node && e.to != -1)
      throw Error(source, at + ".to: must be null for an edge ending at " +
                              to_string(e.end));
    if (e.polyline.empty())
      throw Error(source, at + ".polyline: must hold at least one point");
    for (const Eigen::Vector2d& p : e.polyline)
      if (!p.allFinite()) throw Error(source, at + ".polyline: must be finite");
    if (!(e.length >= 0.0) || !std::isfinite(e.length))
      throw Error(source, at + ".length: must be finite and >= 0");
    if (e.samples.size() != e.sample_gain.size())
      throw Error(source, at + ": samples and sample_gain differ in length");
    if (!std::isfinite(e.mean_gain) || !std::isfinite(e.cost))
      throw Error(source, at + ": mean_gain and cost must be finite");
  }
  for (const MedialAxisPoint& m : g.medial_axis)
    if (!m.position.allFinite() || !std::isfinite(m.radius))
      throw Error(source, "medial_axis: must be finite");
}

Json node_json(const DegeneratePoint& p) {
  Json j;
  j["id"] = p.id;
  j["type"] = to_string(p.type);
  j["winding"] = p.winding;
  j["position"] = point_json(p.position);
  j["separatrix_angles"] = p.separatrix_angles;
  j["delta"] = p.delta;
  j["lfs"] = p.lfs;
  j["location"] = to_string(p.location);
  j["rays"] = to_string(p.rays);
  j["merged"] = p.merged;
  return j;
}

Json edge_json(const TopoEdge& e) {
  Json j;
  j["id"] = e.id;
  j["from"] = e.from;
  j["to"] = e.to >= 0 ? Json(e.to) : Json(nullptr);
  j["end"] = to_string(e.end);
  j["open"] = e.open();
  j["length"] = e.length;
  j["polyline"] = rounded_points(e.polyline);
  if (has_gain(e)) {
    j["samples"] = rounded_points(e.samples);
    j["sample_gain"] = e.sample_gain;
    j["mean_gain"] = e.mean_gain;
    j["cost"] = e.cost;
  }
  return j;
}

// ----- reading -----

std::vector<Eigen::Vector2d> read_points(const nlohmann::json& v,
                                         const std::string& source,
                                         const std::string& at) {
  if (!v.is_array()) throw Error(source, at + ": must be an array of [x, y]");
  std::vector<Eigen::Vector2d> out;
  out.reserve(v.size());
  for (const nlohmann::json& p : v) {
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() ||
        !p[1].is_number())
      throw Error(source, at + ": every point must be [x, y], got " + p.dump());
    out.emplace_back(p[0].get<double>(), p[1].get<double>());
  }
  return out;
}

std::vector<double> read_numbers(const nlohmann::json& v,
                                 const std::string& source,
                                 const std::string& at) {
  if (!v.is_array()) throw Error(source, at + ": must be an array of numbers");
  std::vector<double> out;
  for (const nlohmann::json& x : v) {
    if (!x.is_number())
      throw Error(source, at + ": must hold numbers only, got " + x.dump());
    out.push_back(x.get<double>());
  }
  return out;
}

DegeneratePoint read_node(const nlohmann::json& v, const std::string& source,
                          const std::string& at) {
  if (!v.is_object()) throw Error(source, at + ": must be an object");
  const JsonFields f(v, source, at + ".");
  f.reject_unknown({"id", "type", "winding", "position", "separatrix_angles",
                    "delta", "lfs", "location", "rays", "merged"});
  DegeneratePoint p;
  p.id = f.integer("id");
  if (!parse_degenerate_type(f.string("type"), &p.type))
    throw Error(source, at +
                            ".type: expected wedge, trisector, "
                            "higher_order, source, sink or saddle, got " +
                            f.at("type").dump());
  p.winding = f.integer("winding");
  const std::vector<double> pos = f.numbers("position", 2);
  p.position = Eigen::Vector2d(pos[0], pos[1]);
  p.separatrix_angles = read_numbers(f.at("separatrix_angles"), source,
                                     at + ".separatrix_angles");
  p.delta = f.number("delta");
  p.lfs = f.number("lfs");
  // Optional (older files have none): how the point was found.
  if (f.has("location") &&
      !parse_point_location(f.string("location"), &p.location))
    throw Error(source, at + ".location: expected bilinear_root, "
                             "outline_root or min_norm, got " +
                            f.at("location").dump());
  if (f.has("rays") && !parse_ray_source(f.string("rays"), &p.rays))
    throw Error(source, at + ".rays: expected jacobian or circle, got " +
                            f.at("rays").dump());
  if (f.has("merged")) {
    p.merged = f.integer("merged");
    if (p.merged < 1) throw Error(source, at + ".merged: must be >= 1");
  }
  return p;
}

TopoEdge read_edge(const nlohmann::json& v, const std::string& source,
                   const std::string& at) {
  if (!v.is_object()) throw Error(source, at + ": must be an object");
  const JsonFields f(v, source, at + ".");
  f.reject_unknown({"id", "from", "to", "end", "open", "length", "polyline",
                    "samples", "sample_gain", "mean_gain", "cost"});
  TopoEdge e;
  e.id = f.integer("id");
  e.from = f.integer("from");
  e.to = f.at("to").is_null() ? -1 : f.integer("to");
  if (e.to < -1) throw Error(source, at + ".to: must be a node id or null");
  const std::string end = f.string("end");
  if (!parse_edge_end(end, &e.end))
    throw Error(source, at + ".end: unknown end '" + end + "'");
  const nlohmann::json& open = f.at("open");
  if (!open.is_boolean() || open.get<bool>() != e.open())
    throw Error(source, at + ".open: must be " +
                            std::string(e.open() ? "true" : "false") +
                            " for an edge ending at " + end);
  e.length = f.number("length");
  e.polyline = read_points(f.at("polyline"), source, at + ".polyline");
  const bool any_gain = f.has("samples") || f.has("sample_gain") ||
                        f.has("mean_gain") || f.has("cost");
  if (any_gain) {
    e.samples = read_points(f.at("samples"), source, at + ".samples");
    e.sample_gain =
        read_numbers(f.at("sample_gain"), source, at + ".sample_gain");
    e.mean_gain = f.number("mean_gain");
    e.cost = f.number("cost");
  }
  return e;
}

}  // namespace

void write_topology_json(std::ostream& out, const TopologyGraph& graph) {
  validate_graph(graph, "");
  Json grid;
  grid["width"] = graph.grid.width;
  grid["height"] = graph.grid.height;
  grid["resolution"] = graph.grid.resolution;
  grid["origin"] = point_json(graph.grid.origin);
  Json excluded;
  excluded["occupied"] = graph.excluded_occupied;
  excluded["unknown"] = graph.excluded_unknown;
  out << "{\n";
  out << "\"format\": " << Json(kTopologyFormatTag).dump() << ",\n";
  out << "\"version\": " << kVersion << ",\n";
  out << "\"grid\": " << grid.dump() << ",\n";
  out << "\"time\": " << Json(graph.time).dump() << ",\n";
  out << "\"frame\": " << graph.frame << ",\n";
  out << "\"provenance\": "
      << (graph.provenance.empty() ? Json(nullptr) : Json(graph.provenance))
             .dump()
      << ",\n";
  out << "\"excluded_points\": " << excluded.dump() << ",\n";
  out << "\"nodes\": [";
  for (std::size_t k = 0; k < graph.points.size(); ++k)
    out << (k ? ",\n  " : "\n  ") << node_json(graph.points[k]).dump();
  out << (graph.points.empty() ? "]" : "\n]");
  out << ",\n\"edges\": [";
  for (std::size_t k = 0; k < graph.edges.size(); ++k)
    out << (k ? ",\n  " : "\n  ") << edge_json(graph.edges[k]).dump();
  out << (graph.edges.empty() ? "]" : "\n]");
  if (!graph.medial_axis.empty()) {
    out << ",\n\"medial_axis\": [";
    for (std::size_t k = 0; k < graph.medial_axis.size(); ++k) {
      const MedialAxisPoint& m = graph.medial_axis[k];
      out << (k % 8 ? ", " : (k ? ",\n  " : "\n  "))
          << Json::array({round_um(m.position.x()), round_um(m.position.y()),
                          round_um(m.radius)})
                 .dump();
    }
    out << "\n]";
  }
  out << "\n}\n";
}

void write_topology_json(const std::string& path, const TopologyGraph& graph) {
  write_atomic(path,
               [&](std::ostream& out) { write_topology_json(out, graph); });
}

TopologyGraph read_topology_json(std::istream& in, const std::string& source) {
  const nlohmann::json doc = parse_json_object(in, source, "a topology graph");
  const JsonFields f(doc, source);
  if (!f.has("format") || f.at("format") != kTopologyFormatTag)
    throw Error(source,
                std::string("not a topology graph: expected \"format\": \"") +
                    kTopologyFormatTag + "\"");
  f.reject_unknown({"format", "version", "grid", "time", "frame", "provenance",
                    "excluded_points", "nodes", "edges", "medial_axis"});
  if (f.integer("version") != kVersion)
    throw Error(source, "version: expected " + std::to_string(kVersion) +
                            ", got " + f.at("version").dump());
  TopologyGraph g;
  const JsonFields grid = f.object("grid");
  grid.reject_unknown({"width", "height", "resolution", "origin"});
  g.grid.width = grid.integer("width");
  g.grid.height = grid.integer("height");
  g.grid.resolution = grid.number("resolution");
  const std::vector<double> o = grid.numbers("origin", 2);
  g.grid.origin = Eigen::Vector2d(o[0], o[1]);
  g.time = f.number("time");
  g.frame = f.integer("frame");
  const nlohmann::json& prov = f.at("provenance");
  if (!prov.is_null() && !prov.is_string())
    throw Error(source, "provenance: must be a string or null");
  g.provenance = prov.is_string() ? prov.get<std::string>() : "";
  const JsonFields ex = f.object("excluded_points");
  ex.reject_unknown({"occupied", "unknown"});
  g.excluded_occupied = ex.integer("occupied");
  g.excluded_unknown = ex.integer("unknown");
  const nlohmann::json& nodes = f.at("nodes");
  if (!nodes.is_array()) throw Error(source, "nodes: must be an array");
  for (std::size_t k = 0; k < nodes.size(); ++k)
    g.points.push_back(
        read_node(nodes[k], source, "nodes[" + std::to_string(k) + "]"));
  const nlohmann::json& edges = f.at("edges");
  if (!edges.is_array()) throw Error(source, "edges: must be an array");
  for (std::size_t k = 0; k < edges.size(); ++k)
    g.edges.push_back(
        read_edge(edges[k], source, "edges[" + std::to_string(k) + "]"));
  if (f.has("medial_axis")) {
    const nlohmann::json& m = f.at("medial_axis");
    if (!m.is_array()) throw Error(source, "medial_axis: must be an array");
    for (const nlohmann::json& p : m) {
      if (!p.is_array() || p.size() != 3 || !p[0].is_number() ||
          !p[1].is_number() || !p[2].is_number())
        throw Error(source, "medial_axis: every point must be [x, y, radius]");
      g.medial_axis.push_back(
          {Eigen::Vector2d(p[0].get<double>(), p[1].get<double>()),
           p[2].get<double>()});
    }
  }
  validate_graph(g, source);
  return g;
}

TopologyGraph read_topology_json(const std::string& path) {
  std::ifstream in = open_input(path);
  return read_topology_json(in, path);
}

bool is_topology_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  try {
    const nlohmann::json doc = nlohmann::json::parse(in);
    return doc.is_object() && doc.contains("format") &&
           doc["format"] == kTopologyFormatTag;
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

std::string topology_info(const TopologyGraph& g, const std::string& path) {
  Json j;
  j["path"] = path;
  j["format"] = "json";
  j["content"] = "topology";
  j["width"] = g.grid.width;
  j["height"] = g.grid.height;
  j["resolution"] = g.grid.resolution;
  j["origin"] = point_json(g.grid.origin);
  j["time"] = g.time;
  j["frame"] = g.frame;
  int wedges = 0, trisectors = 0, higher = 0, winding = 0;
  int sources = 0, sinks = 0, saddles = 0;
  for (const DegeneratePoint& p : g.points) {
    wedges += p.type == DegenerateType::kWedge;
    trisectors += p.type == DegenerateType::kTrisector;
    higher += p.type == DegenerateType::kHigherOrder;
    sources += p.type == DegenerateType::kSource;
    sinks += p.type == DegenerateType::kSink;
    saddles += p.type == DegenerateType::kSaddle;
    winding += p.winding;
  }
  j["nodes"] = g.points.size();
  j["wedges"] = wedges;
  j["trisectors"] = trisectors;
  j["higher_order"] = higher;
  if (sources + sinks + saddles > 0) {  // a vector field's skeleton
    j["sources"] = sources;
    j["sinks"] = sinks;
    j["saddles"] = saddles;
  }
  j["winding_sum"] = winding;
  j["excluded_points"] = {{"occupied", g.excluded_occupied},
                          {"unknown", g.excluded_unknown}};
  std::map<EdgeEnd, int> ends;
  double length = 0.0;
  int open = 0;
  bool gain = false;
  for (const TopoEdge& e : g.edges) {
    ++ends[e.end];
    length += e.length;
    open += e.open();
    gain = gain || has_gain(e);
  }
  j["edges"] = g.edges.size();
  j["open_edges"] = open;
  Json by_end;
  for (EdgeEnd e : {EdgeEnd::kDegeneratePoint, EdgeEnd::kRepaired,
                    EdgeEnd::kObstacle, EdgeEnd::kUnknown, EdgeEnd::kBorder,
                    EdgeEnd::kLoop, EdgeEnd::kZeroField, EdgeEnd::kLengthLimit})
    by_end[to_string(e)] = ends[e];
  j["edge_ends"] = by_end;
  const std::vector<int> comp = node_components(g);
  int components = 0;
  for (int c : comp) components = std::max(components, c + 1);
  j["components"] = components;
  j["total_length_m"] = length;
  j["has_gain"] = gain;
  j["medial_axis_points"] =
      g.medial_axis.empty() ? Json(nullptr) : Json(g.medial_axis.size());
  j["provenance"] = g.provenance.empty() ? Json(nullptr) : Json(g.provenance);
  return j.dump(2);
}

}  // namespace ts
