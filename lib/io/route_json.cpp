#include "io/route_json.h"

#include <cmath>
#include <fstream>
#include <limits>

#include "core/atomic_file.h"
#include "core/error.h"
#include "io/json_fields.h"
#include "io/open_input.h"

namespace ts {
namespace {

using Json = nlohmann::ordered_json;
constexpr int kVersion = 1;
constexpr double kInf = std::numeric_limits<double>::infinity();

Json id_json(int id) { return id >= 0 ? Json(id) : Json(nullptr); }
Json point_json(const Eigen::Vector2d& p) {
  return Json::array({p.x(), p.y()});
}

// The checks shared by the writer and the reader.
void validate_plan(const RoutePlan& p, const std::string& source) {
  const auto finite = [&](double v, const std::string& key) {
    if (!std::isfinite(v)) throw Error(source, key + ": must be finite");
  };
  const auto id = [&](int v, const std::string& key) {
    if (v < -1) throw Error(source, key + ": must be an id >= 0 or null");
  };
  if (!(p.stop_gain > 0.0 && p.stop_gain <= 1.0))
    throw Error(source, "stop_gain: must be in (0, 1]");
  finite(p.max_remaining_gain, "max_remaining_gain");
  finite(p.max_inaccessible_gain, "max_inaccessible_gain");
  finite(p.branch_angle, "branch_angle");
  finite(p.root_distance, "root_distance");
  if (!(p.robot_radius >= 0.0) || !std::isfinite(p.robot_radius))
    throw Error(source, "robot_radius: must be finite and >= 0");
  if (!p.target.allFinite() || !p.robot.allFinite() ||
      !p.root_position.allFinite())
    throw Error(source, "target, robot and root_position must be finite");
  if (p.accessible_edges < 0 || p.inaccessible_edges < 0)
    throw Error(source, "accessible_edges, inaccessible_edges: must be >= 0");
  id(p.trisector, "trisector");
  id(p.root, "root");
  id(p.branch_edge, "branch_edge");
  id(p.target_edge, "target_edge");
  if (p.branch < -1 || p.branch >= static_cast<int>(p.branches.size()))
    throw Error(source, "branch: must index branches (or be null)");
  if (p.branch >= 0 && p.branches[p.branch].edge != p.branch_edge)
    throw Error(source, "branch_edge: must be the edge of branches[branch]");
  for (std::size_t k = 0; k < p.branches.size(); ++k) {
    const RouteBranch& b = p.branches[k];
    const std::string at = "branches[" + std::to_string(k) + "]";
    if (b.edge < 0) throw Error(source, at + ".edge: must be an edge id");
    id(b.neighbour, at + ".neighbour");
    id(b.target_edge, at + ".target_edge");
    finite(b.angle, at + ".angle");
    finite(b.max_gain, at + ".max_gain");
    finite(b.edge_gain, at + ".edge_gain");
    finite(b.edge_cost, at + ".edge_cost");
    if (std::isnan(b.cost) || b.cost < 0.0)
      throw Error(source, at + ".cost: must be >= 0 (or null: no target)");
    if (b.targets < 0 || b.subtree_edges < 0)
      throw Error(source, at + ": targets, subtree_edges must be >= 0");
  }
  for (std::size_t k = 0; k < p.tree.size(); ++k) {
    const RouteTreeEdge& t = p.tree[k];
    const std::string at = "tree[" + std::to_string(k) + "]";
    if (t.edge < 0 || t.parent < 0 || t.branch_edge < 0)
      throw Error(source, at + ": edge, parent and branch_edge must be ids");
    id(t.child, at + ".child");
    finite(t.gain, at + ".gain");
    finite(t.cost, at + ".cost");
    finite(t.path_cost, at + ".path_cost");
  }
}

Json branch_json(const RouteBranch& b) {
  Json j;
  j["edge"] = b.edge;
  j["neighbour"] = id_json(b.neighbour);
  j["angle"] = b.angle;
  j["accessible"] = b.accessible;
  j["in_tree"] = b.in_tree;
  j["edge_gain"] = b.edge_gain;
  j["edge_cost"] = b.edge_cost;
  j["cost"] = std::isfinite(b.cost) ? Json(b.cost) : Json(nullptr);
  j["max_gain"] = b.max_gain;
  j["target_edge"] = id_json(b.target_edge);
  j["targets"] = b.targets;
  j["subtree_edges"] = b.subtree_edges;
  return j;
}

Json tree_json(const RouteTreeEdge& t) {
  Json j;
  j["edge"] = t.edge;
  j["parent"] = t.parent;
  j["child"] = id_json(t.child);
  j["branch_edge"] = t.branch_edge;
  j["gain"] = t.gain;
  j["cost"] = t.cost;
  j["path_cost"] = t.path_cost;
  return j;
}

// ----- reading -----

// An id >= 0, or null for none (-1).
int read_id(const JsonFields& f, const char* key) {
  if (f.at(key).is_null()) return -1;
  const int v = f.integer(key);
  if (v < 0)
    throw Error(f.source(), f.name(key) + ": must be an id >= 0 or null");
  return v;
}
bool read_bool(const JsonFields& f, const char* key) {
  const nlohmann::json& v = f.at(key);
  if (!v.is_boolean())
    throw Error(f.source(), f.name(key) + ": must be true or false");
  return v.get<bool>();
}
Eigen::Vector2d read_point(const JsonFields& f, const char* key) {
  const std::vector<double> v = f.numbers(key, 2);
  return {v[0], v[1]};
}
std::string read_text(const JsonFields& f, const char* key, bool nullable) {
  const nlohmann::json& v = f.at(key);
  if (nullable && v.is_null()) return "";
  if (!v.is_string())
    throw Error(f.source(), f.name(key) + ": must be a string" +
                                (nullable ? " or null" : ""));
  return v.get<std::string>();
}

RouteBranch read_branch(const nlohmann::json& v, const std::string& source,
                        const std::string& at) {
  if (!v.is_object()) throw Error(source, at + ": must be an object");
  const JsonFields f(v, source, at + ".");
  f.reject_unknown({"edge", "neighbour", "angle", "accessible", "in_tree",
                    "edge_gain", "edge_cost", "cost", "max_gain", "target_edge",
                    "targets", "subtree_edges"});
  RouteBranch b;
  b.edge = f.integer("edge");
  b.neighbour = read_id(f, "neighbour");
  b.angle = f.number("angle");
  b.accessible = read_bool(f, "accessible");
  b.in_tree = read_bool(f, "in_tree");
  b.edge_gain = f.number("edge_gain");
  b.edge_cost = f.number("edge_cost");
  b.cost = f.at("cost").is_null() ? kInf : f.number("cost");
  b.max_gain = f.number("max_gain");
  b.target_edge = read_id(f, "target_edge");
  b.targets = f.integer("targets");
  b.subtree_edges = f.integer("subtree_edges");
  return b;
}

RouteTreeEdge read_tree_edge(const nlohmann::json& v, const std::string& source,
                             const std::string& at) {
  if (!v.is_object()) throw Error(source, at + ": must be an object");
  const JsonFields f(v, source, at + ".");
  f.reject_unknown(
      {"edge", "parent", "child", "branch_edge", "gain", "cost", "path_cost"});
  RouteTreeEdge t;
  t.edge = f.integer("edge");
  t.parent = f.integer("parent");
  t.child = read_id(f, "child");
  t.branch_edge = f.integer("branch_edge");
  t.gain = f.number("gain");
  t.cost = f.number("cost");
  t.path_cost = f.number("path_cost");
  return t;
}

}  // namespace

void write_route_json(std::ostream& out, const RoutePlan& p) {
  validate_plan(p, "");
  const auto line = [&](const char* key, const Json& value) {
    out << Json(key).dump() << ": " << value.dump() << ",\n";
  };
  out << "{\n";
  line("format", kRouteFormatTag);
  line("version", kVersion);
  line("provenance", p.provenance.empty() ? Json(nullptr) : Json(p.provenance));
  line("terminate", p.terminate);
  line("stop_gain", p.stop_gain);
  line("max_remaining_gain", p.max_remaining_gain);
  line("max_inaccessible_gain", p.max_inaccessible_gain);
  line("accessible_edges", p.accessible_edges);
  line("inaccessible_edges", p.inaccessible_edges);
  line("robot_radius", p.robot_radius);
  line("robot", point_json(p.robot));
  line("root", id_json(p.root));
  line("root_position", point_json(p.root_position));
  line("root_distance", p.root_distance);
  line("trisector", id_json(p.trisector));
  line("branch", id_json(p.branch));
  line("branch_edge", id_json(p.branch_edge));
  line("branch_angle", p.branch_angle);
  line("target_edge", id_json(p.target_edge));
  line("target", point_json(p.target));
  line("reason", p.reason);
  out << "\"branches\": [";
  for (std::size_t k = 0; k < p.branches.size(); ++k)
    out << (k ? ",\n  " : "\n  ") << branch_json(p.branches[k]).dump();
  out << (p.branches.empty() ? "]" : "\n]") << ",\n";
  out << "\"tree\": [";
  for (std::size_t k = 0; k < p.tree.size(); ++k)
    out << (k ? ",\n  " : "\n  ") << tree_json(p.tree[k]).dump();
  out << (p.tree.empty() ? "]" : "\n]") << "\n}\n";
}

void write_route_json(const std::string& path, const RoutePlan& plan) {
  write_atomic(path, [&](std::ostream& out) { write_route_json(out, plan); });
}

RoutePlan read_route_json(std::istream& in, const std::string& source) {
  const nlohmann::json doc = parse_json_object(in, source, "a route plan");
  const JsonFields f(doc, source);
  if (!f.has("format") || f.at("format") != kRouteFormatTag)
    throw Error(source,
                std::string("not a route plan: expected \"format\": \"") +
                    kRouteFormatTag + "\"");
  f.reject_unknown({"format",
                    "version",
                    "provenance",
                    "terminate",
                    "stop_gain",
                    "max_remaining_gain",
                    "max_inaccessible_gain",
                    "accessible_edges",
                    "inaccessible_edges",
                    "robot_radius",
                    "robot",
                    "root",
                    "root_position",
                    "root_distance",
                    "trisector",
                    "branch",
                    "branch_edge",
                    "branch_angle",
                    "target_edge",
                    "target",
                    "reason",
                    "branches",
                    "tree"});
  if (f.integer("version") != kVersion)
    throw Error(source, "version: expected " + std::to_string(kVersion) +
                            ", got " + f.at("version").dump());
  RoutePlan p;
  p.provenance = read_text(f, "provenance", true);
  p.terminate = read_bool(f, "terminate");
  p.stop_gain = f.number("stop_gain");
  p.max_remaining_gain = f.number("max_remaining_gain");
  p.max_inaccessible_gain = f.number("max_inaccessible_gain");
  p.accessible_edges = f.integer("accessible_edges");
  p.inaccessible_edges = f.integer("inaccessible_edges");
  p.robot_radius = f.number("robot_radius");
  p.robot = read_point(f, "robot");
  p.root = read_id(f, "root");
  p.root_position = read_point(f, "root_position");
  p.root_distance = f.number("root_distance");
  p.trisector = read_id(f, "trisector");
  p.branch = read_id(f, "branch");
  p.branch_edge = read_id(f, "branch_edge");
  p.branch_angle = f.number("branch_angle");
  p.target_edge = read_id(f, "target_edge");
  p.target = read_point(f, "target");
  p.reason = read_text(f, "reason", false);
  const nlohmann::json& branches = f.at("branches");
  if (!branches.is_array()) throw Error(source, "branches: must be an array");
  for (std::size_t k = 0; k < branches.size(); ++k)
    p.branches.push_back(read_branch(branches[k], source,
                                     "branches[" + std::to_string(k) + "]"));
  const nlohmann::json& tree = f.at("tree");
  if (!tree.is_array()) throw Error(source, "tree: must be an array");
  for (std::size_t k = 0; k < tree.size(); ++k)
    p.tree.push_back(
        read_tree_edge(tree[k], source, "tree[" + std::to_string(k) + "]"));
  validate_plan(p, source);
  return p;
}

RoutePlan read_route_json(const std::string& path) {
  std::ifstream in = open_input(path);
  return read_route_json(in, path);
}

std::string route_summary(const RoutePlan& p, const std::string& path) {
  Json j;
  j["path"] = path;
  j["format"] = kRouteFormatTag;
  j["terminate"] = p.terminate;
  j["stop_gain"] = p.stop_gain;
  j["max_remaining_gain"] = p.max_remaining_gain;
  j["max_inaccessible_gain"] = p.max_inaccessible_gain;
  j["accessible_edges"] = p.accessible_edges;
  j["inaccessible_edges"] = p.inaccessible_edges;
  j["robot_radius"] = p.robot_radius;
  j["trisector"] = id_json(p.trisector);
  j["root"] = id_json(p.root);
  j["root_distance"] = p.root_distance;
  j["branch"] = id_json(p.branch);
  j["branch_edge"] = id_json(p.branch_edge);
  j["branch_angle"] = p.branch_angle;
  j["target_edge"] = id_json(p.target_edge);
  j["target"] = p.target_edge >= 0 ? point_json(p.target) : Json(nullptr);
  j["target_cost"] =
      p.branch >= 0 ? Json(p.branches[p.branch].cost) : Json(nullptr);
  j["branches"] = p.branches.size();
  j["tree_edges"] = p.tree.size();
  j["reason"] = p.reason;
  return j.dump(2);
}

}  // namespace ts
