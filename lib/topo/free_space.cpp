#include "topo/free_space.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>
#include <queue>
#include <tuple>

#include "core/error.h"

namespace ts {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool is_free(const Grid2D<std::uint8_t>& c, int i, int j) {
  return c.inside(i, j) &&
         c.at(i, j) == static_cast<std::uint8_t>(SpaceClass::kFree);
}

}  // namespace

FreeSpace::FreeSpace(const FloorMap& map)
    : has_map_(true), classes_(map.cells.geometry(), 0) {
  for (std::size_t k = 0; k < classes_.size(); ++k) {
    const SpaceClass c = classify_occupancy(map.cells[k], map.meta.free_thresh,
                                            map.meta.occupied_thresh);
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
  cv::distanceTransform(src, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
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
  const std::uint8_t occupied =
      static_cast<std::uint8_t>(SpaceClass::kOccupied);
  // Square rings of Chebyshev radius r around p's cell: every centre on
  // ring r is at least r - 0.5 cells from p, so the search stops once that
  // exceeds the best distance found.
  double best2 = kInf;  // squared, cells
  const int r_max = std::max(c.width(), c.height());
  for (int r = 0; r <= r_max && (r < 1 || (r - 0.5) * (r - 0.5) <= best2);
       ++r) {
    for (int j = cell.y() - r; j <= cell.y() + r; ++j) {
      if (j < 0 || j >= c.height()) continue;
      const bool edge_row = j == cell.y() - r || j == cell.y() + r;
      const int step = edge_row ? 1 : 2 * r;
      for (int i = cell.x() - r; i <= cell.x() + r; i += std::max(step, 1)) {
        if (i < 0 || i >= c.width() || c.at(i, j) != occupied) continue;
        const double dx = i + 0.5 - g.x(), dy = j + 0.5 - g.y();
        best2 = std::min(best2, dx * dx + dy * dy);
      }
    }
  }
  return std::sqrt(best2) * c.resolution();
}

double local_feature_size(const FreeSpace& space, const Grid2D<float>& distance,
                          const Eigen::Vector2d& p) {
  if (!space.has_map() || space.occupied_cells() == 0) return -1.0;
  const Grid2D<std::uint8_t>& c = space.classes();
  const Eigen::Vector2i cell = c.world_to_cell(p);
  if (!c.inside(cell.x(), cell.y())) return -1.0;
  if (!distance.geometry().same_as(c.geometry()))
    throw Error("", "the distance transform's grid differs from the map's");
  // |p - centre(cell)| <= sqrt(2)/2 cells, so the nearest occupied centre
  // is within distance(cell) + 1 cells of p.
  const int r =
      static_cast<int>(std::ceil(distance.at(cell.x(), cell.y()))) + 1;
  const Eigen::Vector2d g = c.geometry().world_to_grid(p);  // cells
  double best = kInf;
  const int i0 = std::max(0, cell.x() - r);
  const int i1 = std::min(c.width() - 1, cell.x() + r);
  const int j0 = std::max(0, cell.y() - r);
  const int j1 = std::min(c.height() - 1, cell.y() + r);
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i)
      if (c.at(i, j) == static_cast<std::uint8_t>(SpaceClass::kOccupied))
        best = std::min(best, std::hypot(i + 0.5 - g.x(), j + 0.5 - g.y()));
  return best * c.resolution();
}

namespace {

// Free cells on a grid padded by one blocked cell on every side, so that no
// step needs a bounds check: padded index of cell (i, j) = (j + 1) pw + i + 1
// with pw = width + 2.
std::vector<std::uint8_t> padded_free(const Grid2D<std::uint8_t>& c) {
  const int pw = c.width() + 2;
  std::vector<std::uint8_t> free(
      static_cast<std::size_t>(pw) * (c.height() + 2), 0);
  for (int j = 0; j < c.height(); ++j)
    for (int i = 0; i < c.width(); ++i)
      free[static_cast<std::size_t>(j + 1) * pw + i + 1] = is_free(c, i, j);
  return free;
}

}  // namespace

GeodesicVoronoi geodesic_voronoi(const FreeSpace& space,
                                 const std::vector<Eigen::Vector2d>& sources) {
  GeodesicVoronoi out;
  if (!space.has_map()) return out;
  const Grid2D<std::uint8_t>& c = space.classes();
  out.grid = c.geometry();
  const int w = c.width(), h = c.height(), pw = w + 2;
  const std::size_t n = c.size();
  const std::vector<std::uint8_t> free = padded_free(c);
  const std::size_t pn = free.size();
  // Everything in padded indices; chamfer costs in units of res / 5: 5 per
  // side step, 7 per diagonal one.
  std::vector<int> dist(pn, INT32_MAX), src(pn, -1), parent(pn, -1);
  // Dial's bucket queue: every edge costs at most 7, so 8 buckets cycling
  // hold every pending distance; FIFO within a bucket (deterministic).
  std::vector<std::pair<int, int>> bucket[8];  // (padded cell, source)
  std::size_t pending = 0;
  for (std::size_t s = 0; s < sources.size(); ++s) {
    const Eigen::Vector2i cell = c.world_to_cell(sources[s]);
    if (!is_free(c, cell.x(), cell.y())) continue;
    const int k = (cell.y() + 1) * pw + cell.x() + 1;
    const double d = (sources[s] - c.cell_center(cell.x(), cell.y())).norm();
    const int di = static_cast<int>(std::lround(5.0 * d / c.resolution()));
    // Sources come in index order: on equal distance the first one stays.
    if (di < dist[k]) {
      dist[k] = di;
      src[k] = static_cast<int>(s);
      bucket[di & 7].push_back({k, static_cast<int>(s)});
      ++pending;
    }
  }
  const int side[4] = {1, pw, -1, -pw};
  for (int d = 0; pending > 0; ++d) {
    std::vector<std::pair<int, int>>& now = bucket[d & 7];
    // Costs >= 5 never add to the bucket being processed.
    for (std::size_t q = 0; q < now.size(); ++q) {
      const auto [k, s] = now[q];
      --pending;
      if (dist[k] != d || src[k] != s) continue;  // superseded
      for (int m = 0; m < 8; ++m) {
        int step = side[m & 3], cost = 5;
        if (m >= 4) {
          const int b = side[(m + 1) & 3];
          if (!free[k + step] || !free[k + b]) continue;  // no corner cutting
          step += b;
          cost = 7;
        }
        const int nk = k + step;
        if (!free[nk]) continue;
        const int nd = d + cost;
        if (nd < dist[nk] || (nd == dist[nk] && s < src[nk])) {
          dist[nk] = nd;
          src[nk] = s;
          parent[nk] = k;
          bucket[nd & 7].push_back({nk, s});
          ++pending;
        }
      }
    }
    now.clear();
  }
  out.distance.assign(n, kInf);
  out.source.assign(n, -1);
  out.parent.assign(n, -1);
  const double unit = c.resolution() / 5.0;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const int k = (j + 1) * pw + i + 1;
      if (src[k] < 0) continue;
      const std::size_t o = static_cast<std::size_t>(j) * w + i;
      out.distance[o] = dist[k] * unit;
      out.source[o] = src[k];
      if (parent[k] >= 0)
        out.parent[o] = (parent[k] / pw - 1) * w + (parent[k] % pw - 1);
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
  const int w = c.width(), pw = w + 2;
  const std::vector<std::uint8_t> free = padded_free(c);
  const double res = c.resolution();
  // Best crossing per pair: (length, cell on a's side, cell on b's side);
  // the candidates are few (pairs of touching regions), so a sorted vector
  // of (pair, crossing) reduced per pair is enough.
  struct Crossing {
    int a, b;
    double length;
    int ca, cb;
  };
  std::vector<Crossing> crossings;
  // Each unordered neighbour pair once: E, N, NE, NW (map offsets).
  const int oi[4] = {1, 0, 1, -1}, oj[4] = {0, 1, 1, 1};
  for (int j = 0; j < c.height(); ++j) {
    for (int i = 0; i < w; ++i) {
      const int k = j * w + i;
      const int sk = voronoi.source[k];
      if (sk < 0) continue;
      const int pk = (j + 1) * pw + i + 1;
      for (int m = 0; m < 4; ++m) {
        const int pn = pk + oj[m] * pw + oi[m];
        if (!free[pn]) continue;
        if (m >= 2 && (!free[pk + oi[m]] || !free[pk + pw])) continue;
        const int nk = k + oj[m] * w + oi[m];
        const int sn = voronoi.source[nk];
        if (sn < 0 || sn == sk) continue;
        const double len = voronoi.distance[k] + voronoi.distance[nk] +
                           (m < 2 ? res : res * std::sqrt(2.0));
        if (sk < sn)
          crossings.push_back({sk, sn, len, k, nk});
        else
          crossings.push_back({sn, sk, len, nk, k});
      }
    }
  }
  std::sort(crossings.begin(), crossings.end(),
            [](const Crossing& x, const Crossing& y) {
              return std::tie(x.a, x.b, x.length, x.ca, x.cb) <
                     std::tie(y.a, y.b, y.length, y.ca, y.cb);
            });
  for (std::size_t q = 0; q < crossings.size(); ++q) {
    if (q > 0 && crossings[q].a == crossings[q - 1].a &&
        crossings[q].b == crossings[q - 1].b)
      continue;  // the pair's shortest crossing came first
    const Crossing& x = crossings[q];
    SourcePair p;
    p.a = x.a;
    p.b = x.b;
    p.length = x.length;
    const std::vector<Eigen::Vector2d> to_a = path_to_source(voronoi, x.ca);
    const std::vector<Eigen::Vector2d> to_b = path_to_source(voronoi, x.cb);
    p.polyline.push_back(sources[p.a]);
    p.polyline.insert(p.polyline.end(), to_a.rbegin(), to_a.rend());
    p.polyline.insert(p.polyline.end(), to_b.begin(), to_b.end());
    p.polyline.push_back(sources[p.b]);
    out.push_back(std::move(p));
  }
  std::sort(
      out.begin(), out.end(), [](const SourcePair& x, const SourcePair& y) {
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
      out.push_back(
          {c.cell_center(i, j), std::isfinite(d) ? d * c.resolution() : -1.0});
    }
  return out;
}

}  // namespace ts
