#include "field/key_frame.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <nanoflann.hpp>
#include <nlohmann/json.hpp>
#include <queue>
#include <tuple>
#include <utility>

#include "core/atomic_file.h"
#include "core/cell_class.h"
#include "core/error.h"
#include "core/parse.h"
#include "core/union_find.h"
#include "info/artifact_info.h"
#include "io/tfield.h"

namespace ts {

namespace {

constexpr double kMaxFieldCells = 1e8;
// exp(-x) is a normal double for x up to 708; keep a margin.
constexpr double kSeparableExponent = 600.0;

void require(bool ok, const char* option, const std::string& what) {
  if (!ok) throw Error(option, what);
}

// ---------------------------------------------------------------------------
// Farthest-point sampling over boundary cells, in exact integer distances.

// The boundary cells bucketed into square blocks of kBucket x kBucket cells,
// so that the distance update after a new sample visits only the blocks
// within the current sampling radius.
class CellBuckets {
 public:
  static constexpr int kBucket = 16;

  CellBuckets(const std::vector<Eigen::Vector2i>& cells, int width, int height)
      : nx_((width + kBucket - 1) / kBucket),
        ny_((height + kBucket - 1) / kBucket),
        buckets_(static_cast<std::size_t>(nx_) * ny_) {
    for (std::size_t k = 0; k < cells.size(); ++k)
      buckets_[bucket(cells[k].x() / kBucket, cells[k].y() / kBucket)]
          .push_back(static_cast<std::uint32_t>(k));
  }

  std::size_t count() const { return buckets_.size(); }
  const std::vector<std::uint32_t>& cells(std::size_t b) const {
    return buckets_[b];
  }

  // Calls f(b) for every block overlapping the square of half side
  // `radius` cells around `c`.
  template <typename F>
  void for_near(const Eigen::Vector2i& c, std::int64_t radius, F f) const {
    const std::int64_t r = std::min<std::int64_t>(
        radius, std::int64_t{kBucket} * std::max(nx_, ny_));
    const int bx0 =
        static_cast<int>(std::max<std::int64_t>(0, (c.x() - r) / kBucket));
    const int by0 =
        static_cast<int>(std::max<std::int64_t>(0, (c.y() - r) / kBucket));
    const int bx1 = static_cast<int>(
        std::min<std::int64_t>(nx_ - 1, (c.x() + r) / kBucket));
    const int by1 = static_cast<int>(
        std::min<std::int64_t>(ny_ - 1, (c.y() + r) / kBucket));
    for (int by = by0; by <= by1; ++by)
      for (int bx = bx0; bx <= bx1; ++bx) f(bucket(bx, by));
  }

