#include "eval/skeleton_similarity.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <queue>

#include "core/atomic_file.h"
#include "core/cell_class.h"
#include "core/error.h"
#include "core/parse.h"
#include "io/topology_json.h"
#include "topo/free_space.h"

namespace ts {
namespace {

// The 8 neighbours in cyclic order (E, NE, N, NW, W, SW, S, SE).
constexpr int kDi[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kDj[8] = {0, 1, 1, 1, 0, -1, -1, -1};
const double kSqrt2 = std::sqrt(2.0);

bool on_at(const PixelSkeleton& s, int i, int j) {
  return s.grid.inside(i, j) && s.on[s.grid.index(i, j)];
}

// Runs of skeleton cells in the cyclic 8-neighbourhood (crossing number),
// and the number of skeleton neighbours.
int runs(const PixelSkeleton& s, int i, int j, int* neighbours = nullptr) {
  int r = 0, n = 0;
  for (int k = 0; k < 8; ++k) {
    const bool a = on_at(s, i + kDi[k], j + kDj[k]);
    const bool b = on_at(s, i + kDi[(k + 1) % 8], j + kDj[(k + 1) % 8]);
    n += a;
    r += !a && b;
  }
  if (neighbours) *neighbours = n;
  return r;
}

bool is_end(const PixelSkeleton& s, int i, int j) {
  int n = 0;
  return runs(s, i, j, &n) == 1 && n >= 1;
}

// A skeleton of the cells `on` with the radii of `distance` (cells, to the
// truth's nearest occupied cell centre).
PixelSkeleton with_radii(const GridGeometry& grid,
                         const std::vector<std::uint8_t>& on,
                         const Grid2D<float>& distance) {
  PixelSkeleton s;
  s.grid = grid;
  s.on = on;
  s.radius.assign(grid.size(), 0.0);
  for (std::size_t k = 0; k < on.size(); ++k) {
    const double d = distance.data()[k];
    if (on[k]) s.radius[k] = std::isfinite(d) ? d * grid.resolution : 0.0;
  }
  return s;
}

// Sequential thinning to one cell: in row-major passes, a cell with at
// least two skeleton neighbours forming one run (a simple point that is
// not an end point) and a 4-neighbour off the skeleton (a border point) is
// removed at once, until a pass removes none. Each removal keeps the
// 8-connected topology, and end points stay, so branches keep their length
// (Zhang-Suen, OpenCV's thinning, erases a two-cell-thick diagonal
// staircase, which ties along a 45-degree branch leave, instead).
void thin(PixelSkeleton& s) {
  const GridGeometry& g = s.grid;
  for (bool changed = true; changed;) {
    changed = false;
    for (int j = 0; j < g.height; ++j)
      for (int i = 0; i < g.width; ++i) {
        const std::size_t k = g.index(i, j);
        if (!s.on[k]) continue;
        int n = 0;
        if (runs(s, i, j, &n) != 1 || n < 2) continue;
        if (n == 2) {  // the tip of a two-cell-thick line stays
          int a = -1, b = -1;
          for (int q = 0; q < 8; ++q)
            if (on_at(s, i + kDi[q], j + kDj[q])) (a < 0 ? a : b) = q;
          const int dx = kDi[a] - kDi[b], dy = kDj[a] - kDj[b];
          if (std::abs(dx) + std::abs(dy) == 1) continue;
        }
        bool border = false;
        for (int q = 0; q < 8 && !border; q += 2)
          border = !on_at(s, i + kDi[q], j + kDj[q]);
        if (!border) continue;
        s.on[k] = 0;
        changed = true;
      }
  }
}

std::vector<std::uint8_t> free_cells(const FloorMap& truth) {
  std::vector<std::uint8_t> f(truth.cells.geometry().size(), 0);
  for (std::size_t k = 0; k < f.size(); ++k)
    f[k] = classify_occupancy(truth.cells.data()[k], truth.meta.free_thresh,
                              truth.meta.occupied_thresh) == SpaceClass::kFree;
  return f;
}

struct Path {
  double length = 0.0;         // metres
  std::vector<double> radius;  // M samples, metres
};

// Step 1: per end point (in skeleton_nodes order) its paths.
std::vector<std::vector<Path>> end_point_paths(const PixelSkeleton& s,
                                               const std::vector<int>& ends,
                                               int samples) {
  const GridGeometry& g = s.grid;
  const double res = g.resolution;
  std::vector<std::vector<Path>> out(ends.size());
  std::vector<double> dist(g.size());
  std::vector<int> parent(g.size());
  std::vector<int> end_of(g.size(), -1);
  for (std::size_t e = 0; e < ends.size(); ++e) end_of[ends[e]] = e;
  using Item = std::pair<double, int>;
  for (std::size_t e = 0; e < ends.size(); ++e) {
    std::fill(dist.begin(), dist.end(),
              std::numeric_limits<double>::infinity());
    std::fill(parent.begin(), parent.end(), -1);
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
    dist[ends[e]] = 0.0;
    q.push({0.0, ends[e]});
    while (!q.empty()) {
      const auto [d, k] = q.top();
      q.pop();
      if (d > dist[k]) continue;
      const int i = k % g.width, j = k / g.width;
      for (int n = 0; n < 8; ++n) {
        if (!on_at(s, i + kDi[n], j + kDj[n])) continue;
        const int nk = static_cast<int>(g.index(i + kDi[n], j + kDj[n]));
        const double nd = d + (n % 2 ? kSqrt2 : 1.0) * res;
        if (nd < dist[nk] - 1e-12) {
          dist[nk] = nd;
          parent[nk] = k;
          q.push({nd, nk});
        }
      }
    }
    for (std::size_t f = 0; f < ends.size(); ++f) {
      if (f == e || !std::isfinite(dist[ends[f]])) continue;
      std::vector<int> cells;
      for (int k = ends[f]; k >= 0; k = parent[k]) cells.push_back(k);
      std::reverse(cells.begin(), cells.end());  // from end point e
      std::vector<double> arc(cells.size(), 0.0);
      for (std::size_t c = 1; c < cells.size(); ++c) {
        const int a = cells[c - 1], b = cells[c];
        const bool diag =
            a % g.width != b % g.width && a / g.width != b / g.width;
        arc[c] = arc[c - 1] + (diag ? kSqrt2 : 1.0) * res;
      }
      Path p;
      p.length = arc.back();
      for (int m = 0; m < samples; ++m) {
        const double t = p.length * m / (samples - 1);
        const std::size_t hi = std::min<std::size_t>(
            cells.size() - 1,
            std::lower_bound(arc.begin(), arc.end(), t) - arc.begin());
        const std::size_t lo = hi == 0 ? 0 : hi - 1;
        const double span = arc[hi] - arc[lo];
        const double w = span > 0 ? (t - arc[lo]) / span : 1.0;
        p.radius.push_back((1 - w) * s.radius[cells[lo]] +
                           w * s.radius[cells[hi]]);
      }
      out[e].push_back(std::move(p));
    }
  }
  return out;
}

double ratio_term(double a, double b) {
  return a + b > 0.0 ? (a - b) * (a - b) / (a + b) : 0.0;
}

}  // namespace

std::size_t PixelSkeleton::cells() const {
  return static_cast<std::size_t>(std::count(on.begin(), on.end(), 1));
}

SkeletonNodes skeleton_nodes(const PixelSkeleton& s) {
  SkeletonNodes out;
  const GridGeometry& g = s.grid;
  std::vector<std::uint8_t> junction(g.size(), 0);
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      if (!s.on[g.index(i, j)]) continue;
      int n = 0;
      const int r = runs(s, i, j, &n);
      if (r == 1 && n >= 1) out.end_points.push_back(g.index(i, j));
      if (r >= 3) junction[g.index(i, j)] = 1;
    }
  // Clusters of junction cells (8-connected), in order of their first cell.
  std::vector<std::uint8_t> seen(g.size(), 0);
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (!junction[k] || seen[k]) continue;
    std::vector<std::size_t> stack{k}, members;
    seen[k] = 1;
    while (!stack.empty()) {
      const std::size_t c = stack.back();
      stack.pop_back();
      members.push_back(c);
      const int i = c % g.width, j = c / g.width;
      for (int n = 0; n < 8; ++n) {
        const int a = i + kDi[n], b = j + kDj[n];
        if (!g.inside(a, b)) continue;
        const std::size_t nk = g.index(a, b);
        if (junction[nk] && !seen[nk]) seen[nk] = 1, stack.push_back(nk);
      }
    }
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (std::size_t c : members)
      sum += g.cell_center(c % g.width, c / g.width);
    out.junctions.push_back(sum / static_cast<double>(members.size()));
  }
  return out;
}

