#include "plan/route_plan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <queue>
#include <tuple>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/parse.h"
#include "io/robot_profile.h"
#include "io/route_json.h"
#include "io/topology_json.h"
#include "topo/free_space.h"

namespace ts {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTwoPi = 6.283185307179586;
// The branch direction is read this far (metres) from the root along the
// edge, so that the first polyline steps (inside the capture radius of the
// degenerate point, where the field direction is undefined) do not decide it.
constexpr double kAngleReach = 0.25;

// Short numbers for the human-readable reason ("0.0123", "201.25").
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Edges whose far end is not another node: they hang off their `from` node
// as leaves of the tree.
bool leaf_edge(const TopoEdge& e) { return e.to < 0 || e.to == e.from; }

double route_cost(double mean_gain) {
  return 1.0 / std::max(mean_gain, kMinRouteGain);
}

// The structural checks a graph built in memory may fail (the topo.json
// reader guarantees them for files) and the check that info-gain ran.
void check_graph(const TopologyGraph& graph, const std::string& source) {
  const int n = static_cast<int>(graph.points.size());
  for (std::size_t k = 0; k < graph.edges.size(); ++k) {
    const TopoEdge& e = graph.edges[k];
    const std::string at = "edge " + std::to_string(k);
    if (e.id != static_cast<int>(k))
      throw Error(source, at + ": id " + std::to_string(e.id) +
                              " is not its index (ids are edge indices)");
    if (e.from < 0 || e.from >= n || e.to < -1 || e.to >= n)
      throw Error(source, at + ": from/to are not node ids");
    if (!(e.mean_gain >= 0.0) || !std::isfinite(e.mean_gain))
      throw Error(source, at + " has no information gain (mean_gain unset): "
                               "run info-gain on the graph first");
    if (e.polyline.empty()) throw Error(source, at + ": empty polyline");
    for (const Eigen::Vector2d& p : e.polyline)
      if (!p.allFinite()) throw Error(source, at + ": polyline not finite");
    for (const Eigen::Vector2d& p : e.samples)
      if (!p.allFinite()) throw Error(source, at + ": samples not finite");
  }
  for (const DegeneratePoint& p : graph.points)
    if (!p.position.allFinite())
      throw Error(source,
                  "node " + std::to_string(p.id) + ": position not finite");
}

void check_pose(const Pose2D& pose, const FloorMap& map) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) ||
      !std::isfinite(pose.yaw))
    throw Error("--pose", "must be three finite numbers x,y,yaw");
  const GridGeometry& g = map.cells.geometry();
  const Eigen::Vector2i c = g.world_to_cell(pose.position());
  if (!g.inside(c.x(), c.y())) {
    const Eigen::Vector2d hi = g.max_corner();
    throw Error("--pose", "(" + num(pose.x) + ", " + num(pose.y) +
                              ") is outside the floor map, which spans [" +
                              num(g.origin.x()) + ", " + num(hi.x()) + "] x [" +
                              num(g.origin.y()) + ", " + num(hi.y()) + "] m");
  }
}

// Direction (radians in [0, 2 pi)) in which edge e leaves node `root`.
double leaving_angle(const TopoEdge& e, int root,
                     const Eigen::Vector2d& root_position) {
  std::vector<Eigen::Vector2d> pts = e.polyline;
  if (e.to == root && e.from != root) std::reverse(pts.begin(), pts.end());
  Eigen::Vector2d d = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& q : pts) {
    d = q - root_position;
    if (d.norm() >= kAngleReach) break;
  }
  if (d.squaredNorm() == 0.0) return 0.0;
  double a = std::atan2(d.y(), d.x());
  if (a < 0.0) a += kTwoPi;
  return a >= kTwoPi ? 0.0 : a;
}

