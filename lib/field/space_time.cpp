#include "field/space_time.h"

#include <fftw3.h>
#include <omp.h>

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/lattice.h"
#include "core/log.h"
#include "core/parse.h"
#include "info/artifact_info.h"
#include "io/tfield.h"

namespace ts {
namespace {

constexpr double kPi = 3.14159265358979323846;

// eq. 5's normalisation weight w at an interior vertex of the space-time
// grid: 4 spatial neighbours and 2 temporal ones. One constant for every
// row, see space_time.h.
double laplacian_norm(const InterpOptions& o) {
  return 4.0 * o.omega_s + 2.0 * o.omega_t;
}

// ---------------------------------------------------------------------------
// FFTW plumbing

// Scratch memory of the DCT solve: u, the key-frame spectra and per-thread
// transform buffers, one FFTW-aligned block carved into arrays whose starts
// stay 64-byte aligned (fftw_execute_r2r's new-array rule: same alignment as
// the planning arrays). It is kept per calling thread and only grows: on
// this kind of machine first-touching fresh pages costs more than the
// transforms, and repeated calls on one grid size should not pay it again.
class Workspace {
 public:
  ~Workspace() { fftw_free(data_); }
  // `arrays` arrays of n doubles: array q starts at get() + q * stride(n).
  double* reserve(std::size_t arrays, std::size_t n) {
    const std::size_t total = arrays * stride(n);
    if (total > capacity_) {
      fftw_free(data_);
      data_ = nullptr;
      capacity_ = 0;
      data_ = fftw_alloc_real(total);
      if (data_ == nullptr)
        throw Error("", "out of memory for the DCT workspace (" +
                            std::to_string(total * sizeof(double)) + " bytes)");
      capacity_ = total;
    }
    return data_;
  }
  static std::size_t stride(std::size_t n) { return (n + 7) / 8 * 8; }

 private:
  double* data_ = nullptr;
  std::size_t capacity_ = 0;
};

Workspace& thread_workspace() {
  static thread_local Workspace workspace;
  return workspace;
}

// The forward (REDFT10, DCT-II) and inverse (REDFT01, DCT-III) 2D plans of
// one grid size, out of place, made once per size and kept for the process
// (planning is not thread-safe, executing is). FFTW_ESTIMATE: the plan does
// not depend on timing measurements, so results are reproducible.
struct DctPlans {
  fftw_plan forward = nullptr;
  fftw_plan inverse = nullptr;
};

const DctPlans& dct_plans(int width, int height) {
  static std::mutex mutex;
  static std::map<std::pair<int, int>, DctPlans> cache;
  std::lock_guard<std::mutex> lock(mutex);
  DctPlans& plans = cache[{width, height}];
  if (plans.forward == nullptr) {
    const std::size_t n =
        static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    // Planning arrays (FFTW_ESTIMATE does not touch them).
    double* in = fftw_alloc_real(n);
    double* out = fftw_alloc_real(n);
    // Row-major storage: the slow dimension is the row index j (height).
    const unsigned flags = FFTW_ESTIMATE | FFTW_DESTROY_INPUT;
    if (in != nullptr && out != nullptr) {
      plans.forward = fftw_plan_r2r_2d(height, width, in, out, FFTW_REDFT10,
                                       FFTW_REDFT10, flags);
      plans.inverse = fftw_plan_r2r_2d(height, width, in, out, FFTW_REDFT01,
                                       FFTW_REDFT01, flags);
    }
    fftw_free(in);
    fftw_free(out);
    if (plans.forward == nullptr || plans.inverse == nullptr)
      throw Error("", "FFTW could not plan a " + std::to_string(width) + "x" +
                          std::to_string(height) + " DCT");
  }
  return plans;
}

// Eigenvalues 2 - 2 cos(pi i / n), i = 0..n-1, of the path-graph Laplacian
// P_n; its eigenvectors cos(pi i (x + 1/2) / n) are the DCT-II basis.
std::vector<double> path_eigenvalues(int n) {
  std::vector<double> lambda(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) lambda[i] = 2.0 - 2.0 * std::cos(kPi * i / n);
  return lambda;
}

// ---------------------------------------------------------------------------
// The temporal system of one spatial frequency

// Solves (M^2 + alpha (e_0 e_0^T + e_K e_K^T)) u = alpha e_0, M the
// tridiagonal (w_S lambda I + w_T P_{K+1}) / w, for a block of `count`
// frequencies lambda[0..count) at once, by a banded LDL^T factorisation
// (L unit lower triangular with two subdiagonals, D diagonal; A is SPD so no
// pivoting is needed). The block is the inner loop of every step, so the
// compiler vectorises across frequencies; the loop over the K + 1 rows is
// the outer one. Writes scale * u_k of frequency q to u[k * stride + q].
//
// Entries of A = M^2 + ..., with M(k, k) = d_k = c lambda + t_k,
// M(k, k +- 1) = e, c = w_S / w, t_k = w_T deg_k / w, e = -w_T / w:
//   A(k, k)     = d_k^2 + e^2 (number of temporal neighbours of k)
//                 + alpha [k = 0] + alpha [k = K]
//   A(k, k - 1) = e (d_{k-1} + d_k),   A(k, k - 2) = e^2.
class BandedSolver {
 public:
  static constexpr std::size_t kBlock = 128;  // frequencies per block

