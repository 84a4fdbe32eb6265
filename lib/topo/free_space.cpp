#include "topo/free_space.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>
#include <queue>
#include <tuple>

namespace ts {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The 8 neighbour offsets, the orthogonal ones first.
constexpr int kDi[8] = {1, 0, -1, 0, 1, -1, -1, 1};
constexpr int kDj[8] = {0, 1, 0, -1, 1, 1, -1, -1};

bool is_free(const Grid2D<std::uint8_t>& c, int i, int j) {
  return c.inside(i, j) &&
         c.at(i, j) == static_cast<std::uint8_t>(SpaceClass::kFree);
}

// A step from free cell (i, j) in direction k is allowed when the target is
// free and, for a diagonal step, both cells it passes between are free.
bool step_allowed(const Grid2D<std::uint8_t>& c, int i, int j, int k) {
  if (!is_free(c, i + kDi[k], j + kDj[k])) return false;
  if (k < 4) return true;
  return is_free(c, i + kDi[k], j) && is_free(c, i, j + kDj[k]);
}

}  // namespace

FreeSpace::FreeSpace(const FloorMap& map)
    : has_map_(true), classes_(map.cells.geometry(), 0) {
  const double free_max = 100.0 * map.meta.free_thresh;
  const double occ_min = 100.0 * map.meta.occupied_thresh;
  for (std::size_t k = 0; k < classes_.size(); ++k) {
    const int v = map.cells[k];
    SpaceClass c = SpaceClass::kUnknown;
    if (v >= 0 && v <= free_max)
      c = SpaceClass::kFree;
    else if (v >= occ_min && v <= 100)
      c = SpaceClass::kOccupied;
    classes_[k] = static_cast<std::uint8_t>(c);
    occupied_ += c == SpaceClass::kOccupied;
  }
}

Grid2D<float> obstacle_distance(const FreeSpace& space) {
  if (!space.has_map()) return {};
  const Grid2D<std::uint8_t>& c = space.classes();
  Grid2D<float> out(c.geometry(), std::numeric_limits<float>::infinity());
  if (space.occupied_cells() == 0) return out;
  cv::Mat src(c.height(), c.width(), CV_8U);
  for (int j = 0; j < c.height(); ++j)
    for (int i = 0; i < c.width(); ++i)
      src.at<std::uint8_t>(j, i) =
          c.at(i, j) == static_cast<std::uint8_t>(SpaceClass::kOccupied) ? 0
                                                                         : 255;
  cv::Mat dist;
  cv::distanceTransform(src, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE,
                        CV_32F);
  for (int j = 0; j < c.height(); ++j)
    for (int i = 0; i < c.width(); ++i) out.at(i, j) = dist.at<float>(j, i);
  return out;
}

double local_feature_size(const FreeSpace& space, const Eigen::Vector2d& p) {
  if (!space.has_map() || space.occupied_cells() == 0) return -1.0;
  const Grid2D<std::uint8_t>& c = space.classes();
  const Eigen::Vector2i cell = c.world_to_cell(p);
  if (!c.inside(cell.x(), cell.y())) return -1.0;
  const Eigen::Vector2d g = c.geometry().world_to_grid(p);  // cells
  const std::uint8_t occupied = static_cast<std::uint8_t>(SpaceClass::kOccupied);
  // Square rings of Chebyshev radius r around p's cell: every centre on
  // ring r is at least r - 0.5 cells from p, so the search stops once that
  // exceeds the best distance found.
  double best = kInf;
  const int r_max = std::max(c.width(), c.height());
  for (int r = 0; r <= r_max && r - 0.5 <= best; ++r) {
    for (int j = cell.y() - r; j <= cell.y() + r; ++j) {
      if (j < 0 || j >= c.height()) continue;
      const bool edge_row = j == cell.y() - r || j == cell.y() + r;
      const int step = edge_row ? 1 : 2 * r;
      for (int i = cell.x() - r; i <= cell.x() + r; i += std::max(step, 1)) {
        if (i < 0 || i >= c.width() || c.at(i, j) != occupied) continue;
        best = std::min(best, std::hypot(i + 0.5 - g.x(), j + 0.5 - g.y()));
      }
    }
  }
  return best * c.resolution();
}

