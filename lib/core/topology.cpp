#include "core/topology.h"

#include <algorithm>
#include <numeric>

#include "core/union_find.h"

namespace ts {

const char* to_string(DegenerateType type) {
  switch (type) {
    case DegenerateType::kWedge:
      return "wedge";
    case DegenerateType::kTrisector:
      return "trisector";
    case DegenerateType::kHigherOrder:
      return "higher_order";
    case DegenerateType::kSource:
      return "source";
    case DegenerateType::kSink:
      return "sink";
    case DegenerateType::kSaddle:
      return "saddle";
  }
  return "?";
}

const char* to_string(EdgeEnd end) {
  switch (end) {
    case EdgeEnd::kDegeneratePoint:
      return "degenerate_point";
    case EdgeEnd::kObstacle:
      return "obstacle";
    case EdgeEnd::kUnknown:
      return "unknown";
    case EdgeEnd::kBorder:
      return "border";
    case EdgeEnd::kLoop:
      return "loop";
    case EdgeEnd::kLengthLimit:
      return "length_limit";
    case EdgeEnd::kRepaired:
      return "repaired";
    case EdgeEnd::kZeroField:
      return "zero_field";
  }
  return "?";
}

bool parse_degenerate_type(const std::string& name, DegenerateType* type) {
  for (DegenerateType t :
       {DegenerateType::kWedge, DegenerateType::kTrisector,
        DegenerateType::kHigherOrder, DegenerateType::kSource,
        DegenerateType::kSink, DegenerateType::kSaddle}) {
    if (name == to_string(t)) {
      *type = t;
      return true;
    }
  }
  return false;
}

const char* to_string(DegeneratePoint::Location location) {
  switch (location) {
    case DegeneratePoint::Location::kBilinearRoot:
      return "bilinear_root";
    case DegeneratePoint::Location::kOutlineRoot:
      return "outline_root";
    case DegeneratePoint::Location::kMinimumNorm:
      return "min_norm";
  }
  return "?";
}

const char* to_string(DegeneratePoint::RaySource rays) {
  return rays == DegeneratePoint::RaySource::kJacobian ? "jacobian" : "circle";
}

bool parse_point_location(const std::string& s,
                          DegeneratePoint::Location* location) {
  using L = DegeneratePoint::Location;
  for (L l : {L::kBilinearRoot, L::kOutlineRoot, L::kMinimumNorm})
    if (s == to_string(l)) {
      *location = l;
      return true;
    }
  return false;
}

bool parse_ray_source(const std::string& s, DegeneratePoint::RaySource* rays) {
  using R = DegeneratePoint::RaySource;
  for (R r : {R::kJacobian, R::kCircle})
    if (s == to_string(r)) {
      *rays = r;
      return true;
    }
  return false;
}

bool parse_edge_end(const std::string& name, EdgeEnd* end) {
  for (EdgeEnd e :
       {EdgeEnd::kDegeneratePoint, EdgeEnd::kObstacle, EdgeEnd::kUnknown,
        EdgeEnd::kBorder, EdgeEnd::kLoop, EdgeEnd::kLengthLimit,
        EdgeEnd::kRepaired, EdgeEnd::kZeroField}) {
    if (name == to_string(e)) {
      *end = e;
      return true;
    }
  }
  return false;
}

std::vector<int> node_components(const TopologyGraph& graph) {
  const int n = static_cast<int>(graph.points.size());
  UnionFind sets(static_cast<std::size_t>(n));
  for (const TopoEdge& e : graph.edges) {
    if (e.from < 0 || e.to < 0 || e.from >= n || e.to >= n) continue;
    sets.unite(e.from, e.to);
  }
  std::vector<int> label(n, -1), out(n);
  int next = 0;
  for (int k = 0; k < n; ++k) {
    const int r = static_cast<int>(sets.find(k));
    if (label[r] < 0) label[r] = next++;
    out[k] = label[r];
  }
  return out;
}

}  // namespace ts
