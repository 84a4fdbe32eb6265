#include "topo/field_edit.h"

#include <Eigen/LU>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "core/geometry2d.h"
#include "core/field_sampler.h"

namespace ts {
namespace {

// Continuous cell-centre coordinates: the centre of cell (i, j) at (i, j).
Eigen::Vector2d centre_coords(const GridGeometry& grid,
                              const Eigen::Vector2d& p) {
  return (p - grid.origin) / grid.resolution - Eigen::Vector2d(0.5, 0.5);
}

// Distance from point c to the segment a-b (any common unit).
double segment_distance(const Eigen::Vector2d& c, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double len2 = d.squaredNorm();
  const double s =
      len2 > 0.0 ? std::clamp((c - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (c - (a + s * d)).norm();
}

// The 4 x 4 cell centres around the dual square containing p: lower-left
// cell of the block.
Eigen::Vector2i block_corner(const GridGeometry& grid,
                             const Eigen::Vector2d& p) {
  return dual_square_of(grid, p) - Eigen::Vector2i(1, 1);
}

bool blocks_overlap(const Eigen::Vector2i& a, const Eigen::Vector2i& b) {
  return std::abs(a.x() - b.x()) < 4 && std::abs(a.y() - b.y()) < 4;
}

// Clears the flags of the block at `corner` (4 x 4 cells) inside the box.
void clear_block(const CellBox& box, const Eigen::Vector2i& corner,
                 std::vector<std::uint8_t>& flags) {
  for (int j = corner.y(); j < corner.y() + 4; ++j)
    for (int i = corner.x(); i < corner.x() + 4; ++i)
      if (box.contains(i, j)) flags[box.local(i, j)] = 0;
}

// The values of the box, to undo an edit.
struct Saved {
  std::vector<float> t11, t12;
};
Saved save_box(const TensorFrame& f, const GridGeometry& g,
               const CellBox& box) {
  Saved s;
  s.t11.reserve(box.cells());
  s.t12.reserve(box.cells());
  for (int j = box.j0; j < box.j1; ++j)
    for (int i = box.i0; i < box.i1; ++i) {
      s.t11.push_back(f.t11[g.index(i, j)]);
      s.t12.push_back(f.t12[g.index(i, j)]);
    }
  return s;
}
void restore_box(TensorFrame& f, const GridGeometry& g, const CellBox& box,
                 const Saved& s) {
  for (int j = box.j0; j < box.j1; ++j)
    for (int i = box.i0; i < box.i1; ++i) {
      f.t11[g.index(i, j)] = s.t11[box.local(i, j)];
      f.t12[g.index(i, j)] = s.t12[box.local(i, j)];
    }
}

// Index of the point of `points` with winding w nearest to p within `tol`
// metres that is not yet `used`; -1 if none.
int find_point(const std::vector<DegeneratePoint>& points,
               const std::vector<char>& used, const Eigen::Vector2d& p, int w,
               double tol) {
  int best = -1;
  double best_d = tol;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (used[k] || points[k].winding != w) continue;
    const double d = (points[k].position - p).norm();
    if (d <= best_d) {
      best_d = d;
      best = static_cast<int>(k);
    }
  }
  return best;
}

std::string describe(const DegeneratePoint& p) {
  std::ostringstream s;
  s << to_string(p.type) << " at (" << p.position.x() << ", " << p.position.y()
    << ")";
  return s.str();
}

// The points found before an edit, split into the ones operated on (found
// near `targets` with the given windings) and the ones to keep.
struct Split {
  std::vector<DegeneratePoint> kept;
  bool found = true;
};
Split split_points(const std::vector<DegeneratePoint>& before,
                   const std::vector<const DegeneratePoint*>& operated,
                   double tol) {
  Split s;
  std::vector<char> used(before.size(), 0);
  for (const DegeneratePoint* p : operated) {
    const int k = find_point(before, used, p->position, p->winding, tol);
    if (k < 0) {
      s.found = false;
      return s;
    }
    used[k] = 1;
  }
  for (std::size_t k = 0; k < before.size(); ++k)
    if (!used[k]) s.kept.push_back(before[k]);
  return s;
}

// Checks that every kept point is found again in `after` and returns the
// points that are not kept ones (their indices marked in `used`).
bool kept_found(const std::vector<DegeneratePoint>& kept,
                const std::vector<DegeneratePoint>& after,
                std::vector<char>& used, double tol, std::string* reason) {
  for (const DegeneratePoint& p : kept) {
    const int k = find_point(after, used, p.position, p.winding, tol);
    if (k < 0) {
      *reason = "the " + describe(p) + " next to the edit was lost";
      return false;
    }
    used[k] = 1;
  }
  return true;
}

}  // namespace

Eigen::Vector2i dual_square_of(const GridGeometry& grid,
                               const Eigen::Vector2d& p) {
  const Eigen::Vector2d c = centre_coords(grid, p);
  return {static_cast<int>(std::floor(c.x())),
          static_cast<int>(std::floor(c.y()))};
}

EditRegion capsule_region(const GridGeometry& grid, const Eigen::Vector2d& a,
                          const Eigen::Vector2d& b, double margin) {
  if (!(margin > 0.0)) throw Error("", "edit region margin must be positive");
  const Eigen::Vector2d ca = centre_coords(grid, a),
                        cb = centre_coords(grid, b);
  const int pad = static_cast<int>(std::ceil(margin));
  EditRegion r;
  r.box.i0 =
      std::max(0, static_cast<int>(std::floor(std::min(ca.x(), cb.x()))) - pad);
  r.box.j0 =
      std::max(0, static_cast<int>(std::floor(std::min(ca.y(), cb.y()))) - pad);
  r.box.i1 = std::min(
      grid.width,
      static_cast<int>(std::floor(std::max(ca.x(), cb.x()))) + 2 + pad);
  r.box.j1 = std::min(
      grid.height,
      static_cast<int>(std::floor(std::max(ca.y(), cb.y()))) + 2 + pad);
  if (r.box.empty()) return r;
  r.inside.assign(r.box.cells(), 0);
  for (int j = r.box.j0; j < r.box.j1; ++j)
    for (int i = r.box.i0; i < r.box.i1; ++i)
      if (segment_distance(Eigen::Vector2d(i, j), ca, cb) <= margin) {
        r.inside[r.box.local(i, j)] = 1;
        ++r.cells;
      }
  return r;
}

namespace {

constexpr int kDi[4] = {1, -1, 0, 0}, kDj[4] = {0, 0, 1, -1};

// The unknowns of a fill: an index per box cell (-1 for fixed cells).
struct Unknowns {
  const GridGeometry& grid;
  const CellBox& box;
  std::vector<int> index;
  int n = 0;