// The target point of an edge: its sample of largest gain; on ties the one
// nearest the middle of the sample list (the lower index of two equally
// near), so that an edge of constant gain is aimed at its middle, not at
// the node it starts from. Without samples: the middle polyline point.
Eigen::Vector2d target_point(const TopoEdge& e) {
  if (!e.samples.empty() && e.samples.size() == e.sample_gain.size()) {
    const double mid = 0.5 * static_cast<double>(e.samples.size() - 1);
    std::size_t best = 0;
    for (std::size_t k = 1; k < e.samples.size(); ++k) {
      const double gk = e.sample_gain[k], gb = e.sample_gain[best];
      if (gk > gb || (gk == gb && std::abs(k - mid) < std::abs(best - mid)))
        best = k;
    }
    return e.samples[best];
  }
  return e.polyline[e.polyline.size() / 2];
}

// The root: the nearest node with negative winding within the radius, else
// the nearest node. Returns {root, is_trisector}; root -1 without nodes.
std::pair<int, bool> choose_root(const TopologyGraph& graph,
                                 const Eigen::Vector2d& robot,
                                 double trisector_radius) {
  int tri = -1, any = -1;
  double tri_d = kInf, any_d = kInf;
  for (std::size_t k = 0; k < graph.points.size(); ++k) {
    const double d = (graph.points[k].position - robot).norm();
    if (d < any_d) any_d = d, any = static_cast<int>(k);
    if (graph.points[k].winding < 0 && d < tri_d)
      tri_d = d, tri = static_cast<int>(k);
  }
  if (tri >= 0 && tri_d <= trisector_radius) return {tri, true};
  return {any, false};
}

// Prim's minimum-cost spanning tree from `root` over the accessible edges,
// leaf edges (leaf_edge) as extra leaves of their node. Ties: lower edge id.
std::vector<RouteTreeEdge> spanning_tree(const TopologyGraph& graph,
                                         const std::vector<char>& accessible,
                                         const std::vector<double>& cost,
                                         int root) {
  const int n = static_cast<int>(graph.points.size());
  std::vector<std::vector<int>> incident(n);
  for (std::size_t k = 0; k < graph.edges.size(); ++k) {
    if (!accessible[k]) continue;
    const TopoEdge& e = graph.edges[k];
    incident[e.from].push_back(static_cast<int>(k));
    if (!leaf_edge(e)) incident[e.to].push_back(static_cast<int>(k));
  }
  std::vector<RouteTreeEdge> tree;
  if (root < 0) return tree;
  std::vector<char> in_tree(n, 0);
  std::vector<double> node_cost(n, 0.0);  // path cost root -> node
  std::vector<int> node_branch(n, -1);
  // (c(e), edge id, node it was reached from); smallest first.
  using Entry = std::tuple<double, int, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  const auto add_node = [&](int v) {
    in_tree[v] = 1;
    for (int k : incident[v]) {
      const TopoEdge& e = graph.edges[k];
      const int other = leaf_edge(e) ? -1 : (e.from == v ? e.to : e.from);
      if (other < 0 || !in_tree[other]) heap.emplace(cost[k], k, v);
    }
  };
  add_node(root);
  while (!heap.empty()) {
    const auto [c, k, parent] = heap.top();
    heap.pop();
    const TopoEdge& e = graph.edges[k];
    const int child = leaf_edge(e) ? -1 : (e.from == parent ? e.to : e.from);
    if (child >= 0 && in_tree[child]) continue;
    RouteTreeEdge t;
    t.edge = k;
    t.parent = parent;
    t.child = child;
    t.branch_edge = parent == root ? k : node_branch[parent];
    t.gain = e.mean_gain;
    t.cost = c;
    t.path_cost = node_cost[parent] + c;
    tree.push_back(t);
    if (child >= 0) {
      node_cost[child] = t.path_cost;
      node_branch[child] = t.branch_edge;
      add_node(child);
    }
  }
  return tree;
}

}  // namespace