 private:
  std::size_t bucket(int bx, int by) const {
    return static_cast<std::size_t>(by) * nx_ + bx;
  }
  int nx_, ny_;
  std::vector<std::vector<std::uint32_t>> buckets_;
};

// Indices into `cells` (row-major order) of the farthest-point samples with
// sampling distance sqrt(ds2_cells) cells; see key_frame.h step 2.
std::vector<std::uint32_t> farthest_point_sampling(
    const std::vector<Eigen::Vector2i>& cells, int width, int height,
    double ds2_cells) {
  std::vector<std::uint32_t> samples;
  if (cells.empty()) return samples;
  const CellBuckets buckets(cells, width, height);
  constexpr std::int64_t kFar = std::numeric_limits<std::int64_t>::max();
  std::vector<std::int64_t> dist2(cells.size(), kFar);
  // (squared distance to the samples, cell): "farther" = larger distance,
  // then LOWER index. Each block keeps its farthest cell; a max-heap holds
  // the blocks' farthest cells, entries that are no longer a block's
  // farthest being skipped when they surface.
  struct Entry {
    std::int64_t d2;
    std::uint32_t cell;
    std::uint32_t block;
  };
  auto nearer = [](const Entry& a, const Entry& b) {
    return a.d2 < b.d2 || (a.d2 == b.d2 && a.cell > b.cell);
  };
  std::priority_queue<Entry, std::vector<Entry>, decltype(nearer)> heap(nearer);
  std::vector<Entry> farthest(buckets.count(), Entry{-1, 0, 0});
  auto refresh = [&](std::size_t b) {
    Entry best{-1, 0, static_cast<std::uint32_t>(b)};
    for (std::uint32_t k : buckets.cells(b))
      if (dist2[k] > best.d2 || (dist2[k] == best.d2 && k < best.cell))
        best = Entry{dist2[k], k, static_cast<std::uint32_t>(b)};
    farthest[b] = best;
    if (best.d2 >= 0) heap.push(best);
  };

  // After adding sample s whose distance to the earlier samples was
  // `reach2`: a cell can only get closer if |q - s|^2 < dist2[q] <= reach2.
  auto add_sample = [&](std::uint32_t s, std::int64_t reach2) {
    samples.push_back(s);
    const Eigen::Vector2i c = cells[s];
    const auto r = reach2 == kFar
                       ? kFar
                       : static_cast<std::int64_t>(
                             std::ceil(std::sqrt(static_cast<double>(reach2))));
    buckets.for_near(c, r, [&](std::size_t b) {
      bool changed = false;
      for (std::uint32_t k : buckets.cells(b)) {
        const std::int64_t dx = cells[k].x() - c.x(), dy = cells[k].y() - c.y();
        const std::int64_t d2 = dx * dx + dy * dy;
        if (d2 < dist2[k]) {
          dist2[k] = d2;
          changed = true;
        }
      }
      if (changed) refresh(b);
    });
  };

  add_sample(0, kFar);  // the boundary cell of lowest index
  while (!heap.empty()) {
    const Entry top = heap.top();
    const Entry& now = farthest[top.block];
    if (top.d2 != now.d2 || top.cell != now.cell) {
      heap.pop();
      continue;
    }
    if (static_cast<double>(top.d2) < ds2_cells) break;
    heap.pop();
    add_sample(top.cell, top.d2);
  }
  return samples;
}

// ---------------------------------------------------------------------------
// k-d tree over the constraint points (nanoflann).

struct PointCloud2 {
  const std::vector<KeyFrameConstraint>* points;
  std::size_t kdtree_get_point_count() const { return points->size(); }
  double kdtree_get_pt(std::size_t k, std::size_t dim) const {
    return (*points)[k].position[static_cast<int>(dim)];
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<
    nanoflann::L2_Simple_Adaptor<double, PointCloud2>, PointCloud2, 2,
    std::uint32_t>;

}  // namespace

void KeyFrameOptions::validate() const {
  auto finite = [](double v) { return std::isfinite(v); };
  require(finite(ds) && ds > 0.0, "--ds", "must be a positive distance (m)");
  require(finite(sigma) && sigma >= 0.0, "--sigma",
          "must be >= 0 (m; 0: 2.5 d_s)");
  require(finite(resolution) && resolution >= 0.0, "--resolution",
          "must be >= 0 (m; 0: the map's)");
  require(finite(margin) && margin >= 0.0, "--margin", "must be >= 0 (m)");
  require(finite(tangent_radius) && tangent_radius >= 0.0, "--tangent-radius",
          "must be >= 0 (m; 0: 2 d_s)");
  require(finite(cutoff) && cutoff > 0.0, "--cutoff",
          "must be positive (units of sigma^2)");
  require(finite(min_coherence) && min_coherence >= 0.0 && min_coherence <= 1.0,
          "--min-coherence", "must lie in [0, 1]");
  require(finite(time), "--time", "must be a finite time (s)");
  require(finite(snap_tolerance_deg) && snap_tolerance_deg >= 0.0 &&
              snap_tolerance_deg <= 10.0,
          "--snap-tolerance", "must lie in [0, 10] degrees (0: no snap)");
  require(finite(snap_min_length) && snap_min_length >= 0.0,
          "--snap-min-length", "must be >= 0 (m)");
}

double KeyFrameConstraint::theta() const {
  return 0.5 * std::atan2(doubled.y(), doubled.x());
}

Grid2D<std::uint8_t> boundary_cells(const FloorMap& map) {
  const Grid2D<std::int8_t>& c = map.cells;
  // The map's own thresholds (core/cell_class.h), as the topology reads it.
  Grid2D<std::uint8_t> cls(c.geometry(), 0);
  for (std::size_t k = 0; k < cls.size(); ++k)
    cls[k] = static_cast<std::uint8_t>(classify_occupancy(
        c[k], map.meta.free_thresh, map.meta.occupied_thresh));
  Grid2D<std::uint8_t> boundary(c.geometry(), 0);
  const auto kFree = static_cast<std::uint8_t>(SpaceClass::kFree);
  const auto kOcc = static_cast<std::uint8_t>(SpaceClass::kOccupied);
  auto free_at = [&](int i, int j) {
    return cls.inside(i, j) && cls.at(i, j) == kFree;
  };
  for (int j = 0; j < c.height(); ++j)
    for (int i = 0; i < c.width(); ++i)
      if (cls.at(i, j) == kOcc && (free_at(i - 1, j) || free_at(i + 1, j) ||
                                   free_at(i, j - 1) || free_at(i, j + 1)))
        boundary.at(i, j) = 1;
  return boundary;
}

namespace {

// Integer moments of cell offsets: n^2 times their covariance is exact, so a
// neighbourhood symmetric about an axis gives an exactly zero C_xy.
struct Moments {
  std::int64_t n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  void add(const Eigen::Vector2i& d) {
    ++n;
    sx += d.x();
    sy += d.y();
    sxx += std::int64_t{d.x()} * d.x();
    syy += std::int64_t{d.y()} * d.y();
    sxy += std::int64_t{d.x()} * d.y();
  }
  std::int64_t cxx() const { return n * sxx - sx * sx; }
  std::int64_t cyy() const { return n * syy - sy * sy; }
  std::int64_t cxy() const { return n * sxy - sx * sy; }
  // n^2 (C_xx - C_yy, 2 C_xy) = n^2 (λ1 − λ2) (cos 2φ, sin 2φ) of the
  // principal axis φ.
  Eigen::Vector2d doubled() const {
    return {static_cast<double>(cxx() - cyy()),
            2.0 * static_cast<double>(cxy())};
  }
  Eigen::Vector2d centroid() const {
    return Eigen::Vector2d(static_cast<double>(sx), static_cast<double>(sy)) /
           static_cast<double>(n);
  }
};

// A disc whose cells all lie within this many cells of its principal axis
// holds one line: both faces of a thin wall (one cell apart), also as a
// staircase, or an arc of the default disc (8 cells) on a 2 m circle stay
// within it; a disc that reaches the second wall of a corner three cells
// along it does not.
constexpr double kLineCells = 1.5;
// Half-width (cells) of the refinement band around the fitted axis of a
// corner sample's wall: the cells of a digital straight line lie within
// half a cell of it, a cell of the other wall next to the corner about a
// whole cell away.
constexpr double kRefineCells = 0.6;

}  // namespace

BoundaryTangent boundary_tangent(const Grid2D<std::uint8_t>& boundary, int i,
                                 int j, double radius_cells,
                                 bool corner_own_wall) {
  const int r = static_cast<int>(std::floor(radius_cells + 1e-9));
  const double r2 = radius_cells * radius_cells + 1e-9;
  std::vector<Eigen::Vector2i> near;  // offsets of the boundary cells
  Moments all;
  for (int dj = -r; dj <= r; ++dj) {
    for (int di = -r; di <= r; ++di) {
      if (di * di + dj * dj > r2) continue;
      if (!boundary.inside(i + di, j + dj) || !boundary.at(i + di, j + dj))
        continue;
      near.emplace_back(di, dj);
      all.add(near.back());
    }
  }
  BoundaryTangent t;
  const Eigen::Vector2d a = all.doubled();
  if (a.x() == 0.0 && a.y() == 0.0) return t;  // no dominant direction
  t.coherence = a.norm() / static_cast<double>(all.cxx() + all.cyy());
  t.doubled = a / a.norm();  // (±1, 0) exactly when C_xy = 0
  t.centroid = all.centroid();
  // One line (a wall, both faces of a thin wall, an arc, a wall cut short
  // by the map's edge) when every cell lies within kLineCells of the
  // disc's principal axis: that axis is the tangent.
  auto axis_of = [](const Eigen::Vector2d& doubled) {
    const double phi = 0.5 * std::atan2(doubled.y(), doubled.x());
    return Eigen::Vector2d(std::cos(phi), std::sin(phi));
  };
  auto off_axis = [](const Eigen::Vector2i& c, const Eigen::Vector2d& centre,
                     const Eigen::Vector2d& u) {
    const Eigen::Vector2d e = c.cast<double>() - centre;
    return std::abs(e.x() * u.y() - e.y() * u.x());
  };
  {
    const Eigen::Vector2d u = axis_of(a), centre = all.centroid();
    double widest = 0.0;
    for (const Eigen::Vector2i& c : near)
      widest = std::max(widest, off_axis(c, centre, u));
    t.line = widest <= kLineCells;
    if (t.line || !corner_own_wall) return t;
  }
  // Otherwise a corner (or a junction): the sample's own wall is the line
  // through it that holds the most cells within 0.75 cell (candidate
  // directions: towards the farther half of the neighbours, the first
  // found winning a tie; exact integer tests); refine to the principal axis
  // of those cells, then of the cells within kRefineCells of that axis,
  // until the set stays the same.
  std::size_t support = 0;
  Eigen::Vector2i line(0, 0);
  std::int64_t line_len2 = 0;
  auto on_line = [](const Eigen::Vector2i& c, const Eigen::Vector2i& q,
                    std::int64_t len2) {
    const std::int64_t cross =
        std::int64_t{c.x()} * q.y() - std::int64_t{c.y()} * q.x();
    return 16 * cross * cross <= 9 * len2;  // within 0.75 cell
  };
  const double half2 = 0.25 * radius_cells * radius_cells;
  for (int pass = 0; pass < 2 && support == 0; ++pass) {
    for (const Eigen::Vector2i& q : near) {
      const std::int64_t len2 =
          std::int64_t{q.x()} * q.x() + std::int64_t{q.y()} * q.y();
      if (len2 == 0 || (pass == 0 && len2 < half2)) continue;
      std::size_t count = 0;
      for (const Eigen::Vector2i& c : near) count += on_line(c, q, len2);
      if (count > support) {
        support = count;
        line = q;
        line_len2 = len2;
      }
    }
  }
  if (support < 2) return t;
  std::vector<char> in(near.size());
  for (std::size_t k = 0; k < near.size(); ++k)
    in[k] = on_line(near[k], line, line_len2);
  for (int iteration = 0; iteration < 5; ++iteration) {
    Moments m;
    for (std::size_t k = 0; k < near.size(); ++k)
      if (in[k]) m.add(near[k]);
    const Eigen::Vector2d d = m.doubled();
    if (m.n < 2 || (d.x() == 0.0 && d.y() == 0.0)) break;
    t.doubled = d / d.norm();
    const Eigen::Vector2d u = axis_of(d), centre = m.centroid();
    t.line = true;  // the sample's own wall
    t.centroid = centre;
    bool changed = false;
    for (std::size_t k = 0; k < near.size(); ++k) {
      const char now = off_axis(near[k], centre, u) <= kRefineCells;
      changed |= now != in[k];
      in[k] = now;
    }
    if (!changed) break;
  }
  return t;
}

namespace {

// Dominant wall orientations of line tangents `phi` (radians, any range),
// modulo a right angle: see key_frame.h step 3b. Deterministic: the angles
// are sorted, the fullest window wins, ties to the lowest angle.
constexpr double kPeakRatio = 3.0;

// The snap tolerance of step 3b, radians: snap_tolerance_deg on discs of
// at least kSnapRadiusCells cells (the default 0.4 m at 0.05 m), widened in
// proportion on smaller ones (the staircase error of the disc fit grows as
// 1 / radius in cells: up to 5 degrees at 8 cells, 10 at 4), at most 10
// degrees.
constexpr double kSnapRadiusCells = 8.0;
double snap_tolerance(const KeyFrameOptions& options, double radius_cells) {
  const double scale = std::max(1.0, kSnapRadiusCells / radius_cells);
  return std::min(10.0, options.snap_tolerance_deg * scale) * M_PI / 180.0;
}

std::vector<double> dominant_orientations(std::vector<double> phi, double tol,
                                          std::size_t min_support) {
  const double quarter = 0.5 * M_PI;
  for (double& a : phi) {
    a = std::fmod(a, quarter);
    if (a < 0.0) a += quarter;
    if (a >= quarter) a -= quarter;
  }
  std::sort(phi.begin(), phi.end());
  std::vector<double> modes;
  auto near = [&](double a, double m) {
    return std::abs(std::remainder(a - m, quarter)) <= tol;
  };
  // The circular mean in the 4 phi domain (period a right angle).
  auto mean_of = [&](const std::vector<double>& left, double m) {
    double c = 0.0, s = 0.0;
    for (double a : left)
      if (near(a, m)) {
        c += std::cos(4.0 * a);
        s += std::sin(4.0 * a);
      }
    double r = 0.25 * std::atan2(s, c);
    if (r < 0.0) r += quarter;
    return r;
  };
  std::vector<double> left = phi;
  while (!left.empty() && modes.size() < 8 && left.size() >= min_support) {
    // Fullest window [a_k, a_k + 2 tol] (circular), two pointers.
    const std::size_t n = left.size();
    std::size_t best_count = 0, end = 0;
    double best_mid = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      if (end < k) end = k;
      while (end + 1 < k + n) {
        const std::size_t nx = end + 1;
        const double a = left[nx % n] + (nx >= n ? quarter : 0.0);
        if (a - left[k] > 2.0 * tol) break;
        end = nx;
      }
      const std::size_t count = end - k + 1;
      if (count > best_count) {
        best_count = count;
        // The window's middle (its last angle unwrapped past a_k).
        best_mid = 0.5 * (left[k] + left[end % n] + (end >= n ? quarter : 0.0));
      }
    }
    // A peak, not a fluctuation of scattered tangents (a noisy scan, curved
    // walls): at least kPeakRatio times the count the window would hold if
    // the remaining angles were spread evenly over the right angle.
    const double even = static_cast<double>(n) * (2.0 * tol) / quarter;
    if (best_count < min_support ||
        static_cast<double>(best_count) < kPeakRatio * even)
      break;
    double m = best_mid;
    for (int it = 0; it < 3; ++it) m = mean_of(left, m);
    std::size_t members = 0;
    for (double a : left) members += near(a, m);
    if (members < min_support) break;
    modes.push_back(m);
    std::vector<double> rest;
    for (double a : left)
      if (!near(a, m)) rest.push_back(a);
    left.swap(rest);
  }
  std::sort(modes.begin(), modes.end());
  return modes;
}

// A snapped sample of step 3b: which orientation (mode) and quarter turn q
// its tangent took, and its position on its fitted line (metres).
struct SnappedSample {
  std::size_t mode = 0;
  int q = 0;  // tangent = mode + q pi/2, q in {0, 1}
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
};

// Step 3c: a wall run, collinear snapped samples (key_frame.h).
struct WallRun {
  Eigen::Vector2d u, n;  // along the wall, its normal
  Eigen::Vector2d doubled;
  double c = 0.0;                   // offset n . p of the wall line (m)
  double s0 = 0.0, s1 = 0.0;        // extent along u (m)
  bool joined[2] = {false, false};  // end 0 / 1 ends at a junction
};

// The principal axis of arms of equal length leaving a point along the unit
// directions `arms`, as (cos 2θ, sin 2θ); zero when it has no direction
// (the moments of uniform segments [0, 1] d: sum d/2 and sum d d^T/3).
Eigen::Vector2d arms_axis(const std::vector<Eigen::Vector2d>& arms) {
  Eigen::Vector2d m1 = Eigen::Vector2d::Zero();
  Eigen::Matrix2d m2 = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& d : arms) {
    m1 += 0.5 * d;
    m2 += d * d.transpose() / 3.0;
  }
  const double k = static_cast<double>(arms.size());
  const Eigen::Matrix2d c = m2 / k - (m1 / k) * (m1 / k).transpose();
  const Eigen::Vector2d a(c(0, 0) - c(1, 1), 2.0 * c(0, 1));
  const double norm = a.norm();
  if (!(norm > 1e-9 * (c(0, 0) + c(1, 1)))) return Eigen::Vector2d::Zero();
  return a / norm;
}

// Step 3c: the snapped samples regrouped into wall runs, resampled at even
// spacing between the runs' ends, and the junctions where runs meet.
// `snapped[k]` belongs to constraint `index[k]` of `constraints`; corner
// samples (not line) are `corner`. Rewrites `constraints`.
void regularise_walls(const Grid2D<std::uint8_t>& boundary,
                      const std::vector<double>& modes,
                      const std::vector<SnappedSample>& snapped,
                      const std::vector<std::size_t>& index,
                      const std::vector<char>& corner, double ds, double radius,
                      bool chamfer, std::vector<KeyFrameConstraint>& out,
                      SamplingReport* report) {
  const double res = boundary.resolution();
  // Runs: same orientation and quarter turn, offsets within a cell
  // (chained), then split along the wall where samples are farther apart
  // than the sampling allows inside one wall (2 d_s, plus a cell each
  // side for the projection).
  std::vector<std::size_t> order(snapped.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  auto dir_of = [&](const SnappedSample& a) {
    const double phi = modes[a.mode] + a.q * 0.5 * M_PI;
    return Eigen::Vector2d(std::cos(phi), std::sin(phi));
  };
  auto normal_of = [&](const SnappedSample& a) {
    const Eigen::Vector2d u = dir_of(a);
    return Eigen::Vector2d(-u.y(), u.x());
  };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const SnappedSample &x = snapped[a], &y = snapped[b];
    if (x.mode != y.mode) return x.mode < y.mode;
    if (x.q != y.q) return x.q < y.q;
    const double cx = normal_of(x).dot(x.position);
    const double cy = normal_of(y).dot(y.position);
    return cx < cy || (cx == cy && a < b);
  });
  std::vector<WallRun> runs;
  std::vector<char> replaced(out.size(), 0);
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t k = 0; k < order.size();) {
    const SnappedSample& first = snapped[order[k]];
    const Eigen::Vector2d nrm = normal_of(first);
    std::size_t e = k + 1;
    while (e < order.size() && snapped[order[e]].mode == first.mode &&
           snapped[order[e]].q == first.q &&
           nrm.dot(snapped[order[e]].position) -
                   nrm.dot(snapped[order[e - 1]].position) <=
               res)
      ++e;
    std::vector<std::size_t> line(order.begin() + k, order.begin() + e);
    const Eigen::Vector2d u = dir_of(first);
    std::sort(line.begin(), line.end(), [&](std::size_t a, std::size_t b) {
      const double sa = u.dot(snapped[a].position);
      const double sb = u.dot(snapped[b].position);
      return sa < sb || (sa == sb && a < b);
    });
    std::size_t b = 0;
    for (std::size_t m = 1; m <= line.size(); ++m) {
      if (m < line.size() && u.dot(snapped[line[m]].position) -
                                     u.dot(snapped[line[m - 1]].position) <=
                                 2.0 * ds + 2.0 * res)
        continue;
      if (m - b >= 2) groups.emplace_back(line.begin() + b, line.begin() + m);
      b = m;
    }
    k = e;
  }
  for (const std::vector<std::size_t>& g : groups) {
    WallRun r;
    r.u = dir_of(snapped[g[0]]);
    r.n = normal_of(snapped[g[0]]);
    r.doubled = out[index[g[0]]].doubled;
    for (std::size_t k : g) r.c += r.n.dot(snapped[k].position);
    r.c /= static_cast<double>(g.size());
    r.s0 = r.u.dot(snapped[g.front()].position);
    r.s1 = r.u.dot(snapped[g.back()].position);
    // The ends: the farthest boundary cells on the line (within a cell of
    // it) beyond the end samples; every boundary cell lies within d_s of a
    // sample (step 2).
    const int reach = static_cast<int>(std::ceil(ds / res)) + 2;
    for (int end = 0; end < 2; ++end) {
      const std::size_t k = end == 0 ? g.front() : g.back();
      const Eigen::Vector2i c = boundary.world_to_cell(snapped[k].position);
      for (int dj = -reach; dj <= reach; ++dj)
        for (int di = -reach; di <= reach; ++di) {
          const int i = c.x() + di, j = c.y() + dj;
          if (!boundary.inside(i, j) || !boundary.at(i, j)) continue;
          const Eigen::Vector2d x = boundary.cell_center(i, j);
          if (std::abs(r.n.dot(x) - r.c) > res) continue;
          const double s = r.u.dot(x);
          if (end == 0)
            r.s0 = std::min(r.s0, s);
          else
            r.s1 = std::max(r.s1, s);
        }
    }
    for (std::size_t k : g) replaced[index[k]] = 1;
    runs.push_back(r);
  }
  // Junctions: two run ends of walls at least 30 degrees apart whose lines
  // cross within `radius` + d_s of both ends (the corner samples' discs
  // reach the other wall within `radius`).
  const double join = radius + ds;
  struct Candidate {
    std::size_t a, b;
    int ea, eb;
    Eigen::Vector2d x;
  };
  std::vector<Candidate> cand;
  auto end_point = [&](const WallRun& r, int e) -> Eigen::Vector2d {
    return r.c * r.n + (e == 0 ? r.s0 : r.s1) * r.u;
  };
  {
    // Buckets of run ends, `join` wide: pairs only from neighbouring ones.
    std::vector<std::tuple<long, long, std::size_t, int>> ends;
    for (std::size_t k = 0; k < runs.size(); ++k)
      for (int e = 0; e < 2; ++e) {
        const Eigen::Vector2d p = end_point(runs[k], e);
        ends.emplace_back(std::lround(std::floor(p.x() / join)),
                          std::lround(std::floor(p.y() / join)), k, e);
      }
    std::sort(ends.begin(), ends.end());
    for (std::size_t p = 0; p < ends.size(); ++p) {
      const auto [bx, by, a, ea] = ends[p];
      for (long oy = -1; oy <= 1; ++oy)
        for (long ox = -1; ox <= 1; ++ox) {
          auto it = std::lower_bound(
              ends.begin(), ends.end(),
              std::make_tuple(bx + ox, by + oy, std::size_t{0}, 0));
          for (; it != ends.end() && std::get<0>(*it) == bx + ox &&
                 std::get<1>(*it) == by + oy;
               ++it) {
            const std::size_t b = std::get<2>(*it);
            const int eb = std::get<3>(*it);
            if (b <= a) continue;
            const WallRun &ra = runs[a], &rb = runs[b];
            const double cross = ra.u.x() * rb.u.y() - ra.u.y() * rb.u.x();
            if (std::abs(cross) < 0.5) continue;  // < 30 degrees apart
            // x = ra.c ra.n + t ra.u on both lines.
            Eigen::Matrix2d m;
            m << ra.n.x(), ra.n.y(), rb.n.x(), rb.n.y();
            const Eigen::Vector2d x = m.inverse() * Eigen::Vector2d(ra.c, rb.c);
            if ((x - end_point(ra, ea)).norm() > join ||
                (x - end_point(rb, eb)).norm() > join)
              continue;
            cand.push_back({a, b, ea, eb, x});
          }
        }
    }
  }
  // Each run end joins the candidates crossing within 2 cells of its
  // nearest one (a T joins one end to two others at one point).
  std::vector<char> keep(cand.size(), 1);
  {
    std::vector<double> best(2 * runs.size(),
                             std::numeric_limits<double>::infinity());
    std::vector<Eigen::Vector2d> at(2 * runs.size());
    for (const Candidate& c : cand)
      for (int side = 0; side < 2; ++side) {
        const std::size_t r = side == 0 ? c.a : c.b;
        const int e = side == 0 ? c.ea : c.eb;
        const double d = (c.x - end_point(runs[r], e)).norm();
        if (d < best[2 * r + e]) {
          best[2 * r + e] = d;
          at[2 * r + e] = c.x;
        }
      }
    for (std::size_t k = 0; k < cand.size(); ++k)
      keep[k] =
          (cand[k].x - at[2 * cand[k].a + cand[k].ea]).norm() <= 2.0 * res &&
          (cand[k].x - at[2 * cand[k].b + cand[k].eb]).norm() <= 2.0 * res;
  }
  // Candidates crossing within 2 cells of each other (chained) form one
  // junction at their mean crossing.
  UnionFind uf(cand.size());
  {
    // Kept candidates bucketed by their crossing (2-cell buckets): pairs
    // only from neighbouring buckets, so the work stays linear.
    const double cell = 2.0 * res;
    std::vector<std::tuple<long, long, std::size_t>> at;
    for (std::size_t k = 0; k < cand.size(); ++k)
      if (keep[k])
        at.emplace_back(std::lround(std::floor(cand[k].x.x() / cell)),
                        std::lround(std::floor(cand[k].x.y() / cell)), k);
    std::sort(at.begin(), at.end());
    for (const auto& [bx, by, k] : at)
      for (long oy = -1; oy <= 1; ++oy)
        for (long ox = -1; ox <= 1; ++ox)
          for (auto it = std::lower_bound(
                   at.begin(), at.end(),
                   std::make_tuple(bx + ox, by + oy, std::size_t{0}));
               it != at.end() && std::get<0>(*it) == bx + ox &&
               std::get<1>(*it) == by + oy;
               ++it) {
            const std::size_t l = std::get<2>(*it);
            if (l > k && (cand[k].x - cand[l].x).norm() <= cell) uf.unite(k, l);
          }
  }
  // The members of each junction, in candidate order.
  std::vector<std::vector<std::size_t>> members_of(cand.size());
  for (std::size_t k = 0; k < cand.size(); ++k)
    if (keep[k]) members_of[uf.find(k)].push_back(k);
  // Corner samples by cell of `radius` + 2 cells, for the drop below.
  const double drop = radius + 2.0 * res;
  std::vector<std::tuple<long, long, std::size_t>> corners_at;
  for (std::size_t k = 0; k < out.size(); ++k)
    if (corner[k])
      corners_at.emplace_back(
          std::lround(std::floor(out[k].position.x() / drop)),
          std::lround(std::floor(out[k].position.y() / drop)), k);
  std::sort(corners_at.begin(), corners_at.end());
  std::vector<KeyFrameConstraint> junctions;
  std::size_t junction_count = 0;
  for (std::size_t root = 0; root < cand.size(); ++root) {
    if (!keep[root] || uf.find(root) != root) continue;
    Eigen::Vector2d x = Eigen::Vector2d::Zero();
    std::vector<std::pair<std::size_t, int>> arms;
    std::size_t members = 0;
    for (std::size_t k : members_of[root]) {
      x += cand[k].x;
      ++members;
      for (auto arm : {std::make_pair(cand[k].a, cand[k].ea),
                       std::make_pair(cand[k].b, cand[k].eb)})
        if (std::find(arms.begin(), arms.end(), arm) == arms.end())
          arms.push_back(arm);
    }
    x /= static_cast<double>(members);
    // Only two walls meeting: a T or a cross of a thin wall is two or more
    // corners of different rooms at one crossing, whose tangents would
    // cancel; its runs end freely and its corner samples stay.
    if (arms.size() != 2) continue;
    std::vector<Eigen::Vector2d> dirs;
    for (const auto& [r, e] : arms) {
      WallRun& w = runs[r];
      // The run now ends at the junction's foot on its line.
      const double s = w.u.dot(x);
      if (e == 0)
        w.s0 = std::min(s, w.s1);
      else
        w.s1 = std::max(s, w.s0);
      w.joined[e] = true;
      dirs.push_back(e == 0 ? w.u : Eigen::Vector2d(-w.u));
    }
    ++junction_count;
    if (!chamfer) continue;  // both walls keep their own tangent to the apex
    // The junction's own sample: the chamfer of its arms.
    const Eigen::Vector2d d = arms_axis(dirs);
    const long cx = std::lround(std::floor(x.x() / drop));
    const long cy = std::lround(std::floor(x.y() / drop));
    for (long oy = -1; oy <= 1; ++oy)
      for (long ox = -1; ox <= 1; ++ox)
        for (auto it = std::lower_bound(
                 corners_at.begin(), corners_at.end(),
                 std::make_tuple(cx + ox, cy + oy, std::size_t{0}));
             it != corners_at.end() && std::get<0>(*it) == cx + ox &&
             std::get<1>(*it) == cy + oy;
             ++it) {
          const std::size_t k = std::get<2>(*it);
          if ((out[k].position - x).norm() <= drop) replaced[k] = 1;
        }
    if (d.isZero()) continue;
    KeyFrameConstraint kc;
    kc.position = x;
    kc.doubled = d;
    junctions.push_back(kc);
  }
  // Even spacing of at most d_s between the ends; a junction end has the
  // junction's sample instead.
  std::vector<KeyFrameConstraint> result;
  for (const WallRun& w : runs) {
    const double len = w.s1 - w.s0;
    const long n = std::max(1L, static_cast<long>(std::ceil(len / ds - 1e-9)));
    const double h = len / static_cast<double>(n);
    for (long k = 0; k <= n; ++k) {
      if (chamfer && ((k == 0 && w.joined[0]) || (k == n && w.joined[1])))
        continue;
      KeyFrameConstraint kc;
      kc.position = w.c * w.n + (w.s0 + h * static_cast<double>(k)) * w.u;
      kc.doubled = w.doubled;
      result.push_back(kc);
    }
  }
  result.insert(result.end(), junctions.begin(), junctions.end());
  for (std::size_t k = 0; k < out.size(); ++k)
    if (!replaced[k]) result.push_back(out[k]);
  out.swap(result);
  if (report) {
    report->walls = runs.size();
    report->junctions = junction_count;
  }
}