  Unknowns(const GridGeometry& g, const CellBox& b,
           const std::vector<std::uint8_t>& flags)
      : grid(g), box(b), index(b.cells(), -1) {
    if (flags.size() != b.cells())
      throw Error("", "harmonic fill: one flag per box cell is needed");
    for (std::size_t k = 0; k < flags.size(); ++k)
      if (flags[k]) index[k] = n++;
  }
  bool at(int i, int j) const {
    return box.contains(i, j) && index[box.local(i, j)] >= 0;
  }
  int row(int i, int j) const { return index[box.local(i, j)]; }

  // Every connected set of unknowns must touch a fixed cell, else the
  // Laplace problem is singular (flood fill).
  void check_anchored() const {
    std::vector<char> seen(box.cells(), 0);
    std::vector<Eigen::Vector2i> stack;
    for (int j0 = box.j0; j0 < box.j1; ++j0)
      for (int i0 = box.i0; i0 < box.i1; ++i0) {
        if (!at(i0, j0) || seen[box.local(i0, j0)]) continue;
        bool anchored = false;
        stack.assign(1, Eigen::Vector2i(i0, j0));
        seen[box.local(i0, j0)] = 1;
        while (!stack.empty()) {
          const Eigen::Vector2i c = stack.back();
          stack.pop_back();
          for (int d = 0; d < 4; ++d) {
            const int i = c.x() + kDi[d], j = c.y() + kDj[d];
            if (!grid.inside(i, j)) continue;
            if (!at(i, j)) {
              anchored = true;
            } else if (!seen[box.local(i, j)]) {
              seen[box.local(i, j)] = 1;
              stack.emplace_back(i, j);
            }
          }
        }
        if (!anchored)
          throw Error("",
                      "harmonic fill: a part of the region touches no "
                      "fixed cell (the Laplace problem is singular)");
      }
  }