PixelSkeleton medial_axis_skeleton(const FloorMap& truth,
                                   const MedialAxisOptions& options) {
  if (!(options.prune_factor >= 0.0) || !std::isfinite(options.prune_factor))
    throw Error("--prune", "must be finite and >= 0");
  if (!(options.lambda_cells >= 0.0) || !std::isfinite(options.lambda_cells))
    throw Error("--lambda", "must be finite and >= 0");
  const std::vector<std::uint8_t> free = free_cells(truth);
  const GridGeometry& mg = truth.cells.geometry();
  // The feature transform: per free cell its nearest occupied cell (exact,
  // over the occupied cells next to a non-occupied one; ties: the first in
  // row-major order).
  std::vector<Eigen::Vector2i> wall;
  for (int j = 0; j < mg.height; ++j)
    for (int i = 0; i < mg.width; ++i) {
      if (classify_occupancy(truth.cells.at(i, j), truth.meta.free_thresh,
                             truth.meta.occupied_thresh) !=
          SpaceClass::kOccupied)
        continue;
      bool edge = false;
      for (int n = 0; n < 8 && !edge; ++n) {
        const int a = i + kDi[n], b = j + kDj[n];
        edge = mg.inside(a, b) &&
               classify_occupancy(truth.cells.at(a, b), truth.meta.free_thresh,
                                  truth.meta.occupied_thresh) !=
                   SpaceClass::kOccupied;
      }
      if (edge) wall.emplace_back(i, j);
    }
  std::vector<int> feature(mg.size(), -1);
  for (std::size_t k = 0; k < mg.size(); ++k) {
    if (!free[k] || wall.empty()) continue;
    const int i = k % mg.width, j = k / mg.width;
    long best = std::numeric_limits<long>::max();
    for (std::size_t w = 0; w < wall.size(); ++w) {
      const long dx = wall[w].x() - i, dy = wall[w].y() - j;
      if (dx * dx + dy * dy < best) best = dx * dx + dy * dy, feature[k] = w;
    }
  }
  // The lambda-medial axis: free cells p with a free 4-neighbour q whose
  // nearest wall cells lie more than lambda apart, on the side of the
  // larger distance (ties: the lower index), so the ridge is one cell thick
  // across; thinned to one cell (topology-preserving).
  std::vector<std::uint8_t> ridge(mg.size(), 0);
  const double lambda2 = options.lambda_cells * options.lambda_cells;
  auto d2 = [&](std::size_t k) {
    const Eigen::Vector2i f = wall[feature[k]];
    const double dx = f.x() - double(k % mg.width),
                 dy = f.y() - double(k / mg.width);
    return dx * dx + dy * dy;
  };
  // Two passes: strict pairs first; a tie marks the lower index only where
  // neither cell is marked yet (else a 45-degree branch came out two cells
  // thick).
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t k = 0; k < mg.size(); ++k) {
      if (feature[k] < 0) continue;
      const int i = k % mg.width, j = k / mg.width;
      for (int n = 0; n < 8; n += 2) {
        const int a = i + kDi[n], b = j + kDj[n];
        if (!mg.inside(a, b)) continue;
        const std::size_t q = mg.index(a, b);
        if (feature[q] < 0) continue;
        const Eigen::Vector2i sep = wall[feature[k]] - wall[feature[q]];
        if (double(sep.squaredNorm()) <= lambda2) continue;
        const double dk = d2(k), dq = d2(q);
        if (pass == 0 && dk > dq) ridge[k] = 1;
        if (pass == 1 && dk == dq && k < q && ridge[k] != 1 && ridge[q] != 1)
          ridge[k] = 2;
      }
    }
  for (std::uint8_t& r : ridge) r = r != 0;
  const Grid2D<float> distance = obstacle_distance(FreeSpace(truth));
  PixelSkeleton s = with_radii(mg, ridge, distance);
  thin(s);
  const GridGeometry& g = s.grid;
  for (int pass = 0; pass < 50; ++pass) {
    std::vector<std::size_t> remove;
    for (int j = 0; j < g.height; ++j)
      for (int i = 0; i < g.width; ++i) {
        if (!s.on[g.index(i, j)] || !is_end(s, i, j)) continue;
        // Walk the branch to its junction.
        std::vector<std::size_t> chain{g.index(i, j)};
        int ci = i, cj = j;
        double length = 0.0, junction_radius = -1.0;
        for (;;) {
          int best = -1;
          for (int n = 0; n < 8; ++n) {  // 4-neighbours first (even n)
            const int k = (n < 4) ? 2 * n : 2 * (n - 4) + 1;
            const int a = ci + kDi[k], b = cj + kDj[k];
            if (!on_at(s, a, b)) continue;
            if (std::find(chain.begin(), chain.end(), g.index(a, b)) !=
                chain.end())
              continue;
            best = k;
            break;
          }
          if (best < 0) break;  // the whole component is this line
          const int a = ci + kDi[best], b = cj + kDj[best];
          length += (best % 2 ? kSqrt2 : 1.0) * g.resolution;
          if (runs(s, a, b) >= 3) {
            junction_radius = s.radius[g.index(a, b)];
            break;
          }
          if (is_end(s, a, b)) break;  // a simple path end to end
          chain.push_back(g.index(a, b));
          ci = a, cj = b;
        }
        if (junction_radius >= 0.0 &&
            length < options.prune_factor * junction_radius)
          remove.insert(remove.end(), chain.begin(), chain.end());
      }
    if (remove.empty()) break;
    for (std::size_t k : remove) s.on[k] = 0;
  }
  return s;
}

