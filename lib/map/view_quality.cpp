#include "map/view_quality.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "core/error.h"
#include "io/robot_profile.h"

namespace ts {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void check_finite(double v, const char* option) {
  if (!std::isfinite(v)) throw Error(option, "must be a finite number");
}

// A reduced ray grid of one camera: unit directions in the optical frame.
std::vector<Eigen::Vector3d> ray_fan(const CameraIntrinsics& c, int columns,
                                     int rows) {
  std::vector<Eigen::Vector3d> dirs;
  dirs.reserve(static_cast<std::size_t>(columns) * rows);
  for (int j = 0; j < rows; ++j) {
    const double v = (j + 0.5) * c.height / rows - 0.5;
    for (int i = 0; i < columns; ++i) {
      const double u = (i + 0.5) * c.width / columns - 0.5;
      dirs.push_back(Eigen::Vector3d((u - c.cx) / c.fx, (v - c.cy) / c.fy, 1.0)
                         .normalized());
    }
  }
  return dirs;
}

void check_camera(const CameraIntrinsics& c) {
  if (c.width < 1 || c.height < 1)
    throw Error("camera", "width and height must be >= 1");
  if (!std::isfinite(c.fx) || !std::isfinite(c.fy) || c.fx == 0.0 ||
      c.fy == 0.0 || !std::isfinite(c.cx) || !std::isfinite(c.cy))
    throw Error("camera", "fx, fy must be finite and non-zero, cx, cy finite");
  if (!std::isfinite(c.min_range) || !std::isfinite(c.max_range) ||
      c.min_range < 0.0 || !(c.max_range > c.min_range))
    throw Error("camera",
                "view quality needs a valid range 0 <= min_range < max_range "
                "(metres), got [" +
                    std::to_string(c.min_range) + ", " +
                    std::to_string(c.max_range) + "]");
}

}  // namespace

void ViewQualityOptions::validate() const {
  check_finite(floor_z, "--floor-z");
  check_finite(robot_height, "--robot-height");
  check_finite(margin, "--margin");
  if (!(robot_height > 0.0)) throw Error("--robot-height", "must be > 0");
  if (margin < 0.0) throw Error("--margin", "must be >= 0");
  if (ray_columns < 2 || ray_columns > 640)
    throw Error("--ray-columns", "must be in [2, 640]");
  if (ray_rows < 2 || ray_rows > 480)
    throw Error("--ray-rows", "must be in [2, 480]");
}

double binary_entropy(double p) {
  if (!(p > 0.0) || !(p < 1.0)) return 0.0;
  return -p * std::log2(p) - (1.0 - p) * std::log2(1.0 - p);
}

double rescaled_entropy(double p, double clamp_min, double clamp_max) {
  if (p == 0.5) return 1.0;
  const double pc = p < 0.5 ? clamp_min : clamp_max;
  const double h = binary_entropy(p);
  // A degenerate clamping threshold (at or beyond 0.5 on the wrong side)
  // gives no scale: plain entropy.
  if ((p < 0.5 && !(pc < 0.5)) || (p > 0.5 && !(pc > 0.5))) return h;
  const double hc = binary_entropy(pc);
  if (!(hc < 1.0)) return h;
  return std::clamp((h - hc) / (1.0 - hc), 0.0, 1.0);
}

double distance_weight(double r, double min_range, double max_range) {
  if (r < min_range || r > max_range || !(max_range > min_range)) return 0.0;
  const double c = 0.5 * (min_range + max_range);
  const double h = 0.5 * (max_range - min_range);
  const double x = (r - c) / h;
  return 1.0 - 0.5 * x * x;
}

namespace {

// Antiderivative of w_d inside the range (W(c) = 0).
struct RangeWeight {
  double min_range, max_range, c, inv_h2;
  RangeWeight(double lo, double hi)
      : min_range(lo),
        max_range(hi),
        c(0.5 * (lo + hi)),
        inv_h2(1.0 / (0.25 * (hi - lo) * (hi - lo))) {}
  double antiderivative(double r) const {
    const double x = r - c;
    return x - x * x * x * inv_h2 / 6.0;
  }
  // Integral over [r0, r1] clipped to the range.
  double integral(double r0, double r1) const {
    const double a = std::max(r0, min_range), b = std::min(r1, max_range);
    return b > a ? antiderivative(b) - antiderivative(a) : 0.0;
  }
  double weight(double r) const {
    if (r < min_range || r > max_range) return 0.0;
    const double x = r - c;
    return 1.0 - 0.5 * x * x * inv_h2;
  }
};

}  // namespace