  // Solves the Laplace equation for two channels whose Dirichlet values at
  // grid cell g are known(g); one row per unknown.
  template <typename Known>
  Eigen::MatrixX2d solve(const Known& known) const {
    check_anchored();
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(static_cast<std::size_t>(n) * 5);
    Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(n, 2);
    for (int j = box.j0; j < box.j1; ++j)
      for (int i = box.i0; i < box.i1; ++i) {
        if (!at(i, j)) continue;
        const int r = row(i, j);
        int degree = 0;
        for (int d = 0; d < 4; ++d) {
          const int ni = i + kDi[d], nj = j + kDj[d];
          if (!grid.inside(ni, nj)) continue;  // Neumann at the grid border
          ++degree;
          if (at(ni, nj))
            triplets.emplace_back(r, row(ni, nj), -1.0);
          else
            rhs.row(r) += known(grid.index(ni, nj));
        }
        triplets.emplace_back(r, r, static_cast<double>(degree));
      }
    Eigen::SparseMatrix<double> a(n, n);
    a.setFromTriplets(triplets.begin(), triplets.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(a);
    if (solver.info() != Eigen::Success)
      throw Error("", "harmonic fill: the sparse factorisation failed");
    Eigen::MatrixX2d x = solver.solve(rhs);
    if (solver.info() != Eigen::Success || !x.allFinite())
      throw Error("", "harmonic fill: the sparse solve failed");
    return x;
  }

  // The fixed cells next to an unknown (4-neighbours): the Dirichlet data.
  std::vector<std::size_t> dirichlet_cells() const {
    std::vector<char> mark(grid.size(), 0);
    std::vector<std::size_t> out;
    for (int j = box.j0; j < box.j1; ++j)
      for (int i = box.i0; i < box.i1; ++i) {
        if (!at(i, j)) continue;
        for (int d = 0; d < 4; ++d) {
          const int ni = i + kDi[d], nj = j + kDj[d];
          if (!grid.inside(ni, nj) || at(ni, nj)) continue;
          const std::size_t g = grid.index(ni, nj);
          if (!mark[g]) {
            mark[g] = 1;
            out.push_back(g);
          }
        }
      }
    std::sort(out.begin(), out.end());
    return out;
  }
};


}  // namespace

std::size_t harmonic_fill(TensorFrame& frame, const GridGeometry& grid,
                          const CellBox& box,
                          const std::vector<std::uint8_t>& unknown) {
  const Unknowns u(grid, box, unknown);
  if (u.n == 0) return 0;
  const Eigen::MatrixX2d x = u.solve([&](std::size_t g) {
    return Eigen::RowVector2d(frame.t11[g], frame.t12[g]);
  });
  for (int j = box.j0; j < box.j1; ++j)
    for (int i = box.i0; i < box.i1; ++i) {
      if (!u.at(i, j)) continue;
      frame.t11[grid.index(i, j)] = static_cast<float>(x(u.row(i, j), 0));
      frame.t12[grid.index(i, j)] = static_cast<float>(x(u.row(i, j), 1));
    }
  return static_cast<std::size_t>(u.n);
}

std::size_t polar_harmonic_fill(TensorFrame& frame, const GridGeometry& grid,
                                const CellBox& box,
                                const std::vector<std::uint8_t>& unknown,
                                std::string* reason) {
  const Unknowns u(grid, box, unknown);
  if (u.n == 0) return 0;
  // Lift the doubled angle along the Dirichlet cells (8-connected), from
  // the lowest cell index; every pair of 8-neighbours must then agree.
  const std::vector<std::size_t> ring = u.dirichlet_cells();
  std::vector<double> lifted(grid.size(), 0.0);
  std::vector<char> on_ring(grid.size(), 0), done(grid.size(), 0);
  for (std::size_t g : ring) {
    if (frame.t11[g] == 0.0f && frame.t12[g] == 0.0f) {
      *reason = "the field vanishes on the region's border";
      return 0;
    }
    on_ring[g] = 1;
  }
  const auto angle = [&](std::size_t g) {
    return std::atan2(static_cast<double>(frame.t12[g]),
                      static_cast<double>(frame.t11[g]));
  };
  const int w = grid.width;
  std::vector<std::size_t> stack{ring.front()};
  lifted[ring.front()] = angle(ring.front());
  done[ring.front()] = 1;
  std::size_t reached = 1;
  while (!stack.empty()) {
    const std::size_t g = stack.back();
    stack.pop_back();
    const int i = static_cast<int>(g % w), j = static_cast<int>(g / w);
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        if (!grid.inside(i + di, j + dj)) continue;
        const std::size_t h = grid.index(i + di, j + dj);
        if (!on_ring[h]) continue;
        const double step = wrap_angle_pi(angle(h) - angle(g));
        if (!done[h]) {
          done[h] = 1;
          ++reached;
          lifted[h] = lifted[g] + step;
          stack.push_back(h);
        } else if (std::abs(lifted[h] - lifted[g] - step) > 1e-6) {
          *reason =
              "the doubled angle does not close up around the region's "
              "border (it winds, or jumps across a valley of small |T|)";
          return 0;
        }
      }
  }
  if (reached != ring.size()) {
    *reason = "the region's border is not connected";
    return 0;
  }
  const Eigen::MatrixX2d x = u.solve([&](std::size_t g) {
    return Eigen::RowVector2d(lifted[g],
                              std::hypot(frame.t11[g], frame.t12[g]));
  });
  for (int j = box.j0; j < box.j1; ++j)
    for (int i = box.i0; i < box.i1; ++i) {
      if (!u.at(i, j)) continue;
      const double phi = x(u.row(i, j), 0), mu = x(u.row(i, j), 1);
      frame.t11[grid.index(i, j)] = static_cast<float>(mu * std::cos(phi));
      frame.t12[grid.index(i, j)] = static_cast<float>(mu * std::sin(phi));
    }
  return static_cast<std::size_t>(u.n);
}

Eigen::Matrix2d field_jacobian(const TensorField& field, std::size_t frame,
                               const Eigen::Vector2d& p, double h) {
  const FieldSampler sampler(field);
  const double step = h * field.grid.resolution;
  const Eigen::Vector2d ex(step, 0.0), ey(0.0, step);
  Eigen::Matrix2d j;
  j.col(0) = (sampler.tensor_in_frame(p + ex, frame) -
              sampler.tensor_in_frame(p - ex, frame)) /
             (2.0 * step);
  j.col(1) = (sampler.tensor_in_frame(p + ey, frame) -
              sampler.tensor_in_frame(p - ey, frame)) /
             (2.0 * step);
  return j;
}

std::vector<DegeneratePoint> detect_in_box(const TensorFrame& frame,
                                           const GridGeometry& grid,
                                           const CellBox& box,
                                           const DetectionOptions& options) {
  DetectionOptions d = options;
  d.mask = nullptr;
  // Square (i, j) has corners i, i + 1: it touches the box when
  // i0 - 1 <= i < i1.
  d.i_begin = box.i0 - 1;
  d.i_end = box.i1;
  d.j_begin = box.j0 - 1;
  d.j_end = box.j1;
  return detect_degenerate_points(frame, grid, d);
}

void EditOptions::validate() const {
  if (!(initial_margin >= 1.5) || !std::isfinite(initial_margin))
    throw Error("--initial-margin", "must be at least 1.5 cells");
  if (!(margin_step > 0.0) || !std::isfinite(margin_step))
    throw Error("--margin-step", "must be positive");
  if (max_iterations < 1 || max_iterations > 50)
    throw Error("--max-iterations", "must be in [1, 50]");
  if (!(landing_tolerance > 0.0) || !std::isfinite(landing_tolerance))
    throw Error("--landing-tolerance", "must be positive");
  if (!(warp_front >= 1.0) || !std::isfinite(warp_front))
    throw Error("--warp-front", "must be at least 1 cell");
  if (!(warp_side >= 1.0) || !std::isfinite(warp_side))
    throw Error("--warp-side", "must be at least 1 cell");
  detection.validate();
}

namespace {

// The points of `all` whose dual square has a corner in `box` (what
// detect_in_box would find there, given `all` from a larger box: the field
// is restored after every failed attempt, so one detection on the largest
// region serves every smaller one).
std::vector<DegeneratePoint> points_in_box(
    const std::vector<DegeneratePoint>& all, const GridGeometry& grid,
    const CellBox& box) {
  std::vector<DegeneratePoint> out;
  for (const DegeneratePoint& p : all) {
    const Eigen::Vector2i s = dual_square_of(grid, p.position);
    if (s.x() >= box.i0 - 1 && s.x() < box.i1 && s.y() >= box.j0 - 1 &&
        s.y() < box.j1)
      out.push_back(p);
  }
  return out;
}

// The verification of a move: the kept points found again, exactly one
// more point of the moved winding within `tol` metres of the target and
// nothing else. Fills the landing fields of `out`; returns false with a
// reason otherwise.
bool verify_move(const std::vector<DegeneratePoint>& kept,
                 const std::vector<DegeneratePoint>& after, int winding,
                 const Eigen::Vector2d& target, double res, double tol,
                 EditOutcome& out, std::string* reason) {
  out.points_after = static_cast<int>(after.size());
  std::vector<char> used(after.size(), 0);
  if (!kept_found(kept, after, used, 0.5 * res, reason)) return false;
  const int k = find_point(after, used, target, winding,
                           std::numeric_limits<double>::infinity());
  int extra = 0;
  for (std::size_t q = 0; q < after.size(); ++q)
    extra += !used[q] && static_cast<int>(q) != k;
  if (k < 0) {
    *reason = "no point of the moved type near the target";
    return false;
  }
  const double error = (after[k].position - target).norm();
  if (error > tol) {
    std::ostringstream s;
    s << "the point landed " << error / res << " cells from the target";
    *reason = s.str();
    return false;
  }
  if (extra > 0) {
    *reason = std::to_string(extra) + " new degenerate point(s) appeared";
    return false;
  }
  out.done = true;
  out.reason.clear();
  out.landed = after[k].position;
  out.landing_error = error / res;
  return true;
}

// smoothstep on [0, 1]: 0 below, 1 above, C1 with zero slope at both ends.
double smoothstep(double t) {
  if (t <= 0.0) return 0.0;
  if (t >= 1.0) return 1.0;
  return t * t * (3.0 - 2.0 * t);
}

// The blend phi of the warp move (see field_edit.h) in the frame of the
// move: x along e from the source, y across.
struct WarpShape {
  Eigen::Vector2d source, e, n;
  double a = 0.0;        // move distance, metres
  double plateau = 0.0;  // beyond the target and across: phi = 1 (metres)
  double rear = 0.0, front = 0.0, side = 0.0;  // ramp lengths, metres