void RoutePlanOptions::validate() const {
  if (!std::isfinite(stop_gain) || !(stop_gain > 0.0) || stop_gain > 1.0)
    throw Error("--stop-gain", "must be in (0, 1], got " + num(stop_gain));
  if (!std::isfinite(robot_radius) || !(robot_radius >= 0.0))
    throw Error("--robot-radius",
                "must be a finite radius >= 0 m, got " + num(robot_radius));
  if (!std::isfinite(trisector_radius) || !(trisector_radius >= 0.0))
    throw Error("--trisector-radius", "must be a finite distance >= 0 m, got " +
                                          num(trisector_radius));
  if (!std::isfinite(harvested_radius) || !(harvested_radius >= 0.0))
    throw Error("--harvested-radius", "must be a finite distance >= 0 m, got " +
                                          num(harvested_radius));
  for (const Eigen::Vector2d& p : harvested)
    if (!p.allFinite())
      throw Error("--harvested", "every point must be finite");
}

namespace {
// RoutePlanOptions::harvested: the gains of `graph` with every sample near
// a harvested place set to 0 and the edges' means recomputed.
TopologyGraph without_harvested(const TopologyGraph& graph,
                                const RoutePlanOptions& o) {
  TopologyGraph out = graph;
  for (TopoEdge& e : out.edges) {
    if (e.samples.empty() || e.samples.size() != e.sample_gain.size()) continue;
    bool changed = false;
    for (std::size_t k = 0; k < e.samples.size(); ++k)
      for (const Eigen::Vector2d& h : o.harvested)
        if ((e.samples[k] - h).norm() <= o.harvested_radius &&
            e.sample_gain[k] != 0.0) {
          e.sample_gain[k] = 0.0;
          changed = true;
        }
    if (!changed) continue;
    double sum = 0.0;
    for (double g : e.sample_gain) sum += g;
    e.mean_gain = sum / static_cast<double>(e.sample_gain.size());
  }
  return out;
}
}  // namespace

// ----- contact test -----

struct ContactTest::Impl {
  FreeSpace space;
  Grid2D<float> distance;  // cells, obstacle_distance(space)
  double radius = 0.0;
  bool any_occupied = false;

  bool occupied(int i, int j) const {
    return space.classes().at(i, j) ==
           static_cast<std::uint8_t>(SpaceClass::kOccupied);
  }
  // Exact: the occupied cells of the disc's bounding window.
  bool touches_exact(const Eigen::Vector2d& p) const {
    const GridGeometry& g = space.classes().geometry();
    const double res = g.resolution;
    const Eigen::Vector2d lo =
        g.world_to_grid(p - Eigen::Vector2d::Constant(radius));
    const Eigen::Vector2d hi =
        g.world_to_grid(p + Eigen::Vector2d::Constant(radius));
    const int i0 = std::max(0, static_cast<int>(std::floor(lo.x())) - 1);
    const int j0 = std::max(0, static_cast<int>(std::floor(lo.y())) - 1);
    const int i1 =
        std::min(g.width - 1, static_cast<int>(std::floor(hi.x())) + 1);
    const int j1 =
        std::min(g.height - 1, static_cast<int>(std::floor(hi.y())) + 1);
    const double r2 = radius * radius;
    for (int j = j0; j <= j1; ++j) {
      const double y0 = g.origin.y() + j * res, y1 = y0 + res;
      const double dy = std::max({y0 - p.y(), 0.0, p.y() - y1});
      for (int i = i0; i <= i1; ++i) {
        if (!occupied(i, j)) continue;
        const double x0 = g.origin.x() + i * res, x1 = x0 + res;
        const double dx = std::max({x0 - p.x(), 0.0, p.x() - x1});
        const double d2 = dx * dx + dy * dy;
        if (d2 < r2 || d2 == 0.0) return true;
      }
    }
    return false;
  }
};

ContactTest::ContactTest(const FloorMap& map, double radius)
    : impl_(std::make_unique<Impl>()) {
  if (!std::isfinite(radius) || radius < 0.0)
    throw Error("--robot-radius", "must be a finite radius >= 0 m");
  impl_->space = FreeSpace(map);
  impl_->radius = radius;
  impl_->any_occupied = impl_->space.occupied_cells() > 0;
  if (impl_->any_occupied) impl_->distance = obstacle_distance(impl_->space);
}
ContactTest::~ContactTest() = default;
ContactTest::ContactTest(ContactTest&&) noexcept = default;
ContactTest& ContactTest::operator=(ContactTest&&) noexcept = default;

