// Floor estimation (map/floor_estimate.h): synthetic voxel sets with a
// tilted noisy floor, a larger ceiling and a table top (the lowest large
// plane wins); simulated Kinect scans with noise of a room with a table,
// level and with a tilt applied to the floor frame; the real ICL-NUIM frames
// with tilts of a few degrees applied to their poses (recovered to <= 0.5
// degrees); a map without a floor.

#include "map/floor_estimate.h"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "core/error.h"
#include "io/camera_profile.h"
#include "io/robot_profile.h"
#include "io/scan_log.h"
#include "map/map_build.h"
#include "sim/depth_sim.h"
#include "sim/sim_scenes.h"
#include "support/test_support.h"

namespace ts {
namespace {

using testing::kPi;

double deg(double rad) { return rad * 180.0 / kPi; }
double rad(double deg) { return deg * kPi / 180.0; }

// Angle between two directions, degrees.
double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return deg(
      std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)));
}

// The centres of the 0.05 m voxels hit by `points` (one per voxel), as the
// occupied voxels of a map would be.
std::vector<Eigen::Vector3d> voxelise(const std::vector<Eigen::Vector3d>& p) {
  octomap::OcTree tree(0.05);
  for (const Eigen::Vector3d& q : p) tree.updateNode(q.x(), q.y(), q.z(), true);
  return occupied_voxel_centres(tree);
}

// A 6 x 5 m room: the floor through (3, 2.5, 0) with normal `up`, Gaussian
// noise `sigma` (m) along z; a ceiling at 2.6 m over the whole room and
// beyond it (larger than the floor); a 1.2 x 0.8 m table top at 0.75 m;
// four walls. Samples every 2.5 cm.
std::vector<Eigen::Vector3d> room_points(const Eigen::Vector3d& up,
                                         double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<Eigen::Vector3d> p;
  const Eigen::Vector3d c(3, 2.5, 0);
  const double s = 0.025;
  for (double x = 0; x <= 6; x += s)
    for (double y = 0; y <= 5; y += s) {
      // Floor: z with (p - c) . up = 0, plus noise; the table hides some.
      const bool under_table = x > 2 && x < 3.2 && y > 2 && y < 2.8;
      if (!under_table) {
        const double z =
            c.z() - (up.x() * (x - c.x()) + up.y() * (y - c.y())) / up.z();
        p.emplace_back(x, y, z + noise(rng));
      }
    }
  for (double x = -0.5; x <= 6.5; x += s)
    for (double y = -0.5; y <= 5.5; y += s) p.emplace_back(x, y, 2.6);
  for (double x = 2; x <= 3.2; x += s)
    for (double y = 2; y <= 2.8; y += s) p.emplace_back(x, y, 0.75);
  for (double z = 0.1; z <= 2.5; z += s) {
    for (double x = 0; x <= 6; x += s) {
      p.emplace_back(x, -0.05, z);
      p.emplace_back(x, 5.05, z);
    }
    for (double y = 0; y <= 5; y += s) {
      p.emplace_back(-0.05, y, z);
      p.emplace_back(6.05, y, z);
    }
  }
  return p;
}