std::vector<KeyFrameConstraint> sample_from_boundary(
    const Grid2D<std::uint8_t>& boundary, const KeyFrameOptions& options,
    std::size_t* samples, SamplingReport* report) {
  std::vector<Eigen::Vector2i> cells;
  for (int j = 0; j < boundary.height(); ++j)
    for (int i = 0; i < boundary.width(); ++i)
      if (boundary.at(i, j)) cells.emplace_back(i, j);
  const double res = boundary.resolution();
  const double ds_cells = options.ds / res;
  const std::vector<std::uint32_t> picked = farthest_point_sampling(
      cells, boundary.width(), boundary.height(), ds_cells * ds_cells);
  const double radius_cells =
      std::max(1.0, options.effective_tangent_radius() / res);
  if (samples) *samples = picked.size();
  std::vector<BoundaryTangent> tangents(picked.size());
  std::vector<double> line_angles;
  for (std::size_t k = 0; k < picked.size(); ++k) {
    const Eigen::Vector2i c = cells[picked[k]];
    tangents[k] = boundary_tangent(boundary, c.x(), c.y(), radius_cells,
                                   options.corner_own_wall);
    const BoundaryTangent& t = tangents[k];
    if (t.line && t.coherence > 0.0 && t.coherence >= options.min_coherence)
      line_angles.push_back(0.5 * std::atan2(t.doubled.y(), t.doubled.x()));
  }
  // Step 3b: the dominant orientations and the snap of the line tangents.
  const double tol = snap_tolerance(options, radius_cells);
  std::vector<double> modes;
  if (tol > 0.0) {
    const std::size_t support = static_cast<std::size_t>(
        std::max(2.0, std::ceil(options.snap_min_length / options.ds - 1e-9)));
    modes = dominant_orientations(line_angles, tol, support);
  }
  std::size_t snapped = 0;
  std::vector<KeyFrameConstraint> constraints;
  std::vector<SnappedSample> snaps;
  std::vector<std::size_t> snap_index;
  std::vector<char> corner;
  constraints.reserve(picked.size());
  for (std::size_t k = 0; k < picked.size(); ++k) {
    const Eigen::Vector2i c = cells[picked[k]];
    BoundaryTangent t = tangents[k];
    if (t.coherence == 0.0 || t.coherence < options.min_coherence) continue;
    KeyFrameConstraint kc;
    kc.position = boundary.cell_center(c.x(), c.y());
    int which = -1;
    long q = 0;
    if (t.line) {
      const double theta = 0.5 * std::atan2(t.doubled.y(), t.doubled.x());
      double best = tol;
      for (std::size_t m = 0; m < modes.size(); ++m) {
        const double d = std::abs(std::remainder(theta - modes[m], 0.5 * M_PI));
        if (d <= best) {
          best = d;
          which = static_cast<int>(m);
        }
      }
      if (which >= 0) {
        // theta = mode + q pi/2 exactly: T_i = (-1)^q T(mode), so that
        // perpendicular walls get exactly opposite basis tensors.
        const double m = modes[static_cast<std::size_t>(which)];
        q = std::lround((theta - m) / (0.5 * M_PI));
        const double sign = (q % 2 == 0) ? 1.0 : -1.0;
        t.doubled =
            sign * Eigen::Vector2d(std::cos(2.0 * m), std::sin(2.0 * m));
        ++snapped;
      }
      // On the wall's line: the projection of the cell centre onto the
      // line through the disc's centroid along the tangent.
      const double phi = 0.5 * std::atan2(t.doubled.y(), t.doubled.x());
      const Eigen::Vector2d u(std::cos(phi), std::sin(phi));
      const Eigen::Vector2d p = t.centroid + (-t.centroid).dot(u) * u;
      kc.position += p * res;
    }
    kc.doubled = t.doubled;
    if (which >= 0) {
      SnappedSample ss;
      ss.mode = static_cast<std::size_t>(which);
      ss.q = static_cast<int>(((q % 2) + 2) % 2);
      ss.position = kc.position;
      snaps.push_back(ss);
      snap_index.push_back(constraints.size());
    }
    corner.push_back(!t.line);
    constraints.push_back(kc);
  }
  if (report) {
    report->orientations = modes;
    report->snapped = snapped;
  }
  if (!modes.empty())
    regularise_walls(boundary, modes, snaps, snap_index, corner, options.ds,
                     radius_cells * res, !options.corner_own_wall, constraints,
                     report);
  return constraints;
}

}  // namespace