double distance_weight_integral(double r0, double r1, double min_range,
                                double max_range) {
  if (!(max_range > min_range)) return 0.0;
  return RangeWeight(min_range, max_range).integral(r0, r1);
}

// Cells hold the entropy H' >= 0 of a free or unknown voxel and -1 - H' of
// an occupied one, so one float load answers both questions.
//
// Rays are traversed on two levels: blocks of kBlock^3 voxels, and voxels
// inside the blocks that are not uniform. A uniform block (every voxel free
// or unknown with one and the same entropy) adds entropy x the integral of
// w_d over the ray's whole segment through it, which equals the sum over
// its voxels (the integral is additive), in one step instead of ~kBlock.
// The grid's x, y size is rounded up to whole blocks (the extra voxels are
// unknown, as everything outside the grid is).
namespace {

constexpr int kBlock = 4;
constexpr float kMixed = -2.0f;  // block value: not uniform

// Amanatides-Woo traversal state on a lattice of cell size `size` whose
// cell 0 starts at `origin`; parameter r = distance along a unit `dir`.
struct Traversal {
  int idx[3];
  int step[3];
  double t_max[3], t_delta[3];
  Traversal(const Eigen::Vector3d& c, const Eigen::Vector3d& dir, double r,
            const Eigen::Vector3d& origin, double size) {
    // Nudged along the ray so that a start on a face picks the cell the
    // ray goes into.
    const Eigen::Vector3d start = c + (r + 1e-9 * size) * dir;
    for (int a = 0; a < 3; ++a) {
      idx[a] = static_cast<int>(std::floor((start[a] - origin[a]) / size));
      if (dir[a] > 0.0) {
        step[a] = 1;
        t_max[a] = (origin[a] + (idx[a] + 1) * size - c[a]) / dir[a];
        t_delta[a] = size / dir[a];
      } else if (dir[a] < 0.0) {
        step[a] = -1;
        t_max[a] = (origin[a] + idx[a] * size - c[a]) / dir[a];
        t_delta[a] = -size / dir[a];
      } else {
        step[a] = 0;
        t_max[a] = kInf;
        t_delta[a] = kInf;
      }
    }
  }
  // The axis of the next face crossed (ties: x, then y, then z).
  int next_axis() const {
    return t_max[0] <= t_max[1] ? (t_max[0] <= t_max[2] ? 0 : 2)
                                : (t_max[1] <= t_max[2] ? 1 : 2);
  }
  void advance(int axis) {
    idx[axis] += step[axis];
    t_max[axis] += t_delta[axis];
  }
};

}  // namespace

struct EntropyVolume::Impl {
  ViewQualityOptions options;
  double res = 0.0;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  int nx = 0, ny = 0, nz = 0;  // voxels (nx, ny multiples of kBlock)
  int bx = 0, by = 0, bz = 0;  // blocks
  double band_lo = 0.0, band_hi = 0.0;
  std::vector<float> cells;
  std::vector<float> blocks;  // uniform entropy, or kMixed
  // Summed-area table over the (nx + 1) x (ny + 1) voxel column corners of
  // "the column holds a voxel with entropy > 0" (free, unknown or the
  // surface term of an occupied one): a view whose whole reach is free of
  // entropy scores exactly 0 without casting a ray.
  std::vector<std::int64_t> uncertain_columns;

  std::int64_t index(int ix, int iy, int iz) const {
    return (static_cast<std::int64_t>(iz) * ny + iy) * nx + ix;
  }
  bool inside_xy(int ix, int iy) const {
    return ix >= 0 && iy >= 0 && ix < nx && iy < ny;
  }
  // The cell of voxel (ix, iy, iz) of a z inside the band; unknown and free
  // outside the grid in x, y.
  float cell(int ix, int iy, int iz) const {
    return inside_xy(ix, iy) ? cells[index(ix, iy, iz)] : 1.0f;
  }
  float block(int ix, int iy, int iz) const {
    return ix >= 0 && iy >= 0 && ix < bx && iy < by
               ? blocks[(static_cast<std::int64_t>(iz) * by + iy) * bx + ix]
               : 1.0f;
  }
  bool occupied_cell(int ix, int iy, int iz) const {
    iz = std::clamp(iz, 0, nz - 1);  // the band's edges repeat
    return inside_xy(ix, iy) && cells[index(ix, iy, iz)] < 0.0f;
  }
  static double decode(float v) { return v < 0.0f ? -1.0 - v : v; }
  void classify_blocks();
  void count_uncertain_columns();
  // True when no voxel of the band within `reach` metres (a square around
  // c in x, y) has entropy > 0; false when the square leaves the grid.
  bool certain_around(const Eigen::Vector3d& c, double reach) const;

