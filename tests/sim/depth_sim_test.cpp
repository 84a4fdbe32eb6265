// The virtual depth camera against geometry with known answers: every pixel
// of a box room against its analytic z-depth (exact and quantised), the
// range limits of the Kinect v1 profile, the measured noise on flat walls
// against sigma(z), and the determinism of the seeded noise.

#include "sim/depth_sim.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <numeric>

#include "core/error.h"
#include "io/robot_profile.h"
#include "sim_scenes.h"

namespace ts {
namespace {

using testing::box_room;
using testing::box_room_hit;
using testing::kPi;

constexpr double kW = 6.0, kD = 5.0, kH = 2.5;  // the test room, metres

CameraProfile kinect() { return load_camera_profile("kinect-v1"); }

// The Kinect geometry without range limits or noise.
CameraProfile unlimited() {
  CameraProfile c = kinect();
  c.intrinsics.min_range = 0.0;
  c.intrinsics.max_range = 0.0;
  c.noise = DepthNoise{};
  return c;
}

// World direction of pixel (u, v), with camera z component 1.
Eigen::Vector3d pixel_ray(const CameraIntrinsics& c, const Pose3D& pose, int u,
                          int v) {
  return pose.rotation.normalized() *
         Eigen::Vector3d((u - c.cx) / c.fx, (v - c.cy) / c.fy, 1.0);
}

// A pose far from symmetric: the principal point sees the far corner region,
// the image holds the floor, three walls, their corners and (looking up)
// the open top.
struct Shot {
  Eigen::Vector3d position;
  double yaw_deg, pitch_deg;
};
const Shot kShots[] = {
    {{2.2, 1.7, 1.3}, 35.0, 12.0},    // towards the corner x = w, y = d
    {{4.9, 3.8, 0.6}, 200.0, -18.0},  // up: the wall tops and the sky
    {{1.1, 4.2, 2.0}, -60.0, 40.0},   // steeply down into a corner
};

TEST(DepthSimulator, BoxRoomEqualsAnalyticDepth) {
  const CameraProfile cam = unlimited();
  const DepthSimulator sim(box_room(kW, kD, kH, 3), cam);
  EXPECT_EQ(sim.triangle_count(), 90u);
  const CameraIntrinsics& c = cam.intrinsics;
  for (const Shot& shot : kShots) {
    const Pose3D pose = optical_pose(shot.position, shot.yaw_deg * kPi / 180,
                                     shot.pitch_deg * kPi / 180);
    const std::vector<float> metres = sim.render_metres(pose, {});
    const DepthImage image = sim.render(pose, {});
    ASSERT_EQ(metres.size(), 640u * 480u);
    ASSERT_EQ(image.raw.size(), metres.size());
    int per_surface[5] = {0, 0, 0, 0, 0};
    int misses = 0, near_edges = 0, skipped = 0, checked = 0;
    double worst = 0.0;
    for (int v = 0; v < c.height; ++v)
      for (int u = 0; u < c.width; ++u) {
        const std::size_t k = static_cast<std::size_t>(v) * c.width + u;
        const Eigen::Vector3d dir = pixel_ray(c, pose, u, v);
        int surface = -1;
        const double z = box_room_hit(kW, kD, kH, shot.position, dir, &surface);
        if (std::isinf(z)) {
          EXPECT_EQ(metres[k], 0.0f) << "pixel " << u << "," << v;
          EXPECT_EQ(image.raw[k], 0);
          ++misses;
          continue;
        }
        const Eigen::Vector3d p = shot.position + z * dir;
        // Rays grazing the top edge of a wall hit or miss within float
        // rounding: not decidable, not checked.
        if (std::abs(p.z() - kH) < 1e-4) {
          ++skipped;
          continue;
        }
        ++checked;
        ++per_surface[surface];
        const bool x_edge = std::min(p.x(), kW - p.x()) < 0.01;
        const bool y_edge = std::min(p.y(), kD - p.y()) < 0.01;
        const bool floor_edge = p.z() < 0.01;
        if (int(x_edge) + int(y_edge) + int(floor_edge) >= 2) ++near_edges;
        // Float ray casting: within 1e-5 m of the exact z-depth.
        const double err = std::abs(metres[k] - z);
        worst = std::max(worst, err);
        EXPECT_LT(err, 1e-5) << "pixel " << u << "," << v << " z " << z;
        // Quantised: the nearest 1/5000 m step, so within 1e-4 m; where z
        // lies within float error of a half step either neighbour is right.
        const double stored = image.raw[k] / c.depth_scale;
        EXPECT_LE(std::abs(stored - z), 1e-4 + 1e-5)
            << "pixel " << u << "," << v;
        const double steps = z * c.depth_scale;
        if (std::abs(steps - std::floor(steps) - 0.5) > 0.05) {
          EXPECT_EQ(image.raw[k], std::lround(steps))
              << "pixel " << u << "," << v;
        }
      }
    // The pixels cover what the shot was chosen for.
    EXPECT_EQ(checked + misses + skipped, 640 * 480);
    EXPECT_GT(checked, 640 * 480 / 2);
    EXPECT_LT(skipped, 100);
    EXPECT_GT(near_edges, 500) << "corners and floor edges must be in view";
    int surfaces_seen = 0;
    for (int n : per_surface) surfaces_seen += n > 500;
    EXPECT_GE(surfaces_seen, 3);
    if (shot.pitch_deg < 0) {
      EXPECT_GT(misses, 100000);  // the open top
    } else {
      EXPECT_EQ(misses, 0);
    }
    RecordProperty("worst_error_m", std::to_string(worst));
  }
}

TEST(DepthSimulator, KinectRangeLimits) {
  const CameraProfile cam = kinect();
  EXPECT_EQ(cam.intrinsics.min_range, 0.5);
  EXPECT_EQ(cam.intrinsics.max_range, 4.0);
  const DepthSimulator sim(box_room(kW, kD, kH, 2), cam);
  const CameraIntrinsics& c = cam.intrinsics;
  // Close to the wall y = 0 looking at it (z = 0.3 m in the centre), and
  // along the room's diagonal (the far corner is 6.5 m away).
  const Shot shots[] = {{{3.0, 0.3, 1.2}, -90.0, 0.0},
                        {{0.2, 0.2, 1.0}, 40.0, 5.0}};
  int too_near = 0, too_far = 0, valid = 0;
  for (const Shot& shot : shots) {
    const Pose3D pose = optical_pose(shot.position, shot.yaw_deg * kPi / 180,
                                     shot.pitch_deg * kPi / 180);
    const DepthImage image = sim.render(pose, {});
    for (int v = 0; v < c.height; ++v)
      for (int u = 0; u < c.width; ++u) {
        const double z =
            box_room_hit(kW, kD, kH, shot.position, pixel_ray(c, pose, u, v));
        const std::uint16_t raw =
            image.raw[static_cast<std::size_t>(v) * c.width + u];
        if (std::abs(z - 0.5) < 1e-4 || std::abs(z - 4.0) < 1e-4) continue;
        if (z < 0.5 || z > 4.0) {
          EXPECT_EQ(raw, 0) << "z " << z;
          (z < 0.5 ? too_near : too_far) += 1;
        } else {
          EXPECT_NEAR(raw / 5000.0, z, 1.1e-4);
          ++valid;
        }
      }
  }
  EXPECT_GT(too_near, 10000);
  EXPECT_GT(too_far, 10000);
  EXPECT_GT(valid, 50000);
}

// Mean and standard deviation of the valid pixels' error against `truth`.
void error_stats(const DepthImage& image, double truth, double& sum,
                 double& sum2, std::size_t& n) {
  for (std::uint16_t raw : image.raw) {
    ASSERT_NE(raw, 0);
    const double e = raw / 5000.0 - truth;
    sum += e;
    sum2 += e * e;
    ++n;
  }
}

TEST(DepthSimulator, NoiseMatchesSigmaOnFlatWalls) {
  const CameraProfile cam = kinect();
  ASSERT_EQ(cam.noise.type, DepthNoise::Type::kAxialQuadratic);
  const Pose3D at_origin = optical_pose(Eigen::Vector3d::Zero(), 0.0, 0.0);
  for (double distance : {1.0, 2.0, 3.0}) {
    const DepthSimulator sim(testing::facing_wall(distance), cam);
    double sum = 0, sum2 = 0;
    std::size_t n = 0;
    for (std::uint64_t frame = 0; frame < 2; ++frame)
      error_stats(sim.render(at_origin, {true, 7, frame}), distance, sum, sum2,
                  n);
    ASSERT_EQ(n, 2u * 640 * 480);
    const double mean = sum / n;
    const double sd = std::sqrt(sum2 / n - mean * mean);
    const double sigma = 0.0012 + 0.0019 * (distance - 0.4) * (distance - 0.4);
    EXPECT_DOUBLE_EQ(cam.noise.sigma(distance), sigma);
    // 614400 samples estimate sigma to 0.1 %; the 1/5000 m steps add
    // (0.2 mm)^2 / 12 of variance (< 0.05 % here). 10 % is the issue's
    // bound, 2 % what the model must actually meet.
    EXPECT_NEAR(sd, sigma, 0.10 * sigma) << distance << " m";
    EXPECT_NEAR(sd, sigma, 0.02 * sigma) << distance << " m";
    EXPECT_LT(std::abs(mean), 5.0 * sigma / std::sqrt(double(n)))
        << distance << " m: biased noise";
  }
}

TEST(DepthSimulator, EveryPixelGetsItsOwnDraw) {
  // On a wall at 2 m every pixel's measured depth is exactly
  // 2 + sigma(2) n(seed, frame, pixel); with an odd width the pixel pairs
  // sharing a transform straddle rows (and threads).
  for (int width : {640, 15}) {
    CameraProfile cam = kinect();
    cam.intrinsics.width = width;
    cam.intrinsics.height = width == 640 ? 480 : 11;
    cam.intrinsics.cx = (width - 1) / 2.0;
    cam.intrinsics.cy = (cam.intrinsics.height - 1) / 2.0;
    const DepthSimulator sim(testing::facing_wall(2.0), cam);
    const Pose3D pose = optical_pose(Eigen::Vector3d::Zero(), 0.0, 0.0);
    const std::vector<float> m = sim.render_metres(pose, {true, 9, 4});
    ASSERT_EQ(m.size(), static_cast<std::size_t>(width) *
                            static_cast<std::size_t>(cam.intrinsics.height));
    const double sigma = cam.noise.sigma(2.0);
    for (std::size_t k = 0; k < m.size(); ++k)
      ASSERT_NEAR(m[k], 2.0 + sigma * pixel_normal(9, 4, k), 2e-6)
          << "pixel " << k << " of a " << width << " wide image";
    const NormalPair pair = pixel_normal_pair(9, 4, 7);
    EXPECT_EQ(pair.even, pixel_normal(9, 4, 14));
    EXPECT_EQ(pair.odd, pixel_normal(9, 4, 15));
  }
}

TEST(DepthSimulator, NoiseIsIndependentBetweenNeighbours) {
  // Lag-1 correlation along rows and columns of one noisy frame.
  const CameraProfile cam = kinect();
  const DepthSimulator sim(testing::facing_wall(2.0), cam);
  const Pose3D pose = optical_pose(Eigen::Vector3d::Zero(), 0.0, 0.0);
  const std::vector<float> m = sim.render_metres(pose, {true, 1, 0});
  double row = 0, col = 0, var = 0;
  std::size_t n = 0;
  for (int v = 0; v + 1 < 480; ++v)
    for (int u = 0; u + 1 < 640; ++u) {
      const double a = m[v * 640 + u] - 2.0, b = m[v * 640 + u + 1] - 2.0,
                   c = m[(v + 1) * 640 + u] - 2.0;
      row += a * b;
      col += a * c;
      var += a * a;
      ++n;
    }
  EXPECT_LT(std::abs(row / var), 0.01);
  EXPECT_LT(std::abs(col / var), 0.01);
}

TEST(DepthSimulator, PixelNormalIsStandardNormal) {
  double sum = 0, sum2 = 0, within1 = 0, within2 = 0;
  const int n = 1000000;
  for (int k = 0; k < n; ++k) {
    const double x = pixel_normal(3, k / 1000, k % 1000);
    sum += x;
    sum2 += x * x;
    within1 += std::abs(x) < 1.0;
    within2 += std::abs(x) < 2.0;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.005);
  EXPECT_NEAR(sum2 / n, 1.0, 0.005);
  EXPECT_NEAR(within1 / n, 0.682689, 0.002);
  EXPECT_NEAR(within2 / n, 0.954500, 0.001);
  // Counter-based: a pure function of (seed, frame, pixel).
  EXPECT_EQ(pixel_normal(5, 6, 7), pixel_normal(5, 6, 7));
  EXPECT_NE(pixel_normal(5, 6, 7), pixel_normal(5, 7, 6));
  EXPECT_NE(pixel_normal(5, 6, 7), pixel_normal(6, 6, 7));
}

TEST(DepthSimulator, SeededNoiseIsDeterministic) {
  const CameraProfile cam = kinect();
  const DepthSimulator sim(box_room(kW, kD, kH, 2), cam);
  const Pose3D pose =
      optical_pose({2.2, 1.7, 1.3}, 35.0 * kPi / 180, 12.0 * kPi / 180);
  const DepthImage a = sim.render(pose, {true, 42, 3});
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const DepthImage single = sim.render(pose, {true, 42, 3});
  omp_set_num_threads(threads);
  EXPECT_EQ(a.raw, single.raw) << "thread count changed the image";
  EXPECT_EQ(a.raw, sim.render(pose, {true, 42, 3}).raw);

  const DepthImage exact = sim.render(pose, {});
  // Of the valid pixels, the share that differs from `a`.
  auto differing = [&](const DepthImage& b) {
    std::size_t n = 0, valid = 0;
    for (std::size_t k = 0; k < a.raw.size(); ++k) {
      valid += a.raw[k] != 0;
      n += a.raw[k] != 0 && a.raw[k] != b.raw[k];
    }
    return static_cast<double>(n) / valid;
  };
  // Other seed, other frame: nearly all pixels change (a few stay equal by
  // chance of the 0.2 mm steps, sigma >= 1.2 mm = 6 steps); no noise: the
  // exact image.
  EXPECT_GT(differing(sim.render(pose, {true, 43, 3})), 0.9);
  EXPECT_GT(differing(sim.render(pose, {true, 42, 4})), 0.9);
  EXPECT_GT(differing(exact), 0.9);
  EXPECT_EQ(exact.raw, sim.render(pose, {false, 42, 3}).raw);
  // A profile without noise ignores enabled noise.
  CameraProfile quiet = cam;
  quiet.noise = DepthNoise{};
  EXPECT_EQ(DepthSimulator(box_room(kW, kD, kH, 2), quiet)
                .render(pose, {true, 42, 3})
                .raw,
            exact.raw);
}

TEST(DepthSimulator, RejectsBadMeshes) {
  const CameraProfile cam = kinect();
  EXPECT_THROW(DepthSimulator(TriangleMesh{}, cam), Error);
  TriangleMesh bad = box_room(1, 1, 1);
  bad.triangles.back()[2] = static_cast<int>(bad.vertices.size());
  try {
    DepthSimulator sim(bad, cam);
    FAIL() << "accepted an index out of range";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos)
        << e.what();
  }
  TriangleMesh nan = box_room(1, 1, 1);
  nan.vertices[0].x() = std::nanf("");
  EXPECT_THROW(DepthSimulator(nan, cam), Error);
}

}  // namespace
}  // namespace ts