  explicit BandedSolver(const InterpOptions& o)
      : o_(o),
        K_(o.sub_steps),
        rows_(static_cast<std::size_t>(o.sub_steps) + 3),
        l1_(rows_ * kBlock),
        l2_(rows_ * kBlock),
        r_(rows_ * kBlock),
        dd_(rows_ * kBlock),
        z_(rows_ * kBlock) {
    const double norm = laplacian_norm(o);
    c_ = o.omega_s / norm;
    e_ = -o.omega_t / norm;
    // Two virtual rows before row 0: D = 1, everything else 0, so that the
    // recurrences need no special case for k < 2.
    for (std::size_t q = 0; q < 2 * kBlock; ++q) {
      dd_[q] = 1.0;
      r_[q] = 1.0;
    }
  }

  void solve(const double* lambda, std::size_t count, double scale, double* u,
             std::size_t stride) {
    const double e2 = e_ * e_;
    for (int k = 0; k <= K_; ++k) {
      const double t = o_.omega_t * degree(k) / laplacian_norm(o_);
      const double t_prev =
          k > 0 ? o_.omega_t * degree(k - 1) / laplacian_norm(o_) : 0.0;
      const double neighbours = (k > 0 ? 1.0 : 0.0) + (k < K_ ? 1.0 : 0.0);
      const double diag = e2 * neighbours + (k == 0 ? o_.alpha : 0.0) +
                          (k == K_ ? o_.alpha : 0.0);
      const double a1 = k >= 1 ? e_ : 0.0;  // A(k, k-1) = a1 (d_{k-1} + d_k)
      const double a2 = k >= 2 ? e2 : 0.0;  // A(k, k-2)
      const double rhs = k == 0 ? o_.alpha : 0.0;
      const std::size_t row = (static_cast<std::size_t>(k) + 2) * kBlock;
      double* l1 = &l1_[row];
      double* l2 = &l2_[row];
      double* r = &r_[row];
      double* dd = &dd_[row];
      double* z = &z_[row];
      const double* l1m = l1 - kBlock;
      const double* rm1 = r - kBlock;
      const double* rm2 = r - 2 * kBlock;
      const double* dm1 = dd - kBlock;
      const double* dm2 = dd - 2 * kBlock;
      const double* zm1 = z - kBlock;
      const double* zm2 = z - 2 * kBlock;
      for (std::size_t q = 0; q < count; ++q) {
        const double d = c_ * lambda[q] + t;
        const double dp = c_ * lambda[q] + t_prev;
        const double g2 = a2 * rm2[q];  // L(k, k-2)
        const double g1 = (a1 * (dp + d) - g2 * dm2[q] * l1m[q]) * rm1[q];
        const double dk = d * d + diag - g1 * g1 * dm1[q] - g2 * g2 * dm2[q];
        l1[q] = g1;
        l2[q] = g2;
        dd[q] = dk;
        r[q] = 1.0 / dk;
        z[q] = rhs - g1 * zm1[q] - g2 * zm2[q];  // L z = alpha e_0
      }
    }
    // L^T u = D^-1 z, from the last row up; u overwrites z.
    for (int k = K_; k >= 0; --k) {
      const std::size_t row = (static_cast<std::size_t>(k) + 2) * kBlock;
      double* z = &z_[row];
      const double* r = &r_[row];
      double* out = u + static_cast<std::size_t>(k) * stride;
      if (k + 2 <= K_) {
        const double* l1n = &l1_[row + kBlock];
        const double* l2nn = &l2_[row + 2 * kBlock];
        const double* z1 = z + kBlock;
        const double* z2 = z + 2 * kBlock;
        for (std::size_t q = 0; q < count; ++q) {
          z[q] = z[q] * r[q] - l1n[q] * z1[q] - l2nn[q] * z2[q];
          out[q] = scale * z[q];
        }
      } else if (k + 1 <= K_) {
        const double* l1n = &l1_[row + kBlock];
        const double* z1 = z + kBlock;
        for (std::size_t q = 0; q < count; ++q) {
          z[q] = z[q] * r[q] - l1n[q] * z1[q];
          out[q] = scale * z[q];
        }
      } else {
        for (std::size_t q = 0; q < count; ++q) {
          z[q] = z[q] * r[q];
          out[q] = scale * z[q];
        }
      }
    }
  }