std::vector<KeyFrameConstraint> sample_constraints(
    const FloorMap& map, const KeyFrameOptions& options, std::size_t* samples,
    SamplingReport* report) {
  options.validate();
  return sample_from_boundary(boundary_cells(map), options, samples, report);
}

GridGeometry key_frame_grid(const GridGeometry& map,
                            const KeyFrameOptions& options) {
  options.validate();
  const bool same =
      options.resolution == 0.0 || options.resolution == map.resolution;
  const double res = same ? map.resolution : options.resolution;
  // The small slack keeps 0.5 / 0.05 = 10.000000000000002 at 10 cells.
  const double m = std::ceil(options.margin / res - 1e-9);
  const double nx =
      same ? map.width : std::ceil(map.width * map.resolution / res - 1e-9);
  const double ny =
      same ? map.height : std::ceil(map.height * map.resolution / res - 1e-9);
  const double w = nx + 2 * m, h = ny + 2 * m;
  if (!(w * h <= kMaxFieldCells))
    throw Error("", "the field grid would have " + format_double(w) + " x " +
                        format_double(h) + " cells (the limit is 10^8)");
  GridGeometry g;
  g.width = static_cast<int>(w);
  g.height = static_cast<int>(h);
  g.resolution = res;
  g.origin = map.origin - Eigen::Vector2d(m * res, m * res);
  return g;
}

