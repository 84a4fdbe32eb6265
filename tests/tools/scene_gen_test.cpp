// The scene-gen tool end to end: a preset and a HouseExpo plan written as
// a scene folder (exactly the four files; scene.json, floor map and mesh
// read back and agree with the library), byte-identical reruns, --force,
// --mesh-format ply, options reaching the scene. Error paths:
// scene_gen_cli_test.sh.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "io/floor_map.h"
#include "io/mesh.h"
#include "io/scene_info.h"
#include "sim/scene_gen.h"
#include "support/test_support.h"

namespace ts {
namespace {

using nlohmann::json;
using testing::quote;

// Runs scene-gen inside `dir` (relative output names keep the provenance,
// and so the bytes, the same in every folder).
testing::CommandResult scene_gen_in(const std::string& dir,
                                    const std::string& args) {
  return testing::run("cd " + quote(dir) + " && " +
                      quote(testing::tool_path("scene-gen")) + " " + args);
}

const std::vector<std::string> kFiles = {"floor.pgm", "floor.yaml",
                                         "scene.json", "scene.obj"};

TEST(SceneGenTool, PresetFolder) {
  testing::TempDir a, b;
  const testing::CommandResult r =
      scene_gen_in(a.path(), "--preset small --seed 4 -o scene -q");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(testing::list_dir(a.file("scene")), kFiles);
  EXPECT_EQ(testing::list_dir(a.path()), std::vector<std::string>{"scene"});

  // What the library generates for the same seed is what was written.
  SceneOptions o;
  o.seed = 4;
  const Scene lib = generate_scene(ScenePreset::kSmall, o);
  const SceneInfo info = read_scene_info(a.file("scene/scene.json"));
  EXPECT_EQ(info.preset, "small");
  EXPECT_EQ(info.seed, 4u);
  EXPECT_EQ(info.mesh_file, "scene.obj");
  EXPECT_NE(info.provenance.find("scene-gen"), std::string::npos);
  EXPECT_NE(info.provenance.find("seed=4"), std::string::npos);
  EXPECT_EQ(info.start.x, lib.info.start.x);
  EXPECT_EQ(info.start.y, lib.info.start.y);
  EXPECT_EQ(info.area_m2, lib.info.area_m2);
  const FloorMap map = read_floor_map(a.file("scene/floor.yaml"));
  EXPECT_EQ(map.cells.data(), lib.floor_map.cells.data());
  EXPECT_TRUE(map.cells.geometry().same_as(lib.floor_map.cells.geometry()));
  EXPECT_EQ(map.meta.provenance, info.provenance);
  std::ostringstream obj;
  write_obj(obj, lib.mesh,
            info.provenance + "\nfloor frame: +z up, floor at z = 0, metres");
  EXPECT_EQ(testing::read_file(a.file("scene/scene.obj")), obj.str());

  // The summary on stdout.
  const json j = json::parse(r.out);
  EXPECT_EQ(j["output"], "scene");
  EXPECT_EQ(j["preset"], "small");
  EXPECT_EQ(j["rooms"].get<std::size_t>(), lib.info.rooms.size());
  EXPECT_EQ(j["triangles"].get<std::size_t>(), lib.mesh.triangle_count());
  EXPECT_EQ(j["start"]["x"].get<double>(), lib.info.start.x);
  EXPECT_EQ(j["floor_map"]["width"], map.cells.width());

  // Byte-identical in another folder.
  ASSERT_EQ(
      scene_gen_in(b.path(), "--preset small --seed 4 -o scene -q").status, 0);
  for (const std::string& f : kFiles)
    EXPECT_EQ(testing::read_file(b.file("scene/" + f)),
              testing::read_file(a.file("scene/" + f)))
        << f;

  // An existing folder is refused without --force and left as it was.
  const testing::CommandResult again =
      scene_gen_in(a.path(), "--preset small --seed 5 -o scene");
  EXPECT_EQ(again.status, 1);
  EXPECT_EQ(again.err.rfind("scene-gen: error: scene: ", 0), 0u) << again.err;
  EXPECT_EQ(testing::read_file(a.file("scene/scene.obj")), obj.str());
  // With --force the scene files are replaced, other files kept.
  testing::write_file(a.file("scene/notes.txt"), "mine\n");
  ASSERT_EQ(
      scene_gen_in(a.path(), "--preset small --seed 5 -o scene -q --force")
          .status,
      0);
  EXPECT_NE(testing::read_file(a.file("scene/scene.obj")), obj.str());
  EXPECT_EQ(testing::read_file(a.file("scene/notes.txt")), "mine\n");
  EXPECT_EQ(read_scene_info(a.file("scene/scene.json")).seed, 5u);
  EXPECT_EQ(testing::list_dir(a.file("scene")).size(), 5u);
  // An empty folder is fine without --force.
  testing::run("mkdir " + quote(b.file("empty")));
  EXPECT_EQ(scene_gen_in(b.path(), "--preset small -o empty -q").status, 0);
  EXPECT_EQ(testing::list_dir(b.file("empty")), kFiles);
}

TEST(SceneGenTool, HouseExpoPlyAndOptions) {
  testing::TempDir dir;
  const std::string plan =
      quote(testing::data_path("real/house_expo/0004d52d.json"));
  const testing::CommandResult r = scene_gen_in(
      dir.path(),
      "--house-expo " + plan +
          " --furnish --seed 3 --mesh-format ply --ceiling "
          "--robot-height 1.2 --wall-height 2.6 --resolution 0.1 -o h -q");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(testing::list_dir(dir.file("h")),
            (std::vector<std::string>{"floor.pgm", "floor.yaml", "scene.json",
                                      "scene.ply"}));
  EXPECT_EQ(testing::read_file(dir.file("h/scene.ply")).rfind("ply\n", 0), 0u);
  const SceneInfo info = read_scene_info(dir.file("h/scene.json"));
  EXPECT_EQ(info.source, "house_expo");
  EXPECT_EQ(info.plan_id, "0004d52d1aeeb8ae6de39d6bd993e992");
  EXPECT_EQ(info.mesh_file, "scene.ply");
  EXPECT_TRUE(info.furnished);
  EXPECT_TRUE(info.ceiling);
  EXPECT_FALSE(info.furniture.empty());
  EXPECT_DOUBLE_EQ(info.robot_height, 1.2);
  EXPECT_DOUBLE_EQ(info.wall_height, 2.6);
  EXPECT_DOUBLE_EQ(info.bbox_max.z(), 2.6);
  EXPECT_DOUBLE_EQ(read_floor_map(dir.file("h/floor.yaml")).cells.resolution(),
                   0.1);
  // Without --furnish a plan stays empty; presets are furnished unless
  // --no-furnish.
  ASSERT_EQ(
      scene_gen_in(dir.path(), "--house-expo " + plan + " -o bare -q").status,
      0);
  EXPECT_TRUE(read_scene_info(dir.file("bare/scene.json")).furniture.empty());
  ASSERT_EQ(
      scene_gen_in(dir.path(), "--preset medium --no-furnish -o m -q").status,
      0);
  EXPECT_TRUE(read_scene_info(dir.file("m/scene.json")).furniture.empty());
}

TEST(SceneGenTool, PrintConfig) {
  testing::TempDir dir;
  const testing::CommandResult r =
      scene_gen_in(dir.path(), "--preset large --seed 9 -o x --print-config");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* key : {"preset=\"large\"", "seed=9", "robot-height=1.5",
                          "epsilon=0.05", "resolution=0.05", "ceiling=false"})
    EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
  EXPECT_TRUE(testing::list_dir(dir.path()).empty());
}

}  // namespace
}  // namespace ts