 private:
  // Temporal degree of frame k (Neumann: the end frames have one neighbour).
  double degree(int k) const { return (k == 0 || k == K_) ? 1.0 : 2.0; }

  const InterpOptions& o_;
  int K_;
  std::size_t rows_;
  double c_, e_;
  // Per row k (offset by the two virtual rows), per frequency of the block:
  // L(k, k-1), L(k, k-2), 1 / D(k), D(k), and z then u.
  std::vector<double> l1_, l2_, r_, dd_, z_;
};

// ---------------------------------------------------------------------------
// Solvers. Each writes the K + 1 frames of both channels for key frames a
// (frame 0) and b (frame K) on grid g into `out`.

// `count` frames of n values per channel; memory already there is reused
// (a same-sized vector is not reallocated, so its pages are not new).
void shape_frames(std::vector<TensorFrame>& out, std::size_t count,
                  std::size_t n) {
  out.resize(count);
  for (TensorFrame& frame : out) {
    frame.t11.resize(n);
    frame.t12.resize(n);
  }
}

void solve_dct(const GridGeometry& g, const TensorFrame& a,
               const TensorFrame& b, const InterpOptions& o,
               std::vector<TensorFrame>& out) {
  const int K = o.sub_steps;
  const std::size_t frames = static_cast<std::size_t>(K) + 1;
  const std::size_t n = g.size();
  const std::size_t width = static_cast<std::size_t>(g.width);
  const DctPlans& plans = dct_plans(g.width, g.height);
  // Threads only pay off beyond a few thousand cells per frame. Everything
  // that may throw happens before the parallel regions.
  const bool parallel = n >= 16384;
  const int threads = parallel ? std::max(1, omp_get_max_threads()) : 1;
  const std::size_t stride = Workspace::stride(n);
  // Arrays: u (frames), spectra a11 b11 a12 b12 (4), per thread in + out.
  double* const memory = thread_workspace().reserve(
      frames + 4 + 2 * static_cast<std::size_t>(threads), n);
  double* const u = memory;
  double* const spectra = memory + frames * stride;
  double* const scratch = spectra + 4 * stride;
  std::vector<std::unique_ptr<BandedSolver>> solvers;
  for (int t = 0; t < threads; ++t)
    solvers.push_back(std::make_unique<BandedSolver>(o));
  shape_frames(out, frames, n);

  // u(lambda) per frequency f = j * W + i, for the right-hand side alpha e_0,
  // frame-major: u[k * stride + f]. By the time-reversal symmetry of the
  // system (J A J = A), the response to alpha e_K is u_{K-k}. The factor
  // 1 / (4 W H) undoes the gain of the unnormalised REDFT10 -> REDFT01 round
  // trip, so that frame_k = REDFT01(a^ u_k + b^ u_{K-k}).
  const std::vector<double> lw = path_eigenvalues(g.width);
  const std::vector<double> lh = path_eigenvalues(g.height);
  const double scale = 1.0 / (4.0 * static_cast<double>(n));
  const std::size_t block = BandedSolver::kBlock;
  const long blocks = static_cast<long>((n + block - 1) / block);
#pragma omp parallel num_threads(threads)
  {
    BandedSolver& solver = *solvers[omp_get_thread_num()];
    double lambda[BandedSolver::kBlock];
#pragma omp for schedule(dynamic, 16)
    for (long q = 0; q < blocks; ++q) {
      const std::size_t begin = static_cast<std::size_t>(q) * block;
      const std::size_t count = std::min(block, n - begin);
      for (std::size_t f = begin; f < begin + count; ++f)
        lambda[f - begin] = lw[f % width] + lh[f / width];
      solver.solve(lambda, count, scale, u + begin, stride);
    }
  }

  // Spectra of the key frames: a11, b11, a12, b12.
  const std::vector<float>* inputs[4] = {&a.t11, &b.t11, &a.t12, &b.t12};
#pragma omp parallel num_threads(threads)
  {
    double* in = scratch + 2 * omp_get_thread_num() * stride;
#pragma omp for schedule(dynamic, 1)
    for (int c = 0; c < 4; ++c) {
      const std::vector<float>& x = *inputs[c];
      for (std::size_t f = 0; f < n; ++f) in[f] = x[f];
      fftw_execute_r2r(plans.forward, in, spectra + c * stride);
    }
  }

  // One task per (channel, frame); each is independent of the thread count.
  const int tasks = 2 * (K + 1);
#pragma omp parallel num_threads(threads)
  {
    double* in = scratch + 2 * omp_get_thread_num() * stride;
    double* result = in + stride;
#pragma omp for schedule(dynamic, 1)
    for (int task = 0; task < tasks; ++task) {
      const int channel = task / (K + 1);
      const std::size_t k = static_cast<std::size_t>(task % (K + 1));
      const double* sa = spectra + 2 * channel * stride;
      const double* sb = sa + stride;
      const double* uk = u + k * stride;
      const double* ur = u + (static_cast<std::size_t>(K) - k) * stride;
      for (std::size_t f = 0; f < n; ++f) in[f] = sa[f] * uk[f] + sb[f] * ur[f];
      fftw_execute_r2r(plans.inverse, in, result);
      std::vector<float>& dst = channel == 0 ? out[k].t11 : out[k].t12;
      for (std::size_t f = 0; f < n; ++f)
        dst[f] = static_cast<float>(result[f]);
    }
  }
}

void solve_cholmod(const GridGeometry& g, const TensorFrame& a,
                   const TensorFrame& b, const InterpOptions& o,
                   std::vector<TensorFrame>& out) {
  using SparseMatrix = Eigen::SparseMatrix<double>;
  const int K = o.sub_steps;
  const int W = g.width, H = g.height;
  const Eigen::Index n = static_cast<Eigen::Index>(g.size());
  const Eigen::Index unknowns = n * (K + 1);
  auto index = [&](int i, int j, int k) {
    return static_cast<Eigen::Index>(k) * n + static_cast<Eigen::Index>(j) * W +
           i;
  };

  // The combinatorial space-time Laplacian L (degree - weighted adjacency).
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(unknowns) * 7);
  for (int k = 0; k <= K; ++k)
    for (int j = 0; j < H; ++j)
      for (int i = 0; i < W; ++i) {
        const Eigen::Index v = index(i, j, k);
        double degree = 0.0;
        auto edge = [&](Eigen::Index other, double weight) {
          entries.emplace_back(v, other, -weight);
          degree += weight;
        };
        if (i > 0) edge(index(i - 1, j, k), o.omega_s);
        if (i + 1 < W) edge(index(i + 1, j, k), o.omega_s);
        if (j > 0) edge(index(i, j - 1, k), o.omega_s);
        if (j + 1 < H) edge(index(i, j + 1, k), o.omega_s);
        if (k > 0) edge(index(i, j, k - 1), o.omega_t);
        if (k < K) edge(index(i, j, k + 1), o.omega_t);
        entries.emplace_back(v, v, degree);
      }
  SparseMatrix laplacian(unknowns, unknowns);
  laplacian.setFromTriplets(entries.begin(), entries.end());
  entries.clear();