  // Ray [r_begin, r_end] of the band interval; the ray's score S (see the
  // header). `dir` is a unit vector.
  double march(const Eigen::Vector3d& c, const Eigen::Vector3d& dir,
               double r_begin, double r_end, const RangeWeight& w) const;
  // The voxels of block `b` along [r0, r1]: adds to *sum; true when the ray
  // stops at an occupied voxel (then *sum is final, slope applied).
  bool march_block(const Eigen::Vector3d& c, const Eigen::Vector3d& dir,
                   double r0, double r1, const int b[3], int entered,
                   const RangeWeight& w, double* sum) const;
};

void EntropyVolume::Impl::count_uncertain_columns() {
  const std::int64_t w = nx + 1;
  uncertain_columns.assign(static_cast<std::size_t>(w) * (ny + 1), 0);
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      bool any = false;
      for (int z = 0; z < nz && !any; ++z)
        any = decode(cells[index(x, y, z)]) > 0.0;
      uncertain_columns[(y + 1) * w + x + 1] =
          (any ? 1 : 0) + uncertain_columns[y * w + x + 1] +
          uncertain_columns[(y + 1) * w + x] - uncertain_columns[y * w + x];
    }
}

bool EntropyVolume::Impl::certain_around(const Eigen::Vector3d& c,
                                         double reach) const {
  const int x0 =
      static_cast<int>(std::floor((c.x() - reach - origin.x()) / res));
  const int y0 =
      static_cast<int>(std::floor((c.y() - reach - origin.y()) / res));
  const int x1 =
      static_cast<int>(std::floor((c.x() + reach - origin.x()) / res));
  const int y1 =
      static_cast<int>(std::floor((c.y() + reach - origin.y()) / res));
  if (!(x0 >= 0 && y0 >= 0 && x1 < nx && y1 < ny)) return false;
  const std::int64_t w = nx + 1;
  const auto at = [&](int x, int y) { return uncertain_columns[y * w + x]; };
  return at(x1 + 1, y1 + 1) - at(x0, y1 + 1) - at(x1 + 1, y0) + at(x0, y0) == 0;
}

void EntropyVolume::Impl::classify_blocks() {
  blocks.assign(static_cast<std::size_t>(bx) * by * bz, kMixed);
  for (int z = 0; z < bz; ++z)
    for (int y = 0; y < by; ++y)
      for (int x = 0; x < bx; ++x) {
        const float first = cells[index(x * kBlock, y * kBlock, z * kBlock)];
        bool uniform = first >= 0.0f;
        const int z_end = std::min(nz, (z + 1) * kBlock);
        for (int k = z * kBlock; k < z_end && uniform; ++k)
          for (int j = y * kBlock; j < (y + 1) * kBlock && uniform; ++j)
            for (int i = x * kBlock; i < (x + 1) * kBlock && uniform; ++i)
              uniform = cells[index(i, j, k)] == first;
        if (uniform)
          blocks[(static_cast<std::int64_t>(z) * by + y) * bx + x] = first;
      }
}