namespace {

// The per-thread work space of blend_constraints.
struct BlendScratch {
  std::vector<std::pair<std::uint32_t, double>> found;
  std::vector<std::uint32_t> order;
  // The tile's candidate constraints in constraint order: positions and
  // (cos 2 theta, sin 2 theta); d2 doubles as the weights.
  std::vector<double> cx, cy, cc, cs, d2, gx, gy;
};

// Blend stage 1: the candidates of the tile [i0, i1) x [j0, j1) into `ws`
// (constraint order); returns `reach`, an upper bound (metres) on the
// distance from any cell of the tile to its nearest constraint.
double tile_candidates(const KdTree& tree,
                       const std::vector<KeyFrameConstraint>& constraints,
                       const GridGeometry& grid, double cut, int i0, int j0,
                       int i1, int j1, BlendScratch& ws) {
  const double res = grid.resolution;
  auto& found = ws.found;
  auto& order = ws.order;
  const Eigen::Vector2d centre =
      0.5 * (grid.cell_center(i0, j0) + grid.cell_center(i1 - 1, j1 - 1));
  const double h =
      0.5 * res * std::hypot(double(i1 - 1 - i0), double(j1 - 1 - j0));
  // Nearest constraint of the tile centre at D0: every cell of the tile
  // has d_min <= D0 + h, so its terms within the cut-off lie within
  // sqrt((D0 + h)^2 + cut) of the cell, hence within R of the centre.
  std::uint32_t nearest = 0;
  double nearest_d2 = 0.0;
  tree.knnSearch(centre.data(), 1, &nearest, &nearest_d2);
  const double reach = std::sqrt(nearest_d2) + h;
  const double radius = std::sqrt(reach * reach + cut) + h;
  found.clear();
  // nanoflann keeps d^2 < radius^2 strictly: widen by a hair.
  tree.radiusSearch(centre.data(), radius * radius * (1 + 1e-12) + 1e-12, found,
                    nanoflann::SearchParams(32, 0.0f, false));
  // Keep those within reach of the rectangle of the tile's cell centres
  // (the disc around the centre is a superset).
  const Eigen::Vector2d lo = grid.cell_center(i0, j0);
  const Eigen::Vector2d hi = grid.cell_center(i1 - 1, j1 - 1);
  const double need = reach * reach + cut;
  order.clear();
  for (const auto& f : found) {
    const Eigen::Vector2d p = constraints[f.first].position;
    const double dx = std::max({lo.x() - p.x(), 0.0, p.x() - hi.x()});
    const double dy = std::max({lo.y() - p.y(), 0.0, p.y() - hi.y()});
    if (dx * dx + dy * dy <= need * (1 + 1e-12)) order.push_back(f.first);
  }
  std::sort(order.begin(), order.end());  // sum in constraint order
  const std::size_t n = order.size();
  ws.cx.resize(n);
  ws.cy.resize(n);
  ws.cc.resize(n);
  ws.cs.resize(n);
  ws.d2.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const KeyFrameConstraint& c = constraints[order[k]];
    ws.cx[k] = c.position.x();
    ws.cy[k] = c.position.y();
    ws.cc[k] = c.doubled.x();
    ws.cs[k] = c.doubled.y();
  }
  return reach;
}

