// The space-time interpolation of eq. 4-5 (field/space_time.h):
//  - the DCT solve equals the CHOLMOD solve of the same system on odd and
//    even grids (max difference <= 1e-6 of the field's max);
//  - the DCT result satisfies the documented normal equations, checked with
//    a space-time Laplacian written independently here;
//  - frames 0 and K match the key frames within what alpha implies;
//  - constant-in-space key frames give the dense 1D temporal solution;
//  - linear interpolation, frame times, time-reversal symmetry, resampling
//    onto a grown grid, and the bad-input errors.

#include "field/space_time.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "core/error.h"

namespace ts {
namespace {

constexpr double kPi = 3.14159265358979323846;
const double kFloatEps = std::ldexp(1.0, -24);  // float rounding, relative

// A smooth "random" scalar field: a sum of a few plane waves with random
// wave vectors (up to ~3 periods across the grid), phases and amplitudes.
std::vector<float> smooth_random(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  struct Wave {
    double kx, ky, phase, amplitude;
  };
  std::vector<Wave> waves;
  for (int m = 0; m < 5; ++m)
    waves.push_back(
        {u(rng) * 6 * kPi / w, u(rng) * 6 * kPi / h, u(rng) * kPi, u(rng)});
  std::vector<float> f(static_cast<std::size_t>(w) * h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      double v = 0.0;
      for (const Wave& wv : waves)
        v += wv.amplitude * std::cos(wv.kx * i + wv.ky * j + wv.phase);
      f[static_cast<std::size_t>(j) * w + i] = static_cast<float>(v);
    }
  return f;
}

TensorField key_frame(const GridGeometry& g, std::vector<float> t11,
                      std::vector<float> t12, double time = 0.0) {
  TensorField f;
  f.grid = g;
  f.times = {time};
  f.frames.push_back({std::move(t11), std::move(t12)});
  return f;
}

TensorField random_key(int w, int h, unsigned seed) {
  return key_frame(GridGeometry{w, h, 0.05, {1.0, -2.0}},
                   smooth_random(w, h, seed), smooth_random(w, h, seed + 7));
}

TensorField constant_key(const GridGeometry& g, float t11, float t12) {
  return key_frame(g, std::vector<float>(g.size(), t11),
                   std::vector<float>(g.size(), t12));
}

double max_abs(const TensorField& f) {
  double m = 0.0;
  for (const TensorFrame& fr : f.frames)
    for (const auto* c : {&fr.t11, &fr.t12})
      for (float v : *c) m = std::max(m, std::abs(static_cast<double>(v)));
  return m;
}

double max_difference(const TensorField& a, const TensorField& b) {
  EXPECT_EQ(a.frames.size(), b.frames.size());
  double m = 0.0;
  for (std::size_t k = 0; k < a.frames.size(); ++k)
    for (std::size_t f = 0; f < a.grid.size(); ++f) {
      m = std::max(
          m, std::abs(double(a.frames[k].t11[f]) - double(b.frames[k].t11[f])));
      m = std::max(
          m, std::abs(double(a.frames[k].t12[f]) - double(b.frames[k].t12[f])));
    }
  return m;
}

// One channel of a sequence as doubles, frame-major.
std::vector<double> channel(const TensorField& f, bool t12) {
  std::vector<double> x;
  for (const TensorFrame& fr : f.frames)
    for (float v : t12 ? fr.t12 : fr.t11) x.push_back(v);
  return x;
}

// D x with D = L / (4 w_S + 2 w_T), L the combinatorial space-time grid
// Laplacian (degree - weighted adjacency, free borders), written here from
// its definition, independently of the library.
std::vector<double> apply_d(const std::vector<double>& x, int w, int h, int n,
                            const InterpOptions& o) {
  const double norm = 4 * o.omega_s + 2 * o.omega_t;
  std::vector<double> y(x.size());
  auto at = [&](int i, int j, int k) {
    return x[(static_cast<std::size_t>(k) * h + j) * w + i];
  };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const double c = at(i, j, k);
        double s = 0.0;
        if (i > 0) s += o.omega_s * (c - at(i - 1, j, k));
        if (i + 1 < w) s += o.omega_s * (c - at(i + 1, j, k));
        if (j > 0) s += o.omega_s * (c - at(i, j - 1, k));
        if (j + 1 < h) s += o.omega_s * (c - at(i, j + 1, k));
        if (k > 0) s += o.omega_t * (c - at(i, j, k - 1));
        if (k + 1 < n) s += o.omega_t * (c - at(i, j, k + 1));
        y[(static_cast<std::size_t>(k) * h + j) * w + i] = s / norm;
      }
  return y;
}

InterpOptions options_with(SpaceTimeSolver solver, int k = 10) {
  InterpOptions o;
  o.sub_steps = k;
  o.solver = solver;
  return o;
}

class DctVsCholmod : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(DctVsCholmod, SameSolution) {
  const auto [w, h] = GetParam();
  const TensorField a = random_key(w, h, 11);
  const TensorField b = random_key(w, h, 23);
  const TensorField dct =
      interpolate_key_frames(a, b, options_with(SpaceTimeSolver::kDct));
  const TensorField chol =
      interpolate_key_frames(a, b, options_with(SpaceTimeSolver::kCholmod));
  ASSERT_EQ(dct.frames.size(), 11u);
  ASSERT_TRUE(dct.grid.same_as(b.grid));
  const double scale = max_abs(dct);
  EXPECT_GT(scale, 0.5);  // a non-trivial field
  EXPECT_LE(max_difference(dct, chol), 1e-6 * scale);
  // The inner frames are not a copy of either key frame.
  TensorField a_seq = dct, b_seq = dct;
  for (TensorFrame& fr : a_seq.frames) fr = a.frames[0];
  for (TensorFrame& fr : b_seq.frames) fr = b.frames[0];
  EXPECT_GT(max_difference(dct, a_seq), 0.1);
  EXPECT_GT(max_difference(dct, b_seq), 0.1);
}

INSTANTIATE_TEST_SUITE_P(Grids, DctVsCholmod,
                         ::testing::Values(std::make_pair(48, 40),
                                           std::make_pair(63, 37)));

// The DCT result solves (D^T D + alpha (E_0 + E_K)) tau = alpha (E_0 a +
// E_K b) up to the float rounding of the stored frames: with tau_float =
// tau + delta, |delta| <= 2^-24 max|tau|, the residual of row v is at most
// (row sum of |D^T D| + alpha [v in frame 0 or K]) * max|delta|, and the row
// sums of |D| are <= 2, so those of |D^T D| are <= 4.
TEST(SpaceTime, DctSatisfiesTheNormalEquations) {
  const int w = 33, h = 20, K = 10, n = K + 1;
  InterpOptions o = options_with(SpaceTimeSolver::kDct, K);
  o.omega_s = 1.5;  // non-default weights: the normalisation matters
  o.omega_t = 0.75;
  o.alpha = 300.0;
  const TensorField a = random_key(w, h, 5), b = random_key(w, h, 6);
  const TensorField seq = interpolate_key_frames(a, b, o);
  const double scale = max_abs(seq);
  const std::size_t cells = a.grid.size();
  for (bool t12 : {false, true}) {
    const std::vector<double> tau = channel(seq, t12);
    std::vector<double> r = apply_d(apply_d(tau, w, h, n, o), w, h, n, o);
    const std::vector<float>& av = t12 ? a.frames[0].t12 : a.frames[0].t11;
    const std::vector<float>& bv = t12 ? b.frames[0].t12 : b.frames[0].t11;
    double worst_inner = 0.0, worst_end = 0.0;
    for (std::size_t f = 0; f < cells; ++f) {
      r[f] += o.alpha * (tau[f] - av[f]);
      r[K * cells + f] += o.alpha * (tau[K * cells + f] - bv[f]);
    }
    for (std::size_t v = 0; v < r.size(); ++v) {
      const bool end = v < cells || v >= K * cells;
      (end ? worst_end : worst_inner) =
          std::max(end ? worst_end : worst_inner, std::abs(r[v]));
    }
    const double delta = 2 * kFloatEps * scale;  // x2: solver error margin
    EXPECT_LE(worst_inner, 4 * delta) << "t12=" << t12;
    EXPECT_LE(worst_end, (4 + o.alpha) * delta) << "t12=" << t12;
  }
}

// What alpha implies for the end frames. (1) Optimality in frame 0 reads
// alpha (tau_0 - a) = -(D^T D tau)_0, so |tau_0 - a| <= 4 max|tau| / alpha
// (and likewise for frame K). (2) The minimiser's energy is at most that of
// the linear blend, which has no key-frame penalty: alpha (||tau_0 - a||^2 +
// ||tau_K - b||^2) <= ||D tau_lin||^2. The error shrinks like 1 / alpha.
TEST(SpaceTime, EndFramesMatchTheKeyFramesWithinTheAlphaBound) {
  const int w = 40, h = 31, K = 10, n = K + 1;
  const TensorField a = random_key(w, h, 1), b = random_key(w, h, 2);
  InterpOptions lin = options_with(SpaceTimeSolver::kDct, K);
  lin.method = InterpMethod::kLinear;
  const TensorField linear = interpolate_key_frames(a, b, lin);
  double end_error[2] = {0, 0};
  for (int run = 0; run < 2; ++run) {
    InterpOptions o = options_with(SpaceTimeSolver::kDct, K);
    o.alpha = run == 0 ? 5e3 : 5e4;
    const TensorField seq = interpolate_key_frames(a, b, o);
    const double scale = max_abs(seq);
    double linear_energy = 0.0, penalty = 0.0, worst = 0.0;
    for (bool t12 : {false, true}) {
      for (double d : apply_d(channel(linear, t12), w, h, n, o))
        linear_energy += d * d;
      const std::vector<float>& a0 = t12 ? a.frames[0].t12 : a.frames[0].t11;
      const std::vector<float>& bk = t12 ? b.frames[0].t12 : b.frames[0].t11;
      const std::vector<float>& s0 =
          t12 ? seq.frames[0].t12 : seq.frames[0].t11;
      const std::vector<float>& sk =
          t12 ? seq.frames[K].t12 : seq.frames[K].t11;
      for (std::size_t f = 0; f < a.grid.size(); ++f) {
        const double e0 = double(s0[f]) - a0[f], ek = double(sk[f]) - bk[f];
        penalty += e0 * e0 + ek * ek;
        worst = std::max({worst, std::abs(e0), std::abs(ek)});
      }
    }
    EXPECT_LE(worst, 4 * scale / o.alpha + 2 * kFloatEps * scale);
    EXPECT_LE(o.alpha * penalty, linear_energy * (1 + 1e-6));
    end_error[run] = worst;
  }
  EXPECT_GT(end_error[0], 1e-5);  // soft constraints: not exact
  EXPECT_NEAR(end_error[0] / end_error[1], 10.0, 1.0);
}

// Constant key frames: L_s of a constant is 0, so every frame is constant in
// space and the frame values c solve the temporal problem
// ((w_T / w)^2 P^2 + alpha (e_0 e_0^T + e_K e_K^T)) c = alpha (a e_0 + b e_K)
// with w = 4 w_S + 2 w_T, solved densely here.
TEST(SpaceTime, ConstantKeyFramesGiveTheTemporalSolution) {
  const GridGeometry g{21, 14, 0.1, {0.0, 0.0}};
  const int K = 6, n = K + 1;
  const float a11 = 0.7f, a12 = -0.2f, b11 = -0.3f, b12 = 0.9f;
  for (SpaceTimeSolver solver :
       {SpaceTimeSolver::kDct, SpaceTimeSolver::kCholmod}) {
    InterpOptions o = options_with(solver, K);
    o.omega_s = 1.5;
    o.omega_t = 0.5;
    o.alpha = 0.01;  // small: the end frames visibly leave the key values
    const TensorField seq = interpolate_key_frames(
        constant_key(g, a11, a12), constant_key(g, b11, b12), o);

    const double c = o.omega_t / (4 * o.omega_s + 2 * o.omega_t);
    Eigen::MatrixXd p = Eigen::MatrixXd::Zero(n, n);
    for (int k = 0; k + 1 < n; ++k) {
      p(k, k) += 1;
      p(k + 1, k + 1) += 1;
      p(k, k + 1) -= 1;
      p(k + 1, k) -= 1;
    }
    Eigen::MatrixXd m = c * c * p * p;
    m(0, 0) += o.alpha;
    m(K, K) += o.alpha;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 2);
    rhs.row(0) << o.alpha * a11, o.alpha * a12;
    rhs.row(K) << o.alpha * b11, o.alpha * b12;
    const Eigen::MatrixXd expected = m.ldlt().solve(rhs);

    for (int k = 0; k <= K; ++k)
      for (std::size_t f = 0; f < g.size(); ++f) {
        ASSERT_NEAR(seq.frames[k].t11[f], expected(k, 0), 2e-6) << k;
        ASSERT_NEAR(seq.frames[k].t12[f], expected(k, 1), 2e-6) << k;
      }
    // Not the key values: with a small alpha the ends move inwards.
    EXPECT_GT(std::abs(expected(0, 0) - a11), 0.01);
  }
}

