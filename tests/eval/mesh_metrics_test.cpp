// Mesh accuracy and completeness (eval/mesh_metrics.h) on meshes with known
// distances: a plane against itself shifted along its normal (every
// distance is the shift), a half plane (completeness halves), a tilted
// shift; the sampler's area weights; the exact point-to-triangle distance
// against a brute-force minimum over a dense sampling of the triangle.

#include "eval/mesh_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.h"
#include "sim/sim_scenes.h"

namespace ts {
namespace {

using V = Eigen::Vector3d;

// The square [x0, x0 + w] x [0, 1] at height z, as n x n quads.
TriangleMesh plane(double z, double x0 = 0.0, double w = 1.0, int n = 4) {
  return testing::grid_rectangle(V(x0, 0, z), V(w, 0, 0), V(0, 1, 0), n);
}

TEST(SurfaceSamples, AreaWeightsSumToTheMeshArea) {
  const TriangleMesh room = testing::box_room(3.0, 2.0, 2.5, 3);
  const SurfaceSamples s = sample_surface(room, 0.05);
  double area = 0.0;
  for (double a : s.area) area += a;
  EXPECT_NEAR(area, 3.0 * 2.0 + 2.0 * (3.0 + 2.0) * 2.5, 1e-9);
  // Every sample lies on its triangle.
  for (std::size_t i = 0; i < s.size(); i += 97) {
    const Eigen::Vector3i& t = room.triangles[s.triangle[i]];
    const V q = closest_point_on_triangle(
        s.points[i], room.vertices[t[0]].cast<double>(),
        room.vertices[t[1]].cast<double>(), room.vertices[t[2]].cast<double>());
    EXPECT_LT((q - s.points[i]).norm(), 1e-6);
  }
  EXPECT_THROW(sample_surface(room, 0.0), Error);
}

TEST(ClosestPointOnTriangle, MatchesBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const V a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)),
        c(u(rng), u(rng), u(rng));
    const V p = 2.0 * V(u(rng), u(rng), u(rng));
    const double exact = (closest_point_on_triangle(p, a, b, c) - p).norm();
    double brute = 1e300;
    const int n = 300;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const V q = a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n);
        brute = std::min(brute, (q - p).norm());
      }
    EXPECT_LE(exact, brute + 1e-12);
    EXPECT_NEAR(exact, brute, 0.01) << trial;
  }
  // Collinear triangle: the distance to its segment.
  EXPECT_NEAR((closest_point_on_triangle(V(0.5, 1, 0), V(0, 0, 0), V(1, 0, 0),
                                         V(2, 0, 0)) -
               V(0.5, 1, 0))
                  .norm(),
              1.0, 1e-12);
}

TEST(MeshComparison, PlaneShiftedByTwoCentimetres) {
  MeshCompareOptions o;
  o.spacing = 0.01;
  const MeshComparison c = compare_meshes(plane(0.0), plane(0.02), o);
  EXPECT_NEAR(c.accuracy.mean, 0.02, 1e-6);
  EXPECT_NEAR(c.accuracy.rms, 0.02, 1e-6);
  EXPECT_NEAR(c.accuracy.median, 0.02, 1e-6);
  EXPECT_NEAR(c.accuracy.max, 0.02, 1e-6);
  EXPECT_NEAR(c.accuracy.area_m2, 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(c.accuracy.within, 1.0);
  EXPECT_NEAR(c.completeness.mean, 0.02, 1e-6);
  EXPECT_DOUBLE_EQ(c.completeness.within, 1.0);
  // 6 cm: outside the 5 cm threshold everywhere.
  const MeshComparison far = compare_meshes(plane(0.0), plane(0.06), o);
  EXPECT_NEAR(far.accuracy.mean, 0.06, 1e-6);
  EXPECT_DOUBLE_EQ(far.accuracy.within, 0.0);
}

TEST(MeshComparison, HalfAReconstructionIsHalfComplete) {
  MeshCompareOptions o;
  o.spacing = 0.01;
  // The reconstruction covers x in [0, 0.5], 1 cm above the reference.
  const MeshComparison c =
      compare_meshes(plane(0.0), plane(0.01, 0.0, 0.5, 2), o);
  EXPECT_NEAR(c.accuracy.mean, 0.01, 1e-6);
  EXPECT_DOUBLE_EQ(c.accuracy.within, 1.0);
  // Reference points at x > 0.5 are sqrt((x - 0.5)^2 + 0.01^2) away: within
  // 5 cm for x < 0.5 + sqrt(0.05^2 - 0.01^2) = 0.549.
  EXPECT_NEAR(c.completeness.within, 0.5 + std::sqrt(0.0025 - 0.0001), 0.01);
  EXPECT_NEAR(c.completeness.max, std::hypot(0.5, 0.01), 0.01);
  // Completeness over a region: only the reference at x < 0.5 counts.
  const MeshComparison r =
      compare_meshes(plane(0.0), plane(0.01, 0.0, 0.5, 2), o,
                     [](const V& p) { return p.x() < 0.5; });
  EXPECT_NEAR(r.completeness.area_m2, 0.5, 0.01);
  EXPECT_NEAR(r.completeness.mean, 0.01, 1e-6);
  EXPECT_DOUBLE_EQ(r.completeness.within, 1.0);
}

TEST(MeshComparison, TiltedPlaneHasTheAnalyticMeanDistance) {
  // z = 0.1 x over x in [0, 1]: distance to z = 0 is z (the projection
  // stays inside the unit square), so the area-weighted mean is 0.05 and
  // the within-5cm fraction 0.5.
  MeshCompareOptions o;
  o.spacing = 0.005;
  const TriangleMesh tilted =
      testing::grid_rectangle(V(0, 0, 0), V(1, 0, 0.1), V(0, 1, 0), 8);
  const MeshComparison c = compare_meshes(plane(0.0), tilted, o);
  EXPECT_NEAR(c.accuracy.mean, 0.05, 1e-4);
  EXPECT_NEAR(c.accuracy.within, 0.5, 0.01);
  EXPECT_NEAR(c.accuracy.max, 0.1, 0.001);
}

TEST(MeshComparison, EmptyReconstructionAndBadOptions) {
  MeshCompareOptions o;
  const MeshComparison c = compare_meshes(plane(0.0), TriangleMesh{}, o);
  EXPECT_EQ(c.accuracy.samples, 0u);
  EXPECT_DOUBLE_EQ(c.completeness.within, 0.0);
  EXPECT_TRUE(std::isinf(c.completeness.max));
  o.threshold = 0.0;
  EXPECT_THROW(compare_meshes(plane(0.0), plane(0.0), o), Error);
}

}  // namespace
}  // namespace ts