PixelSkeleton graph_skeleton(const TopologyGraph& graph,
                             const FloorMap& truth) {
  const std::vector<std::uint8_t> free = free_cells(truth);
  const GridGeometry& g = truth.cells.geometry();
  std::vector<std::uint8_t> drawn(g.size(), 0);
  auto mark = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2i c = g.world_to_cell(p);
    if (!g.inside(c.x(), c.y())) return;
    const std::size_t k = g.index(c.x(), c.y());
    if (free[k]) drawn[k] = 1;
  };
  for (const DegeneratePoint& p : graph.points) mark(p.position);
  for (const TopoEdge& e : graph.edges)
    for (std::size_t q = 0; q + 1 < e.polyline.size(); ++q) {
      const Eigen::Vector2d a = e.polyline[q], b = e.polyline[q + 1];
      const int n = std::max(
          1,
          static_cast<int>(std::ceil((b - a).norm() / (0.25 * g.resolution))));
      for (int m = 0; m <= n; ++m) mark(a + (b - a) * (double(m) / n));
    }
  PixelSkeleton s = with_radii(g, drawn, obstacle_distance(FreeSpace(truth)));
  thin(s);
  return s;
}

std::vector<int> min_cost_assignment(const Eigen::MatrixXd& cost,
                                     double* total) {
  const int rows = static_cast<int>(cost.rows()),
            cols = static_cast<int>(cost.cols());
  if (!cost.allFinite()) throw Error("", "assignment costs must be finite");
  if (rows > cols) {  // assign the columns instead
    double t = 0.0;
    const std::vector<int> by_col = min_cost_assignment(cost.transpose(), &t);
    std::vector<int> out(rows, -1);
    for (int c = 0; c < cols; ++c)
      if (by_col[c] >= 0) out[by_col[c]] = c;
    if (total) *total = t;
    return out;
  }
  // Kuhn-Munkres with row and column potentials u, v (1-based; column 0 is
  // the virtual start): each row is added in turn along a shortest
  // augmenting path in reduced costs.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(rows + 1, 0.0), v(cols + 1, 0.0);
  std::vector<int> match(cols + 1, 0), way(cols + 1, 0);
  for (int r = 1; r <= rows; ++r) {
    match[0] = r;
    int c0 = 0;
    std::vector<double> minv(cols + 1, inf);
    std::vector<char> used(cols + 1, 0);
    do {
      used[c0] = 1;
      const int r0 = match[c0];
      double delta = inf;
      int c1 = 0;
      for (int c = 1; c <= cols; ++c) {
        if (used[c]) continue;
        const double cur = cost(r0 - 1, c - 1) - u[r0] - v[c];
        if (cur < minv[c]) minv[c] = cur, way[c] = c0;
        if (minv[c] < delta) delta = minv[c], c1 = c;
      }
      for (int c = 0; c <= cols; ++c) {
        if (used[c]) {
          u[match[c]] += delta;
          v[c] -= delta;
        } else {
          minv[c] -= delta;
        }
      }
      c0 = c1;
    } while (match[c0] != 0);
    do {
      const int c1 = way[c0];
      match[c0] = match[c1];
      c0 = c1;
    } while (c0);
  }
  std::vector<int> out(rows, -1);
  double t = 0.0;
  for (int c = 1; c <= cols; ++c)
    if (match[c] > 0) {
      out[match[c] - 1] = c - 1;
      t += cost(match[c] - 1, c - 1);
    }
  if (total) *total = t;
  return out;
}