TEST(SpaceTime, LinearBlendReproducesTheEndpointsExactly) {
  const TensorField a = random_key(30, 20, 3), b = random_key(30, 20, 4);
  InterpOptions o;
  o.method = InterpMethod::kLinear;
  o.sub_steps = 4;
  const TensorField seq = interpolate_key_frames(a, b, o);
  ASSERT_EQ(seq.frames.size(), 5u);
  EXPECT_EQ(seq.frames[0].t11, a.frames[0].t11);
  EXPECT_EQ(seq.frames[0].t12, a.frames[0].t12);
  EXPECT_EQ(seq.frames[4].t11, b.frames[0].t11);
  EXPECT_EQ(seq.frames[4].t12, b.frames[0].t12);
  for (std::size_t f = 0; f < a.grid.size(); ++f) {
    EXPECT_NEAR(seq.frames[2].t11[f],
                0.5 * (a.frames[0].t11[f] + b.frames[0].t11[f]), 1e-6);
    EXPECT_NEAR(seq.frames[1].t12[f],
                0.75 * a.frames[0].t12[f] + 0.25 * b.frames[0].t12[f], 1e-6);
  }
}

TEST(SpaceTime, FrameTimesFollowThePreviousKeyFrame) {
  TensorField a = random_key(8, 6, 1), b = random_key(8, 6, 2);
  a.times = {7.5};
  b.times = {100.0};  // not used
  InterpOptions o;
  o.time_step = 4.0;
  const TensorField seq = interpolate_key_frames(a, b, o);
  ASSERT_EQ(seq.times.size(), 11u);
  for (int k = 0; k <= 10; ++k) EXPECT_DOUBLE_EQ(seq.times[k], 7.5 + 0.4 * k);
  EXPECT_EQ(seq.times.back(), 11.5);
  EXPECT_TRUE(seq.provenance.empty());
  seq.validate("seq");
}