  // A = D^T D + alpha (E_0 + E_K), D = L / w; L is symmetric.
  const double norm = laplacian_norm(o);
  SparseMatrix system = (laplacian * laplacian).pruned();
  system /= norm * norm;
  for (Eigen::Index v = 0; v < n; ++v) {
    entries.emplace_back(v, v, o.alpha);
    entries.emplace_back(static_cast<Eigen::Index>(K) * n + v,
                         static_cast<Eigen::Index>(K) * n + v, o.alpha);
  }
  SparseMatrix boundary(unknowns, unknowns);
  boundary.setFromTriplets(entries.begin(), entries.end());
  system += boundary;

  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(unknowns, 2);
  for (Eigen::Index v = 0; v < n; ++v) {
    rhs(v, 0) = o.alpha * a.t11[v];
    rhs(v, 1) = o.alpha * a.t12[v];
    rhs(K * n + v, 0) = o.alpha * b.t11[v];
    rhs(K * n + v, 1) = o.alpha * b.t12[v];
  }

  Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> cholesky;
  cholesky.cholmod().print = 0;  // we report failures ourselves
  cholesky.compute(system);
  if (cholesky.info() != Eigen::Success)
    throw Error("--solver cholmod",
                "CHOLMOD could not factorise the space-time system of " +
                    std::to_string(unknowns) + " unknowns");
  const Eigen::MatrixXd x = cholesky.solve(rhs);
  if (cholesky.info() != Eigen::Success)
    throw Error("--solver cholmod", "CHOLMOD could not solve the system");

