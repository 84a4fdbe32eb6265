// Floor projection (map-project): exact cells on hand-built octrees, the
// grid lattice, option validation, and the real geb079 building scan checked
// against an independent point-query implementation of the same rule.

#include "map/floor_projection.h"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>

#include "core/error.h"
#include "io/octomap_io.h"
#include "support/test_support.h"

namespace ts {
namespace {

constexpr float kOcc = 2.0f;    // log-odds of an occupied voxel (p = 0.88)
constexpr float kFree = -2.0f;  // log-odds of a free voxel (p = 0.12)

// Sets the 0.1 m voxel whose lower corner is (x, y, z) metres.
void set_voxel(octomap::OcTree& tree, double x, double y, double z,
               float log_odds) {
  tree.setNodeValue(octomap::point3d(x + 0.05, y + 0.05, z + 0.05), log_odds);
}

int count(const FloorMap& map, std::int8_t value) {
  int n = 0;
  for (std::int8_t v : map.cells.data()) n += (v == value);
  return n;
}

// The scene of the main test, 0.1 m voxels, band (0.05, 1.5]:
//  - a free slab z in [0.5, 0.6) over x, y in [0, 1);
//  - an occupied wall x in [1.0, 1.1), y in [0, 1), z in [0.2, 0.3);
//  - occupied voxels over the slab: above the robot (z [1.6, 1.7)), touching
//    the band top (z [1.5, 1.6)), on the floor (z [-0.1, 0)) -- all ignored --
//    and just inside the top (z [1.4, 1.5)) -- an obstacle;
//  - an occupied voxel under the slab (z [0.2, 0.3) at x [0.2, 0.3), y [0.6,
//    0.7)): with the one above it, occupied wins in either visiting order;
//  - an occupied voxel z in [0, 0.1) at x, y [1.5, 1.6): inside the band for
//    epsilon 0.05, touching its bottom for epsilon 0.1;
//  - a lone free voxel at x [1.8, 1.9), y [0, 0.1), and a free voxel under
//    the floor at x [1.8, 1.9), y [0.8, 0.9) (ignored).
octomap::OcTree scene() {
  octomap::OcTree tree(0.1);
  for (int a = 0; a < 10; ++a)
    for (int b = 0; b < 10; ++b) set_voxel(tree, 0.1 * a, 0.1 * b, 0.5, kFree);
  for (int b = 0; b < 10; ++b) set_voxel(tree, 1.0, 0.1 * b, 0.2, kOcc);
  set_voxel(tree, 0.3, 0.3, 1.6, kOcc);
  set_voxel(tree, 0.5, 0.5, 1.5, kOcc);
  set_voxel(tree, 0.1, 0.8, -0.1, kOcc);
  set_voxel(tree, 0.7, 0.2, 1.4, kOcc);
  set_voxel(tree, 0.2, 0.6, 0.2, kOcc);
  set_voxel(tree, 1.5, 0.5, 0.0, kOcc);
  set_voxel(tree, 1.8, 0.0, 0.5, kFree);
  set_voxel(tree, 1.8, 0.8, -0.1, kFree);
  return tree;
}

ProjectionOptions scene_options() {
  ProjectionOptions o;
  o.floor_z = 0.0;
  o.epsilon = 0.05;
  o.robot_height = 1.5;
  o.resolution = 0.05;
  o.bounds = Eigen::Vector4d(0.0, 0.0, 2.0, 1.0);
  return o;
}

TEST(FloorProjection, HandBuiltSceneGivesExactCells) {
  const octomap::OcTree tree = scene();
  const FloorMap map = project_floor(tree, scene_options());
  ASSERT_EQ(map.cells.width(), 40);
  ASSERT_EQ(map.cells.height(), 20);
  EXPECT_DOUBLE_EQ(map.cells.resolution(), 0.05);
  EXPECT_NEAR(map.cells.origin().x(), 0.0, 1e-12);
  EXPECT_NEAR(map.cells.origin().y(), 0.0, 1e-12);

  // Expected map: every 0.1 m voxel covers 2 x 2 cells of 0.05 m.
  Grid2D<std::int8_t> expected(map.cells.geometry(), kCellUnknown);
  const auto mark = [&](double x, double y, std::int8_t v) {
    const int i = static_cast<int>(std::lround(x / 0.05));
    const int j = static_cast<int>(std::lround(y / 0.05));
    for (int dj = 0; dj < 2; ++dj)
      for (int di = 0; di < 2; ++di) expected.at(i + di, j + dj) = v;
  };
  for (int a = 0; a < 10; ++a)
    for (int b = 0; b < 10; ++b) mark(0.1 * a, 0.1 * b, kCellFree);
  for (int b = 0; b < 10; ++b) mark(1.0, 0.1 * b, kCellOccupied);
  mark(0.7, 0.2, kCellOccupied);
  mark(0.2, 0.6, kCellOccupied);
  mark(1.5, 0.5, kCellOccupied);
  mark(1.8, 0.0, kCellFree);

  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 40; ++i)
      ASSERT_EQ(map.cells.at(i, j), expected.at(i, j))
          << "cell " << i << "," << j;
  // Slab minus the two obstacles over / under it, plus the lone voxel.
  EXPECT_EQ(count(map, kCellFree), 400 - 8 + 4);
  EXPECT_EQ(count(map, kCellOccupied), 40 + 4 + 4 + 4);
  EXPECT_EQ(count(map, kCellUnknown), 800 - 396 - 52);
}

TEST(FloorProjection, VoxelTouchingTheBandBottomIsFloor) {
  const octomap::OcTree tree = scene();
  ProjectionOptions o = scene_options();
  o.epsilon = 0.1;  // the voxel z in [0, 0.1) now only touches the band
  const FloorMap map = project_floor(tree, o);
  EXPECT_EQ(map.cells.at(30, 10), kCellUnknown);
  EXPECT_EQ(map.cells.at(31, 11), kCellUnknown);
  EXPECT_EQ(map.cells.at(20, 5), kCellOccupied);  // the wall stays
  EXPECT_EQ(count(map, kCellOccupied), 40 + 4 + 4);
}

TEST(FloorProjection, LowRobotIgnoresHigherObstacles) {
  const octomap::OcTree tree = scene();
  ProjectionOptions o = scene_options();
  o.robot_height = 0.25;  // band (0.05, 0.25]: walls and floor-level voxel
  const FloorMap map = project_floor(tree, o);
  EXPECT_EQ(count(map, kCellOccupied), 40 + 4 + 4);
  EXPECT_EQ(count(map, kCellFree), 0);  // the slab at 0.5 m is above the band
  EXPECT_EQ(map.cells.at(14, 4), kCellUnknown);
}

TEST(FloorProjection, RobotHeightIsMeasuredFromTheFloor) {
  // The same scene lifted by 2 m with floor_z = 2 gives the same map: the
  // band is (floor_z + epsilon, floor_z + robot_height].
  const octomap::OcTree flat = scene();
  octomap::OcTree lifted(0.1);
  for (auto it = flat.begin_leafs(); it != flat.end_leafs(); ++it)
    lifted.setNodeValue(octomap::point3d(it.getX(), it.getY(), it.getZ() + 2.0),
                        it->getLogOdds());
  ProjectionOptions o = scene_options();
  o.floor_z = 2.0;
  const FloorMap a = project_floor(flat, scene_options());
  const FloorMap b = project_floor(lifted, o);
  EXPECT_EQ(a.cells.data(), b.cells.data());
  EXPECT_EQ(count(b, kCellOccupied), 40 + 4 + 4 + 4);
}

TEST(FloorProjection, PrunedLeafCoversAllItsCells) {
  // 8 x 8 x 8 free voxels filling one depth-13 node (0.8 m cube at the
  // origin): OctoMap prunes them into a single leaf.
  octomap::OcTree tree(0.1);
  for (int a = 0; a < 8; ++a)
    for (int b = 0; b < 8; ++b)
      for (int c = 0; c < 8; ++c)
        set_voxel(tree, 0.1 * a, 0.1 * b, 0.1 * c, kFree);
  tree.prune();
  ASSERT_EQ(tree.getNumLeafNodes(), 1u);
  ASSERT_NEAR(tree.begin_leafs().getSize(), 0.8, 1e-9);

  ProjectionOptions o;
  o.bounds = Eigen::Vector4d(-0.4, -0.4, 1.2, 1.2);
  const FloorMap map = project_floor(tree, o);
  ASSERT_EQ(map.cells.width(), 32);
  ASSERT_EQ(map.cells.height(), 32);
  for (int j = 0; j < 32; ++j)
    for (int i = 0; i < 32; ++i) {
      const bool inside = i >= 8 && i < 24 && j >= 8 && j < 24;
      ASSERT_EQ(map.cells.at(i, j), inside ? kCellFree : kCellUnknown)
          << i << "," << j;
    }
}

TEST(FloorProjection, CoarseGridKeepsThinObstacles) {
  // 0.25 m cells over 0.1 m voxels: a voxel holding a cell centre marks that
  // cell; a voxel holding none marks the cell containing its own centre.
  octomap::OcTree tree(0.1);
  set_voxel(tree, 0.3, 0.3, 0.5, kOcc);  // holds centre (0.375, 0.375)
  set_voxel(tree, 0.5, 0.8, 0.5, kOcc);  // x: no centre in [0.5, 0.6)
  ProjectionOptions o;
  o.resolution = 0.25;
  o.bounds = Eigen::Vector4d(0.0, 0.0, 1.0, 1.0);
  const FloorMap map = project_floor(tree, o);
  ASSERT_EQ(map.cells.width(), 4);
  EXPECT_EQ(map.cells.at(1, 1), kCellOccupied);
  EXPECT_EQ(map.cells.at(2, 3), kCellOccupied);
  EXPECT_EQ(count(map, kCellOccupied), 2);
  EXPECT_EQ(count(map, kCellUnknown), 14);
}

TEST(FloorProjection, DefaultBoundsSnapToTheLattice) {
  octomap::OcTree tree(0.1);
  set_voxel(tree, 0.3, 0.3, 0.5, kOcc);  // bbox [0.3, 0.4]^2
  ProjectionOptions o;
  GridGeometry g = projection_grid(tree, o);
  EXPECT_EQ(g.width, 2);
  EXPECT_EQ(g.height, 2);
  EXPECT_NEAR(g.origin.x(), 0.3, 1e-12);

  // Margin 0.12: [0.18, 0.52] snaps outwards to [0.15, 0.55] = 8 cells.
  o.margin = 0.12;
  g = projection_grid(tree, o);
  EXPECT_EQ(g.width, 8);
  EXPECT_EQ(g.height, 8);
  EXPECT_NEAR(g.origin.x(), 0.15, 1e-12);
  EXPECT_NEAR(g.origin.y(), 0.15, 1e-12);

  // Explicit bounds off the lattice: origin down, far corner up.
  o.bounds = Eigen::Vector4d(-0.07, 0.03, 0.41, 0.5);
  g = projection_grid(tree, o);
  EXPECT_NEAR(g.origin.x(), -0.1, 1e-12);
  EXPECT_NEAR(g.origin.y(), 0.0, 1e-12);
  EXPECT_EQ(g.width, 11);   // [-0.1, 0.45]
  EXPECT_EQ(g.height, 10);  // [0.0, 0.5]
  // The voxel lands on the same lattice cells in both maps.
  const FloorMap m = project_floor(tree, o);
  EXPECT_EQ(m.cells.at(8, 6), kCellOccupied);  // centre 0.325 - (-0.1)
  EXPECT_EQ(count(m, kCellOccupied), 4);
}

TEST(FloorProjection, EmptyTree) {
  octomap::OcTree tree(0.1);
  ProjectionOptions o;
  EXPECT_THROW(project_floor(tree, o), Error);
  o.bounds = Eigen::Vector4d(0, 0, 1, 0.5);
  const FloorMap m = project_floor(tree, o);
  EXPECT_EQ(m.cells.width(), 20);
  EXPECT_EQ(m.cells.height(), 10);
  EXPECT_EQ(count(m, kCellUnknown), 200);
}

TEST(FloorProjection, ValidateRejectsNonsense) {
  const auto bad = [](auto change) {
    ProjectionOptions o;
    change(o);
    EXPECT_THROW(o.validate(), Error);
  };
  ProjectionOptions ok;
  EXPECT_NO_THROW(ok.validate());
  bad([](ProjectionOptions& o) { o.resolution = 0.0; });
  bad([](ProjectionOptions& o) { o.resolution = -0.05; });
  bad([](ProjectionOptions& o) { o.resolution = NAN; });
  bad([](ProjectionOptions& o) { o.epsilon = -0.01; });
  bad([](ProjectionOptions& o) { o.margin = -1.0; });
  bad([](ProjectionOptions& o) { o.robot_height = 0.05; });  // = floor + eps
  bad([](ProjectionOptions& o) {
    o.robot_height = 0.02;  // band (0.05, 0.02]
  });
  bad([](ProjectionOptions& o) { o.bounds = Eigen::Vector4d(1, 0, 0, 1); });
  bad([](ProjectionOptions& o) { o.bounds = Eigen::Vector4d(0, 1, 1, 1); });
  bad([](ProjectionOptions& o) {
    o.bounds = Eigen::Vector4d(0, 0, INFINITY, 1);
  });
  bad([](ProjectionOptions& o) { o.floor_z = INFINITY; });
}

TEST(FloorProjection, HugeGridIsRefused) {
  octomap::OcTree tree(0.1);
  ProjectionOptions o;
  o.bounds = Eigen::Vector4d(-1000, -1000, 1000, 1000);  // 4e4^2 cells
  EXPECT_THROW(projection_grid(tree, o), Error);
}

// geb079: a real laser scan of a building floor (OctoMap distribution),
// 0.08 m voxels, bounding box x [-8, 30.96], y [-7.52, 7.44], z [-0.32, 2.8].
// Its occupied voxels peak at z in [-0.16, 0) (the floor surface), free space
// starts at z = 0 and the ceiling is at 2.64..2.8, so the default band
// (0.05, 1.5] sits between floor and ceiling.
TEST(FloorProjection, Geb079MatchesPointQueries) {
  const OctreeFile file =
      read_octree(testing::data_path("real/octomap_geb079/geb079.bt"));
  const octomap::OcTree& tree = *file.tree;
  ASSERT_DOUBLE_EQ(tree.getResolution(), 0.08);
  const ProjectionOptions o;  // floor 0, epsilon 0.05, robot 1.5, 0.05 m
  const FloorMap map = project_floor(tree, o);

  // x: floor(-8 / 0.05) = -160 .. ceil(30.96 / 0.05) = 620 -> 780 cells;
  // y: floor(-7.52 / 0.05) = -151 .. ceil(7.44 / 0.05) = 149 -> 300 cells.
  ASSERT_EQ(map.cells.width(), 780);
  ASSERT_EQ(map.cells.height(), 300);
  EXPECT_NEAR(map.cells.origin().x(), -8.0, 1e-9);
  EXPECT_NEAR(map.cells.origin().y(), -7.55, 1e-9);

  // Independent check of every cell: query the tree at the cell centre at
  // the centre height of each 0.08 m voxel layer overlapping the band, i.e.
  // layers [0, 0.08) .. [1.44, 1.52) (19 layers). A pruned leaf is found by
  // OcTree::search like any voxel, so this is the same rule computed per
  // point instead of per leaf.
  int mismatches = 0, occupied = 0, free = 0;
  for (int j = 0; j < map.cells.height(); ++j) {
    for (int i = 0; i < map.cells.width(); ++i) {
      const Eigen::Vector2d c = map.cells.cell_center(i, j);
      std::int8_t v = kCellUnknown;
      for (int k = 0; k < 19 && v != kCellOccupied; ++k) {
        const octomap::OcTreeNode* n =
            tree.search(c.x(), c.y(), 0.04 + 0.08 * k);
        if (n) v = tree.isNodeOccupied(n) ? kCellOccupied : kCellFree;
      }
      mismatches += (v != map.cells.at(i, j));
      occupied += (v == kCellOccupied);
      free += (v == kCellFree);
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(count(map, kCellOccupied), occupied);
  EXPECT_EQ(count(map, kCellFree), free);

  // Free area bounds from the tree itself: the free footprint of the band is
  // at least its mean free slice area (free leaf volume inside the band /
  // band height), and the map's free area is that footprint minus the
  // occupied cells; at most, it is the known footprint, which is inside the
  // bounding box (39 m x 15 m = 585 m^2 of corridor and rooms).
  double free_volume = 0.0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (tree.isNodeOccupied(*it)) continue;
    const double h = it.getSize() / 2, z = it.getZ();
    const double overlap = std::min(z + h, 1.5) - std::max(z - h, 0.05);
    if (overlap > 0) free_volume += it.getSize() * it.getSize() * overlap;
  }
  const double cell = 0.05 * 0.05;
  const double free_area = count(map, kCellFree) * cell;
  const double occupied_area = count(map, kCellOccupied) * cell;
  const double mean_slice = free_volume / (1.5 - 0.05);
  EXPECT_GT(free_area, mean_slice - occupied_area);
  EXPECT_LT(free_area + occupied_area, 39.0 * 15.0);
  // A building floor is mostly walkable: more free than occupied area.
  EXPECT_GT(free_area, occupied_area);
}

}  // namespace
}  // namespace ts