// The system is symmetric under time reversal, and the DCT solve keeps that
// bit for bit: swapping the key frames reverses the sequence.
TEST(SpaceTime, SwappingTheKeyFramesReversesTheSequence) {
  const TensorField a = random_key(25, 18, 8), b = random_key(25, 18, 9);
  const InterpOptions o = options_with(SpaceTimeSolver::kDct, 7);
  const TensorField ab = interpolate_key_frames(a, b, o);
  const TensorField ba = interpolate_key_frames(b, a, o);
  for (int k = 0; k <= 7; ++k) {
    EXPECT_EQ(ab.frames[k].t11, ba.frames[7 - k].t11) << k;
    EXPECT_EQ(ab.frames[k].t12, ba.frames[7 - k].t12) << k;
  }
}

TEST(SpaceTime, DeterministicAndOneSubStepWorks) {
  const TensorField a = random_key(17, 9, 1), b = random_key(17, 9, 2);
  InterpOptions o = options_with(SpaceTimeSolver::kDct, 1);
  const TensorField x = interpolate_key_frames(a, b, o);
  const TensorField y = interpolate_key_frames(a, b, o);
  ASSERT_EQ(x.frames.size(), 2u);
  EXPECT_EQ(max_difference(x, y), 0.0);
  o.solver = SpaceTimeSolver::kCholmod;
  EXPECT_LE(max_difference(x, interpolate_key_frames(a, b, o)),
            1e-6 * max_abs(x));
}