SkeletonComparison compare_skeletons(const PixelSkeleton& a,
                                     const PixelSkeleton& b,
                                     const PathSimilarityOptions& options) {
  if (options.samples < 2) throw Error("--samples", "must be >= 2");
  if (!(options.alpha >= 0.0) || !std::isfinite(options.alpha))
    throw Error("--alpha", "must be finite and >= 0");
  const int M = options.samples;
  const SkeletonNodes na = skeleton_nodes(a), nb = skeleton_nodes(b);
  std::vector<std::vector<Path>> pa = end_point_paths(a, na.end_points, M);
  std::vector<std::vector<Path>> pb = end_point_paths(b, nb.end_points, M);
  SkeletonComparison out;
  out.end_points_a = na.end_points.size();
  out.end_points_b = nb.end_points.size();
  for (const auto& v : pa) out.paths_a += v.size();
  for (const auto& v : pb) out.paths_b += v.size();
  if (out.paths_a == 0 || out.paths_b == 0) {
    const bool both = out.paths_a == 0 && out.paths_b == 0;
    out.dissimilarity = both ? 0.0 : std::numeric_limits<double>::infinity();
    out.similarity = both ? 1.0 : 0.0;
    return out;
  }
  // Common scales R and L.
  double rsum = 0.0, lsum = 0.0;
  std::size_t rn = 0;
  for (const PixelSkeleton* s : {&a, &b})
    for (std::size_t k = 0; k < s->on.size(); ++k)
      if (s->on[k]) rsum += s->radius[k], ++rn;
  for (const auto* set : {&pa, &pb})
    for (const auto& v : *set)
      for (const Path& p : v) lsum += p.length;
  const double R = rsum > 0.0 ? rsum / rn : 1.0;
  const double L = lsum > 0.0 ? lsum / (out.paths_a + out.paths_b) : 1.0;
  for (auto* set : {&pa, &pb})
    for (auto& v : *set)
      for (Path& p : v) {
        p.length /= L;
        for (double& r : p.radius) r /= R;
      }
  auto null_path = [&](const Path& p) {
    double m = 0.0;
    for (double r : p.radius) m += r;
    return m / M + options.alpha * p.length;
  };
  auto pd = [&](const Path& p, const Path& q) {
    double s = 0.0;
    for (int m = 0; m < M; ++m) s += ratio_term(p.radius[m], q.radius[m]);
    return s / M + options.alpha * ratio_term(p.length, q.length);
  };
  auto null_end = [&](const std::vector<Path>& ps) {
    double s = 0.0;
    for (const Path& p : ps) s += null_path(p);
    return ps.empty() ? 0.0 : s / ps.size();
  };
  // Step 3.
  auto end_cost = [&](const std::vector<Path>& pu,
                      const std::vector<Path>& pv) {
    const std::size_t n = std::max(pu.size(), pv.size());
    if (n == 0) return 0.0;
    if (pu.empty() || pv.empty()) {
      double s = 0.0;
      for (const Path& p : pu.empty() ? pv : pu) s += null_path(p);
      return s / n;
    }
    Eigen::MatrixXd c(pu.size(), pv.size());
    for (std::size_t x = 0; x < pu.size(); ++x)
      for (std::size_t y = 0; y < pv.size(); ++y) c(x, y) = pd(pu[x], pv[y]);
    double total = 0.0;
    const std::vector<int> as = min_cost_assignment(c, &total);
    std::vector<char> used(pv.size(), 0);
    for (std::size_t x = 0; x < pu.size(); ++x)
      if (as[x] >= 0)
        used[as[x]] = 1;
      else
        total += null_path(pu[x]);
    for (std::size_t y = 0; y < pv.size(); ++y)
      if (!used[y]) total += null_path(pv[y]);
    return total / n;
  };
  // Step 4.
  Eigen::MatrixXd c(pa.size(), pb.size());
  for (std::size_t x = 0; x < pa.size(); ++x)
    for (std::size_t y = 0; y < pb.size(); ++y)
      c(x, y) = end_cost(pa[x], pb[y]);
  double total = 0.0;
  const std::vector<int> as = min_cost_assignment(c, &total);
  std::vector<char> used(pb.size(), 0);
  for (std::size_t x = 0; x < pa.size(); ++x)
    if (as[x] >= 0) {
      used[as[x]] = 1;
      ++out.matched_end_points;
    } else {
      total += null_end(pa[x]);
    }
  for (std::size_t y = 0; y < pb.size(); ++y)
    if (!used[y]) total += null_end(pb[y]);
  out.dissimilarity = total / std::max(pa.size(), pb.size());
  out.similarity = 1.0 / (1.0 + out.dissimilarity);
  return out;
}