double ContactTest::radius() const { return impl_->radius; }

bool ContactTest::touches(const Eigen::Vector2d& p) const {
  const Impl& m = *impl_;
  if (!m.any_occupied) return false;
  const GridGeometry& g = m.distance.geometry();
  const Eigen::Vector2i c = g.world_to_cell(p);
  if (g.inside(c.x(), c.y())) {
    // D = distance between the centre of p's cell and the nearest occupied
    // cell centre. p lies within res/sqrt2 of its cell centre and every
    // point of a cell within res/sqrt2 of that cell's centre, so the nearest
    // occupied square is at least D - sqrt2 res and at most D + res/sqrt2
    // away from p.
    const double res = g.resolution;
    const double d = static_cast<double>(m.distance.at(c.x(), c.y())) * res;
    // (1 nm of slack for the float distances.)
    if (d - std::sqrt(2.0) * res > m.radius + 1e-9) return false;
    if (d + std::sqrt(0.5) * res < m.radius - 1e-9) return true;
  }
  return m.touches_exact(p);
}

bool ContactTest::accessible(const TopoEdge& edge) const {
  for (const Eigen::Vector2d& p : edge.samples)
    if (touches(p)) return false;
  for (const Eigen::Vector2d& p : edge.polyline)
    if (touches(p)) return false;
  return true;
}

bool edge_accessible(const TopoEdge& edge, const FloorMap& map,
                     double robot_radius) {
  return ContactTest(map, robot_radius).accessible(edge);
}

// ----- reachable space -----

ReachableSpace::ReachableSpace(const FloorMap& map, const ContactTest& contact,
                               const Eigen::Vector2d& start) {
  const FreeSpace space(map);
  const GridGeometry& g = map.cells.geometry();
  reach_ = Grid2D<std::uint8_t>(g, 0);
  auto is_free = [&](int i, int j) {
    return space.classes().at(i, j) ==
           static_cast<std::uint8_t>(SpaceClass::kFree);
  };
  // clear: 0 unknown yet, 1 clear, 2 not clear (computed lazily: the disc
  // test is the expensive part and most of a large map is never visited).
  Grid2D<std::uint8_t> clear(g, 0);
  auto is_clear = [&](int i, int j) {
    std::uint8_t& c = clear.at(i, j);
    if (c == 0)
      c = is_free(i, j) && !contact.touches(g.cell_center(i, j)) ? 1 : 2;
    return c == 1;
  };
  const Eigen::Vector2i s = g.world_to_cell(start);
  if (!g.inside(s.x(), s.y()) || !is_free(s.x(), s.y())) return;
  std::vector<int> queue;
  auto push = [&](int i, int j) {
    reach_.at(i, j) = 1;
    queue.push_back(j * g.width + i);
  };
  if (is_clear(s.x(), s.y())) {
    push(s.x(), s.y());
  } else {
    // Seeds: clear cells near the start, connected to it through free cells
    // inside the window (so that no seed lies behind a thin wall).
    const int w =
        static_cast<int>(std::ceil(2.0 * contact.radius() / g.resolution)) + 1;
    Grid2D<std::uint8_t> seen(g, 0);
    std::vector<int> local{s.y() * g.width + s.x()};
    seen.at(s.x(), s.y()) = 1;
    for (std::size_t k = 0; k < local.size(); ++k) {
      const int i = local[k] % g.width, j = local[k] / g.width;
      if (is_clear(i, j)) push(i, j);
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int a = i + di, b = j + dj;
          if (!g.inside(a, b) || std::abs(a - s.x()) > w ||
              std::abs(b - s.y()) > w || seen.at(a, b) || !is_free(a, b))
            continue;
          seen.at(a, b) = 1;
          local.push_back(b * g.width + a);
        }
    }
  }
  for (std::size_t k = 0; k < queue.size(); ++k) {
    const int i = queue[k] % g.width, j = queue[k] / g.width;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int a = i + di, b = j + dj;
        if (!g.inside(a, b) || reach_.at(a, b) || !is_clear(a, b)) continue;
        push(a, b);
      }
  }
  cells_ = queue.size();
}