// Blend stage 2, near the constraints (the nearest within about 24 sigma
// of every cell of the tile): exp(-d^2/sigma^2) itself is representable
// for every term within the cut-off, and it factors into x and y parts:
// w_k = gx_k(i) gy_k(j). The common factor exp(d_min^2/sigma^2) of the
// normalised weights cancels in T^ = sum w T / sum w, and the cut-off
// w_k / w_nearest < e^-C reads w_k < e^-C max_k w_k. So the tile needs
// (width + height) exps per candidate instead of one per cell and
// candidate.
void blend_tile_separable(const GridGeometry& grid, double inv_s2,
                          double keep_ratio, int i0, int j0, int i1, int j1,
                          BlendScratch& ws, TensorFrame& frame) {
  const double res = grid.resolution;
  const std::size_t n = ws.cx.size();
  const int tw = i1 - i0, th = j1 - j0;
  ws.gx.resize(n * tw);
  ws.gy.resize(n * th);
  // Along a row of cells at spacing res the Gaussian obeys
  // g(c + 1) = g(c) s(c), s(c + 1) = s(c) q, q = exp(-2 res^2 /
  // sigma^2): two exps per candidate and axis instead of one per cell
  // (the recurrence adds a few ulps over a tile).
  const double q = std::exp(-2.0 * res * res * inv_s2);
  auto table = [&](std::vector<double>& g, const std::vector<double>& at,
                   double first, int count) {
    for (std::size_t k = 0; k < n; ++k) {
      const double d = first - at[k];
      double v = std::exp(-(d * d) * inv_s2);
      double step = std::exp(-(2.0 * d * res + res * res) * inv_s2);
      for (int c = 0; c < count; ++c) {
        g[c * n + k] = v;
        v *= step;
        step *= q;
      }
    }
  };
  table(ws.gx, ws.cx, grid.cell_center(i0, j0).x(), tw);
  table(ws.gy, ws.cy, grid.cell_center(i0, j0).y(), th);
  for (int r = 0; r < th; ++r) {
    const double* __restrict gyr = ws.gy.data() + r * n;
    const double* __restrict ccp = ws.cc.data();
    const double* __restrict csp = ws.cs.data();
    double* __restrict w = ws.d2.data();  // the weights, reusing d2
    for (int c = 0; c < tw; ++c) {
      const double* __restrict gxc = ws.gx.data() + c * n;
      double wmax = 0.0;
#pragma omp simd reduction(max : wmax)
      for (std::size_t k = 0; k < n; ++k) {
        w[k] = gxc[k] * gyr[k];
        wmax = w[k] > wmax ? w[k] : wmax;
      }
      const double keep = wmax * keep_ratio;
      double t11 = 0.0, t12 = 0.0, wsum = 0.0;
      // A SIMD reduction: the compiled order of the partial sums is
      // fixed, so the result is the same on every run.
#pragma omp simd reduction(+ : t11, t12, wsum)
      for (std::size_t k = 0; k < n; ++k) {
        const double wk = w[k] >= keep ? w[k] : 0.0;
        t11 += wk * ccp[k];
        t12 += wk * csp[k];
        wsum += wk;
      }
      const std::size_t at = grid.index(i0 + c, j0 + r);
      frame.t11[at] = static_cast<float>(t11 / wsum);
      frame.t12[at] = static_cast<float>(t12 / wsum);
    }
  }
}

