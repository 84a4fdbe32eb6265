// Which ground-truth voxels the robot's camera can see (eval/observable.h)
// on an analytic scene: the 2 m x 1.5 m box room of coverage_test (walls on
// voxel centres) with a solid block standing in it. The answer for the
// room's wall voxels is computed independently here: a voxel is seen when
// some camera centre of rule 2 has one of the voxel's 9 target points in
// range and within the elevation window, and the ray towards it meets the
// wall's plane inside the voxel with a segment that misses the block (the
// room is convex, so the block is the only occluder). The TurtleBot's level
// camera at 0.30 m sees no wall voxel whose elevation exceeds half the
// vertical field of view from every centre: the top layers of the walls.

#include "eval/observable.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "io/camera_profile.h"
#include "io/robot_profile.h"
#include "plan/route_plan.h"
#include "sim/sim_scenes.h"

namespace ts {
namespace {

using V = Eigen::Vector3d;
constexpr double kRes = 0.05;
// The block: x in [0.8, 1.2], y in [0.3, 0.7], z in [0, 0.6].
const V kBlockLo(0.8, 0.3, 0.0), kBlockHi(1.2, 0.7, 0.6);

TriangleMesh block() {
  const V d = kBlockHi - kBlockLo;
  TriangleMesh m;
  const V x(d.x(), 0, 0), y(0, d.y(), 0), z(0, 0, d.z());
  m.append(testing::grid_rectangle(kBlockLo, x, z, 1));
  m.append(testing::grid_rectangle(kBlockLo + y, x, z, 1));
  m.append(testing::grid_rectangle(kBlockLo, y, z, 1));
  m.append(testing::grid_rectangle(kBlockLo + x, y, z, 1));
  m.append(testing::grid_rectangle(kBlockLo + z, x, y, 1));
  return m;
}

TriangleMesh scene() {
  TriangleMesh m = testing::box_room(2.0, 1.5, 2.5, 2);
  m.append(block());
  for (Eigen::Vector3f& v : m.vertices) v += Eigen::Vector3f(0.025f, 0.025f, 0);
  return m;
}

// The floor map: the walls' cells (columns 0 and 40, rows 0 and 30) and
// the block's cells occupied, the rest of the room free.
FloorMap floor_map() {
  GridGeometry g;
  g.resolution = kRes;
  g.width = 41;
  g.height = 31;
  FloorMap map = make_floor_map(g, kCellFree);
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      const Eigen::Vector2d c = map.cells.cell_center(i, j);
      const bool wall = i == 0 || i == 40 || j == 0 || j == 30;
      const bool in_block = c.x() > kBlockLo.x() + 0.025 &&
                            c.x() < kBlockHi.x() + 0.025 &&
                            c.y() > kBlockLo.y() + 0.025 &&
                            c.y() < kBlockHi.y() + 0.025;
      if (wall || in_block) map.cells.at(i, j) = kCellOccupied;
    }
  return map;
}

// Does the open segment a -> b pass through the block's interior?
bool blocked(const V& a, const V& b) {
  const V lo = kBlockLo + V(0.025, 0.025, 0), hi = kBlockHi + V(0.025, 0.025, 0);
  double t0 = 0.0, t1 = 1.0;
  const V d = b - a;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (a[k] <= lo[k] || a[k] >= hi[k]) return false;
      continue;
    }
    double u = (lo[k] - a[k]) / d[k], w = (hi[k] - a[k]) / d[k];
    if (u > w) std::swap(u, w);
    t0 = std::max(t0, u);
    t1 = std::min(t1, w);
  }
  return t0 < t1 - 1e-9;
}

GroundTruthSurface truth() {
  SurfaceVoxelOptions o;
  o.resolution = kRes;
  o.robot_height = 1.5;
  o.start = Eigen::Vector2d(1.6, 1.1);
  return ground_truth_surface(scene(), o);
}