std::string topo_conformity_file(const std::string& topology_path,
                                 const std::string& truth_path,
                                 const std::string& output,
                                 const MedialAxisOptions& axis,
                                 const PathSimilarityOptions& options,
                                 const std::string& provenance) {
  if (!output.empty()) {
    if (file_extension(output) != ".json")
      throw Error(output, "the output must be a .json file");
    check_not_input(output, {topology_path, truth_path});
  }
  const TopologyGraph graph = read_topology_json(topology_path);
  const FloorMap truth = read_floor_map(truth_path);
  if (!output.empty())
    check_not_input(output, {resolve_beside(truth_path, truth.meta.image)});
  const PixelSkeleton ma = medial_axis_skeleton(truth, axis);
  const PixelSkeleton sk = graph_skeleton(graph, truth);
  const SkeletonComparison r = compare_skeletons(sk, ma, options);
  bool vector = false;
  for (const DegeneratePoint& p : graph.points)
    vector = vector || is_vector_critical_point(p.type);
  auto part = [](const PixelSkeleton& s, std::size_t paths) {
    const SkeletonNodes n = skeleton_nodes(s);
    return nlohmann::ordered_json{{"cells", s.cells()},
                                  {"end_points", n.end_points.size()},
                                  {"junctions", n.junctions.size()},
                                  {"paths", paths}};
  };
  nlohmann::ordered_json j;
  j["format"] = "tensorscan-topo-conformity";
  j["topology"] = topology_path;
  j["map"] = truth_path;
  j["field_kind"] =
      graph.points.empty() ? "empty" : (vector ? "vector" : "tensor");
  j["similarity"] = r.similarity;
  j["dissimilarity"] = std::isfinite(r.dissimilarity)
                           ? nlohmann::ordered_json(r.dissimilarity)
                           : nlohmann::ordered_json(nullptr);
  j["samples"] = options.samples;
  j["alpha"] = options.alpha;
  j["prune_factor"] = axis.prune_factor;
  j["medial_axis"] = part(ma, r.paths_b);
  j["skeleton"] = part(sk, r.paths_a);
  j["matched_end_points"] = r.matched_end_points;
  j["provenance"] = provenance;
  const std::string text = j.dump(2);
  if (!output.empty())
    write_atomic(output, [&](std::ostream& out) { out << text << '\n'; });
  return text;
}

}  // namespace ts