  shape_frames(out, static_cast<std::size_t>(K) + 1,
               static_cast<std::size_t>(n));
  for (int k = 0; k <= K; ++k) {
    TensorFrame& frame = out[static_cast<std::size_t>(k)];
    for (Eigen::Index v = 0; v < n; ++v) {
      frame.t11[v] = static_cast<float>(x(k * n + v, 0));
      frame.t12[v] = static_cast<float>(x(k * n + v, 1));
    }
  }
}

// Point-wise (1 - s) a + s b with s = k / K, in double; s = 0 and s = 1 give
// a and b exactly.
void interpolate_linear(const TensorFrame& a, const TensorFrame& b, int K,
                        std::vector<TensorFrame>& out) {
  const std::size_t n = a.t11.size();
  shape_frames(out, static_cast<std::size_t>(K) + 1, n);
  for (int k = 0; k <= K; ++k) {
    const double s = static_cast<double>(k) / K;
    TensorFrame& frame = out[static_cast<std::size_t>(k)];
    for (std::size_t f = 0; f < n; ++f) {
      frame.t11[f] = static_cast<float>((1.0 - s) * a.t11[f] + s * b.t11[f]);
      frame.t12[f] = static_cast<float>((1.0 - s) * a.t12[f] + s * b.t12[f]);
    }
  }
}

void require_key_frame(const TensorField& field, const std::string& source) {
  if (field.frame_count() != 1)
    throw Error(source, "has " + std::to_string(field.frame_count()) +
                            " frames, but a key frame (one frame, as "
                            "field-build writes it) is needed here");
}

bool finite(double v) { return std::isfinite(v); }

}  // namespace

void InterpOptions::validate() const {
  if (sub_steps < 1 || sub_steps > 10000)
    throw Error("--sub-steps",
                "K must be in 1..10000 (the sequence has K + 1 frames), got " +
                    std::to_string(sub_steps));
  if (!finite(alpha) || !(alpha > 0.0))
    throw Error("--alpha", "must be a positive finite number");
  if (!finite(omega_s) || omega_s < 0.0)
    throw Error("--omega-s", "must be a finite number >= 0");
  if (!finite(omega_t) || !(omega_t > 0.0))
    throw Error("--omega-t",
                "must be a positive finite number (with omega_t = 0 the "
                "inner frames would be unconstrained)");
  if (!finite(time_step) || !(time_step > 0.0))
    throw Error("--time-step", "must be a positive number of seconds");
}

