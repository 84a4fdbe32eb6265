// FieldSampler (core/field_sampler.h): bilinear interpolation between cell
// centres reproduces a linear field, linear interpolation in time between
// frames, the clamping rules at the grid border and in time, and the major
// eigenvector rule against the half-angle formula.

#include "core/field_sampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.h"

namespace ts {
namespace {

constexpr double kPi = 3.14159265358979323846;

// t11 = c0 + c1 x + c2 y, t12 = c3 + c4 x + c5 y at the cell centres.
TensorFrame linear_frame(const GridGeometry& g, const double c[6]) {
  TensorFrame f;
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      const Eigen::Vector2d p = g.cell_center(i, j);
      f.t11.push_back(static_cast<float>(c[0] + c[1] * p.x() + c[2] * p.y()));
      f.t12.push_back(static_cast<float>(c[3] + c[4] * p.x() + c[5] * p.y()));
    }
  return f;
}

Eigen::Vector2d linear_value(const double c[6], const Eigen::Vector2d& p) {
  return {c[0] + c[1] * p.x() + c[2] * p.y(),
          c[3] + c[4] * p.x() + c[5] * p.y()};
}

const double kA[6] = {0.25, 0.5, -0.75, -0.125, 0.25, 0.375};
const double kB[6] = {-0.5, -0.25, 0.5, 0.75, -0.5, 0.125};

TensorField two_frames(const GridGeometry& g) {
  TensorField f;
  f.grid = g;
  f.times = {2.0, 6.0};
  f.frames = {linear_frame(g, kA), linear_frame(g, kB)};
  return f;
}

TEST(FieldSampler, BilinearIsExactOnALinearFieldAndLinearInTime) {
  const GridGeometry g{12, 9, 0.25, {-1.0, 0.5}};
  const TensorField field = two_frames(g);
  const FieldSampler s(field);
  std::mt19937 rng(3);
  // Inside the rectangle of the cell centres.
  std::uniform_real_distribution<double> ux(-1.0 + 0.125, -1.0 + 3.0 - 0.125);
  std::uniform_real_distribution<double> uy(0.5 + 0.125, 0.5 + 2.25 - 0.125);
  for (int n = 0; n < 200; ++n) {
    const Eigen::Vector2d p(ux(rng), uy(rng));
    const Eigen::Vector2d a = linear_value(kA, p), b = linear_value(kB, p);
    EXPECT_LT((s.tensor(p, 2.0) - a).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_LT((s.tensor(p, 6.0) - b).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_LT((s.tensor(p, 3.0) - (0.75 * a + 0.25 * b)).cwiseAbs().maxCoeff(),
              1e-6);
    EXPECT_LT((s.tensor_in_frame(p, 1) - b).cwiseAbs().maxCoeff(), 1e-6);
    // Clamped in time.
    EXPECT_EQ(s.tensor(p, -5.0), s.tensor(p, 2.0));
    EXPECT_EQ(s.tensor(p, 60.0), s.tensor(p, 6.0));
  }
  // At a cell centre the stored value itself.
  const Eigen::Vector2d c = g.cell_center(4, 7);
  EXPECT_EQ(s.tensor(c, 2.0).x(), double(field.frames[0].t11[g.index(4, 7)]));
  EXPECT_DOUBLE_EQ(s.start_time(), 2.0);
  EXPECT_DOUBLE_EQ(s.end_time(), 6.0);
}

TEST(FieldSampler, ClampsOntoTheRectangleOfCellCentres) {
  const GridGeometry g{6, 5, 0.5, {0.0, 0.0}};
  const TensorField field = two_frames(g);
  const FieldSampler s(field);
  // Centres span x in [0.25, 2.75], y in [0.25, 2.25].
  const Eigen::Vector2d corner = s.tensor({0.25, 0.25}, 2.0);
  EXPECT_EQ(s.tensor({-3.0, -1e9}, 2.0), corner);
  EXPECT_EQ(s.tensor({0.1, 0.0}, 2.0), corner);  // the outer half cell
  // Beyond the right border: constant along x, still linear along y.
  const Eigen::Vector2d right = s.tensor({2.75, 1.1}, 2.0);
  EXPECT_EQ(s.tensor({40.0, 1.1}, 2.0), right);
  EXPECT_LT((right - linear_value(kA, {2.75, 1.1})).cwiseAbs().maxCoeff(),
            1e-6);
  EXPECT_EQ(s.tensor({2.75, 2.25}, 2.0).x(),
            double(field.frames[0].t11[g.index(5, 4)]));
  EXPECT_EQ(s.tensor({5.0, 5.0}, 2.0).x(),
            double(field.frames[0].t11[g.index(5, 4)]));
  // NaN behaves like -infinity.
  EXPECT_EQ(s.tensor({std::nan(""), std::nan("")}, std::nan("")), corner);
}

TEST(FieldSampler, OneCellAxesAndEqualTimes) {
  TensorField f;
  f.grid = GridGeometry{1, 3, 1.0, {0.0, 0.0}};
  f.times = {0.0, 1.0, 1.0, 2.0};
  for (float v : {1.0f, 2.0f, 3.0f, 4.0f})
    f.frames.push_back({{v, v, 2 * v}, {0.f, 0.f, 0.f}});
  const FieldSampler s(f);
  EXPECT_DOUBLE_EQ(s.tensor({7.0, 0.5}, 0.5).x(), 1.5);
  EXPECT_DOUBLE_EQ(s.tensor({7.0, 2.0}, 0.5).x(), 2.25);  // between rows 1, 2
  // At t = 1 the later of the two frames at time 1 wins.
  EXPECT_DOUBLE_EQ(s.tensor({0.5, 0.5}, 1.0).x(), 3.0);
  EXPECT_DOUBLE_EQ(s.tensor({0.5, 0.5}, 1.5).x(), 3.5);
}

TEST(FieldSampler, MajorDirection) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-kPi / 2, kPi / 2);
  for (int n = 0; n < 1000; ++n) {
    const double theta = n == 0 ? kPi / 2 : u(rng), mu = 0.01 + 3.0 * n / 1000;
    const Eigen::Vector2d t(mu * std::cos(2 * theta), mu * std::sin(2 * theta));
    const Eigen::Vector2d d = FieldSampler::major_eigenvector(t);
    EXPECT_NEAR(d.norm(), 1.0, 1e-12);
    // Eigenvector of [t11 t12; t12 -t11] with eigenvalue +mu.
    const Eigen::Matrix2d m =
        (Eigen::Matrix2d() << t.x(), t.y(), t.y(), -t.x()).finished();
    EXPECT_LT((m * d - mu * d).norm(), 1e-12 * (1 + mu));
    // The representative in (-pi/2, pi/2].
    const double angle = std::atan2(d.y(), d.x());
    EXPECT_GT(angle, -kPi / 2);
    EXPECT_LE(angle, kPi / 2);
    EXPECT_NEAR(std::remainder(angle - theta, kPi), 0.0, 1e-9);
  }
  EXPECT_EQ(FieldSampler::major_eigenvector({0.0, 0.0}),
            Eigen::Vector2d::Zero());
  EXPECT_EQ(FieldSampler::major_eigenvector({-2.0, 0.0}),
            Eigen::Vector2d(0.0, 1.0));
  EXPECT_EQ(FieldSampler::major_eigenvector({3.0, 0.0}),
            Eigen::Vector2d(1.0, 0.0));

  // Through the sampler: t11 = cos 2theta, t12 = sin 2theta with theta = 30°.
  TensorField f;
  f.grid = GridGeometry{2, 2, 1.0, {0.0, 0.0}};
  f.times = {0.0};
  const float c = static_cast<float>(std::cos(kPi / 3));
  const float s = static_cast<float>(std::sin(kPi / 3));
  f.frames.push_back({{c, c, c, c}, {s, s, s, s}});
  const Eigen::Vector2d d = FieldSampler(f).major_direction({0.7, 1.2}, 0.0);
  EXPECT_NEAR(d.x(), std::cos(kPi / 6), 1e-7);
  EXPECT_NEAR(d.y(), std::sin(kPi / 6), 1e-7);
}

TEST(FieldSampler, RejectsAnInvalidField) {
  TensorField f;
  f.grid = GridGeometry{2, 2, 1.0, {0.0, 0.0}};
  f.times = {0.0};
  f.frames.push_back({{1.f, 2.f}, {1.f, 2.f}});  // 2 values for 4 cells
  EXPECT_THROW(FieldSampler(f, "f.tfield"), Error);
}

}  // namespace
}  // namespace ts