  double phi(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d d = p - source;
    const double x = d.dot(e), y = std::abs(d.dot(n));
    double along;
    if (x < 0.0)
      along = smoothstep((x + rear) / rear);
    else if (x <= a + plateau)
      along = 1.0;
    else
      along = smoothstep(1.0 - (x - a - plateau) / front);
    const double across =
        y <= plateau ? 1.0 : smoothstep(1.0 - (y - plateau) / side);
    return along * across;
  }
  // The cells whose centres may have phi > 0.
  CellBox box(const GridGeometry& grid) const {
    const double wy = plateau + side;
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = -lo;
    for (double x : {-rear, a + plateau + front})
      for (double y : {-wy, wy}) {
        const Eigen::Vector2d c =
            (source + x * e + y * n - grid.origin) / grid.resolution;
        lo = lo.cwiseMin(c);
        hi = hi.cwiseMax(c);
      }
    CellBox b;
    b.i0 = std::max(0, static_cast<int>(std::floor(lo.x())) - 1);
    b.j0 = std::max(0, static_cast<int>(std::floor(lo.y())) - 1);
    b.i1 = std::min(grid.width, static_cast<int>(std::ceil(hi.x())) + 1);
    b.j1 = std::min(grid.height, static_cast<int>(std::ceil(hi.y())) + 1);
    return b;
  }
};

// Method 1: the diffeomorphic warp V'(p) = V(p - a e phi(p)).
bool warp_move(TensorField& field, std::size_t frame,
               const DegeneratePoint& point, const Eigen::Vector2d& target,
               double keep_radius, const EditOptions& options, EditOutcome& out,
               std::string* reason) {
  const GridGeometry& grid = field.grid;
  TensorFrame& f = field.frames[frame];
  const double res = grid.resolution;
  WarpShape w;
  w.source = point.position;
  const Eigen::Vector2d d = target - point.position;
  w.a = d.norm();
  w.e = d / w.a;
  w.n = Eigen::Vector2d(-w.e.y(), w.e.x());
  // At least the 4 x 4 cells around the target are a pure shift.
  w.plateau = std::max(2.0 * res, keep_radius);
  // 1 - a d(phi)/dx >= 1 - a 1.5 / rear > 0.2: a diffeomorphism.
  w.rear = 2.0 * w.a + 2.0 * res;
  w.front = options.warp_front * res;
  w.side = std::max(options.warp_side * res, 0.5 * w.a);
  const CellBox box = w.box(grid);
  out.iterations += 1;
  out.box = box;
  const std::vector<DegeneratePoint> before =
      detect_in_box(f, grid, box, options.detection);
  out.points_before = static_cast<int>(before.size());
  const Split split = split_points(before, {&point}, 0.5 * res);
  if (!split.found) {
    *reason = "the point is not where its graph node is";
    return false;
  }
  // A kept point must not be dragged along: its block must see phi = 0.
  for (const DegeneratePoint& k : split.kept) {
    const Eigen::Vector2i c = block_corner(grid, k.position);
    for (int j = c.y(); j < c.y() + 4; ++j)
      for (int i = c.x(); i < c.x() + 4; ++i)
        if (w.phi(grid.cell_center(i, j)) > 0.0) {
          *reason = "the " + describe(k) + " lies in the warp's support";
          return false;
        }
  }
  const TensorField original = field;
  const FieldSampler sampler(original);
  const Saved saved = save_box(f, grid, box);
  std::size_t changed = 0;
  for (int j = box.j0; j < box.j1; ++j)
    for (int i = box.i0; i < box.i1; ++i) {
      const Eigen::Vector2d p = grid.cell_center(i, j);
      const double phi = w.phi(p);
      if (phi <= 0.0) continue;
      const Eigen::Vector2d v =
          sampler.tensor_in_frame(p - (w.a * phi) * w.e, frame);
      f.t11[grid.index(i, j)] = static_cast<float>(v.x());
      f.t12[grid.index(i, j)] = static_cast<float>(v.y());
      ++changed;
    }
  out.cells = changed;
  const std::vector<DegeneratePoint> after =
      detect_in_box(f, grid, box, options.detection);
  if (verify_move(split.kept, after, point.winding, target, res,
                  options.landing_tolerance * res, out, reason)) {
    out.method = "warp";
    return true;
  }
  restore_box(f, grid, box, saved);
  return false;
}

// Method 2: the linear model at the target, Laplacian fill around it, on
// growing capsules.
bool laplacian_move(TensorField& field, std::size_t frame,
                    const DegeneratePoint& point, const Eigen::Vector2d& target,
                    const Eigen::Matrix2d& jac, const EditOptions& options,
                    EditOutcome& out, std::string* reason) {
  const GridGeometry& grid = field.grid;
  TensorFrame& f = field.frames[frame];
  const double res = grid.resolution;
  const Eigen::Vector2i core = block_corner(grid, target);
  const double largest = options.initial_margin +
                         (options.max_iterations - 1) * options.margin_step;
  const std::vector<DegeneratePoint> around = detect_in_box(
      f, grid, capsule_region(grid, point.position, target, largest).box,
      options.detection);
  for (int it = 0; it < options.max_iterations; ++it) {
    const double margin = options.initial_margin + it * options.margin_step;
    const EditRegion region =
        capsule_region(grid, point.position, target, margin);
    out.iterations += 1;
    const std::vector<DegeneratePoint> before =
        points_in_box(around, grid, region.box);
    out.points_before = static_cast<int>(before.size());
    const Split split = split_points(before, {&point}, 0.5 * res);
    if (!split.found) {
      *reason = "the point is not where its graph node is";
      return false;
    }
    for (const DegeneratePoint& k : split.kept)
      if (blocks_overlap(block_corner(grid, k.position), core)) {
        *reason = "the " + describe(k) +
                  " lies within two cells of the "
                  "target";
        return false;
      }
    // Unknowns: the capsule minus the target's core and the kept points.
    std::vector<std::uint8_t> unknown = region.inside;
    clear_block(region.box, core, unknown);
    for (const DegeneratePoint& k : split.kept)
      clear_block(region.box, block_corner(grid, k.position), unknown);
    // The core may stick out of the capsule's box (a small margin): the
    // saved values and the verification domain cover both.
    CellBox domain = region.box;
    domain.i0 = std::min(domain.i0, core.x());
    domain.j0 = std::min(domain.j0, core.y());
    domain.i1 = std::max(domain.i1, core.x() + 4);
    domain.j1 = std::max(domain.j1, core.y() + 4);
    out.box = domain;
    const Saved saved = save_box(f, grid, domain);
    std::size_t changed = 0;
    for (int j = core.y(); j < core.y() + 4; ++j)
      for (int i = core.x(); i < core.x() + 4; ++i) {
        const Eigen::Vector2d v = jac * (grid.cell_center(i, j) - target);
        f.t11[grid.index(i, j)] = static_cast<float>(v.x());
        f.t12[grid.index(i, j)] = static_cast<float>(v.y());
        ++changed;
      }
    changed += harmonic_fill(f, grid, region.box, unknown);
    out.cells = changed;
    const std::vector<DegeneratePoint> after =
        detect_in_box(f, grid, domain, options.detection);
    if (verify_move(split.kept, after, point.winding, target, res,
                    options.landing_tolerance * res, out, reason)) {
      out.method = "laplacian";
      return true;
    }
    restore_box(f, grid, domain, saved);
  }
  return false;
}

}  // namespace

EditOutcome move_degenerate_point(TensorField& field, std::size_t frame,
                                  const DegeneratePoint& point,
                                  const Eigen::Vector2d& target,
                                  const EditOptions& options,
                                  double keep_radius) {
  EditOutcome out;
  const GridGeometry& grid = field.grid;
  field.frames.at(frame);
  if (std::abs(point.winding) != 1) {
    out.reason = "only wedges and trisectors can be moved";
    return out;
  }
  if ((target - point.position).norm() < 0.5 * grid.resolution) {
    out.reason = "the target is within half a cell of the point";
    return out;
  }
  const Eigen::Vector2i core = block_corner(grid, target);
  if (core.x() < 0 || core.y() < 0 || core.x() + 4 > grid.width ||
      core.y() + 4 > grid.height) {
    out.reason = "the target is within two cells of the grid border";
    return out;
  }
  std::string warp_reason, laplacian_reason;
  if (warp_move(field, frame, point, target, keep_radius, options, out,
                &warp_reason))
    return out;
  // The linear model of the point; its determinant must agree with the
  // index, else the model would put a zero of the wrong type at the target.
  Eigen::Matrix2d jac = field_jacobian(field, frame, point.position, 1.0);
  if (jac.determinant() * point.winding <= 0.0)
    jac = field_jacobian(field, frame, point.position, 0.5);
  if (jac.determinant() * point.winding <= 0.0) {
    laplacian_reason = "the Jacobian at the point disagrees with its index";
  } else if (laplacian_move(field, frame, point, target, jac, options, out,
                            &laplacian_reason)) {
    return out;
  }
  out.reason = "warp: " + warp_reason + "; laplacian (" +
               std::to_string(out.iterations - 1) +
               " regions): " + laplacian_reason;
  return out;
}

EditOutcome cancel_degenerate_pair(TensorField& field, std::size_t frame,
                                   const DegeneratePoint& a,
                                   const DegeneratePoint& b,
                                   const EditOptions& options) {
  EditOutcome out;
  const GridGeometry& grid = field.grid;
  TensorFrame& f = field.frames.at(frame);
  const double res = grid.resolution;
  if (a.winding + b.winding != 0) {
    out.reason = "the windings of the pair do not add up to 0";
    return out;
  }
  std::string reason;
  const double largest = options.initial_margin +
                         (options.max_iterations - 1) * options.margin_step;
  const std::vector<DegeneratePoint> around = detect_in_box(
      f, grid, capsule_region(grid, a.position, b.position, largest).box,
      options.detection);
  for (int it = 0; it < options.max_iterations; ++it) {
    const double margin = options.initial_margin + it * options.margin_step;
    const EditRegion region =
        capsule_region(grid, a.position, b.position, margin);
    out.iterations = it + 1;
    out.box = region.box;
    const std::vector<DegeneratePoint> before =
        points_in_box(around, grid, region.box);
    out.points_before = static_cast<int>(before.size());
    const Split split = split_points(before, {&a, &b}, 0.5 * res);
    if (!split.found) {
      out.reason = "the pair is not where its graph nodes are";
      return out;
    }
    std::vector<std::uint8_t> unknown = region.inside;
    for (const DegeneratePoint& k : split.kept)
      clear_block(region.box, block_corner(grid, k.position), unknown);
    const Saved saved = save_box(f, grid, region.box);
    // (t11, t12) first, then the polar form (doubled angle and anisotropy).
    std::string why[2];
    for (int method = 0; method < 2; ++method) {
      if (method == 0) {
        out.cells = harmonic_fill(f, grid, region.box, unknown);
      } else {
        const std::size_t cells =
            polar_harmonic_fill(f, grid, region.box, unknown, &why[1]);
        if (cells == 0) continue;  // no lift: nothing was written
        out.cells = cells;
      }
      const std::vector<DegeneratePoint> after =
          detect_in_box(f, grid, region.box, options.detection);
      out.points_after = static_cast<int>(after.size());
      std::vector<char> used(after.size(), 0);
      if (kept_found(split.kept, after, used, 0.5 * res, &why[method])) {
        int extra = 0;
        for (char u : used) extra += !u;
        if (extra == 0) {
          out.done = true;
          out.method = method == 0 ? "laplacian" : "polar";
          out.reason.clear();
          return out;
        }
        why[method] =
            std::to_string(extra) + " degenerate point(s) left in the region";
      }
      restore_box(f, grid, region.box, saved);
    }
    reason = "laplacian: " + why[0] + "; polar: " + why[1];
  }
  out.reason = "not regular after " + std::to_string(out.iterations) +
               " regions: " + reason;
  return out;
}

}  // namespace ts