TensorFrame resample_key_frame(const TensorField& older,
                               const GridGeometry& target,
                               const std::string& source) {
  older.validate(source);
  require_key_frame(older, source);
  const GridGeometry& g = older.grid;
  if (!same_resolution(g, target))
    throw Error(source, "two key frames with different resolutions: " +
                            format_double(g.resolution) + " m here, " +
                            format_double(target.resolution) +
                            " m in the current key frame");
  if (g.same_as(target)) return older.frames[0];

  // Offset of the old grid in cells of the new one.
  const Eigen::Vector2d offset = lattice_offset(g, target);
  const Eigen::Vector2d whole(std::round(offset.x()), std::round(offset.y()));
  if (!on_common_lattice(g, target))
    throw Error(source,
                "the two key frames are not on a common lattice: their "
                "origins differ by (" +
                    format_double(offset.x()) + ", " +
                    format_double(offset.y()) +
                    ") cells, not a whole number of cells");
  TensorFrame out;
  out.t11.assign(target.size(), 0.0f);
  out.t12.assign(target.size(), 0.0f);
  // Old cell (i, j) lands on new cell (i + di, j + dj). Offsets beyond the
  // grids' sizes mean no overlap (and must not overflow an int).
  const double limit = 4.0e9;
  if (std::abs(whole.x()) > limit || std::abs(whole.y()) > limit) return out;
  const long long di = static_cast<long long>(whole.x());
  const long long dj = static_cast<long long>(whole.y());
  const long long i_begin = std::max<long long>(0, -di);
  const long long i_end = std::min<long long>(g.width, target.width - di);
  for (long long j = 0; j < g.height; ++j) {
    const long long jt = j + dj;
    if (jt < 0 || jt >= target.height || i_begin >= i_end) continue;
    const std::size_t from = static_cast<std::size_t>(j * g.width + i_begin);
    const std::size_t to =
        static_cast<std::size_t>(jt * target.width + i_begin + di);
    const std::size_t count = static_cast<std::size_t>(i_end - i_begin);
    std::copy_n(older.frames[0].t11.begin() + from, count,
                out.t11.begin() + to);
    std::copy_n(older.frames[0].t12.begin() + from, count,
                out.t12.begin() + to);
  }
  return out;
}

void interpolate_key_frames_into(const TensorField& prev,
                                 const TensorField& key,
                                 const InterpOptions& options, TensorField& seq,
                                 const std::string& prev_source,
                                 const std::string& key_source) {
  options.validate();
  if (&seq == &prev || &seq == &key)
    throw Error("", "interpolate_key_frames_into: the output aliases an input");
  key.validate(key_source);
  require_key_frame(key, key_source);
  prev.validate(prev_source);
  require_key_frame(prev, prev_source);
  // The previous key frame on the current grid (no copy when it already is).
  TensorFrame resampled;
  const TensorFrame* a = &prev.frames[0];
  if (!prev.grid.same_as(key.grid)) {
    resampled = resample_key_frame(prev, key.grid, prev_source);
    a = &resampled;
  }
  const TensorFrame& b = key.frames[0];
  const GridGeometry& g = key.grid;
  const double t0 = prev.times.front();

  const auto start = std::chrono::steady_clock::now();
  const char* how = "linear";
  if (options.method == InterpMethod::kLinear) {
    interpolate_linear(*a, b, options.sub_steps, seq.frames);
  } else if (options.solver == SpaceTimeSolver::kDct) {
    solve_dct(g, *a, b, options, seq.frames);
    how = "space-time (DCT)";
  } else {
    solve_cholmod(g, *a, b, options, seq.frames);
    how = "space-time (CHOLMOD)";
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  log_debug(std::string(how) + " interpolation of " + std::to_string(g.width) +
            "x" + std::to_string(g.height) + " cells, " +
            std::to_string(seq.frames.size()) +
            " frames: " + std::to_string(seconds * 1e3) + " ms");

  seq.grid = g;
  seq.provenance.clear();
  seq.times.clear();
  for (int k = 0; k <= options.sub_steps; ++k)
    seq.times.push_back(t0 + options.time_step * k / options.sub_steps);
}

TensorField interpolate_key_frames(const TensorField& prev,
                                   const TensorField& key,
                                   const InterpOptions& options,
                                   const std::string& prev_source,
                                   const std::string& key_source) {
  TensorField seq;
  interpolate_key_frames_into(prev, key, options, seq, prev_source, key_source);
  return seq;
}

std::string interpolate_key_frame_files(const std::string& prev,
                                        const std::string& key,
                                        const std::string& output,
                                        const InterpOptions& options,
                                        const std::string& provenance) {
  options.validate();
  if (file_extension(output) != ".tfield")
    throw Error(output, "the output must be a .tfield file");
  check_not_input(output, {prev, key});
  const TensorField a = read_tfield(prev);
  const TensorField b = read_tfield(key);
  TensorField seq = interpolate_key_frames(a, b, options, prev, key);
  seq.provenance = provenance;
  write_tfield(output, seq);
  return tensor_field_info(seq, output);
}

}  // namespace ts
