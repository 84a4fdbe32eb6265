#include "topo/topo_graph.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <numeric>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/geometry2d.h"
#include "core/union_find.h"
#include "core/log.h"
#include "core/parse.h"
#include "io/tfield.h"
#include "io/topology_json.h"
#include "topo/free_space.h"

namespace ts {
namespace {

// Largest distance from a point of `a` to the polyline `b`; stops early
// (returning a value > limit) once it exceeds `limit`.
double directed_hausdorff(const std::vector<Eigen::Vector2d>& a,
                          const std::vector<Eigen::Vector2d>& b, double limit) {
  double worst = 0.0;
  for (const Eigen::Vector2d& p : a) {
    double best = std::numeric_limits<double>::infinity();
    if (b.size() == 1) best = (p - b[0]).norm();
    for (std::size_t k = 1; k < b.size() && best > worst; ++k)
      best = std::min(best, point_segment_distance(p, b[k - 1], b[k]));
    worst = std::max(worst, best);
    if (worst > limit) return worst;
  }
  return worst;
}

// True when every point of `a` lies within `limit` of the polyline `b`.
// Two traces of one streamline run along each other (the same way or
// reversed), so each point is first sought near the segment that matched
// the previous point (a window of 16 segments either way), and only then
// along all of b.
bool covers(const std::vector<Eigen::Vector2d>& b,
            const std::vector<Eigen::Vector2d>& a, double limit) {
  if (a.empty()) return true;
  if (b.size() == 1) {
    for (const Eigen::Vector2d& p : a)
      if ((p - b[0]).norm() > limit) return false;
    return true;
  }
  const long m = static_cast<long>(b.size()) - 1;  // segments 1..m
  auto near_segment = [&](const Eigen::Vector2d& p, long k) {
    return point_segment_distance(p, b[k - 1], b[k]) <= limit;
  };
  auto find = [&](const Eigen::Vector2d& p, long hint) -> long {
    constexpr long kWindow = 16;
    for (long d = 0; d <= kWindow; ++d) {
      if (hint + d <= m && near_segment(p, hint + d)) return hint + d;
      if (d > 0 && hint - d >= 1 && near_segment(p, hint - d)) return hint - d;
    }
    for (long k = 1; k <= m; ++k)
      if (near_segment(p, k)) return k;
    return -1;
  };
  long hint = 1;
  for (const Eigen::Vector2d& p : a) {
    hint = find(p, hint);
    if (hint < 0) return false;
  }
  return true;
}

// Drops the interior points of straight runs (the cell-centre staircase of
// a grid path keeps only its corners).
std::vector<Eigen::Vector2d> drop_collinear(
    const std::vector<Eigen::Vector2d>& p) {
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> out{p.front()};
  for (std::size_t k = 1; k + 1 < p.size(); ++k) {
    const Eigen::Vector2d u = p[k] - out.back(), v = p[k + 1] - p[k];
    const double cross = u.x() * v.y() - u.y() * v.x();
    if (std::abs(cross) > 1e-9 * u.norm() * v.norm() || u.dot(v) <= 0.0)
      out.push_back(p[k]);
  }
  out.push_back(p.back());
  return out;
}

// True when the closed curve `ring` (even-odd rule) encloses the centre of
// a map cell that is not free, or one of `points` other than a and b: then
// two edges forming it are not homotopic in the free space punctured at the
// other points. Scanline over the map rows the ring spans.
bool encloses_anything(const std::vector<Eigen::Vector2d>& ring,
                       const FreeSpace& space,
                       const std::vector<DegeneratePoint>& points, int a,
                       int b) {
  const std::size_t n = ring.size();
  auto inside = [&](const Eigen::Vector2d& q) {
    bool in = false;
    for (std::size_t k = 0, l = n - 1; k < n; l = k++) {
      const Eigen::Vector2d& p0 = ring[l];
      const Eigen::Vector2d& p1 = ring[k];
      if ((p0.y() > q.y()) != (p1.y() > q.y()) &&
          q.x() <
              p0.x() + (q.y() - p0.y()) * (p1.x() - p0.x()) / (p1.y() - p0.y()))
        in = !in;
    }
    return in;
  };
  for (const DegeneratePoint& p : points)
    if (p.id != a && p.id != b && inside(p.position)) return true;
  if (!space.has_map()) return false;
  const Grid2D<std::uint8_t>& c = space.classes();
  Eigen::Vector2d lo = ring[0], hi = ring[0];
  for (const Eigen::Vector2d& p : ring) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector2d glo = c.geometry().world_to_grid(lo);
  const Eigen::Vector2d ghi = c.geometry().world_to_grid(hi);
  const int j0 = std::max(0, static_cast<int>(std::floor(glo.y() - 0.5)));
  const int j1 = std::min(c.height() - 1, static_cast<int>(std::ceil(ghi.y())));
  std::vector<double> xs;
  for (int j = j0; j <= j1; ++j) {
    const double y = c.origin().y() + (j + 0.5) * c.resolution();
    xs.clear();
    for (std::size_t k = 0, l = n - 1; k < n; l = k++) {
      const Eigen::Vector2d& p0 = ring[l];
      const Eigen::Vector2d& p1 = ring[k];
      if ((p0.y() > y) != (p1.y() > y))
        xs.push_back(p0.x() +
                     (y - p0.y()) * (p1.x() - p0.x()) / (p1.y() - p0.y()));
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Cell centres strictly between xs[k] and xs[k + 1].
      const double g0 = (xs[k] - c.origin().x()) / c.resolution() - 0.5;
      const double g1 = (xs[k + 1] - c.origin().x()) / c.resolution() - 0.5;
      const int i0 = std::max(0, static_cast<int>(std::floor(g0)) + 1);
      const int i1 =
          std::min(c.width() - 1, static_cast<int>(std::ceil(g1)) - 1);
      for (int i = i0; i <= i1; ++i)
        if (c.at(i, j) != static_cast<std::uint8_t>(SpaceClass::kFree))
          return true;
    }
  }
  return false;
}

// Removes the later of two traces that are one graph edge: two traces
// joining the same two points (either way: a separatrix traced from both
// ends, or two rays of one point running into the same streamline) whose
// polylines are within `tolerance` (Hausdorff, metres) or bound a region
// free of obstacles, unknown cells and other points (homotopic edges); and
// two traces from the same point with the same end elsewhere within
// `tolerance` of each other.
void remove_duplicates(std::vector<TopoEdge>& edges,
                       const std::vector<DegeneratePoint>& points,
                       const FreeSpace& space, double tolerance) {
  std::vector<bool> drop(edges.size(), false);
  auto middle_near = [&](const std::vector<Eigen::Vector2d>& a,
                         const std::vector<Eigen::Vector2d>& b) {
    const Eigen::Vector2d& p = a[a.size() / 2];
    if (b.size() == 1) return (p - b[0]).norm() <= tolerance;
    for (std::size_t k = 1; k < b.size(); ++k)
      if (point_segment_distance(p, b[k - 1], b[k]) <= tolerance) return true;
    return false;
  };
  // The middle of each against the other first: the ends of two traces
  // between the same points always agree, their middles do not when the
  // traces differ.
  auto within = [&](std::size_t x, std::size_t y) {
    if (tolerance <= 0.0) return false;
    const auto& px = edges[x].polyline;
    const auto& py = edges[y].polyline;
    // Cheap rejection first: the middle of each against the other.
    if (!middle_near(px, py) || !middle_near(py, px)) return false;
    return covers(px, py, tolerance) && covers(py, px, tolerance);
  };
  for (std::size_t x = 0; x < edges.size(); ++x) {
    if (drop[x]) continue;
    const TopoEdge& ex = edges[x];
    for (std::size_t y = x + 1; y < edges.size(); ++y) {
      if (drop[y]) continue;
      const TopoEdge& ey = edges[y];
      if (ex.to < 0) {
        if (ey.to < 0 && ey.from == ex.from && ey.end == ex.end && within(x, y))
          drop[y] = true;
        continue;
      }
      const bool reversed = ey.from == ex.to && ey.to == ex.from;
      const bool same = ey.from == ex.from && ey.to == ex.to;
      if (!(reversed || same)) continue;
      if (within(x, y)) {
        drop[y] = true;
        continue;
      }
      // The ring: x's polyline, then y's back to the start.
      std::vector<Eigen::Vector2d> ring = ex.polyline;
      if (same)
        ring.insert(ring.end(), ey.polyline.rbegin(), ey.polyline.rend());
      else
        ring.insert(ring.end(), ey.polyline.begin(), ey.polyline.end());
      if (!encloses_anything(ring, space, points, ex.from, ex.to))
        drop[y] = true;
    }
  }
  std::size_t k = 0;
  for (std::size_t x = 0; x < edges.size(); ++x) {
    if (drop[x]) continue;
    if (k != x) edges[k] = std::move(edges[x]);
    ++k;
  }
  edges.resize(k);
}

// Joins the components of the traced graph along free-space paths (§6).
void repair(TopologyGraph& g, const FreeSpace& space) {
  const int n = static_cast<int>(g.points.size());
  std::vector<int> comp = node_components(g);
  const int components =
      n == 0 ? 0 : *std::max_element(comp.begin(), comp.end()) + 1;
  if (components < 2) return;
  std::vector<Eigen::Vector2d> sources;
  for (const DegeneratePoint& p : g.points) sources.push_back(p.position);
  const GeodesicVoronoi voronoi = geodesic_voronoi(space, sources);
  std::vector<SourcePair> pairs =
      adjacent_source_pairs(voronoi, space, sources);
  // Kruskal over the components.
  UnionFind sets(static_cast<std::size_t>(components));
  int added = 0;
  for (SourcePair& pair : pairs) {
    if (!sets.unite(comp[pair.a], comp[pair.b])) continue;
    TopoEdge e;
    e.from = pair.a;
    e.to = pair.b;
    e.end = EdgeEnd::kRepaired;
    e.polyline = drop_collinear(pair.polyline);
    e.length = polyline_length(e.polyline);
    g.edges.push_back(std::move(e));
    ++added;
  }
  log_debug("repair: " + std::to_string(components) + " components, " +
            std::to_string(added) + " edges added");
}

}  // namespace

void TopologyOptions::validate() const {
  detection.validate();
  trace.validate();
  if (!(duplicate_tolerance >= 0.0 && duplicate_tolerance <= 100.0))
    throw Error("--duplicate-tolerance", "must be in [0, 100] cells");
}

double polyline_hausdorff(const std::vector<Eigen::Vector2d>& a,
                          const std::vector<Eigen::Vector2d>& b) {
  if (a.empty() || b.empty()) return std::numeric_limits<double>::infinity();
  const double inf = std::numeric_limits<double>::infinity();
  return std::max(directed_hausdorff(a, b, inf), directed_hausdorff(b, a, inf));
}

TopologyGraph extract_topology(const TensorField& field, std::size_t frame,
                               const FloorMap* map,
                               const TopologyOptions& options,
                               const std::string& source) {
  options.validate();
  field.validate(source);
  if (frame >= field.frame_count())
    throw Error(source, "frame " + std::to_string(frame) +
                            " is out of range: the field has " +
                            std::to_string(field.frame_count()) + " frame(s)");
  TopologyGraph g;
  g.grid = field.grid;
  g.time = field.times[frame];
  g.frame = static_cast<int>(frame);

  std::vector<DegeneratePoint> found = detect_degenerate_points(
      field.frames[frame], field.grid, options.detection);
  const FreeSpace space = map ? FreeSpace(*map) : FreeSpace();
  for (DegeneratePoint& p : found) {
    const SpaceClass c = space.classify(p.position);
    if (c == SpaceClass::kOccupied) {
      ++g.excluded_occupied;
    } else if (c == SpaceClass::kUnknown) {
      ++g.excluded_unknown;
    } else {
      p.id = static_cast<int>(g.points.size());
      g.points.push_back(std::move(p));
    }
  }
  for (DegeneratePoint& p : g.points)
    p.lfs = local_feature_size(space, p.position);

  const SeparatrixTracer tracer(field, frame, g.points, space, options.trace);
  for (const DegeneratePoint& p : g.points) {
    for (double angle : p.separatrix_angles) {
      SeparatrixTrace t = tracer.trace(p.id, angle);
      TopoEdge e;
      e.from = p.id;
      e.to = t.to;
      e.end = t.end;
      e.polyline = std::move(t.polyline);
      e.length = t.length;
      g.edges.push_back(std::move(e));
    }
  }
  remove_duplicates(g.edges, g.points, space,
                    options.duplicate_tolerance * field.grid.resolution);
  if (options.repair && space.has_map()) repair(g, space);
  for (std::size_t k = 0; k < g.edges.size(); ++k)
    g.edges[k].id = static_cast<int>(k);
  if (options.medial_axis)
    g.medial_axis = medial_axis(space, obstacle_distance(space));
  return g;
}

std::string extract_topology_file(const std::string& input, int frame,
                                  const std::string& map_path,
                                  const std::string& output,
                                  const TopologyOptions& options,
                                  const std::string& provenance) {
  if (file_extension(output) != ".json")
    throw Error(output, "the output must be a .json file");
  check_not_input(output, {input, map_path});
  const TensorField field = read_tfield(input);
  if (frame < -1 || frame >= static_cast<int>(field.frame_count()))
    throw Error(input, "frame " + std::to_string(frame) +
                           " is out of range: the field has " +
                           std::to_string(field.frame_count()) + " frame(s)");
  const std::size_t k =
      frame < 0 ? field.frame_count() - 1 : static_cast<std::size_t>(frame);
  const FloorMap map = read_floor_map(map_path);
  check_not_input(output, {resolve_beside(map_path, map.meta.image)});
  // The map must overlap the field, else every point would be "unknown".
  const Eigen::Vector2d flo = field.grid.origin, fhi = field.grid.max_corner();
  const Eigen::Vector2d mlo = map.cells.origin(),
                        mhi = map.cells.geometry().max_corner();
  if (!(mlo.x() < fhi.x() && mlo.y() < fhi.y() && flo.x() < mhi.x() &&
        flo.y() < mhi.y()))
    throw Error(map_path,
                "the floor map does not overlap the field of " + input);
  TopologyGraph g = extract_topology(field, k, &map, options, input);
  g.provenance = provenance;
  write_topology_json(output, g);
  nlohmann::ordered_json j =
      nlohmann::ordered_json::parse(topology_info(g, output));
  // The frames the robot follows (design.md §5: frames m..K of a sequence,
  // m = K / 2): the interpolation matches the key frame K only softly and
  // can bring back a pair that topo-simplify cancelled there, so their
  // points are counted too (known free space, as the nodes).
  if (field.frame_count() > 1) {
    const FreeSpace space(map);
    const std::size_t last = field.frame_count() - 1;
    nlohmann::ordered_json frames = nlohmann::ordered_json::array();
    for (std::size_t f = last / 2; f <= last; ++f) {
      int wedges = 0, trisectors = 0, other = 0;
      for (const DegeneratePoint& p : detect_degenerate_points(
               field.frames[f], field.grid, options.detection)) {
        if (space.classify(p.position) != SpaceClass::kFree) continue;
        wedges += p.type == DegenerateType::kWedge;
        trisectors += p.type == DegenerateType::kTrisector;
        other += p.type == DegenerateType::kHigherOrder;
      }
      frames.push_back({{"frame", f},
                        {"time", field.times[f]},
                        {"wedges", wedges},
                        {"trisectors", trisectors},
                        {"higher_order", other}});
    }
    j["followed_frames"] = frames;
  }
  return j.dump(2);
}

}  // namespace ts
