// Procedural scenes (generate_scene): every preset keeps its promises
// (area, rooms, doors, wall dimensions, connected free space, a start pose
// with 0.5 m clearance), the ground-truth floor map equals the map rebuilt
// from the written OBJ text alone (scene_check.h), the band options change
// the map and never the geometry, and the same seed gives the same bytes.

#include "sim/scene_gen.h"

#include <gtest/gtest.h>

#include <sstream>

#include "core/error.h"
#include "io/mesh.h"
#include "io/scene_info.h"
#include "scene_check.h"

namespace ts {
namespace {

using testing::ObjMesh;

std::string obj_text(const Scene& s) {
  std::ostringstream out;
  write_obj(out, s.mesh, "test");
  return out.str();
}

std::string json_text(const Scene& s) {
  std::ostringstream out;
  write_scene_info(out, s.info);
  return out.str();
}

SceneOptions seeded(std::uint64_t seed) {
  SceneOptions o;
  o.seed = seed;
  return o;
}

// The checks every generated scene must pass.
void check_scene(const Scene& s, ScenePreset preset) {
  SCOPED_TRACE(std::string(preset_name(preset)) + " seed " +
               std::to_string(s.info.seed));
  const PresetLimits lim = preset_limits(preset);
  const SceneInfo& info = s.info;
  EXPECT_GE(info.area_m2, lim.min_area_m2);
  EXPECT_LE(info.area_m2, lim.max_area_m2);
  EXPECT_GE(static_cast<int>(info.rooms.size()), lim.min_rooms);
  EXPECT_LE(static_cast<int>(info.rooms.size()), lim.max_rooms);
  EXPECT_GE(info.wall_height, 2.5);
  EXPECT_LE(info.wall_height, 3.0);
  EXPECT_GE(info.outer_wall_thickness, 0.1);
  EXPECT_LE(info.outer_wall_thickness, 0.2);
  EXPECT_GE(info.inner_wall_thickness, 0.1);
  EXPECT_LE(info.inner_wall_thickness, 0.2);

  const Grid2D<std::int8_t>& map = s.floor_map.cells;
  const GridGeometry& g = map.geometry();
  // Room areas add up to the floor inside the walls (rasterised).
  double rooms = 0;
  for (const SceneRoom& r : info.rooms) {
    EXPECT_GT(r.area_m2, 2.0) << r.name;
    rooms += r.area_m2;
  }
  EXPECT_NEAR(rooms, info.area_m2, 0.03 * info.area_m2);
  EXPECT_LE(info.free_area_m2, info.area_m2 * 1.02);
  EXPECT_GE(info.free_area_m2, info.area_m2 * 0.6);

  // Doors: 0.8-1.0 m, and the floor of each opening is free.
  EXPECT_GE(info.doors.size(), info.rooms.size() - 1);
  for (const SceneDoor& d : info.doors) {
    EXPECT_GE(d.width, 0.8 - 1e-9);
    EXPECT_LE(d.width, 1.0 + 1e-9);
    const double along =
        std::max(d.opening[2] - d.opening[0], d.opening[3] - d.opening[1]);
    EXPECT_NEAR(along, d.width, 1e-9);
    int cells = 0;
    for (int j = 0; j < g.height; ++j)
      for (int i = 0; i < g.width; ++i) {
        const Eigen::Vector2d c = g.cell_center(i, j);
        if (c.x() > d.opening[0] && c.x() < d.opening[2] &&
            c.y() > d.opening[1] && c.y() < d.opening[3]) {
          ++cells;
          EXPECT_EQ(map.at(i, j), kCellFree) << "door cell " << i << "," << j;
        }
      }
    EXPECT_GT(cells, 0);
  }

  // The map equals the one rebuilt from the OBJ text, and its free space is
  // one piece.
  const ObjMesh mesh = testing::parse_obj(obj_text(s));
  const std::vector<std::int8_t> rebuilt =
      testing::rasterise_mesh(mesh, g, info.epsilon, info.robot_height);
  long differ = 0;
  for (std::size_t k = 0; k < rebuilt.size(); ++k)
    differ += rebuilt[k] != map[k];
  EXPECT_EQ(differ, 0);
  EXPECT_EQ(testing::free_components(map.data(), g.width, g.height), 1);

  // Start pose: a free cell, 0.5 m from every obstacle footprint of the
  // mesh and from every non-free cell centre.
  const Eigen::Vector2d p(info.start.x, info.start.y);
  const Eigen::Vector2i c = g.world_to_cell(p);
  ASSERT_TRUE(g.inside(c.x(), c.y()));
  EXPECT_EQ(map.at(c.x(), c.y()), kCellFree);
  const double clearance =
      testing::mesh_clearance(mesh, p, info.epsilon, info.robot_height);
  EXPECT_GE(clearance, 0.5);
  EXPECT_NEAR(clearance, info.start_clearance, 1e-6);
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i)
      if (map.at(i, j) != kCellFree) {
        ASSERT_GE((g.cell_center(i, j) - p).norm(), 0.5);
      }
}

struct Heights {
  int taller = 0, lower = 0;
};
Heights furniture_heights(const SceneInfo& info) {
  Heights h;
  for (const SceneFurniture& f : info.furniture) {
    double top = 0;
    for (const ScenePrism& p : f.parts) top = std::max(top, p.z_max);
    (top > info.robot_height ? h.taller : h.lower)++;
  }
  return h;
}

TEST(SceneGen, ApartmentPresetsKeepTheirPromises) {
  int l_rooms = 0, furnished = 0;
  for (ScenePreset preset :
       {ScenePreset::kSmall, ScenePreset::kMedium, ScenePreset::kLarge})
    for (std::uint64_t seed : {1, 2, 3}) {
      const Scene s = generate_scene(preset, seeded(seed));
      check_scene(s, preset);
      for (const SceneRoom& r : s.info.rooms) l_rooms += r.boxes.size() == 2;
      furnished += !s.info.furniture.empty();
      if (preset != ScenePreset::kSmall) {
        const Heights h = furniture_heights(s.info);
        EXPECT_GT(h.taller, 0) << preset_name(preset) << " " << seed;
        EXPECT_GT(h.lower, 0) << preset_name(preset) << " " << seed;
      }
    }
  EXPECT_GT(l_rooms, 0);  // some rooms are L-shaped
  EXPECT_EQ(furnished, 9);
}

TEST(SceneGen, OfficeHasCorridorsAndManyRooms) {
  const Scene s = generate_scene(ScenePreset::kOffice, seeded(4));
  check_scene(s, ScenePreset::kOffice);
  EXPECT_EQ(s.info.rooms[0].type, "corridor");
  EXPECT_GE(s.info.rooms.size(), 12u);
  // Every room but the corridor has a door, most of them onto the corridor.
  std::vector<int> doors(s.info.rooms.size(), 0);
  int to_corridor = 0;
  for (const SceneDoor& d : s.info.doors) {
    ++doors[d.room_a];
    ++doors[d.room_b];
    to_corridor += d.room_a == 0;
  }
  for (std::size_t r = 1; r < doors.size(); ++r) EXPECT_GT(doors[r], 0) << r;
  EXPECT_GE(to_corridor, static_cast<int>(s.info.rooms.size()) - 2);
  const Heights h = furniture_heights(s.info);
  EXPECT_GT(h.taller, 0);
  EXPECT_GT(h.lower, 10);
}

TEST(SceneGen, SameSeedSameBytesOtherSeedOtherScene) {
  const Scene a = generate_scene(ScenePreset::kMedium, seeded(5));
  const Scene b = generate_scene(ScenePreset::kMedium, seeded(5));
  const Scene c = generate_scene(ScenePreset::kMedium, seeded(6));
  EXPECT_EQ(obj_text(a), obj_text(b));
  EXPECT_EQ(json_text(a), json_text(b));
  EXPECT_EQ(a.floor_map.cells.data(), b.floor_map.cells.data());
  EXPECT_NE(obj_text(a), obj_text(c));
  // Furniture does not move the layout: the walls are the same without it.
  SceneOptions bare = seeded(5);
  bare.furnish = false;
  const Scene d = generate_scene(ScenePreset::kMedium, bare);
  EXPECT_TRUE(d.info.furniture.empty());
  ASSERT_EQ(d.info.walls.size(), a.info.walls.size());
  for (std::size_t k = 0; k < a.info.walls.size(); ++k)
    EXPECT_EQ(d.info.walls[k].footprint, a.info.walls[k].footprint);
  EXPECT_NEAR(d.info.free_area_m2, d.info.area_m2, 0.02 * d.info.area_m2);
}

// Finds a cell under a table top away from its legs and chairs.
bool cell_under_table(const Scene& s, Eigen::Vector2i& cell) {
  const GridGeometry& g = s.floor_map.cells.geometry();
  for (const SceneFurniture& f : s.info.furniture)
    for (const ScenePrism& top : f.parts) {
      if (top.kind != "top") continue;
      const Eigen::Vector2d c =
          0.5 * (top.footprint[0] + top.footprint[2]);  // centre of the box
      bool clear = true;
      for (const SceneFurniture& o : s.info.furniture)
        for (const ScenePrism& p : o.parts)
          if (&p != &top && p.z_max > 0.05 && p.z_min < 0.6 &&
              (c - 0.5 * (p.footprint[0] + p.footprint[2])).norm() < 0.3)
            clear = false;
      if (!clear) continue;
      cell = g.world_to_cell(c);
      return true;
    }
  return false;
}

TEST(SceneGen, RobotHeightDecidesWhetherTableTopsAreObstacles) {
  SceneOptions low = seeded(2);
  low.robot_height = 0.6;
  const Scene tall = generate_scene(ScenePreset::kLarge, seeded(2));
  const Scene small = generate_scene(ScenePreset::kLarge, low);
  EXPECT_EQ(obj_text(tall), obj_text(small));  // same geometry
  Eigen::Vector2i c;
  ASSERT_TRUE(cell_under_table(tall, c));
  EXPECT_EQ(tall.floor_map.cells.at(c.x(), c.y()), kCellOccupied);
  EXPECT_EQ(small.floor_map.cells.at(c.x(), c.y()), kCellFree);
  EXPECT_GT(small.info.free_area_m2, tall.info.free_area_m2 + 1.0);
  // The rebuilt map follows the band too.
  const std::vector<std::int8_t> rebuilt = testing::rasterise_mesh(
      testing::parse_obj(obj_text(small)), small.floor_map.cells.geometry(),
      low.epsilon, low.robot_height);
  EXPECT_EQ(rebuilt, small.floor_map.cells.data());
}

TEST(SceneGen, CeilingAndResolutionOptions) {
  SceneOptions o = seeded(3);
  o.ceiling = true;
  const Scene with = generate_scene(ScenePreset::kSmall, o);
  const Scene without = generate_scene(ScenePreset::kSmall, seeded(3));
  EXPECT_EQ(with.floor_map.cells.data(), without.floor_map.cells.data());
  EXPECT_GT(with.mesh.triangle_count(), without.mesh.triangle_count());
  int ceiling = 0;
  for (const testing::Solid& s :
       testing::solids_of(testing::parse_obj(obj_text(with))))
    ceiling +=
        s.z_min == s.z_max && std::abs(s.z_min - with.info.wall_height) < 1e-6;
  EXPECT_EQ(ceiling, 1);
  EXPECT_TRUE(with.info.ceiling);

  o.ceiling = false;
  o.resolution = 0.1;
  o.wall_height = 2.6;
  const Scene coarse = generate_scene(ScenePreset::kSmall, o);
  EXPECT_DOUBLE_EQ(coarse.floor_map.cells.resolution(), 0.1);
  EXPECT_DOUBLE_EQ(coarse.info.wall_height, 2.6);
  EXPECT_EQ(testing::rasterise_mesh(testing::parse_obj(obj_text(coarse)),
                                    coarse.floor_map.cells.geometry(),
                                    o.epsilon, o.robot_height),
            coarse.floor_map.cells.data());
}

TEST(SceneGen, BadOptionsAreErrors) {
  EXPECT_THROW(parse_preset("tiny"), Error);
  EXPECT_EQ(parse_preset("office"), ScenePreset::kOffice);
  const auto fails = [](auto change) {
    SceneOptions o;
    change(o);
    EXPECT_THROW(generate_scene(ScenePreset::kSmall, o), Error);
  };
  fails([](SceneOptions& o) { o.robot_height = 2.5; });
  fails([](SceneOptions& o) { o.epsilon = 0.0; });
  fails([](SceneOptions& o) { o.resolution = 0; });
  fails([](SceneOptions& o) { o.wall_height = 1.5; });
  fails([](SceneOptions& o) { o.wall_thickness = -0.1; });
}

}  // namespace
}  // namespace ts