// Blend stage 2, far from everything: weights relative to the nearest
// constraint, exp(-(|p - p_i|^2 - d_min^2) / sigma^2) per term.
void blend_tile_direct(const GridGeometry& grid, double cut, double inv_s2,
                       int i0, int j0, int i1, int j1, BlendScratch& ws,
                       TensorFrame& frame) {
  const std::size_t n = ws.cx.size();
  for (int j = j0; j < j1; ++j) {
    for (int i = i0; i < i1; ++i) {
      const Eigen::Vector2d p = grid.cell_center(i, j);
      double dmin2 = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < n; ++k) {
        const double dx = ws.cx[k] - p.x(), dy = ws.cy[k] - p.y();
        ws.d2[k] = dx * dx + dy * dy;
        dmin2 = std::min(dmin2, ws.d2[k]);
      }
      double t11 = 0.0, t12 = 0.0, wsum = 0.0;
      for (std::size_t k = 0; k < n; ++k) {
        const double excess = ws.d2[k] - dmin2;
        if (excess > cut) continue;  // w < e^-C
        const double w = std::exp(-excess * inv_s2);
        t11 += w * ws.cc[k];
        t12 += w * ws.cs[k];
        wsum += w;
      }
      const std::size_t at = grid.index(i, j);  // wsum >= 1 (nearest)
      frame.t11[at] = static_cast<float>(t11 / wsum);
      frame.t12[at] = static_cast<float>(t12 / wsum);
    }
  }
}

}  // namespace