// A grid of one row or one column (DCT of length 1 along an axis).
TEST(SpaceTime, DegenerateGridShapes) {
  for (auto [w, h] :
       {std::make_pair(1, 12), std::make_pair(9, 1), std::make_pair(1, 1)}) {
    const TensorField a = random_key(w, h, 4), b = random_key(w, h, 5);
    const TensorField dct =
        interpolate_key_frames(a, b, options_with(SpaceTimeSolver::kDct, 3));
    const TensorField chol = interpolate_key_frames(
        a, b, options_with(SpaceTimeSolver::kCholmod, 3));
    EXPECT_LE(max_difference(dct, chol), 1e-6 * max_abs(dct)) << w << "x" << h;
  }
}

// The previous key frame on a smaller grid, 3 cells right and 2 up of the
// new origin: copied cell for cell, zero where it did not reach.
TEST(SpaceTime, ResamplesAGrownGrid) {
  const GridGeometry old_grid{5, 4, 0.05, {0.15, 0.10}};
  const GridGeometry new_grid{10, 8, 0.05, {0.0, 0.0}};
  std::vector<float> t11(old_grid.size()), t12(old_grid.size());
  for (std::size_t f = 0; f < t11.size(); ++f) {
    t11[f] = 1.0f + f;
    t12[f] = -1.0f - f;
  }
  const TensorField older = key_frame(old_grid, t11, t12);
  const TensorFrame r = resample_key_frame(older, new_grid, "old.tfield");
  ASSERT_EQ(r.t11.size(), new_grid.size());
  double total = 0.0;
  for (int j = 0; j < new_grid.height; ++j)
    for (int i = 0; i < new_grid.width; ++i) {
      const std::size_t f = new_grid.index(i, j);
      const int oi = i - 3, oj = j - 2;
      if (old_grid.inside(oi, oj)) {
        EXPECT_EQ(r.t11[f], t11[old_grid.index(oi, oj)]) << i << "," << j;
        EXPECT_EQ(r.t12[f], t12[old_grid.index(oi, oj)]) << i << "," << j;
      } else {
        EXPECT_EQ(r.t11[f], 0.0f);
        EXPECT_EQ(r.t12[f], 0.0f);
      }
      total += r.t11[f];
    }
  EXPECT_EQ(total, 20.0 * 21.0 / 2.0);  // every old cell landed once

  // A grid that shrank on one side (the old one sticks out on the left).
  const GridGeometry shifted{6, 8, 0.05, {0.25, -0.05}};
  const TensorFrame s = resample_key_frame(older, shifted, "old.tfield");
  // Old (2, 0) -> new (0, 3); old (4, 3) -> new (2, 6); old (0, 0) dropped.
  EXPECT_EQ(s.t11[shifted.index(0, 3)], t11[old_grid.index(2, 0)]);
  EXPECT_EQ(s.t11[shifted.index(2, 6)], t11[old_grid.index(4, 3)]);
  EXPECT_EQ(s.t11[shifted.index(3, 3)], 0.0f);

  // Through the interpolation: the sequence lives on the new grid.
  const TensorField key = constant_key(new_grid, 0.5f, 0.25f);
  InterpOptions o;
  o.method = InterpMethod::kLinear;
  const TensorField seq = interpolate_key_frames(older, key, o);
  EXPECT_TRUE(seq.grid.same_as(new_grid));
  EXPECT_EQ(seq.frames[0].t11, r.t11);
}