TEST(FloorEstimate, LowestLargePlaneOfATiltedNoisyRoom) {
  // 3 degrees about an axis at 30 degrees from x.
  const Eigen::Vector3d axis(std::cos(rad(30)), std::sin(rad(30)), 0);
  const Eigen::Vector3d up =
      Eigen::AngleAxisd(rad(3.0), axis) * Eigen::Vector3d::UnitZ();
  const std::vector<Eigen::Vector3d> pts = voxelise(room_points(up, 0.01, 7));
  const FloorEstimate e = estimate_floor(pts, 0.05);
  EXPECT_NEAR(e.tilt_deg, 3.0, 0.5);
  EXPECT_LT(angle_deg(e.normal, up), 0.5);
  // Ceiling and floor at least (the table top shares its plane with a
  // slice of the walls, which is no surface).
  EXPECT_GE(e.planes, 2);
  // The floor, not the larger ceiling or the table: through (3, 2.5, 0).
  EXPECT_NEAR(e.normal.dot(Eigen::Vector3d(3, 2.5, 0) - e.centroid), 0.0, 0.03);
  EXPECT_LT(e.plane_z, 0.3);
  // A 3-degree floor 6 x 5 m spans about tan(3) * 6.3 = 0.33 m of height:
  // the spread covers it and epsilon follows.
  EXPECT_GT(e.spread, 0.25);
  EXPECT_LT(e.spread, 0.45);
  EXPECT_NEAR(e.suggested_epsilon(0.05), e.spread + 0.05, 1e-6);
  // floor_z is the bottom of the lowest floor voxels: below the plane at
  // the room's low corner, not below the lowest voxel.
  double lowest = 1e9;
  for (const Eigen::Vector3d& q : pts) lowest = std::min(lowest, q.z());
  EXPECT_GE(e.floor_z, lowest - 0.025 - 1e-9);
  EXPECT_LT(e.residual_rms, 0.03);
  EXPECT_GT(e.inliers, 5000u);
  EXPECT_EQ(e.points, pts.size());

  // Deterministic: the same numbers again.
  const FloorEstimate again = estimate_floor(pts, 0.05);
  EXPECT_EQ(again.normal, e.normal);
  EXPECT_EQ(again.floor_z, e.floor_z);
  EXPECT_EQ(again.inliers, e.inliers);
}

TEST(FloorEstimate, LevelNoisyFloorGivesItsSpread) {
  // Level, sigma = 2 cm: the floor voxels spread over about +-2 sigma.
  const std::vector<Eigen::Vector3d> pts =
      voxelise(room_points(Eigen::Vector3d::UnitZ(), 0.02, 3));
  const FloorEstimate e = estimate_floor(pts, 0.05);
  EXPECT_LT(e.tilt_deg, 0.3);
  EXPECT_NEAR(e.plane_z, 0.0, 0.02);
  EXPECT_NEAR(e.floor_z, -0.075, 0.051);  // bottom of the z = -0.05 voxels
  EXPECT_GE(e.spread, 0.05);
  EXPECT_LE(e.spread, 0.15 + 1e-9);
  EXPECT_GE(e.suggested_epsilon(0.05), 0.1);
  // Never below the default.
  const std::vector<Eigen::Vector3d> exact =
      voxelise(room_points(Eigen::Vector3d::UnitZ(), 0.0, 3));
  const FloorEstimate f = estimate_floor(exact, 0.05);
  EXPECT_EQ(f.spread, 0.0);
  EXPECT_EQ(f.suggested_epsilon(0.05), 0.05);
  EXPECT_NEAR(f.floor_z, 0.0, 1e-9);  // the z = 0.025 voxels' bottom
}

TEST(FloorEstimate, NoFloorIsAnError) {
  std::vector<Eigen::Vector3d> walls;
  for (double z = 0; z <= 2; z += 0.05)
    for (double x = 0; x <= 4; x += 0.05) walls.emplace_back(x, 0, z);
  try {
    estimate_floor(walls, 0.05, {}, "map.ot");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "map.ot");
    EXPECT_NE(e.message().find("no floor found"), std::string::npos)
        << e.message();
  }
  FloorEstimateOptions bad;
  bad.max_tilt_deg = 60;
  EXPECT_THROW(estimate_floor(walls, 0.05, bad), Error);
  EXPECT_THROW(estimate_floor(walls, 0.0), Error);
}