GeodesicVoronoi geodesic_voronoi(const FreeSpace& space,
                                 const std::vector<Eigen::Vector2d>& sources) {
  GeodesicVoronoi out;
  if (!space.has_map()) return out;
  const Grid2D<std::uint8_t>& c = space.classes();
  out.grid = c.geometry();
  const int w = c.width(), h = c.height();
  const std::size_t n = c.size();
  out.distance.assign(n, kInf);
  out.source.assign(n, -1);
  out.parent.assign(n, -1);
  // Free cells on a grid padded by one blocked cell, so that no step needs
  // a bounds check; padded index of cell (i, j) = (j + 1) (w + 2) + i + 1.
  const int pw = w + 2;
  std::vector<std::uint8_t> free(static_cast<std::size_t>(pw) * (h + 2), 0);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      free[static_cast<std::size_t>(j + 1) * pw + i + 1] = is_free(c, i, j);
  // Chamfer costs (units of res / 5): 5 per side step, 7 per diagonal one.
  std::vector<int> dist(n, INT32_MAX), src(n, -1);
  // Dial's bucket queue: every edge costs at most 7, so 8 buckets cycling
  // hold every pending distance; FIFO within a bucket (deterministic).
  std::vector<std::pair<int, int>> bucket[8];  // (cell, source)
  for (std::size_t s = 0; s < sources.size(); ++s) {
    const Eigen::Vector2i cell = c.world_to_cell(sources[s]);
    if (!is_free(c, cell.x(), cell.y())) continue;
    const int k = static_cast<int>(c.geometry().index(cell.x(), cell.y()));
    const double d = (sources[s] - c.cell_center(cell.x(), cell.y())).norm();
    const int di = static_cast<int>(std::lround(5.0 * d / c.resolution()));
    // Sources come in index order: on equal distance the first one stays.
    if (di < dist[k]) {
      dist[k] = di;
      src[k] = static_cast<int>(s);
      bucket[di & 7].push_back({k, static_cast<int>(s)});
    }
  }
  std::size_t pending = 0;
  for (const auto& b : bucket) pending += b.size();
  const int side[4] = {1, pw, -1, -pw};
  for (int d = 0; pending > 0; ++d) {
    std::vector<std::pair<int, int>>& now = bucket[d & 7];
    // Costs >= 5 never add to the bucket being processed.
    for (std::size_t q = 0; q < now.size(); ++q) {
      const auto [k, s] = now[q];
      --pending;
      if (dist[k] != d || src[k] != s) continue;  // superseded
      const int i = k % w, j = k / w;
      const int pk = (j + 1) * pw + i + 1;
      for (int m = 0; m < 8; ++m) {
        int step, cost;
        if (m < 4) {
          step = side[m];
          cost = 5;
        } else {
          const int a = side[m - 4], b = side[(m - 3) & 3];
          if (!free[pk + a] || !free[pk + b]) continue;  // no corner cutting
          step = a + b;
          cost = 7;
        }
        if (!free[pk + step]) continue;
        const int pn = pk + step;
        const int nk = (pn / pw - 1) * w + (pn % pw - 1);
        const int nd = d + cost;
        if (nd < dist[nk] || (nd == dist[nk] && s < src[nk])) {
          dist[nk] = nd;
          src[nk] = s;
          out.parent[nk] = k;
          bucket[nd & 7].push_back({nk, s});
          ++pending;
        }
      }
    }
    now.clear();
  }
  const double unit = c.resolution() / 5.0;
  for (std::size_t k = 0; k < n; ++k) {
    if (src[k] < 0) continue;
    out.distance[k] = dist[k] * unit;
    out.source[k] = src[k];
  }
  return out;
}