void expect_error(const std::function<void()>& f, const std::string& file,
                  const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no error, expected '" << part << "'";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(SpaceTime, BadInput) {
  const TensorField a = random_key(8, 6, 1), b = random_key(8, 6, 2);
  TensorField coarse = a;
  coarse.grid.resolution = 0.1;
  expect_error(
      [&] { interpolate_key_frames(coarse, b, {}, "prev.tfield", "key"); },
      "prev.tfield", "two key frames with different resolutions");
  TensorField off = a;
  off.grid.origin.x() += 0.02;
  expect_error([&] { interpolate_key_frames(off, b, {}, "prev.tfield"); },
               "prev.tfield", "not on a common lattice");
  const TensorField seq = interpolate_key_frames(a, b, {});
  expect_error([&] { interpolate_key_frames(seq, b, {}, "seq.tfield"); },
               "seq.tfield", "has 11 frames, but a key frame");
  expect_error([&] { interpolate_key_frames(a, seq, {}, "", "seq.tfield"); },
               "seq.tfield", "has 11 frames, but a key frame");
  InterpOptions o;
  o.sub_steps = 0;
  expect_error([&] { interpolate_key_frames(a, b, o); }, "--sub-steps",
               "K must be in 1..10000");
  o = {};
  o.alpha = 0;
  expect_error([&] { o.validate(); }, "--alpha", "positive");
  o = {};
  o.omega_t = 0;
  expect_error([&] { o.validate(); }, "--omega-t", "positive");
  o = {};
  o.omega_s = -1;
  expect_error([&] { o.validate(); }, "--omega-s", ">= 0");
  o = {};
  o.time_step = std::nan("");
  expect_error([&] { o.validate(); }, "--time-step", "positive");
}

}  // namespace
}  // namespace ts