// Kinect v1 scans with its noise of a 5 x 4 m box room (2.5 m walls, no
// ceiling) with a 1.2 x 0.8 m table top at 0.75 m, inserted into a 0.05 m
// OcTree in a floor frame tilted by `tilt_deg` about x.
octomap::OcTree simulated_map(double tilt_deg) {
  TriangleMesh room = testing::box_room(5, 4, 2.5, 4);
  const TriangleMesh table =
      testing::grid_rectangle({2, 1.6, 0.75}, {1.2, 0, 0}, {0, 0.8, 0}, 2);
  const int base = static_cast<int>(room.vertices.size());
  room.vertices.insert(room.vertices.end(), table.vertices.begin(),
                       table.vertices.end());
  for (const auto& t : table.triangles)
    room.triangles.emplace_back(t[0] + base, t[1] + base, t[2] + base);
  const CameraProfile cam = load_camera_profile("kinect-v1");
  const DepthSimulator sim(room, cam);
  Eigen::Isometry3d world_to_floor = Eigen::Isometry3d::Identity();
  world_to_floor.linear() =
      Eigen::AngleAxisd(rad(tilt_deg), Eigen::Vector3d::UnitX())
          .toRotationMatrix();
  octomap::OcTree tree(0.05);
  std::size_t f = 0;
  for (const Eigen::Vector3d& at :
       {Eigen::Vector3d(1.5, 1.5, 1.2), Eigen::Vector3d(3.5, 2.5, 1.2)})
    for (int k = 0; k < 8; ++k) {
      const Pose3D pose = optical_pose(at, k * 2 * kPi / 8, 0.6);
      const DepthImage d = sim.render(pose, {true, 5, f++});
      insert_frame(tree, depth_points(d, cam.intrinsics, 2, "sim"),
                   world_to_floor * pose.isometry(), cam.intrinsics.max_range);
    }
  tree.updateInnerOccupancy();
  tree.prune();
  return tree;
}

TEST(FloorEstimate, SimulatedNoisyScans) {
  const octomap::OcTree level = simulated_map(0.0);
  const FloorEstimate e = estimate_floor(level);
  EXPECT_LT(e.tilt_deg, 0.5);
  EXPECT_NEAR(e.plane_z, 0.0, 0.03);  // the floor, not the table at 0.75
  EXPECT_NEAR(e.floor_z, 0.0, 0.06);
  EXPECT_GE(e.suggested_epsilon(0.05), 0.05);
  EXPECT_LT(e.suggested_epsilon(0.05), 0.25);

  const octomap::OcTree tilted = simulated_map(2.5);
  const FloorEstimate t = estimate_floor(tilted);
  EXPECT_NEAR(t.tilt_deg, 2.5, 0.5);
  const Eigen::Vector3d up =
      Eigen::AngleAxisd(rad(2.5), Eigen::Vector3d::UnitX()) *
      Eigen::Vector3d::UnitZ();
  EXPECT_LT(angle_deg(t.normal, up), 0.5);
}

// The tilts applied to the ICL-NUIM poses: about x, about y, diagonally.
std::vector<std::pair<Eigen::Vector3d, double>> icl_tilts() {
  return {{Eigen::Vector3d::UnitX(), 3.0},
          {Eigen::Vector3d::UnitY(), -4.0},
          {Eigen::Vector3d(1, 1, 0).normalized(), 2.0}};
}

// The ICL-NUIM living room (+y up) with the floor frame tilted by `tilt`
// after levelling: camera poses are moved by tilt * R(+y -> +z).
// Measured: the level map's floor normal is itself 0.6 deg off +z (the same
// at 2, 2.5 and 5 cm voxels), so the tilts are checked relative to it.
octomap::OcTree icl_map(const Eigen::Matrix3d& tilt) {
  ScanLogOptions lo;
  lo.intrinsics = load_camera_intrinsics("icl-nuim");
  const ScanLog log = ScanLog::open(testing::data_path("real/icl_nuim_5"), lo);
  MapBuildOptions o;
  o.stride = 2;
  // 2 cm voxels: the five frames see only ~2 m^2 of floor, about 1.5 m
  // across, over which 0.5 degrees change the height by 1.3 cm, a quarter
  // of a default 5 cm voxel; the tilt resolution of a voxel fit scales with
  // the voxel size over the floor's extent.
  o.octree.resolution = 0.02;
  o.has_world_to_floor = true;
  Eigen::Isometry3d w2f = Eigen::Isometry3d::Identity();
  w2f.linear() = tilt * up_axis_rotation("+y");
  o.world_to_floor = Pose3D::from_isometry(w2f);
  octomap::OcTree tree(o.octree.resolution);
  insert_scans(log, o, tree);
  return tree;
}