EntropyVolume::EntropyVolume(const octomap::OcTree& tree,
                             const ViewQualityOptions& options)
    : impl_(std::make_unique<Impl>()) {
  options.validate();
  Impl& v = *impl_;
  v.options = options;
  v.res = tree.getResolution();
  const double res = v.res;
  // The lattice bounds of the leaves (voxel indices, max exclusive).
  constexpr long kNone = std::numeric_limits<long>::max();
  long lo[2] = {kNone, kNone}, hi[2] = {-kNone, -kNone};
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const double half = 0.5 * it.getSize();
    const double c[2] = {it.getX(), it.getY()};
    for (int a = 0; a < 2; ++a) {
      lo[a] = std::min(lo[a], std::lround((c[a] - half) / res));
      hi[a] = std::max(hi[a], std::lround((c[a] + half) / res));
    }
  }
  if (lo[0] == kNone) lo[0] = lo[1] = hi[0] = hi[1] = 0;  // empty tree
  const long m = static_cast<long>(std::ceil(options.margin / res - 1e-9));
  const long kx = lo[0] - m, ky = lo[1] - m;
  // Rounded up to whole blocks (the extra voxels are unknown).
  const auto whole = [](long n) { return (n + kBlock - 1) / kBlock * kBlock; };
  const long nx = whole(hi[0] - lo[0] + 2 * m),
             ny = whole(hi[1] - lo[1] + 2 * m);
  // Layers whose centres (k + 0.5) res lie in [floor, floor + height].
  const double top = options.floor_z + options.robot_height;
  const long kz0 =
      static_cast<long>(std::ceil(options.floor_z / res - 0.5 - 1e-9));
  const long kz1 = static_cast<long>(std::floor(top / res - 0.5 + 1e-9));
  const long nz = std::max(0L, kz1 - kz0 + 1);
  if (nz < 1)
    throw Error("--robot-height",
                "the height band holds no voxel layer of the map's "
                "resolution " +
                    std::to_string(res) + " m");
  if (static_cast<double>(nx) * ny * nz > 2e9)
    throw Error("", "the map's volume is too large for a dense copy (" +
                        std::to_string(nx) + " x " + std::to_string(ny) +
                        " x " + std::to_string(nz) + " voxels)");
  v.nx = static_cast<int>(nx);
  v.ny = static_cast<int>(ny);
  v.nz = static_cast<int>(nz);
  v.origin = Eigen::Vector3d(kx * res, ky * res, kz0 * res);
  v.band_lo = kz0 * res;
  v.band_hi = (kz1 + 1) * res;
  v.cells.assign(static_cast<std::size_t>(nx) * ny * nz, 1.0f);
  const double pmin = tree.getClampingThresMin();
  const double pmax = tree.getClampingThresMax();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const double half = 0.5 * it.getSize();
    const double c[3] = {it.getX(), it.getY(), it.getZ()};
    const long base[3] = {kx, ky, kz0};
    const long n[3] = {nx, ny, nz};
    long b[3], e[3];
    bool empty = false;
    for (int a = 0; a < 3; ++a) {
      b[a] = std::max(0L, std::lround((c[a] - half) / res) - base[a]);
      e[a] = std::min(n[a], std::lround((c[a] + half) / res) - base[a]);
      empty = empty || b[a] >= e[a];
    }
    if (empty) continue;
    const double h = options.unknown_only
                         ? 0.0
                         : rescaled_entropy(it->getOccupancy(), pmin, pmax);
    const float value = tree.isNodeOccupied(*it) ? static_cast<float>(-1.0 - h)
                                                 : static_cast<float>(h);
    for (long z = b[2]; z < e[2]; ++z)
      for (long y = b[1]; y < e[1]; ++y)
        for (long x = b[0]; x < e[0]; ++x)
          v.cells[v.index(static_cast<int>(x), static_cast<int>(y),
                          static_cast<int>(z))] = value;
  }
  v.bx = v.nx / kBlock;
  v.by = v.ny / kBlock;
  v.bz = (v.nz + kBlock - 1) / kBlock;
  v.classify_blocks();
  v.count_uncertain_columns();
}

EntropyVolume::EntropyVolume(const EntropyVolume& other,
                             const ViewQualityOptions& options)
    : impl_(std::make_unique<Impl>(*other.impl_)) {
  options.validate();
  const ViewQualityOptions& o = other.impl_->options;
  if (options.floor_z != o.floor_z || options.robot_height != o.robot_height ||
      options.margin != o.margin)
    throw Error("", "an entropy volume copy may change the ray grid only");
  impl_->options = options;
}

EntropyVolume::~EntropyVolume() = default;
EntropyVolume::EntropyVolume(EntropyVolume&&) noexcept = default;
EntropyVolume& EntropyVolume::operator=(EntropyVolume&&) noexcept = default;