bool ReachableSpace::reachable(const Eigen::Vector2d& p) const {
  const GridGeometry& g = reach_.geometry();
  const Eigen::Vector2i c = g.world_to_cell(p);
  return g.inside(c.x(), c.y()) && reach_.at(c.x(), c.y()) != 0;
}

std::vector<Eigen::Vector2d> ReachableSpace::lattice_points(
    double spacing) const {
  const double res = reach_.resolution();
  const long k = std::max(1L, std::lround(spacing / res));
  auto on_lattice = [&](double c) {
    const long w = static_cast<long>(std::floor(c / res));
    return ((w % k) + k) % k == 0;
  };
  std::vector<Eigen::Vector2d> out;
  for (int j = 0; j < reach_.height(); ++j)
    for (int i = 0; i < reach_.width(); ++i) {
      if (!reach_.at(i, j)) continue;
      const Eigen::Vector2d p = reach_.cell_center(i, j);
      if (on_lattice(p.x()) && on_lattice(p.y())) out.push_back(p);
    }
  return out;
}

bool ReachableSpace::accessible(const TopoEdge& edge) const {
  const std::vector<Eigen::Vector2d>& points =
      edge.samples.empty() ? edge.polyline : edge.samples;
  for (const Eigen::Vector2d& p : points)
    if (reachable(p)) return true;
  return false;
}

// ----- planning -----

// Both plan_route: with the caller's contact test and reachable space, or
// (null) its own.
static RoutePlan plan_route_impl(const TopologyGraph& graph_in,
                                 const FloorMap& map, const Pose2D& pose,
                                 const RoutePlanOptions& options,
                                 const ContactTest* shared_contact,
                                 const ReachableSpace* shared_reach);

RoutePlan plan_route(const TopologyGraph& graph, const FloorMap& map,
                     const Pose2D& pose, const RoutePlanOptions& options) {
  return plan_route_impl(graph, map, pose, options, nullptr, nullptr);
}

RoutePlan plan_route(const TopologyGraph& graph, const FloorMap& map,
                     const Pose2D& pose, const RoutePlanOptions& options,
                     const ContactTest& contact, const ReachableSpace& reach) {
  return plan_route_impl(graph, map, pose, options, &contact, &reach);
}

