// scene.json: a written description reads back to the same values and the
// same bytes; every missing or nonsensical key is an error naming it.

#include "io/scene_info.h"

#include <gtest/gtest.h>

#include <sstream>

#include "core/error.h"
#include "support/test_support.h"

namespace ts {
namespace {

SceneInfo sample() {
  SceneInfo s;
  s.provenance = "scene-gen 0.1.0 preset=\"small\" seed=7";
  s.source = "preset";
  s.preset = "small";
  s.seed = 18446744073709551615ULL;  // the largest seed survives
  s.furnished = true;
  s.wall_height = 2.65;
  s.outer_wall_thickness = 0.18;
  s.inner_wall_thickness = 0.12;
  s.area_m2 = 24.5;
  s.free_area_m2 = 20.0025;
  s.bbox_min = {-0.18, -0.18, 0};
  s.bbox_max = {5.18, 5.18, 2.65};
  s.start = {2.475, 1.025, 1.5707963267948966};
  s.start_clearance = 0.93;
  s.outline = {{0, 0}, {5, 0}, {5, 5}, {0, 5}};
  s.rooms = {{"living_room", "living_room", {{0, 0, 3, 5}}, 14.5},
             {"bedroom", "bedroom", {{3, 0, 5, 5}, {0, 0, 1, 1}}, 9.25}};
  s.doors = {{0, 1, {2.94, 1.2, 3.06, 2.1}, 0.9, 2.05}};
  s.walls = {{"outer_wall", {{0, 0}, {0, -0.18}, {5, -0.18}, {5, 0}}, 0, 2.65},
             {"lintel",
              {{2.94, 1.2}, {3.06, 1.2}, {3.06, 2.1}, {2.94, 2.1}},
              2.05,
              2.65}};
  SceneFurniture f;
  f.type = "table";
  f.room = 0;
  f.footprint = {1, 1, 2.2, 1.8};
  f.parts = {{"top", {{1, 1}, {2.2, 1}, {2.2, 1.8}, {1, 1.8}}, 0.71, 0.75}};
  s.furniture = {f};
  return s;
}

std::string text_of(const SceneInfo& s) {
  std::ostringstream out;
  write_scene_info(out, s);
  return out.str();
}

SceneInfo parse(const std::string& text) {
  std::istringstream in(text);
  return read_scene_info(in, "scene.json");
}

TEST(SceneInfo, RoundTrip) {
  const std::string text = text_of(sample());
  const SceneInfo back = parse(text);
  EXPECT_EQ(text_of(back), text);
  EXPECT_EQ(back.seed, 18446744073709551615ULL);
  EXPECT_EQ(back.start.x, 2.475);
  EXPECT_EQ(back.start.yaw, 1.5707963267948966);
  EXPECT_EQ(back.rooms[1].boxes.size(), 2u);
  EXPECT_EQ(back.doors[0].room_b, 1);
  EXPECT_EQ(back.walls[1].z_min, 2.05);
  EXPECT_EQ(back.furniture[0].parts[0].footprint[2], Eigen::Vector2d(2.2, 1.8));
  EXPECT_EQ(back.mesh_file, "scene.obj");
  EXPECT_EQ(back.plan, "");
  // One key a line, lists one element a line.
  EXPECT_NE(text.find("\n  \"start\": {\"x\":2.475,\"y\":1.025,"),
            std::string::npos);
  EXPECT_NE(text.find("\n  \"rooms\": [\n    {\"name\":\"living_room\""),
            std::string::npos);
  EXPECT_NE(text.find("\"plan\": null"), std::string::npos);

  testing::TempDir dir;
  write_scene_info(dir.file("scene.json"), sample());
  EXPECT_EQ(testing::read_file(dir.file("scene.json")), text);
  EXPECT_EQ(text_of(read_scene_info(dir.file("scene.json"))), text);
  // info tells a scene.json from other JSON by its format key.
  EXPECT_TRUE(is_scene_info(dir.file("scene.json")));
  testing::write_file(dir.file("camera.json"), "{\"width\": 640}");
  testing::write_file(dir.file("broken.json"), "{\"format\": ");
  EXPECT_FALSE(is_scene_info(dir.file("camera.json")));
  EXPECT_FALSE(is_scene_info(dir.file("broken.json")));
  EXPECT_FALSE(is_scene_info(dir.file("missing.json")));
}

TEST(SceneInfo, BadDocumentsAreErrors) {
  const std::string good = text_of(sample());
  const auto expect = [&](const std::string& from, const std::string& to,
                          const std::string& part) {
    const std::size_t at = good.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    std::string text = good;
    text.replace(at, from.size(), to);
    try {
      parse(text);
      ADD_FAILURE() << "no error for " << to;
    } catch (const Error& e) {
      EXPECT_EQ(e.file(), "scene.json");
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
          << to << " -> " << e.what();
    }
  };
  expect("\"tensorscan-scene\"", "\"other\"", "'format'");
  expect("\"version\": 1", "\"version\": 2", "version 2");
  expect("\"start\": {\"x\":2.475,", "\"start\": {", "'start.x'");
  expect("\"yaw\":1.5707963267948966", "\"yaw\":\"east\"",
         "'start.yaw' must be a number");
  expect("\"robot_height\": 1.5", "\"robot_height\": 0",
         "'robot_height' must be >= ");
  expect("\"rooms\":[0,1]", "\"rooms\":[0,2]",
         "'doors[0].rooms[1]' must be an index below 2");
  expect("[1.0,1.0,0.71,2.2,1.8,0.75]", "[1.0,1.0,0.9,2.2,1.8,0.75]",
         "min <= max");
  expect("\"source\": \"preset\"", "\"source\": \"camera\"", "'source'");
  expect("\"seed\": 18446744073709551615", "\"seed\": -1", "'seed'");
  expect("\"frame\": \"floor\"", "\"frame\": \"world\"", "'frame'");
  expect("\"outline\": [", "\"outlines\": [", "missing required key 'outline'");
  try {
    parse("{\"format\": ");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos);
  }
  EXPECT_THROW(read_scene_info("/nonexistent/scene.json"), Error);
}

}  // namespace
}  // namespace ts