std::vector<Eigen::Vector2d> path_to_source(const GeodesicVoronoi& voronoi,
                                            int cell) {
  std::vector<Eigen::Vector2d> out;
  for (int k = cell; k >= 0; k = voronoi.parent[k])
    out.push_back(voronoi.grid.cell_center(k % voronoi.grid.width,
                                           k / voronoi.grid.width));
  return out;
}

std::vector<SourcePair> adjacent_source_pairs(
    const GeodesicVoronoi& voronoi, const FreeSpace& space,
    const std::vector<Eigen::Vector2d>& sources) {
  std::vector<SourcePair> out;
  if (!space.has_map()) return out;
  const Grid2D<std::uint8_t>& c = space.classes();
  const double res = c.resolution();
  // Best crossing per pair: (length, cell on a's side, cell on b's side).
  std::map<std::pair<int, int>, std::tuple<double, int, int>> best;
  for (int j = 0; j < c.height(); ++j) {
    for (int i = 0; i < c.width(); ++i) {
      const int k = static_cast<int>(c.geometry().index(i, j));
      const int sk = voronoi.source[k];
      if (sk < 0) continue;
      // Each unordered neighbour pair once: E, N, NE, NW.
      for (int m : {0, 1, 4, 5}) {
        if (!step_allowed(c, i, j, m)) continue;
        const int nk = static_cast<int>(c.geometry().index(i + kDi[m], j + kDj[m]));
        const int sn = voronoi.source[nk];
        if (sn < 0 || sn == sk) continue;
        const double len = voronoi.distance[k] + voronoi.distance[nk] +
                           (m < 4 ? res : res * std::sqrt(2.0));
        const int a = std::min(sk, sn), b = std::max(sk, sn);
        const int ca = sk == a ? k : nk, cb = sk == a ? nk : k;
        const auto key = std::make_pair(a, b);
        const auto it = best.find(key);
        const std::tuple<double, int, int> cand{len, ca, cb};
        if (it == best.end() || cand < it->second) best[key] = cand;
      }
    }
  }
  for (const auto& [key, value] : best) {
    SourcePair p;
    p.a = key.first;
    p.b = key.second;
    p.length = std::get<0>(value);
    std::vector<Eigen::Vector2d> to_a = path_to_source(voronoi, std::get<1>(value));
    std::vector<Eigen::Vector2d> to_b = path_to_source(voronoi, std::get<2>(value));
    p.polyline.push_back(sources[p.a]);
    p.polyline.insert(p.polyline.end(), to_a.rbegin(), to_a.rend());
    p.polyline.insert(p.polyline.end(), to_b.begin(), to_b.end());
    p.polyline.push_back(sources[p.b]);
    out.push_back(std::move(p));
  }
  std::sort(out.begin(), out.end(), [](const SourcePair& x, const SourcePair& y) {
    return std::tie(x.length, x.a, x.b) < std::tie(y.length, y.a, y.b);
  });
  return out;
}

std::vector<MedialAxisPoint> medial_axis(const FreeSpace& space,
                                         const Grid2D<float>& distance) {
  std::vector<MedialAxisPoint> out;
  if (!space.has_map()) return out;
  const Grid2D<std::uint8_t>& c = space.classes();
  cv::Mat src(c.height(), c.width(), CV_8U);
  for (int j = 0; j < c.height(); ++j)
    for (int i = 0; i < c.width(); ++i)
      src.at<std::uint8_t>(j, i) = is_free(c, i, j) ? 255 : 0;
  cv::Mat skeleton;
  cv::ximgproc::thinning(src, skeleton, cv::ximgproc::THINNING_ZHANGSUEN);
  for (int j = 0; j < c.height(); ++j)
    for (int i = 0; i < c.width(); ++i) {
      if (!skeleton.at<std::uint8_t>(j, i)) continue;
      const double d = distance.at(i, j);
      out.push_back({c.cell_center(i, j),
                     std::isfinite(d) ? d * c.resolution() : -1.0});
    }
  return out;
}

}  // namespace ts