double EntropyVolume::resolution() const { return impl_->res; }
const ViewQualityOptions& EntropyVolume::options() const {
  return impl_->options;
}
Eigen::Vector3i EntropyVolume::size() const {
  return {impl_->nx, impl_->ny, impl_->nz};
}
Eigen::Vector3d EntropyVolume::origin() const { return impl_->origin; }
double EntropyVolume::band_min_z() const { return impl_->band_lo; }
double EntropyVolume::band_max_z() const { return impl_->band_hi; }

double EntropyVolume::entropy(const Eigen::Vector3d& p) const {
  const Impl& v = *impl_;
  if (!(p.z() >= v.band_lo && p.z() < v.band_hi)) return 0.0;
  const Eigen::Vector3d q = (p - v.origin) / v.res;
  const int ix = static_cast<int>(std::floor(q.x()));
  const int iy = static_cast<int>(std::floor(q.y()));
  const int iz = std::clamp(static_cast<int>(std::floor(q.z())), 0, v.nz - 1);
  return Impl::decode(v.cell(ix, iy, iz));
}

bool EntropyVolume::occupied(const Eigen::Vector3d& p) const {
  const Impl& v = *impl_;
  if (!(p.z() >= v.band_lo && p.z() < v.band_hi)) return false;
  const Eigen::Vector3d q = (p - v.origin) / v.res;
  const int ix = static_cast<int>(std::floor(q.x()));
  const int iy = static_cast<int>(std::floor(q.y()));
  const int iz = std::clamp(static_cast<int>(std::floor(q.z())), 0, v.nz - 1);
  return v.occupied_cell(ix, iy, iz);
}

double EntropyVolume::total_entropy() const {
  double sum = 0.0;
  for (float c : impl_->cells) sum += Impl::decode(c);
  return sum;
}

double EntropyVolume::total_entropy(const Eigen::Vector2d& min,
                                    const Eigen::Vector2d& max) const {
  const Impl& v = *impl_;
  // Columns k with centre (k + 0.5) res in [min, max], grid-relative.
  const auto first = [&](double a, double o) {
    return static_cast<long>(std::ceil((a - o) / v.res - 0.5 - 1e-9));
  };
  const auto last = [&](double a, double o) {
    return static_cast<long>(std::floor((a - o) / v.res - 0.5 + 1e-9));
  };
  const long x0 = first(min.x(), v.origin.x()),
             x1 = last(max.x(), v.origin.x());
  const long y0 = first(min.y(), v.origin.y()),
             y1 = last(max.y(), v.origin.y());
  double sum = 0.0;
  for (long y = y0; y <= y1; ++y)
    for (long x = x0; x <= x1; ++x) {
      if (!v.inside_xy(static_cast<int>(x), static_cast<int>(y))) {
        sum += v.nz;
        continue;
      }
      for (int z = 0; z < v.nz; ++z)
        sum += Impl::decode(
            v.cells[v.index(static_cast<int>(x), static_cast<int>(y), z)]);
    }
  return sum;
}

bool EntropyVolume::Impl::march_block(const Eigen::Vector3d& c,
                                      const Eigen::Vector3d& dir, double r0,
                                      double r1, const int b[3], int entered,
                                      const RangeWeight& w, double* sum) const {
  Traversal t(c, dir, r0, origin, res);
  // Rounding at the block's faces must not leave the block.
  for (int a = 0; a < 3; ++a)
    t.idx[a] = std::clamp(t.idx[a], b[a] * kBlock, b[a] * kBlock + kBlock - 1);
  t.idx[2] = std::min(t.idx[2], nz - 1);
  double r = r0;
  while (true) {
    const int axis = t.next_axis();
    const double r_next = t.t_max[axis];
    const float value = cell(t.idx[0], t.idx[1], t.idx[2]);
    if (value < 0.0f) {
      // The surface: its own voxel as one voxel-deep observation, then the
      // slope weight of the whole ray.
      *sum += decode(value) * w.weight(r) * res;
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            if ((dx || dy || dz) &&
                occupied_cell(t.idx[0] + dx, t.idx[1] + dy, t.idx[2] + dz))
              n -= Eigen::Vector3d(dx, dy, dz);
      if (n.squaredNorm() < 1e-12 && entered >= 0)
        n[entered] = -t.step[entered];
      const double slope =
          n.squaredNorm() < 1e-12 ? 1.0 : std::abs(dir.dot(n.normalized()));
      *sum *= slope;
      return true;
    }
    if (value > 0.0f) *sum += value * w.integral(r, std::min(r_next, r1));
    if (r_next >= r1) return false;
    t.advance(axis);
    if (axis == 2 && (t.idx[2] < 0 || t.idx[2] >= nz)) return false;
    entered = axis;
    r = r_next;
  }
}

