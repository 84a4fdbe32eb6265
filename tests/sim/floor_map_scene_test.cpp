// Scenes extruded from map_server maps (sim/floor_map_scene.h): the
// ground truth is the map's three classes, walls cover exactly the
// occupied cells and floor exactly the free ones, the start lies in the
// free component of most area with the exact clearance; on the ROS
// map_server test maps, a crop of the Willow Garage map and synthetic maps.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/error.h"
#include "io/floor_map.h"
#include "sim/floor_map_scene.h"
#include "support/test_support.h"

namespace ts {
namespace {

using testing::data_path;

// The area (m^2) of the mesh's upward-facing triangles at z = 0: the floor.
double floor_area(const TriangleMesh& m) {
  double area = 0.0;
  for (const Eigen::Vector3i& t : m.triangles) {
    const Eigen::Vector3d a = m.vertices[t[0]].cast<double>();
    const Eigen::Vector3d b = m.vertices[t[1]].cast<double>();
    const Eigen::Vector3d c = m.vertices[t[2]].cast<double>();
    if (a.z() != 0 || b.z() != 0 || c.z() != 0) continue;
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.z() > 0) area += 0.5 * n.z();
  }
  return area;
}

// Checks the rule of floor_map_scene.h against the map, cell by cell.
void expect_extrusion_of(const FloorMap& map, const Scene& s) {
  const GridGeometry& g = map.cells.geometry();
  ASSERT_TRUE(s.floor_map.cells.geometry().same_as(g));
  long free_cells = 0, occupied = 0, covered = 0;
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      const int v = map.cells.at(i, j);
      const int want = v < 0 ? kCellUnknown
                       : v >= 100 * map.meta.occupied_thresh ? kCellOccupied
                       : v <= 100 * map.meta.free_thresh     ? kCellFree
                                                             : kCellUnknown;
      ASSERT_EQ(s.floor_map.cells.at(i, j), want) << i << "," << j;
      free_cells += want == kCellFree;
      occupied += want == kCellOccupied;
      // Exactly the occupied cells' centres lie in a wall footprint.
      const Eigen::Vector2d c = g.cell_center(i, j);
      int in_walls = 0;
      for (const ScenePrism& w : s.info.walls)
        in_walls += c.x() > w.footprint[0].x() && c.x() < w.footprint[2].x() &&
                    c.y() > w.footprint[0].y() && c.y() < w.footprint[2].y();
      EXPECT_EQ(in_walls, want == kCellOccupied ? 1 : 0) << i << "," << j;
      covered += in_walls;
    }
  EXPECT_EQ(covered, occupied);
  const double cell = g.resolution * g.resolution;
  EXPECT_NEAR(floor_area(s.mesh), free_cells * cell, 1e-6 * free_cells);
  EXPECT_NEAR(s.info.free_area_m2, free_cells * cell, 1e-9);
  for (const ScenePrism& w : s.info.walls) {
    EXPECT_EQ(w.z_min, 0.0);
    EXPECT_EQ(w.z_max, s.info.wall_height);
  }
  // The start is a free cell centre with the clearance it claims: no
  // non-free cell square and no map edge nearer (brute force).
  const Eigen::Vector2i sc =
      g.world_to_cell({s.info.start.x, s.info.start.y});
  ASSERT_TRUE(g.inside(sc.x(), sc.y()));
  EXPECT_EQ(s.floor_map.cells.at(sc.x(), sc.y()), kCellFree);
  const Eigen::Vector2d p(s.info.start.x, s.info.start.y);
  double nearest = std::min(
      std::min(p.x() - g.origin.x(), g.origin.x() + g.width * g.resolution - p.x()),
      std::min(p.y() - g.origin.y(), g.origin.y() + g.height * g.resolution - p.y()));
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      if (s.floor_map.cells.at(i, j) == kCellFree) continue;
      const Eigen::Vector2d c = g.cell_center(i, j);
      const double dx = std::max(0.0, std::abs(c.x() - p.x()) - g.resolution / 2);
      const double dy = std::max(0.0, std::abs(c.y() - p.y()) - g.resolution / 2);
      nearest = std::min(nearest, std::hypot(dx, dy));
    }
  EXPECT_NEAR(s.info.start_clearance, nearest, 1e-6);
}

