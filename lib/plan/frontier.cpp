#include "plan/frontier.h"

#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <queue>

#include "topo/free_space.h"

namespace ts {

namespace {

// Rules 1-3: per map cell 1 = a frontier cell of a cluster that counts
// (row-major, the map's grid), and the clusters' member cells.
struct FrontierCells {
  std::vector<std::uint8_t> frontier;
  std::vector<std::vector<std::size_t>> clusters;
};

FrontierCells frontier_cells(
    const FloorMap& map, const ReachableSpace& reach,
    const std::function<bool(const Eigen::Vector2d&)>& inside_scene,
    int min_cells) {
  FrontierCells out;
  const FreeSpace space(map);
  const GridGeometry& g = map.cells.geometry();
  const Grid2D<std::uint8_t>& r = reach.cells();
  const auto unknown = static_cast<std::uint8_t>(SpaceClass::kUnknown);
  auto index = [&](int i, int j) {
    return static_cast<std::size_t>(j) * g.width + i;
  };
  // Rule 2.
  std::vector<std::uint8_t>& frontier = out.frontier;
  frontier.assign(static_cast<std::size_t>(g.width) * g.height, 0);
  const int di4[4] = {1, -1, 0, 0}, dj4[4] = {0, 0, 1, -1};
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      if (!r.at(i, j)) continue;
      for (int k = 0; k < 4; ++k) {
        const int ni = i + di4[k], nj = j + dj4[k];
        const bool outside = ni < 0 || nj < 0 || ni >= g.width || nj >= g.height;
        if (!outside && space.classes().at(ni, nj) != unknown) continue;
        if (inside_scene && !inside_scene(g.cell_center(ni, nj))) continue;
        frontier[index(i, j)] = 1;
        break;
      }
    }
  // Rule 3: clusters (8-connected), small ones dropped (marked 0).
  std::vector<int> label(frontier.size(), -1);
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      if (!frontier[index(i, j)] || label[index(i, j)] >= 0) continue;
      std::vector<std::size_t> members{index(i, j)};
      label[index(i, j)] = 1;
      for (std::size_t q = 0; q < members.size(); ++q) {
        const int ci = static_cast<int>(members[q] % g.width),
                  cj = static_cast<int>(members[q] / g.width);
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di) {
            const int ni = ci + di, nj = cj + dj;
            if (ni < 0 || nj < 0 || ni >= g.width || nj >= g.height) continue;
            const std::size_t n = index(ni, nj);
            if (!frontier[n] || label[n] >= 0) continue;
            label[n] = 1;
            members.push_back(n);
          }
      }
      if (static_cast<int>(members.size()) < min_cells) {
        for (std::size_t m : members) frontier[m] = 0;
        continue;
      }
      out.clusters.push_back(std::move(members));
    }
  return out;
}

}  // namespace

FrontierReport find_frontier(
    const FloorMap& map, const ReachableSpace& reach,
    const Eigen::Vector2d& robot,
    const std::function<bool(const Eigen::Vector2d&)>& inside_scene,
    int min_cells) {
  FrontierReport out;
  const GridGeometry& g = map.cells.geometry();
  const Grid2D<std::uint8_t>& r = reach.cells();
  auto index = [&](int i, int j) {
    return static_cast<std::size_t>(j) * g.width + i;
  };
  const FrontierCells fc = frontier_cells(map, reach, inside_scene, min_cells);
  const std::vector<std::uint8_t>& frontier = fc.frontier;
  out.clusters = fc.clusters.size();
  for (const std::vector<std::size_t>& c : fc.clusters)
    out.frontier_cells += c.size();
  if (out.frontier_cells == 0) return out;
  // Rule 4: breadth-first from the robot's cell over the reachable cells.
  const Eigen::Vector2i s = g.world_to_cell(robot);
  std::vector<int> steps(frontier.size(), -1);
  std::deque<std::size_t> queue;
  if (s.x() >= 0 && s.y() >= 0 && s.x() < g.width && s.y() < g.height) {
    steps[index(s.x(), s.y())] = 0;
    queue.push_back(index(s.x(), s.y()));
  }
  while (!queue.empty()) {
    const std::size_t c = queue.front();
    queue.pop_front();
    const int ci = static_cast<int>(c % g.width),
              cj = static_cast<int>(c / g.width);
    if (frontier[c]) {
      out.has_nearest = true;
      out.nearest = g.cell_center(ci, cj);
      out.nearest_steps = steps[c];
      return out;
    }
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int ni = ci + di, nj = cj + dj;
        if (ni < 0 || nj < 0 || ni >= g.width || nj >= g.height) continue;
        const std::size_t n = index(ni, nj);
        // The robot's own cell may not be reachable (it stands nearer than
        // its radius to a wall): the search starts there anyway.
        if (steps[n] >= 0 || !r.at(ni, nj)) continue;
        steps[n] = steps[c] + 1;
        queue.push_back(n);
      }
  }
  return out;
}

std::vector<FrontierCluster> frontier_clusters(
    const FloorMap& map, const ReachableSpace& reach,
    const Eigen::Vector2d& robot,
    const std::function<bool(const Eigen::Vector2d&)>& inside_scene,
    int min_cells) {
  const GridGeometry& g = map.cells.geometry();
  const Grid2D<std::uint8_t>& r = reach.cells();
  const FrontierCells fc = frontier_cells(map, reach, inside_scene, min_cells);
  std::vector<FrontierCluster> out;
  if (fc.clusters.empty()) return out;
  // Dijkstra over the reachable cells from the robot's cell (metres).
  const std::size_t n = static_cast<std::size_t>(g.width) * g.height;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(n, inf);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  const Eigen::Vector2i s = g.world_to_cell(robot);
  if (s.x() >= 0 && s.y() >= 0 && s.x() < g.width && s.y() < g.height) {
    const std::size_t c = static_cast<std::size_t>(s.y()) * g.width + s.x();
    dist[c] = 0.0;
    queue.push({0.0, c});
  }
  const double side = g.resolution, diagonal = std::sqrt(2.0) * g.resolution;
  while (!queue.empty()) {
    const auto [d, c] = queue.top();
    queue.pop();
    if (d > dist[c]) continue;
    const int ci = static_cast<int>(c % g.width),
              cj = static_cast<int>(c / g.width);
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        if (di == 0 && dj == 0) continue;
        const int ni = ci + di, nj = cj + dj;
        if (ni < 0 || nj < 0 || ni >= g.width || nj >= g.height ||
            !r.at(ni, nj))
          continue;
        const std::size_t m = static_cast<std::size_t>(nj) * g.width + ni;
        const double nd = d + (di != 0 && dj != 0 ? diagonal : side);
        if (nd < dist[m]) {
          dist[m] = nd;
          queue.push({nd, m});
        }
      }
  }
  for (const std::vector<std::size_t>& members : fc.clusters) {
    FrontierCluster c;
    c.distance = inf;
    for (std::size_t m : members) {
      const Eigen::Vector2d p = g.cell_center(static_cast<int>(m % g.width),
                                              static_cast<int>(m / g.width));
      c.cells.push_back(p);
      c.centroid += p;
      if (dist[m] < c.distance) {
        c.distance = dist[m];
        c.nearest = p;
      }
    }
    c.centroid /= static_cast<double>(c.cells.size());
    if (!std::isfinite(c.distance)) c.nearest = c.cells.front();
    double best = inf;
    for (const Eigen::Vector2d& p : c.cells)
      if ((p - c.centroid).norm() < best) {
        best = (p - c.centroid).norm();
        c.middle = p;
      }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace ts