double EntropyVolume::Impl::march(const Eigen::Vector3d& c,
                                  const Eigen::Vector3d& dir, double r_begin,
                                  double r_end, const RangeWeight& w) const {
  Traversal t(c, dir, r_begin, origin, res * kBlock);
  t.idx[2] = std::clamp(t.idx[2], 0, bz - 1);
  double r = r_begin;
  double sum = 0.0;
  int entered = -1;  // axis of the face the current block was entered by
  while (true) {
    const int axis = t.next_axis();
    const double r_next = t.t_max[axis];
    const double r1 = std::min(r_next, r_end);
    const float value = block(t.idx[0], t.idx[1], t.idx[2]);
    if (value > 0.0f) {
      sum += value * w.integral(r, r1);
    } else if (value == kMixed) {
      if (march_block(c, dir, r, r1, t.idx, entered, w, &sum)) return sum;
    }
    if (r_next >= r_end) break;
    t.advance(axis);
    if (axis == 2 && (t.idx[2] < 0 || t.idx[2] >= bz)) break;
    entered = axis;
    r = r_next;
  }
  return sum;
}

namespace {

// [r0, r1] of the ray c + r dir (r >= 0) inside the band; r0 > r1 if none.
void band_interval(const EntropyVolume::Impl& v, const Eigen::Vector3d& c,
                   const Eigen::Vector3d& dir, double* r0, double* r1) {
  if (std::abs(dir.z()) < 1e-15) {
    const bool in = c.z() >= v.band_lo && c.z() <= v.band_hi;
    *r0 = in ? 0.0 : 1.0;
    *r1 = in ? kInf : 0.0;
    return;
  }
  double a = (v.band_lo - c.z()) / dir.z(), b = (v.band_hi - c.z()) / dir.z();
  if (a > b) std::swap(a, b);
  *r0 = std::max(a, 0.0);
  *r1 = b;
}

// The quality of one view. With beat >= 0 (branch and bound for the best
// of several views), the view is abandoned, returning -1, as soon as even
// all-unknown remaining rays could not lift it above beat - 1e-12; a view
// that is not abandoned returns exactly what it returns without a bound
// (same sums in the same order).
double quality_of(const EntropyVolume::Impl& v,
                  const std::vector<Eigen::Vector3d>& fan, const RangeWeight& w,
                  const Pose3D& pose, double beat = -1.0) {
  const Eigen::Matrix3d R = pose.rotation.normalized().toRotationMatrix();
  const Eigen::Vector3d& c = pose.translation;
  struct Ray {
    Eigen::Vector3d dir;
    double begin, end, reference;
  };
  std::vector<Ray> rays;
  rays.reserve(fan.size());
  double reference = 0.0;
  for (const Eigen::Vector3d& d_cam : fan) {
    const Eigen::Vector3d dir = R * d_cam;
    double b0, b1;
    band_interval(v, c, dir, &b0, &b1);
    const double r_end = std::min(b1, w.max_range);
    if (!(r_end > b0)) continue;
    const double ref = w.integral(b0, r_end);
    reference += ref;
    rays.push_back({dir, b0, r_end, ref});
  }
  if (!(reference > 0.0)) return 0.0;
  // Nothing uncertain within reach: every ray scores exactly 0 (what the
  // march below would sum), so skip it.
  if (v.certain_around(c, w.max_range + v.res)) return 0.0;
  const double floor = (beat - 1e-12) * reference;
  double seen = 0.0, remaining = reference;
  for (const Ray& ray : rays) {
    if (ray.end > w.min_range)
      seen += v.march(c, ray.dir, ray.begin, ray.end, w);
    remaining -= ray.reference;
    if (beat >= 0.0 && seen + remaining < floor) return -1.0;
  }
  return std::clamp(seen / reference, 0.0, 1.0);
}

}  // namespace