TensorFrame blend_constraints(
    const std::vector<KeyFrameConstraint>& constraints,
    const GridGeometry& grid, double sigma, double cutoff) {
  if (constraints.empty())
    throw Error("", "no constraints to blend into a tensor field");
  if (!(sigma > 0.0) || !std::isfinite(sigma))
    throw Error("--sigma", "must be positive");
  if (!(cutoff > 0.0) || !std::isfinite(cutoff))
    throw Error("--cutoff", "must be positive");
  TensorFrame frame;
  frame.t11.assign(grid.size(), 0.0f);
  frame.t12.assign(grid.size(), 0.0f);
  if (grid.size() == 0) return frame;

  const PointCloud2 cloud{&constraints};
  KdTree tree(2, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  const double s2 = sigma * sigma;
  const double inv_s2 = 1.0 / s2;
  const double cut = cutoff * s2;  // m^2
  const double keep_ratio = std::exp(-cutoff);
  const double res = grid.resolution;
  // Tiles of about sigma x sigma: one nearest query and one radius query per
  // tile, and a candidate list not much longer than any of its cells needs.
  const int tile =
      static_cast<int>(std::clamp<long>(std::lround(sigma / res), 2, 32));
  const int tiles_x = (grid.width + tile - 1) / tile;
  const int tiles_y = (grid.height + tile - 1) / tile;
  const long tiles = static_cast<long>(tiles_x) * tiles_y;

#pragma omp parallel
  {
    BlendScratch ws;
#pragma omp for schedule(dynamic, 8)
    for (long t = 0; t < tiles; ++t) {
      const int i0 = static_cast<int>(t % tiles_x) * tile;
      const int j0 = static_cast<int>(t / tiles_x) * tile;
      const int i1 = std::min(grid.width, i0 + tile);
      const int j1 = std::min(grid.height, j0 + tile);
      const double reach =
          tile_candidates(tree, constraints, grid, cut, i0, j0, i1, j1, ws);
      if (reach * reach * inv_s2 + cutoff < kSeparableExponent)
        blend_tile_separable(grid, inv_s2, keep_ratio, i0, j0, i1, j1, ws,
                             frame);
      else
        blend_tile_direct(grid, cut, inv_s2, i0, j0, i1, j1, ws, frame);
    }
  }
  return frame;
}

KeyFrame build_key_frame(const FloorMap& map, const KeyFrameOptions& options,
                         const std::string& provenance,
                         const std::string& source) {
  options.validate();
  KeyFrame key;
  const Grid2D<std::uint8_t> boundary = boundary_cells(map);
  for (std::uint8_t b : boundary.data()) key.boundary_cell_count += b;
  if (key.boundary_cell_count == 0) {
    std::size_t free = 0, occupied = 0;
    for (std::int8_t v : map.cells.data()) {
      const SpaceClass k =
          classify_occupancy(v, map.meta.free_thresh, map.meta.occupied_thresh);
      free += k == SpaceClass::kFree;
      occupied += k == SpaceClass::kOccupied;
    }
    throw Error(source, "no occupied cell borders a free cell (the map has " +
                            std::to_string(free) + " free and " +
                            std::to_string(occupied) +
                            " occupied cells): no boundary to take tensor "
                            "constraints from");
  }
  SamplingReport report;
  key.constraints =
      sample_from_boundary(boundary, options, &key.sample_count, &report);
  key.wall_orientations = report.orientations;
  key.snapped_count = report.snapped;
  key.wall_count = report.walls;
  key.junction_count = report.junctions;
  if (key.constraints.empty())
    throw Error(source, "none of the " + std::to_string(key.sample_count) +
                            " boundary samples has a tangent (coherence >= " +
                            format_double(options.min_coherence) +
                            "): the occupied cells next to free space are "
                            "isolated specks");
  const double sigma = options.effective_sigma();
  key.field.grid = key_frame_grid(map.cells.geometry(), options);
  key.field.times = {options.time};
  key.field.frames = {blend_constraints(key.constraints, key.field.grid, sigma,
                                        options.cutoff)};
  key.field.provenance =
      provenance + (provenance.empty() ? "" : " ") +
      "blend=weight_normalised sigma_m=" + format_double(sigma) +
      " cutoff_sigma2=" + format_double(options.cutoff);
  return key;
}

std::vector<TangentConstraint> tangent_constraints(
    const std::vector<KeyFrameConstraint>& constraints) {
  std::vector<TangentConstraint> out(constraints.size());
  for (std::size_t k = 0; k < constraints.size(); ++k) {
    out[k].position = constraints[k].position;
    out[k].theta = constraints[k].theta();
  }
  return out;
}

std::string build_key_frame_file(const std::string& input,
                                 const std::string& output,
                                 const std::string& constraints_output,
                                 const KeyFrameOptions& options,
                                 const std::string& provenance) {
  options.validate();
  if (file_extension(output) != ".tfield")
    throw Error(output, "the output must be a .tfield file");
  const bool with_csv = !constraints_output.empty();
  if (with_csv && file_extension(constraints_output) != ".csv")
    throw Error(constraints_output,
                "the constraints output must be a .csv file");
  if (with_csv && constraints_output == output)
    throw Error(output, "the field and the constraints cannot be one file");
  check_not_input(output, {input});
  if (with_csv) check_not_input(constraints_output, {input, output});
  const FloorMap map = read_floor_map(input);
  const std::string image = resolve_beside(input, map.meta.image);
  check_not_input(output, {image});
  if (with_csv) check_not_input(constraints_output, {image});

  // Open both outputs first: a missing folder fails before the work.
  AtomicFile field_file(output);
  std::unique_ptr<AtomicFile> csv_file;
  if (with_csv) csv_file = std::make_unique<AtomicFile>(constraints_output);

  const KeyFrame key = build_key_frame(map, options, provenance, input);
  // Write both, then commit the field last: a field on disk implies that
  // its constraints file (when asked for) is complete.
  if (csv_file)
    write_constraints_csv(csv_file->stream(),
                          tangent_constraints(key.constraints));
  write_tfield(field_file.stream(), key.field, output);
  if (csv_file) csv_file->commit();
  field_file.commit();

  nlohmann::ordered_json j =
      nlohmann::ordered_json::parse(tensor_field_info(key.field, output));
  const double res = map.cells.resolution();
  nlohmann::ordered_json orientations_deg = nlohmann::ordered_json::array();
  for (double m : key.wall_orientations)
    orientations_deg.push_back(m * 180.0 / M_PI);
  j["key_frame"] = {
      {"boundary_cells", key.boundary_cell_count},
      {"boundary_length_m", key.boundary_cell_count * res},
      {"samples", key.sample_count},
      {"constraints", key.constraints.size()},
      {"ds_m", options.ds},
      {"sigma_m", options.effective_sigma()},
      {"cutoff_sigma2", options.cutoff},
      {"tangent_radius_m", std::max(res, options.effective_tangent_radius())},
      {"min_coherence", options.min_coherence},
      {"corner_own_wall", options.corner_own_wall},
      {"snap_tolerance_deg", options.snap_tolerance_deg},
      {"snap_tolerance_used_deg",
       snap_tolerance(options,
                      std::max(1.0, options.effective_tangent_radius() / res)) *
           180.0 / M_PI},
      {"snap_min_length_m", options.snap_min_length},
      {"wall_orientations_deg", orientations_deg},
      {"snapped", key.snapped_count},
      {"wall_runs", key.wall_count},
      {"junctions", key.junction_count},
      {"constraints_path", with_csv ? nlohmann::ordered_json(constraints_output)
                                    : nlohmann::ordered_json(nullptr)}};
  return j.dump(2);
}

}  // namespace ts
