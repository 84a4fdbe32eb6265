// Extruding the repo's HouseExpo plan (tests/data/real/house_expo/
// 0004d52d.json): walls stand outside the contour, so the free area of the
// ground-truth map is the contour's shoelace area (computed here from the
// raw JSON) within 2%; the map equals the one rebuilt from the OBJ text;
// furnishing keeps items inside the contour and the free space connected;
// same seed, same bytes.

#include "sim/house_expo.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "io/house_expo.h"
#include "io/mesh.h"
#include "io/scene_info.h"
#include "scene_check.h"
#include "support/test_support.h"

namespace ts {
namespace {

const std::string kPlan = "real/house_expo/0004d52d.json";

// The contour as stored, without any project code.
std::vector<Eigen::Vector2d> raw_contour() {
  const nlohmann::json j =
      nlohmann::json::parse(testing::read_file(testing::data_path(kPlan)));
  std::vector<Eigen::Vector2d> p;
  for (const auto& v : j["verts"])
    p.emplace_back(v[0].get<double>(), v[1].get<double>());
  return p;
}

bool inside(const std::vector<Eigen::Vector2d>& poly,
            const Eigen::Vector2d& q) {
  bool in = false;
  for (std::size_t k = 0, j = poly.size() - 1; k < poly.size(); j = k++)
    if ((poly[k].y() > q.y()) != (poly[j].y() > q.y()) &&
        q.x() < poly[j].x() + (q.y() - poly[j].y()) *
                                  (poly[k].x() - poly[j].x()) /
                                  (poly[k].y() - poly[j].y()))
      in = !in;
  return in;
}

std::string obj_text(const Scene& s) {
  std::ostringstream out;
  write_obj(out, s.mesh, "test");
  return out.str();
}

Scene extrude(bool furnish, std::uint64_t seed) {
  SceneOptions o;
  o.furnish = furnish;
  o.seed = seed;
  o.wall_thickness = 0.15;
  return extrude_house_expo(read_house_expo(testing::data_path(kPlan)), o,
                            kPlan);
}

TEST(HouseExpoScene, FreeAreaIsThePolygonArea) {
  const std::vector<Eigen::Vector2d> poly = raw_contour();
  const double area = std::abs(testing::shoelace(poly));
  EXPECT_NEAR(area, 57.30435, 1e-6);  // the plan's own contour

  const Scene s = extrude(false, 0);
  const Grid2D<std::int8_t>& map = s.floor_map.cells;
  const GridGeometry& g = map.geometry();
  EXPECT_NEAR(s.info.area_m2, area, 1e-9);
  long free = 0, inside_cells = 0, occupied_inside = 0;
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      const bool in = inside(poly, g.cell_center(i, j));
      inside_cells += in;
      free += map.at(i, j) == kCellFree;
      occupied_inside += in && map.at(i, j) == kCellOccupied;
      // Free exactly inside the contour; walls only outside it.
      ASSERT_EQ(map.at(i, j) == kCellFree, in) << i << "," << j;
    }
  EXPECT_EQ(occupied_inside, 0);
  const double free_area = free * g.resolution * g.resolution;
  EXPECT_NEAR(free_area, area, 0.02 * area);
  EXPECT_NEAR(free_area, s.info.free_area_m2, 1e-6);
  EXPECT_EQ(free, inside_cells);

  // The map rebuilt from the mesh alone is the same map.
  const testing::ObjMesh mesh = testing::parse_obj(obj_text(s));
  EXPECT_EQ(
      testing::rasterise_mesh(mesh, g, s.info.epsilon, s.info.robot_height),
      map.data());
  // The plan's free space is one piece; walls close it: no free cell
  // touches an unknown one.
  EXPECT_EQ(testing::free_components(map.data(), g.width, g.height), 1);
  for (int j = 1; j + 1 < g.height; ++j)
    for (int i = 1; i + 1 < g.width; ++i)
      if (map.at(i, j) == kCellFree) {
        for (const auto& d : {Eigen::Vector2i(1, 0), Eigen::Vector2i(-1, 0),
                              Eigen::Vector2i(0, 1), Eigen::Vector2i(0, -1)}) {
          ASSERT_NE(map.at(i + d.x(), j + d.y()), kCellUnknown)
              << i << "," << j;
        }
      }

  // Start pose: free, 0.5 m clear of every wall.
  const Eigen::Vector2d p(s.info.start.x, s.info.start.y);
  EXPECT_TRUE(inside(poly, p));
  EXPECT_GE(
      testing::mesh_clearance(mesh, p, s.info.epsilon, s.info.robot_height),
      0.5);
  // Rooms are the plan's boxes.
  ASSERT_EQ(s.info.rooms.size(), 3u);
  EXPECT_EQ(s.info.rooms[0].name, "Storage");
  EXPECT_EQ(s.info.rooms[1].type, "bedroom");
  EXPECT_TRUE(s.info.doors.empty());
  EXPECT_DOUBLE_EQ(s.info.outer_wall_thickness, 0.15);
}

TEST(HouseExpoScene, FurnishedPlan) {
  const std::vector<Eigen::Vector2d> poly = raw_contour();
  const Scene s = extrude(true, 3);
  ASSERT_GE(s.info.furniture.size(), 3u);
  for (const SceneFurniture& f : s.info.furniture)
    for (const ScenePrism& p : f.parts)
      for (const Eigen::Vector2d& q : p.footprint) {
        // Corners lie inside or on the contour: nudge them towards the
        // footprint's centre by 1 mm before the test.
        const Eigen::Vector2d c = 0.5 * (p.footprint[0] + p.footprint[2]);
        EXPECT_TRUE(inside(poly, q + (c - q).normalized() * 1e-3)) << f.type;
      }
  const GridGeometry& g = s.floor_map.cells.geometry();
  EXPECT_EQ(testing::rasterise_mesh(testing::parse_obj(obj_text(s)), g,
                                    s.info.epsilon, s.info.robot_height),
            s.floor_map.cells.data());
  EXPECT_EQ(
      testing::free_components(s.floor_map.cells.data(), g.width, g.height), 1);
  const Scene bare = extrude(false, 3);
  EXPECT_LT(s.info.free_area_m2, bare.info.free_area_m2 - 1.0);
  // Deterministic.
  EXPECT_EQ(obj_text(s), obj_text(extrude(true, 3)));
  EXPECT_NE(obj_text(s), obj_text(extrude(true, 4)));
}

TEST(HouseExpoScene, BadOptionsAndPlans) {
  const HouseExpoPlan plan = read_house_expo(testing::data_path(kPlan));
  SceneOptions o;
  o.robot_height = 0;
  EXPECT_THROW(extrude_house_expo(plan, o, kPlan), Error);
  o = SceneOptions();
  o.inner_wall_thickness = 0.1;  // the plan's interior walls are its own
  EXPECT_THROW(extrude_house_expo(plan, o, kPlan), Error);
  // A 0.6 m square has no pose with 0.5 m clearance.
  HouseExpoPlan tiny;
  tiny.contour = {{0, 0}, {0.6, 0}, {0.6, 0.6}, {0, 0.6}};
  try {
    extrude_house_expo(tiny, SceneOptions(), "tiny.json");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "tiny.json");
    EXPECT_NE(std::string(e.what()).find("0.5 m"), std::string::npos);
  }
}

}  // namespace
}  // namespace ts