TEST(FloorMapScene, MapServerTestMap2) {
  // 12 x 12 cells of 0.1 m, origin (-2, -3), negate 1, thresholds 0.5/0.2
  // (README of tests/data/real/map_server_test): a walled room with an
  // inner partial ring of walls.
  const FloorMap map =
      read_floor_map(data_path("real/map_server_test/testmap2.yaml"));
  SceneOptions o;
  o.wall_height = 2.4;
  const Scene s = extrude_floor_map(map, o, 0.1, "testmap2.yaml");
  expect_extrusion_of(map, s);
  EXPECT_EQ(s.info.source, "floor_map");
  EXPECT_EQ(s.info.plan, "testmap2.yaml");
  EXPECT_EQ(s.info.wall_height, 2.4);
  EXPECT_EQ(s.info.resolution, 0.1);
  EXPECT_NEAR(s.info.free_area_m2, 0.88, 1e-9);  // 88 free cells
  // The free cells form one component; its centre-most cell is (5, 6).
  EXPECT_NEAR(s.info.area_m2, 0.88, 1e-9);
  EXPECT_DOUBLE_EQ(s.info.start.x, -1.45);
  EXPECT_DOUBLE_EQ(s.info.start.y, -2.35);
  EXPECT_DOUBLE_EQ(s.info.start.yaw, 0.0);
  EXPECT_DOUBLE_EQ(s.info.start_clearance, 0.35);
  ASSERT_EQ(s.info.rooms.size(), 1u);
  EXPECT_EQ(s.info.rooms[0].boxes[0], Eigen::Vector4d(-1.9, -2.9, -0.9, -1.9));
  // Same map, same scene, to the byte of every vertex.
  const Scene again = extrude_floor_map(map, o, 0.1, "testmap2.yaml");
  EXPECT_EQ(again.mesh.vertices, s.mesh.vertices);
  EXPECT_EQ(again.mesh.triangles, s.mesh.triangles);
}

TEST(FloorMapScene, MapServerTestMapNeedsClearance) {
  // testmap: the largest free area is 0.71 m^2 with at most 0.25 m of
  // clearance, too little for Fetch (0.28 m + one cell).
  const FloorMap map =
      read_floor_map(data_path("real/map_server_test/testmap.yaml"));
  try {
    extrude_floor_map(map, SceneOptions{}, 0.28, "testmap.yaml");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "testmap.yaml");
    EXPECT_NE(std::string(e.what()).find("0.25 m of clearance"),
              std::string::npos)
        << e.what();
  }
  const Scene s = extrude_floor_map(map, SceneOptions{}, 0.1, "testmap.yaml");
  expect_extrusion_of(map, s);
  EXPECT_EQ(s.info.wall_height, 2.5);  // 0: the default
  EXPECT_DOUBLE_EQ(s.info.start.x, 2.35);
  EXPECT_DOUBLE_EQ(s.info.start.y, 3.55);
  EXPECT_DOUBLE_EQ(s.info.start.yaw, M_PI / 2);
  EXPECT_DOUBLE_EQ(s.info.start_clearance, 0.25);
  EXPECT_THROW(extrude_floor_map(map, SceneOptions{}, 0.0, "m"), Error);
}

