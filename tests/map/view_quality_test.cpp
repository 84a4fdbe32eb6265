// View quality (lib/map/view_quality.h) on hand-made OctoMaps with known
// answers: a view into a fully unknown world scores 1, into fully known
// space 0, into half-known volumes the value derived from the ray geometry
// (by symmetry, by brute-force quadrature along every ray, and in closed
// form for a wall with the slope weight).

#include "map/view_quality.h"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "io/robot_profile.h"

namespace ts {
namespace {

constexpr double kRes = 0.1;

CameraIntrinsics kinect() {
  CameraIntrinsics c;  // 640 x 480, fx = fy = 525, cx 319.5, cy 239.5
  c.min_range = 0.5;
  c.max_range = 4.0;
  return c;
}

ViewQualityOptions options() {
  ViewQualityOptions o;
  o.floor_z = 0.0;
  o.robot_height = 1.5;  // band: voxel layers 0..14, z in [0, 1.5]
  o.margin = 1.0;
  return o;
}

// Sets every voxel whose centre lies in [lo, hi) to `log_odds` (clamped by
// the tree to its thresholds).
void fill_box(octomap::OcTree& tree, const Eigen::Vector3d& lo,
              const Eigen::Vector3d& hi, float log_odds) {
  for (double z = lo.z() + 0.5 * kRes; z < hi.z(); z += kRes)
    for (double y = lo.y() + 0.5 * kRes; y < hi.y(); y += kRes)
      for (double x = lo.x() + 0.5 * kRes; x < hi.x(); x += kRes)
        tree.setNodeValue(octomap::point3d(x, y, z), log_odds, true);
  tree.updateInnerOccupancy();
}

float known_free(const octomap::OcTree& t) {
  return t.getClampingThresMinLog();
}
float known_occupied(const octomap::OcTree& t) {
  return t.getClampingThresMaxLog();
}

// The test's own copy of the documented ray grid (world unit directions).
std::vector<Eigen::Vector3d> rays(const CameraIntrinsics& c,
                                  const ViewQualityOptions& o,
                                  const Pose3D& pose) {
  std::vector<Eigen::Vector3d> out;
  const Eigen::Matrix3d R = pose.rotation.toRotationMatrix();
  for (int j = 0; j < o.ray_rows; ++j)
    for (int i = 0; i < o.ray_columns; ++i) {
      const double u = (i + 0.5) * c.width / o.ray_columns - 0.5;
      const double v = (j + 0.5) * c.height / o.ray_rows - 0.5;
      out.push_back(R *
                    Eigen::Vector3d((u - c.cx) / c.fx, (v - c.cy) / c.fy, 1.0)
                        .normalized());
    }
  return out;
}

TEST(DistanceWeight, ParabolaOverTheRange) {
  EXPECT_DOUBLE_EQ(distance_weight(2.25, 0.5, 4.0), 1.0);
  EXPECT_DOUBLE_EQ(distance_weight(0.5, 0.5, 4.0), 0.5);
  EXPECT_DOUBLE_EQ(distance_weight(4.0, 0.5, 4.0), 0.5);
  EXPECT_DOUBLE_EQ(distance_weight(0.4, 0.5, 4.0), 0.0);
  EXPECT_DOUBLE_EQ(distance_weight(4.1, 0.5, 4.0), 0.0);
  // 1 - 0.5 ((r - c) / h)^2 at r = 3.125: x = 0.5 -> 0.875.
  EXPECT_DOUBLE_EQ(distance_weight(3.125, 0.5, 4.0), 0.875);
  // The integral over the whole range: 3.5 (1 - 0.5 / 3) = 2.91666...
  EXPECT_NEAR(distance_weight_integral(0.0, 10.0, 0.5, 4.0), 3.5 * (5.0 / 6.0),
              1e-12);
  // Against a midpoint quadrature on a sub-interval.
  double q = 0.0;
  const int n = 100000;
  for (int k = 0; k < n; ++k)
    q += distance_weight(1.0 + (k + 0.5) * 2.0 / n, 0.5, 4.0) * 2.0 / n;
  EXPECT_NEAR(distance_weight_integral(1.0, 3.0, 0.5, 4.0), q, 1e-9);
}

TEST(Entropy, RescaledBetweenClampingAndHalf) {
  octomap::OcTree tree(kRes);
  const double pmin = tree.getClampingThresMin(),
               pmax = tree.getClampingThresMax();
  EXPECT_DOUBLE_EQ(binary_entropy(0.5), 1.0);
  EXPECT_NEAR(binary_entropy(0.25), 0.811278124459, 1e-12);
  EXPECT_DOUBLE_EQ(rescaled_entropy(0.5, pmin, pmax), 1.0);
  EXPECT_NEAR(rescaled_entropy(pmin, pmin, pmax), 0.0, 1e-12);
  EXPECT_NEAR(rescaled_entropy(pmax, pmin, pmax), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(rescaled_entropy(0.01, pmin, pmax), 0.0);  // beyond clamp

  // One hit (log-odds 0.85) and the voxel queries of the volume.
  fill_box(tree, {0, 0, 0.5}, {0.1, 0.1, 0.6}, 0.85f);
  fill_box(tree, {1, 0, 0.5}, {1.1, 0.1, 0.6}, known_free(tree));
  const EntropyVolume v(tree, options());
  const double p = 1.0 - 1.0 / (1.0 + std::exp(0.85));
  const double expected =
      (binary_entropy(p) - binary_entropy(pmax)) / (1.0 - binary_entropy(pmax));
  EXPECT_NEAR(v.entropy({0.05, 0.05, 0.55}), expected, 1e-6);
  EXPECT_TRUE(v.occupied({0.05, 0.05, 0.55}));
  EXPECT_NEAR(v.entropy({1.05, 0.05, 0.55}), 0.0, 1e-7);
  EXPECT_FALSE(v.occupied({1.05, 0.05, 0.55}));
  EXPECT_DOUBLE_EQ(v.entropy({0.55, 0.05, 0.55}), 1.0);   // unknown
  EXPECT_DOUBLE_EQ(v.entropy({0.55, 0.05, 1.55}), 0.0);   // above the band
  EXPECT_DOUBLE_EQ(v.entropy({0.55, 0.05, -0.05}), 0.0);  // below the floor
  EXPECT_DOUBLE_EQ(v.entropy({50, 50, 0.5}), 1.0);        // outside the grid
  EXPECT_FALSE(v.occupied({50, 50, 0.5}));
  // Grid: leaves span x in [0, 1.1], y in [0, 0.1], + 1 m margin: 31 x 21
  // voxels, rounded up to whole 4-voxel blocks.
  EXPECT_EQ(v.size(), Eigen::Vector3i(32, 24, 15));
  EXPECT_TRUE(v.origin().isApprox(Eigen::Vector3d(-1.0, -1.0, 0.0)));
  EXPECT_NEAR(v.band_min_z(), 0.0, 1e-12);
  EXPECT_NEAR(v.band_max_z(), 1.5, 1e-12);
  EXPECT_NEAR(v.total_entropy(), 32 * 24 * 15 - 2 + expected, 1e-3);
  // A 10 m x 10 m region: columns outside the grid count 15 bits each.
  EXPECT_NEAR(v.total_entropy({-5, -5}, {5, 5}), 100 * 100 * 15 - 2 + expected,
              1e-2);
}

TEST(ViewQuality, FullyUnknownWorldScoresOne) {
  octomap::OcTree tree(kRes);  // nothing observed
  const EntropyVolume v(tree, options());
  const CameraIntrinsics cam = kinect();
  EXPECT_NEAR(view_quality(v, cam, optical_pose({0, 0, 0.75}, 0.0, 0.0)), 1.0,
              1e-9);
  // Looking down from high up: rays leave the band through the floor.
  EXPECT_NEAR(view_quality(v, cam, optical_pose({0.3, -0.2, 1.4}, 1.0, 0.8)),
              1.0, 1e-9);
  // Far outside the grid the world is still unknown.
  EXPECT_NEAR(view_quality(v, cam, optical_pose({30, 30, 0.5}, 2.0, 0.2)), 1.0,
              1e-9);
  // Above the band looking up: nothing to see.
  EXPECT_EQ(view_quality(v, cam, optical_pose({0, 0, 2.0}, 0.0, -0.6)), 0.0);
}

TEST(ViewQuality, FullyKnownSpaceScoresZero) {
  octomap::OcTree tree(kRes);
  fill_box(tree, {-6, -6, 0}, {6, 6, 1.5}, known_free(tree));
  const EntropyVolume v(tree, options());
  for (double yaw : {0.0, 1.0, 2.5, 4.0})
    EXPECT_NEAR(view_quality(v, kinect(), optical_pose({0, 0, 0.75}, yaw, 0.3)),
                0.0, 1e-7);
  // Near the edge of the known box (unknown space within reach, so every
  // ray is marched) looking inwards: still 0; looking out: > 0.
  EXPECT_NEAR(view_quality(v, kinect(), optical_pose({4.5, 0, 0.75}, M_PI, 0)),
              0.0, 1e-7);
  EXPECT_GT(view_quality(v, kinect(), optical_pose({4.5, 0, 0.75}, 0.0, 0)),
            0.2);
}

TEST(ViewQuality, UnknownOnlyCountsUnmappedVoxels) {
  // Known for y >= 0 but barely (log-odds -0.2: p = 0.45, far from the
  // clamping threshold, H' = 0.97): with the rescaled entropy that half
  // still scores almost as unknown; with unknown_only it is mapped (0) and
  // V is the unmapped half's share, 1/2 by the symmetry of the test below.
  octomap::OcTree tree(kRes);
  fill_box(tree, {-6, 0, 0}, {6, 6, 1.5}, -0.2f);
  const Pose3D look = optical_pose({0, 0, 0.75}, 0.0, 0.0);
  const EntropyVolume rescaled(tree, options());
  EXPECT_GT(view_quality(rescaled, kinect(), look), 0.95);
  ViewQualityOptions o = options();
  o.unknown_only = true;
  const EntropyVolume unmapped(tree, o);
  EXPECT_NEAR(view_quality(unmapped, kinect(), look), 0.5, 1e-9);
  EXPECT_EQ(unmapped.entropy({1.0, 1.0, 0.75}), 0.0);
  EXPECT_EQ(unmapped.entropy({1.0, -1.0, 0.75}), 1.0);
  // Looking into the mapped half only: nothing.
  EXPECT_NEAR(
      view_quality(unmapped, kinect(), optical_pose({0, 0, 0.75}, M_PI / 2, 0)),
      0.0, 1e-7);
}

TEST(ViewQuality, HalfKnownBySymmetry) {
  // Known for y >= 0, the camera on the plane y = 0 looking along +x: the
  // left half of the ray grid (world +y) sees known space only, the right
  // half unknown space only; the ray grid is symmetric, so V = 1/2.
  octomap::OcTree tree(kRes);
  fill_box(tree, {-6, 0, 0}, {6, 6, 1.5}, known_free(tree));
  const EntropyVolume v(tree, options());
  const CameraIntrinsics cam = kinect();
  EXPECT_NEAR(view_quality(v, cam, optical_pose({0, 0, 0.75}, 0.0, 0.0)), 0.5,
              1e-9);
  EXPECT_NEAR(view_quality(v, cam, optical_pose({0, 0, 0.75}, 0.0, 0.5)), 0.5,
              1e-9);
  // The best of four yaws looks into the unknown half (-y).
  const BestView best = best_view(v, cam, {0, 0, 0.75},
                                  {0.0, M_PI / 2, M_PI, 3 * M_PI / 2}, {0.0});
  EXPECT_DOUBLE_EQ(best.yaw, 3 * M_PI / 2);
  EXPECT_NEAR(best.quality, 1.0, 1e-9);
  EXPECT_NEAR(view_quality(v, cam, optical_pose({0, 0, 0.75}, M_PI / 2, 0)),
              0.0, 1e-7);
}

TEST(ViewQuality, KnownBeyondAPlaneMatchesQuadrature) {
  // Known for x >= 1: each ray sees unknown space up to x = 1 only. The
  // expected value integrates w_d along every ray (midpoint rule, step dr)
  // over its part within range, band and x < 1, divided by the same
  // without the x condition. Quadrature error: at most dr * max w_d = dr
  // per ray boundary, over a reference of at least min_R per ray, so the
  // tolerance is 2 dr / min_R.
  octomap::OcTree tree(kRes);
  fill_box(tree, {1, -6, 0}, {6, 6, 1.5}, known_free(tree));
  const ViewQualityOptions o = options();
  const EntropyVolume v(tree, o);
  const CameraIntrinsics cam = kinect();
  for (double pitch : {0.0, 0.35}) {
    const Pose3D pose = optical_pose({0, 0.03, 0.75}, 0.1, pitch);
    const double dr = 1e-4;
    double seen = 0.0, ref = 0.0, min_ref = 1e9;
    for (const Eigen::Vector3d& d : rays(cam, o, pose)) {
      double s = 0.0, r_ray = 0.0;
      for (double r = cam.min_range + 0.5 * dr; r < cam.max_range; r += dr) {
        const Eigen::Vector3d p = pose.translation + r * d;
        if (p.z() < 0.0 || p.z() > 1.5) continue;
        const double w = distance_weight(r, cam.min_range, cam.max_range) * dr;
        r_ray += w;
        if (p.x() < 1.0) s += w;
      }
      seen += s;
      ref += r_ray;
      if (r_ray > 0) min_ref = std::min(min_ref, r_ray);
    }
    const double expected = seen / ref;
    EXPECT_GT(expected, 0.05);
    EXPECT_LT(expected, 0.6);
    EXPECT_NEAR(view_quality(v, cam, pose), expected, 2 * dr / min_ref)
        << "pitch " << pitch;
  }
}

// A wall of occupied voxels in front of an unknown world: every ray that
// reaches the wall (x = 2) inside the band and range stops there, and its
// score is |cos| of its angle with the wall normal (+-x) times the integral
// of w_d up to the wall (the wall's own voxels are known: no surface term).
double wall_expected(const CameraIntrinsics& cam, const ViewQualityOptions& o,
                     const Pose3D& pose) {
  double seen = 0.0, ref = 0.0;
  const Eigen::Vector3d& c = pose.translation;
  for (const Eigen::Vector3d& d : rays(cam, o, pose)) {
    // Band exit (the floor or z = 1.5).
    double band = 1e9;
    if (d.z() < 0) band = (0.0 - c.z()) / d.z();
    if (d.z() > 0) band = (1.5 - c.z()) / d.z();
    const double end = std::min(band, cam.max_range);
    ref += distance_weight_integral(0.0, end, cam.min_range, cam.max_range);
    const double hit = d.x() > 0 ? (2.0 - c.x()) / d.x() : 1e9;
    if (hit < end)
      seen += std::abs(d.x()) *
              distance_weight_integral(0.0, hit, cam.min_range, cam.max_range);
    else
      seen += distance_weight_integral(0.0, end, cam.min_range, cam.max_range);
  }
  return seen / ref;
}

TEST(ViewQuality, WallSlopeWeight) {
  const CameraIntrinsics cam = kinect();
  const ViewQualityOptions o = options();
  for (double thickness : {0.5, 0.1}) {  // neighbour normal; face fallback
    octomap::OcTree tree(kRes);
    fill_box(tree, {2, -6, 0}, {2 + thickness, 6, 1.5}, known_occupied(tree));
    const EntropyVolume v(tree, o);
    for (double yaw : {0.0, 0.4}) {
      const Pose3D pose = optical_pose({0, 0.02, 0.7}, yaw, 0.1);
      const double expected = wall_expected(cam, o, pose);
      EXPECT_GT(expected, 0.3);
      EXPECT_LT(expected, 0.95);
      EXPECT_NEAR(view_quality(v, cam, pose), expected, 1e-9)
          << "thickness " << thickness << " yaw " << yaw;
    }
  }
}

// best_view's branch and bound: the exhaustive first maximum of
// view_qualities, quality and angles bit for bit, at positions that see
// known, unknown and occupied space (so that views are abandoned).
TEST(ViewQuality, BestViewIsTheExhaustiveMaximum) {
  octomap::OcTree tree(kRes);
  fill_box(tree, {-1, 0, 0}, {3, 2, 1.5}, known_free(tree));
  fill_box(tree, {2, -3, 0}, {2.2, 3, 1.5}, known_occupied(tree));
  fill_box(tree, {-3, -3, 0}, {-1, -1, 1.5}, known_free(tree));
  const EntropyVolume v(tree, options());
  const CameraIntrinsics cam = kinect();
  const std::vector<double> yaws = {0.0, 0.7, 1.4, 2.1, 2.8, 3.5, 4.2, 4.9};
  const std::vector<double> pitches = {-0.2, 0.1, 0.4};
  int differ = 0;  // positions whose views differ (the bound has work)
  for (int k = 0; k < 24; ++k) {
    const Eigen::Vector3d c(0.2 * k - 2.5, 0.15 * k - 1.5, 0.4 + 0.03 * k);
    std::vector<Pose3D> poses;
    for (double yaw : yaws)
      for (double pitch : pitches) poses.push_back(optical_pose(c, yaw, pitch));
    const std::vector<double> q = view_qualities(v, cam, poses);
    std::size_t first = 0;
    for (std::size_t i = 1; i < q.size(); ++i)
      if (q[i] > q[first]) first = i;
    if (*std::min_element(q.begin(), q.end()) < q[first]) ++differ;
    const BestView b = best_view(v, cam, c, yaws, pitches);
    EXPECT_EQ(b.quality, q[first]) << k;
    EXPECT_EQ(b.yaw, yaws[first / pitches.size()]) << k;
    EXPECT_EQ(b.pitch, pitches[first % pitches.size()]) << k;
  }
  EXPECT_GE(differ, 12);
}

// A copy with another ray grid: what the tree gives with that grid, view
// for view and entropy for entropy; other options are refused.
TEST(ViewQuality, CopyWithAnotherRayGridEqualsARebuild) {
  octomap::OcTree tree(kRes);
  fill_box(tree, {-1, 0, 0}, {3, 2, 1.5}, known_free(tree));
  fill_box(tree, {2, -3, 0}, {2.2, 3, 1.5}, known_occupied(tree));
  ViewQualityOptions coarse = options();
  coarse.ray_columns = 16;
  coarse.ray_rows = 12;
  const EntropyVolume built(tree, coarse);
  const EntropyVolume fine(tree, options());
  const EntropyVolume copy(built, options());
  EXPECT_EQ(copy.options().ray_columns, options().ray_columns);
  EXPECT_EQ(copy.size(), fine.size());
  EXPECT_EQ(copy.origin(), fine.origin());
  EXPECT_EQ(copy.total_entropy(), fine.total_entropy());
  const CameraIntrinsics cam = kinect();
  for (int k = 0; k < 12; ++k) {
    const Pose3D p = optical_pose({0.3 * k - 2, 0.1 * k - 1, 0.5 + 0.05 * k},
                                  0.5 * k, 0.05 * k - 0.3);
    EXPECT_EQ(view_quality(copy, cam, p), view_quality(fine, cam, p)) << k;
  }
  ViewQualityOptions other = options();
  other.margin += 0.5;
  EXPECT_THROW({ const EntropyVolume bad(built, other); }, Error);
}

TEST(ViewQuality, ParallelEqualsSerialAndValidates) {
  octomap::OcTree tree(kRes);
  fill_box(tree, {-1, 0, 0}, {3, 2, 1.5}, known_free(tree));
  fill_box(tree, {2, -3, 0}, {2.2, 3, 1.5}, known_occupied(tree));
  const EntropyVolume v(tree, options());
  const CameraIntrinsics cam = kinect();
  std::vector<Pose3D> poses;
  for (int k = 0; k < 40; ++k)
    poses.push_back(optical_pose({0.1 * k - 2, 0.05 * k - 1, 0.3 + 0.02 * k},
                                 0.3 * k, 0.05 * k - 0.5));
  const std::vector<double> q = view_qualities(v, cam, poses);
  ASSERT_EQ(q.size(), poses.size());
  for (std::size_t k = 0; k < poses.size(); ++k) {
    EXPECT_EQ(q[k], view_quality(v, cam, poses[k])) << k;
    EXPECT_GE(q[k], 0.0);
    EXPECT_LE(q[k], 1.0);
  }
  // The best of each group of 8 by branch and bound: the exhaustive maximum
  // bit for bit.
  const std::vector<double> best = best_view_qualities(v, cam, poses, 8);
  ASSERT_EQ(best.size(), 5u);
  for (std::size_t g = 0; g < 5; ++g)
    EXPECT_EQ(best[g],
              *std::max_element(q.begin() + 8 * g, q.begin() + 8 * g + 8));
  EXPECT_THROW(best_view_qualities(v, cam, poses, 7), Error);
  CameraIntrinsics bad = cam;
  bad.max_range = 0.0;
  EXPECT_THROW(view_quality(v, bad, poses[0]), Error);
  EXPECT_THROW(best_view(v, cam, {0, 0, 1}, {}, {0.0}), Error);
  ViewQualityOptions o = options();
  o.ray_columns = 1;
  EXPECT_THROW(o.validate(), Error);
  o = options();
  o.margin = -1;
  EXPECT_THROW(EntropyVolume(tree, o), Error);
  o = options();
  o.robot_height = std::nan("");
  EXPECT_THROW(o.validate(), Error);
}

}  // namespace
}  // namespace ts
