// Ground-truth surface voxels and coverage (eval/coverage.h) on a tiny
// analytic scene: a 2 m x 1.5 m box room whose walls lie on voxel centres,
// so every count is known by hand, plus a sealed box outside it whose faces
// no sensor in the room can see. Coverage of hand-made OctoMaps against the
// hand counts and against a brute-force reference of the tolerance rule.

#include "eval/coverage.h"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <set>
#include <tuple>

#include "core/error.h"
#include "io/floor_map.h"
#include "sim/scene_gen.h"
#include "sim/sim_scenes.h"

namespace ts {
namespace {

using V = Eigen::Vector3d;
constexpr double kRes = 0.05;

// Walls at x = 0.025, 2.025 and y = 0.025, 1.525 (voxel centres: lattice
// columns i = 0, 40 and rows j = 0, 30), 2.5 m high, with a floor at z = 0.
TriangleMesh room() {
  TriangleMesh m = testing::box_room(2.0, 1.5, 2.5, 2);
  for (Eigen::Vector3f& v : m.vertices) v += Eigen::Vector3f(0.025f, 0.025f, 0);
  return m;
}

// A closed 0.5 m x 0.5 m enclosure beyond the room's x = 2.025 wall.
TriangleMesh sealed_box() {
  TriangleMesh m = testing::box_room(0.5, 0.5, 2.5, 1);
  for (Eigen::Vector3f& v : m.vertices) v += Eigen::Vector3f(2.525f, 0.525f, 0);
  return m;
}

SurfaceVoxelOptions options() {
  SurfaceVoxelOptions o;
  o.resolution = kRes;
  o.epsilon = 0.05;
  o.robot_height = 1.5;  // band layers k = 1..29
  o.start = Eigen::Vector2d(1.0, 0.75);
  return o;
}

using Key = std::tuple<int, int, int>;

octomap::OcTree map_with(const std::vector<Eigen::Vector3i>& occupied,
                         const std::vector<Eigen::Vector3i>& free = {}) {
  octomap::OcTree tree(kRes);
  for (const Eigen::Vector3i& v : occupied)
    tree.updateNode(
        octomap::OcTreeKey(v.x() + 32768, v.y() + 32768, v.z() + 32768), 2.0f);
  for (const Eigen::Vector3i& v : free)
    tree.updateNode(
        octomap::OcTreeKey(v.x() + 32768, v.y() + 32768, v.z() + 32768), -2.0f);
  return tree;
}

// The coverage rule by brute force over the marked voxels.
std::size_t brute_force(const GroundTruthSurface& gt,
                        const std::vector<Eigen::Vector3i>& occupied, int tol) {
  std::size_t n = 0;
  for (const Eigen::Vector3i& g : gt.voxels) {
    bool seen = false;
    for (const Eigen::Vector3i& o : occupied)
      seen = seen || (g - o).cwiseAbs().maxCoeff() <= tol;
    n += seen;
  }
  return n;
}

TEST(GroundTruthSurface, BoxRoomCountsByHand) {
  const GroundTruthSurface gt = ground_truth_surface(room(), options());
  // Per layer the wall ring is 41 + 41 + 29 + 29 = 140 voxels; the four
  // corner columns touch no free voxel face-on, leaving 2 * 39 + 2 * 29.
  EXPECT_EQ(gt.surface_voxels_in_band, 140u * 29u);
  EXPECT_EQ(gt.voxels.size(), 136u * 29u);
  EXPECT_EQ(gt.free_voxels_reached, 39u * 29u * 29u);
  for (const Eigen::Vector3i& v : gt.voxels) {
    EXPECT_TRUE(v.z() >= 1 && v.z() <= 29);
    EXPECT_TRUE(v.x() == 0 || v.x() == 40 || v.y() == 0 || v.y() == 30);
  }
  EXPECT_TRUE(
      std::is_sorted(gt.voxels.begin(), gt.voxels.end(),
                     [](const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
                       return std::lexicographical_compare(
                           a.data(), a.data() + 3, b.data(), b.data() + 3);
                     }));

  // The sealed box adds surface in the band but nothing visible.
  TriangleMesh both = room();
  both.append(sealed_box());
  const GroundTruthSurface gt2 = ground_truth_surface(both, options());
  EXPECT_GT(gt2.surface_voxels_in_band, gt.surface_voxels_in_band);
  EXPECT_EQ(gt2.voxels, gt.voxels);

  // A lower robot: fewer layers (k = 1..19 for 1.0 m).
  SurfaceVoxelOptions low = options();
  low.robot_height = 1.0;
  EXPECT_EQ(ground_truth_surface(room(), low).voxels.size(), 136u * 19u);
}

TEST(Coverage, HandMadeMapsAgainstHandCountsAndBruteForce) {
  const GroundTruthSurface gt = ground_truth_surface(room(), options());
  // Exactly the visible voxels of the x = 0.025 wall.
  std::vector<Eigen::Vector3i> wall;
  for (int k = 1; k <= 29; ++k)
    for (int j = 1; j <= 29; ++j) wall.emplace_back(0, j, k);
  const CoverageCount exact = surface_coverage(map_with(wall), gt, 0);
  EXPECT_EQ(exact.observed, 29u * 29u);
  EXPECT_EQ(exact.total, 136u * 29u);
  EXPECT_DOUBLE_EQ(exact.rate(), 29.0 * 29.0 / (136.0 * 29.0));

  // The y = 0.025 wall's hits one voxel into the room (j = 1): found only
  // with the tolerance, which then also reaches the x-walls' voxels at
  // j = 1 and 2 (Chebyshev distance 1 from (1, 1, k) and (39, 1, k)).
  std::vector<Eigen::Vector3i> shifted, far;
  for (int k = 1; k <= 29; ++k)
    for (int i = 1; i <= 39; ++i) {
      shifted.emplace_back(i, 1, k);
      far.emplace_back(i, 2, k);
    }
  const octomap::OcTree m1 = map_with(shifted);
  EXPECT_EQ(surface_coverage(m1, gt, 0).observed, 0u);
  EXPECT_EQ(surface_coverage(m1, gt, 1).observed, 39u * 29u + 4u * 29u);
  EXPECT_EQ(surface_coverage(m1, gt, 1).observed, brute_force(gt, shifted, 1));
  // Two voxels into the room: the y-wall is out of reach of the default
  // tolerance; only the x-walls' voxels at j = 1..3 are within one voxel.
  EXPECT_EQ(surface_coverage(map_with(far), gt, 1).observed, 6u * 29u);
  EXPECT_EQ(surface_coverage(map_with(far), gt, 2).observed,
            brute_force(gt, far, 2));

  // Free (observed empty) voxels on the wall do not count.
  EXPECT_EQ(surface_coverage(map_with({}, wall), gt, 1).observed, 0u);

  // Everything: full coverage; the map's resolution must match.
  EXPECT_EQ(surface_coverage(map_with(gt.voxels), gt, 0).rate(), 1.0);
  octomap::OcTree coarse(0.1);
  EXPECT_THROW(surface_coverage(coarse, gt, 1), Error);
  EXPECT_THROW(surface_coverage(m1, gt, -1), Error);
}

TEST(GroundTruthSurface, RejectsBadInput) {
  SurfaceVoxelOptions o = options();
  o.start = Eigen::Vector2d(5.0, 0.75);  // outside the room's mesh
  EXPECT_THROW(ground_truth_surface(room(), o), Error);
  o = options();
  o.epsilon = 1.5;
  EXPECT_THROW(ground_truth_surface(room(), o), Error);
  o = options();
  o.resolution = 0.0;
  EXPECT_THROW(ground_truth_surface(room(), o), Error);
  EXPECT_THROW(ground_truth_surface(TriangleMesh{}, options()), Error);
}

}  // namespace
}  // namespace ts