static RoutePlan plan_route_impl(const TopologyGraph& graph_in,
                                 const FloorMap& map, const Pose2D& pose,
                                 const RoutePlanOptions& options,
                                 const ContactTest* shared_contact,
                                 const ReachableSpace* shared_reach) {
  options.validate();
  check_graph(graph_in, "topology graph");
  const TopologyGraph harvested_graph =
      options.harvested.empty() ? TopologyGraph()
                                : without_harvested(graph_in, options);
  const TopologyGraph& graph =
      options.harvested.empty() ? graph_in : harvested_graph;
  check_pose(pose, map);
  if (shared_contact && shared_contact->radius() != options.robot_radius)
    throw Error("--robot-radius",
                "the shared contact test is of another robot radius");
  // Built here unless the caller shares its own (the same sets).
  std::optional<ContactTest> own_contact;
  if (!shared_contact) own_contact.emplace(map, options.robot_radius);
  const ContactTest& contact = shared_contact ? *shared_contact : *own_contact;
  std::optional<ReachableSpace> own_reach;
  if (!shared_reach) own_reach.emplace(map, contact, pose.position());
  const ReachableSpace& reach = shared_reach ? *shared_reach : *own_reach;

  RoutePlan plan;
  plan.stop_gain = options.stop_gain;
  plan.robot_radius = options.robot_radius;
  plan.robot = pose.position();

  // 1-2. Accessibility, costs and the termination test.
  const std::size_t m = graph.edges.size();
  std::vector<char> accessible(m, 0);
  std::vector<double> cost(m, 0.0);
  int best_accessible = -1;  // largest gain, lower id on ties
  for (std::size_t k = 0; k < m; ++k) {
    const TopoEdge& e = graph.edges[k];
    accessible[k] = reach.accessible(e) ? 1 : 0;
    cost[k] = route_cost(e.mean_gain);
    if (accessible[k]) {
      ++plan.accessible_edges;
      if (best_accessible < 0 ||
          e.mean_gain > graph.edges[best_accessible].mean_gain)
        best_accessible = static_cast<int>(k);
    } else {
      ++plan.inaccessible_edges;
      plan.max_inaccessible_gain =
          std::max(plan.max_inaccessible_gain, e.mean_gain);
    }
  }
  if (best_accessible >= 0)
    plan.max_remaining_gain = graph.edges[best_accessible].mean_gain;
  plan.terminate =
      plan.accessible_edges > 0 && plan.max_remaining_gain < options.stop_gain;

  // 3. The root.
  const auto [root, at_trisector] =
      choose_root(graph, plan.robot, options.trisector_radius);
  plan.root = root;
  if (root >= 0) {
    plan.root_position = graph.points[root].position;
    plan.root_distance = (plan.root_position - plan.robot).norm();
    if (at_trisector) plan.trisector = root;
  }

  // 4. The tree.
  plan.tree = spanning_tree(graph, accessible, cost, root);

  // 5. Branches: every edge at the root, in id order.
  for (std::size_t k = 0; k < m && root >= 0; ++k) {
    const TopoEdge& e = graph.edges[k];
    if (e.from != root && e.to != root) continue;
    RouteBranch b;
    b.edge = static_cast<int>(k);
    b.neighbour = e.to < 0 ? -1 : (e.from == root ? e.to : e.from);
    b.angle = leaving_angle(e, root, plan.root_position);
    b.accessible = accessible[k] != 0;
    b.edge_gain = e.mean_gain;
    b.edge_cost = cost[k];
    b.cost = kInf;
    b.max_gain = e.mean_gain;
    for (const RouteTreeEdge& t : plan.tree) {
      if (t.edge == b.edge) b.in_tree = true;
      if (t.branch_edge != b.edge) continue;
      ++b.subtree_edges;
      b.max_gain = std::max(b.max_gain, t.gain);
      if (t.gain < options.stop_gain) continue;
      ++b.targets;
      if (t.path_cost < b.cost ||
          (t.path_cost == b.cost && t.edge < b.target_edge)) {
        b.cost = t.path_cost;
        b.target_edge = t.edge;
      }
    }
    plan.branches.push_back(b);
  }

  // The choice: least cost, lower edge id on ties (branches are in id
  // order, so the first minimum wins).
  for (std::size_t k = 0; k < plan.branches.size(); ++k) {
    const RouteBranch& b = plan.branches[k];
    if (!b.in_tree || !std::isfinite(b.cost)) continue;
    if (plan.branch < 0 || b.cost < plan.branches[plan.branch].cost)
      plan.branch = static_cast<int>(k);
  }

  const std::string root_text =
      root < 0 ? std::string("no node")
               : std::string(at_trisector ? "trisector " : "node ") +
                     std::to_string(root) + " (" + num(plan.root_distance) +
                     " m away" +
                     (at_trisector ? std::string(")")
                                   : std::string(", no trisector within ") +
                                         num(options.trisector_radius) + " m)");
  if (m == 0) {
    plan.reason =
        "the graph has no edges: nothing to route along, no grounds "
        "to stop";
  } else if (plan.accessible_edges == 0) {
    plan.reason = "none of the " + std::to_string(m) +
                  " edges is accessible for a robot of radius " +
                  num(options.robot_radius) + " m: no grounds to stop";
  } else if (plan.terminate) {
    plan.reason = "every accessible edge has mean gain below " +
                  num(options.stop_gain) + " (largest " +
                  num(plan.max_remaining_gain) + "): exploration finished";
  } else if (plan.branch >= 0) {
    const RouteBranch& b = plan.branches[plan.branch];
    plan.branch_edge = b.edge;
    plan.branch_angle = b.angle;
    plan.target_edge = b.target_edge;
    int in_tree = 0;
    for (const RouteBranch& x : plan.branches) in_tree += x.in_tree;
    plan.reason = "at " + root_text + ": leave along edge " +
                  std::to_string(b.edge) + "; its branch reaches target edge " +
                  std::to_string(b.target_edge) + " (gain " +
                  num(graph.edges[b.target_edge].mean_gain) +
                  ") at tree cost " + num(b.cost) + ", the least of " +
                  std::to_string(in_tree) + " branch(es)";
  } else {
    plan.target_edge = best_accessible;
    plan.reason = "at " + root_text +
                  ": no target (gain >= " + num(options.stop_gain) +
                  ") is reachable along accessible edges; head for edge " +
                  std::to_string(best_accessible) + " (gain " +
                  num(plan.max_remaining_gain) + ") without a branch";
  }
  if (plan.target_edge >= 0)
    plan.target = target_point(graph.edges[plan.target_edge]);
  return plan;
}