double view_quality(const EntropyVolume& volume, const CameraIntrinsics& camera,
                    const Pose3D& camera_to_world) {
  check_camera(camera);
  if (!camera_to_world.translation.allFinite() ||
      !camera_to_world.rotation.coeffs().allFinite())
    throw Error("camera", "the camera pose must be finite");
  const ViewQualityOptions& o = volume.options();
  return quality_of(volume.impl(), ray_fan(camera, o.ray_columns, o.ray_rows),
                    RangeWeight(camera.min_range, camera.max_range),
                    camera_to_world);
}

std::vector<double> view_qualities(const EntropyVolume& volume,
                                   const CameraIntrinsics& camera,
                                   const std::vector<Pose3D>& views) {
  check_camera(camera);
  for (const Pose3D& p : views)
    if (!p.translation.allFinite() || !p.rotation.coeffs().allFinite())
      throw Error("camera", "every camera pose must be finite");
  const ViewQualityOptions& o = volume.options();
  const std::vector<Eigen::Vector3d> fan =
      ray_fan(camera, o.ray_columns, o.ray_rows);
  const RangeWeight w(camera.min_range, camera.max_range);
  std::vector<double> out(views.size(), 0.0);
  const long n = static_cast<long>(views.size());
  // Each view writes its own slot: the result does not depend on the
  // thread count or schedule.
#pragma omp parallel for schedule(dynamic, 4) if (n > 1)
  for (long k = 0; k < n; ++k)
    out[k] = quality_of(volume.impl(), fan, w, views[k]);
  return out;
}

std::vector<double> best_view_qualities(const EntropyVolume& volume,
                                        const CameraIntrinsics& camera,
                                        const std::vector<Pose3D>& views,
                                        std::size_t group) {
  check_camera(camera);
  if (group < 1 || views.size() % group != 0)
    throw Error("", "best_view_qualities: the views must form whole groups");
  for (const Pose3D& p : views)
    if (!p.translation.allFinite() || !p.rotation.coeffs().allFinite())
      throw Error("camera", "every camera pose must be finite");
  const ViewQualityOptions& o = volume.options();
  const std::vector<Eigen::Vector3d> fan =
      ray_fan(camera, o.ray_columns, o.ray_rows);
  const RangeWeight w(camera.min_range, camera.max_range);
  const long n = static_cast<long>(views.size() / group);
  std::vector<double> out(n, 0.0);
  // One group per iteration, its views in order: the bound only depends on
  // the group's own earlier views, so the result is schedule-independent.
#pragma omp parallel for schedule(dynamic, 1) if (n > 1)
  for (long k = 0; k < n; ++k) {
    double best = 0.0;
    for (std::size_t i = 0; i < group && best < 1.0; ++i)
      best = std::max(
          best, quality_of(volume.impl(), fan, w, views[k * group + i], best));
    out[k] = best;
  }
  return out;
}

BestView best_view(const EntropyVolume& volume, const CameraIntrinsics& camera,
                   const Eigen::Vector3d& position,
                   const std::vector<double>& yaws,
                   const std::vector<double>& pitches) {
  if (yaws.empty() || pitches.empty())
    throw Error("", "best_view needs at least one yaw and one pitch");
  check_camera(camera);
  std::vector<Pose3D> poses;
  poses.reserve(yaws.size() * pitches.size());
  for (double yaw : yaws)
    for (double pitch : pitches) {
      poses.push_back(optical_pose(position, yaw, pitch));
      if (!poses.back().translation.allFinite() ||
          !poses.back().rotation.coeffs().allFinite())
        throw Error("camera", "every camera pose must be finite");
    }
  const ViewQualityOptions& o = volume.options();
  const std::vector<Eigen::Vector3d> fan =
      ray_fan(camera, o.ray_columns, o.ray_rows);
  const RangeWeight w(camera.min_range, camera.max_range);
  // In order, each view bounded by the best before it (quality_of): a view
  // abandoned could not have beaten it, one not abandoned has its exact
  // quality, and nothing beats 1, so the result (ties: the first) is the
  // maximum over all views.
  BestView best;
  best.quality = -1.0;
  for (std::size_t i = 0; i < yaws.size() && best.quality < 1.0; ++i)
    for (std::size_t j = 0; j < pitches.size() && best.quality < 1.0; ++j) {
      const double v =
          quality_of(volume.impl(), fan, w, poses[i * pitches.size() + j],
                     best.quality >= 0.0 ? best.quality : -1.0);
      if (v > best.quality) best = {v, yaws[i], pitches[j]};
    }
  return best;
}

}  // namespace ts