TEST(FloorEstimate, IclNuimTiltsAreRecovered) {
  const FloorEstimate level =
      estimate_floor(icl_map(Eigen::Matrix3d::Identity()));
  // The room's own floor, levelled by "+y up", is close to horizontal.
  EXPECT_LT(level.tilt_deg, 1.5);
  for (const auto& [axis, degrees] : icl_tilts()) {
    const Eigen::Matrix3d r =
        Eigen::AngleAxisd(rad(degrees), axis).toRotationMatrix();
    const FloorEstimate e = estimate_floor(icl_map(r));
    // The tilted map's floor normal is the level one turned by the tilt.
    const Eigen::Vector3d expected = r * level.normal;
    EXPECT_LT(angle_deg(e.normal, expected), 0.5) << degrees << " deg";
    EXPECT_NEAR(e.tilt_deg, angle_deg(expected, Eigen::Vector3d::UnitZ()), 0.5)
        << degrees << " deg";
  }
}

// map-build --level on the ICL-NUIM frames: the floor plane is fitted to the
// scans' points (not voxels), so a tilt applied to the poses is recovered
// at the default 5 cm resolution, and the levelled frame is the same for
// every applied tilt.
TEST(FloorEstimate, LevelledIclNuimMapsAgree) {
  ScanLogOptions lo;
  lo.intrinsics = load_camera_intrinsics("icl-nuim");
  const ScanLog log = ScanLog::open(testing::data_path("real/icl_nuim_5"), lo);
  auto level = [&](const Eigen::Matrix3d& tilt, MapBuildSummary& s) {
    MapBuildOptions o;
    o.has_world_to_floor = true;
    Eigen::Isometry3d w2f = Eigen::Isometry3d::Identity();
    w2f.linear() = tilt * up_axis_rotation("+y");
    o.world_to_floor = Pose3D::from_isometry(w2f);
    return level_world_to_floor(log, o, s);
  };
  MapBuildSummary s0;
  const Eigen::Isometry3d l0 = level(Eigen::Matrix3d::Identity(), s0);
  EXPECT_TRUE(s0.levelled);
  EXPECT_LT(s0.level_tilt_deg, 1.5);
  EXPECT_LT(s0.level_floor_z, -0.8);  // the floor lies below the cameras
  // The world's floor normal, as the levelled frame sees it: +z.
  const Eigen::Vector3d n0 = s0.level_normal;
  for (const auto& [axis, degrees] : icl_tilts()) {
    const Eigen::Matrix3d r =
        Eigen::AngleAxisd(rad(degrees), axis).toRotationMatrix();
    MapBuildSummary s;
    const Eigen::Isometry3d l = level(r, s);
    EXPECT_LT(angle_deg(s.level_normal, r * n0), 0.5) << degrees << " deg";
    EXPECT_NEAR(s.level_tilt_deg, angle_deg(r * n0, Eigen::Vector3d::UnitZ()),
                0.5)
        << degrees << " deg";
    // Both levelled frames put the world's vertical on +z.
    const Eigen::Vector3d up_world =
        l0.linear().transpose() * Eigen::Vector3d::UnitZ();
    EXPECT_LT(angle_deg(l.linear() * up_world, Eigen::Vector3d::UnitZ()), 0.5)
        << degrees << " deg";
    // ... and the floor at the same height, z = 0.
    EXPECT_NEAR((l * (l0.inverse() * Eigen::Vector3d(0.1, 0.2, 0))).z(), 0.0,
                0.03);
  }
}

}  // namespace
}  // namespace ts