namespace ts {
namespace {

// Against scene-gen's independent ground truth: on a furnished `small`
// scene, every ground-truth surface voxel stands over (within one cell of)
// an occupied cell of the scene's floor map, and every occupied cell that
// borders a free cell reachable from the start has a surface voxel over it
// (within one cell): the voxels are the obstacles' faces towards the room.
TEST(GroundTruthSurface, AgreesWithTheSceneFloorMap) {
  SceneOptions so;
  so.seed = 2;
  const Scene scene = generate_scene(ScenePreset::kSmall, so);
  SurfaceVoxelOptions o;
  o.resolution = so.resolution;
  o.epsilon = so.epsilon;
  o.robot_height = so.robot_height;
  o.start = scene.info.start.position();
  const GroundTruthSurface gt = ground_truth_surface(scene.mesh, o);
  ASSERT_GT(gt.voxels.size(), 1000u);
  const Grid2D<std::int8_t>& map = scene.floor_map.cells;
  auto near = [&](const Eigen::Vector2d& p, std::int8_t value) {
    const Eigen::Vector2i c = map.world_to_cell(p);
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di)
        if (map.inside(c.x() + di, c.y() + dj) &&
            map.at(c.x() + di, c.y() + dj) == value)
          return true;
    return false;
  };
  std::set<std::pair<int, int>> columns;
  for (const Eigen::Vector3i& v : gt.voxels) {
    const Eigen::Vector2d centre((v.x() + 0.5) * kRes, (v.y() + 0.5) * kRes);
    EXPECT_TRUE(near(centre, kCellOccupied)) << v.transpose();
    columns.insert({v.x(), v.y()});
  }
  // Occupied cells with a free 4-neighbour: a voxel column within a cell.
  std::size_t border = 0, matched = 0;
  for (int j = 0; j < map.height(); ++j)
    for (int i = 0; i < map.width(); ++i) {
      if (map.at(i, j) != kCellOccupied) continue;
      bool borders_free = false;
      for (const auto& d : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
        borders_free =
            borders_free || (map.inside(i + d.first, j + d.second) &&
                             map.at(i + d.first, j + d.second) == kCellFree);
      if (!borders_free) continue;
      ++border;
      const Eigen::Vector2d c = map.cell_center(i, j);
      const int vi = static_cast<int>(std::floor(c.x() / kRes));
      const int vj = static_cast<int>(std::floor(c.y() / kRes));
      bool found = false;
      for (int dj = -1; dj <= 1 && !found; ++dj)
        for (int di = -1; di <= 1 && !found; ++di)
          found = columns.count({vi + di, vj + dj}) > 0;
      matched += found;
    }
  ASSERT_GT(border, 100u);
  EXPECT_EQ(matched, border);
}

}  // namespace
}  // namespace ts