TEST(FloorMapScene, WillowCrop) {
  // A 20 x 16 m crop of the Willow Garage map (0.1 m cells), x 16-36 m,
  // y 12-28 m: its densest part, origin moved with the crop. With
  // map_server's thresholds most of the map's grey wall pixels are
  // undecided (unknown): 256 cells are occupied, 25044 free.
  const FloorMap full =
      read_floor_map(data_path("real/willow/willow-2010-02-18-0.10.yaml"));
  const int i0 = 160, j0 = 120, w = 200, h = 160;
  ASSERT_LE(i0 + w, full.cells.width());
  ASSERT_LE(j0 + h, full.cells.height());
  FloorMap crop = full;
  GridGeometry g = full.cells.geometry();
  g.width = w;
  g.height = h;
  g.origin += Eigen::Vector2d(i0, j0) * g.resolution;
  crop.cells = Grid2D<std::int8_t>(g, kCellUnknown);
  long free_cells = 0, occupied = 0;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      crop.cells.at(i, j) = full.cells.at(i0 + i, j0 + j);
      free_cells += crop.cells.at(i, j) == kCellFree;
      occupied += crop.cells.at(i, j) == kCellOccupied;
    }
  EXPECT_EQ(free_cells, 25044);
  EXPECT_EQ(occupied, 256);
  const Scene s = extrude_floor_map(crop, SceneOptions{}, 0.28, "willow");
  expect_extrusion_of(crop, s);
  EXPECT_GE(s.info.start_clearance, 0.38);
  // The start's component is the largest: at least half of the free cells
  // here (the crop's open area); merging leaves fewer walls than cells.
  EXPECT_GE(s.info.area_m2, 0.5 * free_cells * 0.01);
  EXPECT_LE(s.info.area_m2, free_cells * 0.01 + 1e-9);
  EXPECT_LT(s.info.walls.size(), static_cast<std::size_t>(occupied));
  // Regression values of this crop (the brute force above checks the
  // clearance; the rule picks the centre-most cell of the big component).
  EXPECT_DOUBLE_EQ(s.info.start.x, 18.55);
  EXPECT_DOUBLE_EQ(s.info.start.y, 19.25);
  EXPECT_DOUBLE_EQ(s.info.start.yaw, M_PI / 2);
  EXPECT_NEAR(s.info.start_clearance, 1.834, 0.001);
  EXPECT_NEAR(s.info.area_m2, 246.04, 1e-9);
  EXPECT_EQ(s.info.walls.size(), 202u);
}

TEST(FloorMapScene, LargestAreaNotLargestClearance) {
  // A 4 x 4 m square room (more clearance) and, apart from it, a 1 m wide,
  // 30 m long corridor (more area): the start goes into the corridor.
  // Cells outside both are unknown and get no geometry.
  FloorMap map = make_floor_map(GridGeometry{400, 80, 0.1, {0.0, 0.0}},
                                kCellUnknown);
  const auto fill = [&](int a0, int b0, int a1, int b1, std::int8_t v) {
    for (int j = b0; j < b1; ++j)
      for (int i = a0; i < a1; ++i) map.cells.at(i, j) = v;
  };
  fill(0, 0, 42, 42, kCellOccupied);
  fill(1, 1, 41, 41, kCellFree);  // 16 m^2
  fill(49, 59, 351, 71, kCellOccupied);
  fill(50, 60, 350, 70, kCellFree);  // 30 m^2
  const Scene s = extrude_floor_map(map, SceneOptions{}, 0.28, "synthetic");
  expect_extrusion_of(map, s);
  EXPECT_NEAR(s.info.area_m2, 30.0, 1e-9);
  EXPECT_NEAR(s.info.free_area_m2, 46.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.info.start.y, 6.45);  // the corridor's middle row
  EXPECT_DOUBLE_EQ(s.info.start_clearance, 0.45);  // to the row-59 wall
  EXPECT_TRUE(s.info.start.yaw == 0.0 || s.info.start.yaw == M_PI);
  // Merged walls: each ring is a bottom, a top and two side rectangles.
  EXPECT_LE(s.info.walls.size(), 8u);
  // Every vertex is a corner of a known cell (none stands over unknown).
  for (const Eigen::Vector3f& v : s.mesh.vertices) {
    const int ci = static_cast<int>(std::lround(v.x() / 0.1));
    const int cj = static_cast<int>(std::lround(v.y() / 0.1));
    bool known = false;
    for (int dj = -1; dj <= 0; ++dj)
      for (int di = -1; di <= 0; ++di)
        known |= map.cells.inside(ci + di, cj + dj) &&
                 map.cells.at(ci + di, cj + dj) != kCellUnknown;
    EXPECT_TRUE(known) << v.transpose() << " lies over unknown";
  }
  // A map without free cells is an error naming it.
  FloorMap walls_only = make_floor_map(GridGeometry{5, 5, 0.1, {0.0, 0.0}},
                                       kCellOccupied);
  EXPECT_THROW(extrude_floor_map(walls_only, SceneOptions{}, 0.28, "w"),
               Error);
}

}  // namespace
}  // namespace ts