std::string plan_route_file(const RoutePlanFiles& files, const Pose2D& pose,
                            RoutePlanOptions options,
                            const std::string& provenance) {
  if (file_extension(files.output) != ".json")
    throw Error(files.output, "the output must be a .json file");
  check_not_input(files.output, {files.input, files.map});
  const TopologyGraph graph = read_topology_json(files.input);
  check_graph(graph, files.input);
  const FloorMap map = read_floor_map(files.map);
  check_not_input(files.output, {resolve_beside(files.map, map.meta.image)});
  if (!files.robot.empty())
    options.robot_radius = load_robot_profile(files.robot).base_radius;
  RoutePlan plan = plan_route(graph, map, pose, options);
  plan.provenance = provenance;
  write_route_json(files.output, plan);
  return route_summary(plan, files.output);
}

std::vector<std::vector<Eigen::Vector2d>> route_skeleton(
    const TopologyGraph& graph, const RoutePlan& route,
    const Eigen::Vector2d& target) {
  std::vector<std::vector<Eigen::Vector2d>> out;
  auto polyline = [&](int id) -> const std::vector<Eigen::Vector2d>* {
    for (const TopoEdge& e : graph.edges)
      if (e.id == id) return &e.polyline;
    return nullptr;
  };
  // The tree edge passing nearest to the target.
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < route.tree.size(); ++k) {
    const std::vector<Eigen::Vector2d>* line = polyline(route.tree[k].edge);
    if (!line) continue;
    for (const Eigen::Vector2d& p : *line) {
      const double d = (p - target).norm();
      if (d < best_d) {
        best_d = d;
        best = static_cast<int>(k);
      }
    }
  }
  if (best < 0) {
    // No tree to follow (a graph without nodes, or a tree of no edge in
    // this graph): the whole skeleton is the corridor.
    for (const TopoEdge& e : graph.edges)
      if (!e.polyline.empty()) out.push_back(e.polyline);
    return out;
  }
  // Up the tree to the root: the tree edge whose child is this one's parent.
  std::vector<int> chain{best};
  for (std::size_t guard = 0; guard < route.tree.size(); ++guard) {
    const int parent =
        route.tree[static_cast<std::size_t>(chain.back())].parent;
    if (parent == route.root) break;
    int up = -1;
    for (std::size_t k = 0; k < route.tree.size(); ++k)
      if (route.tree[k].child == parent) {
        up = static_cast<int>(k);
        break;
      }
    if (up < 0) break;
    chain.push_back(up);
  }
  for (auto it = chain.rbegin(); it != chain.rend(); ++it)
    out.push_back(*polyline(route.tree[static_cast<std::size_t>(*it)].edge));
  return out;
}

}  // namespace ts