TEST(Observable, TurtleBotWallsAgreeWithTheGeometry) {
  const GroundTruthSurface gt = truth();
  const RobotProfile robot = load_robot_profile("turtlebot");
  const CameraProfile camera = load_camera_profile(robot.camera);
  ObservableOptions o;
  const Observability seen = observable_voxels(
      scene(), gt, floor_map(), robot, camera, {1.6, 1.1}, o);
  ASSERT_EQ(seen.observable.size(), gt.voxels.size());
  EXPECT_GT(seen.base_positions, 4u);
  EXPECT_EQ(seen.camera_centres, seen.base_positions);  // fixed camera

  // The same centres (rule 1 via the plan module's reachable space, rule 2
  // for a fixed camera) and rule 3 by plain geometry.
  const FloorMap map = floor_map();
  const ContactTest contact(map, robot.base_radius);
  const ReachableSpace reach(map, contact, {1.6, 1.1});
  std::vector<V> centres;
  for (int j = 0; j < map.cells.height(); ++j)
    for (int i = 0; i < map.cells.width(); ++i)
      if (reach.cells().at(i, j) && i % 5 == 0 && j % 5 == 0) {
        const Eigen::Vector2d c = map.cells.cell_center(i, j);
        centres.emplace_back(c.x(), c.y(), robot.mount.position.z());
      }
  ASSERT_EQ(centres.size(), seen.base_positions);
  const double half_vfov =
      std::atan(0.5 * camera.intrinsics.height / camera.intrinsics.fy);
  int walls = 0, walls_seen = 0, top_seen = 0, block_hidden = 0;
  for (std::size_t q = 0; q < gt.voxels.size(); ++q) {
    const Eigen::Vector3i& v = gt.voxels[q];
    const bool wall = v.x() == 0 || v.x() == 40 || v.y() == 0 || v.y() == 30;
    if (!wall) continue;
    const V p = (v.cast<double>().array() + 0.5).matrix() * kRes;
    // The wall's plane: the coordinate axis and value of its voxels.
    const int axis = v.x() == 0 || v.x() == 40 ? 0 : 1;
    const double plane = p[axis];
    const V lo = p - V::Constant(0.5 * kRes + 1e-4);
    const V hi = p + V::Constant(0.5 * kRes + 1e-4);
    bool expect = false;
    bool hidden_by_block = false;
    std::vector<V> targets = {p};
    for (int k = 0; k < 8; ++k)
      targets.push_back(p + 0.25 * kRes * V(k & 1 ? 1 : -1, k & 2 ? 1 : -1,
                                            k & 4 ? 1 : -1));
    for (const V& target : targets) {
      for (const V& c : centres) {
        const V to = target - c;
        const double d = to.norm();
        if (d < camera.intrinsics.min_range ||
            d > camera.intrinsics.max_range)
          continue;
        if (std::abs(std::asin(to.z() / d)) > half_vfov) continue;
        // Where the ray meets the wall's plane (the convex room's first
        // surface along it, unless the block is in the way).
        const V hit = c + to * ((plane - c[axis]) / to[axis]);
        if (!((hit.array() >= lo.array()).all() &&
              (hit.array() <= hi.array()).all()))
          continue;
        if (blocked(c, hit)) {
          hidden_by_block = true;
          continue;
        }
        expect = true;
        break;
      }
      if (expect) break;
    }
    ++walls;
    walls_seen += expect;
    EXPECT_EQ(seen.observable[q] != 0, expect)
        << "voxel " << v.transpose() << " at " << p.transpose();
    if (expect && v.z() >= 20) ++top_seen;
    if (!expect && hidden_by_block) ++block_hidden;
  }
  // Some wall voxels seen, the top of the walls not: a level camera at
  // 0.30 m sees up to 0.30 + D tan(vfov / 2) at horizontal distance D, and
  // no centre is farther than D_max from any voxel of the room.
  EXPECT_GT(walls_seen, walls / 4);
  EXPECT_LT(walls_seen, walls);
  double d_max = 0.0;
  for (const V& c : centres)
    for (const Eigen::Vector3i& v : gt.voxels)
      d_max = std::max(
          d_max, ((v.head<2>().cast<double>().array() + 0.5).matrix() * kRes -
                  c.head<2>())
                     .norm());
  const double z_max = robot.mount.position.z() + d_max * std::tan(half_vfov);
  int above = 0;
  for (std::size_t q = 0; q < gt.voxels.size(); ++q)
    if ((gt.voxels[q].z() + 0.25) * kRes > z_max) {  // its lowest target
      ++above;
      EXPECT_EQ(seen.observable[q], 0);
    }
  EXPECT_GT(above, 100);   // the band reaches 1.5 m, z_max ~1.3 m
  EXPECT_GT(top_seen, 0);  // layers 20 and up from the far side
  // The block hides some wall voxels from every centre that could see them.
  EXPECT_GT(block_hidden, 0);
  // The block's top (z = 0.6 m, above the camera) faces up: never seen.
  for (std::size_t q = 0; q < gt.voxels.size(); ++q) {
    const Eigen::Vector3i& v = gt.voxels[q];
    if (v.z() == 12 && v.x() > 17 && v.x() < 24 && v.y() > 7 && v.y() < 14) {
      EXPECT_EQ(seen.observable[q], 0) << v.transpose();
    }
  }
}

TEST(Observable, FetchSeesMoreAndTheCountsAddUp) {
  const GroundTruthSurface gt = truth();
  const RobotProfile fetch = load_robot_profile("fetch");
  const RobotProfile turtle = load_robot_profile("turtlebot");
  const CameraProfile camera = load_camera_profile(fetch.camera);
  const Observability f = observable_voxels(scene(), gt, floor_map(), fetch,
                                            camera, {1.6, 1.1}, {});
  const Observability t = observable_voxels(scene(), gt, floor_map(), turtle,
                                            camera, {1.6, 1.1}, {});
  // The arm's heights up to 1.5 m and its 60 degrees of downward pitch see
  // the walls' upper layers and the block's top.
  EXPECT_GT(f.observable_voxels, t.observable_voxels);
  EXPECT_GT(f.camera_centres, f.base_positions);
  std::size_t n = 0;
  for (std::uint8_t b : f.observable) n += b;
  EXPECT_EQ(n, f.observable_voxels);
  // The strict count over observable voxels: all strict-observed voxels
  // that are observable, over the observable ones.
  std::vector<VoxelState> states(gt.voxels.size(), VoxelState::kMissedUnknown);
  std::size_t strict_seen = 0;
  for (std::size_t q = 0; q < states.size(); q += 3) {
    states[q] = VoxelState::kStrict;
    strict_seen += f.observable[q];
  }
  const CoverageCount c = observable_coverage(states, f);
  EXPECT_EQ(c.total, f.observable_voxels);
  EXPECT_EQ(c.observed, strict_seen);
  // Deterministic, and bad options are refused.
  const Observability again = observable_voxels(scene(), gt, floor_map(),
                                                fetch, camera, {1.6, 1.1}, {});
  EXPECT_EQ(again.observable, f.observable);
  ObservableOptions bad;
  bad.base_spacing = 0.0;
  EXPECT_THROW(observable_voxels(scene(), gt, floor_map(), fetch, camera,
                                 {1.6, 1.1}, bad),
               Error);
  EXPECT_THROW(observable_voxels(scene(), gt, floor_map(), fetch, camera,
                                 {0.03, 0.03}, {}),
               Error);  // the disc cannot stand in the corner
}

}  // namespace
}  // namespace ts
