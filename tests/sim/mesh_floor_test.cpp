// mesh_floor (sim/mesh_floor.h): the floor, ground-truth map and start of a
// bare mesh by ray casting, checked against scene-gen's analytic ground
// truth of the same mesh (the band rule of docs/formats.md "Scenes").

#include "sim/mesh_floor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>

#include "core/error.h"
#include "sim/scene_gen.h"

namespace ts {
namespace {

struct Agreement {
  long cells = 0, same = 0;
  long confusion[3][3] = {};  // [ray cast][truth]: unknown, free, occupied
  double share() const { return static_cast<double>(same) / cells; }
  std::string text() const {
    std::string t = std::to_string(same) + " of " + std::to_string(cells) +
                    " (ray cast x truth, unknown/free/occupied):";
    for (const auto& row : confusion)
      for (long v : row) t += " " + std::to_string(v);
    return t;
  }
};

int class_index(std::int8_t v) {
  return v == kCellUnknown ? 0 : v == kCellFree ? 1 : 2;
}

Agreement compare(const FloorMap& a, const FloorMap& b) {
  Agreement out;
  EXPECT_EQ(a.cells.width(), b.cells.width());
  EXPECT_EQ(a.cells.height(), b.cells.height());
  EXPECT_LT((a.cells.origin() - b.cells.origin()).norm(), 1e-9);
  if (a.cells.width() != b.cells.width() ||
      a.cells.height() != b.cells.height())
    return out;
  for (std::size_t k = 0; k < a.cells.geometry().size(); ++k) {
    ++out.cells;
    if (a.cells[k] == b.cells[k]) ++out.same;
    ++out.confusion[class_index(a.cells[k])][class_index(b.cells[k])];
  }
  return out;
}

// Generated scenes (one with a ceiling, which faces down into the rooms):
// the ray-cast map equals the analytic ground truth cell for cell.
TEST(MeshFloor, MatchesTheGeneratedGroundTruth) {
  for (const auto& [preset, seed, ceiling] :
       {std::tuple{ScenePreset::kSmall, 1, false},
        std::tuple{ScenePreset::kSmall, 2, true},
        std::tuple{ScenePreset::kMedium, 7, false}}) {
    SceneOptions so;
    so.seed = seed;
    so.ceiling = ceiling;
    const Scene scene = generate_scene(preset, so);
    const MeshFloor f = mesh_floor(scene.mesh, {}, "scene.ply");
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_NEAR(f.floor_z, 0.0, 1e-6);
    EXPECT_NEAR(f.tilt_deg, 0.0, 0.1);
    const Agreement a = compare(f.map, scene.floor_map);
    EXPECT_EQ(a.same, a.cells) << a.text();
    // The start is free in the truth and clear by the robot plus a cell.
    const Eigen::Vector2i c =
        scene.floor_map.cells.world_to_cell(f.start.position());
    EXPECT_EQ(scene.floor_map.cells.at(c.x(), c.y()), kCellFree);
    EXPECT_GE(f.start_clearance, 0.28 + 0.05 - 1e-9);
  }
}

// The floor need not lie at z = 0: a mesh lifted by 0.8 m gives the same
// map with floor_z = 0.8; one tilted by 10 degrees is refused.
TEST(MeshFloor, FindsAFloorAwayFromZeroAndRefusesATiltedOne) {
  SceneOptions so;
  so.seed = 3;
  const Scene scene = generate_scene(ScenePreset::kSmall, so);
  const MeshFloor level = mesh_floor(scene.mesh, {}, "scene.ply");
  TriangleMesh lifted = scene.mesh;
  for (Eigen::Vector3f& v : lifted.vertices) v.z() += 0.8f;
  const MeshFloor up = mesh_floor(lifted, {}, "lifted.ply");
  EXPECT_NEAR(up.floor_z, 0.8, 1e-5);
  const Agreement a = compare(up.map, level.map);
  EXPECT_GE(a.share(), 0.999) << a.text();
  EXPECT_LT((up.start.position() - level.start.position()).norm(), 1e-9);

  TriangleMesh tilted = scene.mesh;
  const float c = std::cos(0.1745f), s = std::sin(0.1745f);
  for (Eigen::Vector3f& v : tilted.vertices)
    v = Eigen::Vector3f(v.x(), c * v.y() - s * v.z(), s * v.y() + c * v.z());
  try {
    mesh_floor(tilted, {}, "tilted.ply");
    ADD_FAILURE() << "a 10-degree floor was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "tilted.ply");
    EXPECT_NE(std::string(e.what()).find("tilted"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(mesh_floor(TriangleMesh{}, {}, "empty.ply"), Error);
  MeshFloorOptions bad;
  bad.epsilon = 2.0;
  EXPECT_THROW(mesh_floor(scene.mesh, bad, "scene.ply"), Error);
}

}  // namespace
}  // namespace ts
