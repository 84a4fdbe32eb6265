// Ground-truth surface voxels and coverage (eval/coverage.h) on a tiny
// analytic scene: a 2 m x 1.5 m box room whose walls lie on voxel centres,
// so every count is known by hand, plus a sealed box outside it whose faces
// no sensor in the room can see; the voxels' normal axes and lattice steps
// (walls on the lattice, a wall at 45 degrees, a thin two-faced panel).
// Strict and normal-tolerance coverage of hand-made OctoMaps against the
// hand counts and against set lookups (random maps); the old 3D dilation
// only for contrast.

#include "eval/coverage.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <random>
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

// Both rules by set lookups over the marked voxels (the reference).
CoverageRates brute_force(const GroundTruthSurface& gt,
                          const std::vector<Eigen::Vector3i>& occupied) {
  std::set<Key> occ;
  for (const Eigen::Vector3i& o : occupied) occ.insert({o.x(), o.y(), o.z()});
  auto has = [&](const Eigen::Vector3i& v) {
    return occ.count({v.x(), v.y(), v.z()}) > 0;
  };
  CoverageRates r;
  r.strict.total = r.normal.total = gt.voxels.size();
  for (std::size_t q = 0; q < gt.voxels.size(); ++q) {
    const Eigen::Vector3i& v = gt.voxels[q];
    const Eigen::Vector3i& d = gt.normal_steps[q];
    r.strict.observed += has(v);
    r.normal.observed += has(v) || has(v + d) || has(v - d);
  }
  return r;
}

// The old, loose figure: an occupied voxel within Chebyshev distance 1 (a
// 3D dilation). Only for contrast: no metric reports it any more.
std::size_t dilated(const GroundTruthSurface& gt,
                    const std::vector<Eigen::Vector3i>& occupied) {
  std::size_t n = 0;
  for (const Eigen::Vector3i& g : gt.voxels) {
    bool seen = false;
    for (const Eigen::Vector3i& o : occupied)
      seen = seen || (g - o).cwiseAbs().maxCoeff() <= 1;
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

TEST(GroundTruthSurface, NormalAxesAndLatticeSteps) {
  // The walls' axes are the coordinate axes, signed positive.
  const GroundTruthSurface gt = ground_truth_surface(room(), options());
  ASSERT_EQ(gt.normals.size(), gt.voxels.size());
  ASSERT_EQ(gt.normal_steps.size(), gt.voxels.size());
  for (std::size_t q = 0; q < gt.voxels.size(); ++q) {
    const Eigen::Vector3i& v = gt.voxels[q];
    const bool x_wall = v.x() == 0 || v.x() == 40;
    const Eigen::Vector3f want =
        x_wall ? Eigen::Vector3f(1, 0, 0) : Eigen::Vector3f(0, 1, 0);
    EXPECT_LT((gt.normals[q] - want).norm(), 1e-6f) << v.transpose();
    EXPECT_EQ(gt.normal_steps[q], want.cast<int>()) << v.transpose();
  }
  // A free-standing wall at 45 degrees and a 1 cm panel whose two opposite
  // faces share voxel column i = 30: the diagonal's voxels step diagonally,
  // the panel's faces agree on +x instead of cancelling.
  TriangleMesh m = room();
  m.append(testing::grid_rectangle(V(0.41, 0.40, 0), V(0.7, 0.7, 0),
                                   V(0, 0, 2.5), 1));
  m.append(
      testing::grid_rectangle(V(1.51, 0.3, 0), V(0, 0.3, 0), V(0, 0, 2.5), 1));
  m.append(testing::grid_rectangle(V(1.52, 0.3, 0), V(0, 0, 2.5), V(0, 0.3, 0),
                                   1));  // facing the other way
  const GroundTruthSurface more = ground_truth_surface(m, options());
  int diagonal = 0, panel = 0;
  for (std::size_t q = 0; q < more.voxels.size(); ++q) {
    const Eigen::Vector3i& v = more.voxels[q];
    if (v.x() == 0 || v.x() == 40 || v.y() == 0 || v.y() == 30) continue;
    const Eigen::Vector3d n = more.normals[q].cast<double>();
    EXPECT_NEAR(n.norm(), 1.0, 1e-6);
    if (v.x() == 30) {
      ++panel;
      EXPECT_LT((n - V(1, 0, 0)).norm(), 1e-6) << v.transpose();
      EXPECT_EQ(more.normal_steps[q], Eigen::Vector3i(1, 0, 0));
    } else {
      ++diagonal;
      EXPECT_NEAR(std::abs(n.dot(V(1, -1, 0).normalized())), 1.0, 1e-6)
          << v.transpose();
      EXPECT_EQ(more.normal_steps[q], Eigen::Vector3i(1, -1, 0));
    }
  }
  EXPECT_EQ(panel, 6 * 29);  // y in [0.3, 0.6]: rows j = 6..11
  // x - y = 0.01 for x in [0.41, 1.11]: (8, 8), (i, i - 1) and (i, i) for
  // i = 9..21, then (22, 21): 28 a layer (see the analytic test below).
  EXPECT_EQ(diagonal, 28 * 29);

  // The step rule on its own: the face until 22.5 degrees off it, then the
  // edge; the corner along the space diagonal; signs do not matter.
  auto at = [](double deg) {
    const double a = deg * M_PI / 180.0;
    return V(std::cos(a), std::sin(a), 0);
  };
  EXPECT_EQ(normal_lattice_step(V(1, 0, 0)), Eigen::Vector3i(1, 0, 0));
  EXPECT_EQ(normal_lattice_step(V(0, 0, -1)), Eigen::Vector3i(0, 0, 1));
  EXPECT_EQ(normal_lattice_step(at(22.0)), Eigen::Vector3i(1, 0, 0));
  EXPECT_EQ(normal_lattice_step(at(23.0)), Eigen::Vector3i(1, 1, 0));
  EXPECT_EQ(normal_lattice_step(at(-67.0)), Eigen::Vector3i(1, -1, 0));
  EXPECT_EQ(normal_lattice_step(at(-68.0)), Eigen::Vector3i(0, 1, 0));
  EXPECT_EQ(normal_lattice_step(-at(135.0)), Eigen::Vector3i(1, -1, 0));
  EXPECT_EQ(normal_lattice_step(V(1, 1, 1).normalized()),
            Eigen::Vector3i(1, 1, 1));
  EXPECT_EQ(normal_lattice_step(V(-1, 1, 1).normalized()),
            Eigen::Vector3i(1, -1, -1));
}

TEST(Coverage, StrictCountsExactlyTheOccupiedSurfaceVoxels) {
  const GroundTruthSurface gt = ground_truth_surface(room(), options());
  const std::size_t total = 136u * 29u;
  // Exactly the visible voxels of the x = 0.025 wall: both rules count
  // them and nothing else (the y-walls' end voxels beside them, which a 3D
  // dilation would add, lie along the surface, not along their normal).
  std::vector<Eigen::Vector3i> wall;
  for (int k = 1; k <= 29; ++k)
    for (int j = 1; j <= 29; ++j) wall.emplace_back(0, j, k);
  const CoverageRates exact = surface_coverage(map_with(wall), gt);
  EXPECT_EQ(exact.strict.observed, 29u * 29u);
  EXPECT_EQ(exact.strict.total, total);
  EXPECT_EQ(exact.normal.observed, 29u * 29u);
  EXPECT_EQ(exact.normal.total, total);
  EXPECT_DOUBLE_EQ(exact.strict.rate(), 29.0 * 29.0 / (136.0 * 29.0));
  EXPECT_EQ(dilated(gt, wall), 29u * 29u + 2u * 29u);

  // Isolated voxels of that wall, every 4th row and layer: each counts
  // alone; its tangential neighbours (the same wall) count under neither.
  std::vector<Eigen::Vector3i> dots, front, behind, diagonal;
  for (int k = 1; k <= 29; k += 4)
    for (int j = 2; j <= 28; j += 4) {
      dots.emplace_back(0, j, k);
      front.emplace_back(1, j, k);         // one voxel into the room
      behind.emplace_back(-1, j, k);       // one voxel into the wall's back
      diagonal.emplace_back(1, j + 1, k);  // along the normal and beside
    }
  const std::size_t n = dots.size();  // 8 layers x 7 rows
  ASSERT_EQ(n, 56u);
  const CoverageRates d = surface_coverage(map_with(dots), gt);
  EXPECT_EQ(d.strict.observed, n);
  EXPECT_EQ(d.normal.observed, n);
  // 3 x 3 each, 2 x 3 in the band's bottom and top layers.
  EXPECT_EQ(dilated(gt, dots), 9 * n - 6 * 7);
  // Shifted one voxel along the normal, either side: normal only.
  for (const auto* shifted : {&front, &behind}) {
    const CoverageRates r = surface_coverage(map_with(*shifted), gt);
    EXPECT_EQ(r.strict.observed, 0u);
    EXPECT_EQ(r.normal.observed, n);
    EXPECT_EQ(r.normal.observed, brute_force(gt, *shifted).normal.observed);
  }
  // Shifted along the normal and one voxel along the wall: the voxel in
  // front of which it lies counts, the one it was meant for does not.
  const CoverageRates diag = surface_coverage(map_with(diagonal), gt);
  EXPECT_EQ(diag.strict.observed, 0u);
  EXPECT_EQ(diag.normal.observed, n);
  // A tangential shift off the surface's edge: the wall's top layer k = 29
  // observed one layer higher (k = 30, above the band) counts under neither.
  std::vector<Eigen::Vector3i> above;
  for (int j = 1; j <= 29; ++j) above.emplace_back(0, j, 30);
  const CoverageRates up = surface_coverage(map_with(above), gt);
  EXPECT_EQ(up.strict.observed, 0u);
  EXPECT_EQ(up.normal.observed, 0u);
  EXPECT_EQ(dilated(gt, above), 29u + 2u);  // + the y-walls' end voxels

  // The y = 0.025 wall's hits one voxel into the room (j = 1): the y-wall
  // under the normal tolerance, and the x-walls' voxels (0, 1, k) and
  // (40, 1, k), whose normal neighbours (1, 1, k) and (39, 1, k) are hits.
  std::vector<Eigen::Vector3i> shifted, far;
  for (int k = 1; k <= 29; ++k)
    for (int i = 1; i <= 39; ++i) {
      shifted.emplace_back(i, 1, k);
      far.emplace_back(i, 2, k);
    }
  const CoverageRates s1 = surface_coverage(map_with(shifted), gt);
  EXPECT_EQ(s1.strict.observed, 0u);
  EXPECT_EQ(s1.normal.observed, 39u * 29u + 2u * 29u);
  EXPECT_EQ(dilated(gt, shifted), 39u * 29u + 4u * 29u);
  // Two voxels into the room: only the x-walls' voxels at j = 2.
  const CoverageRates s2 = surface_coverage(map_with(far), gt);
  EXPECT_EQ(s2.strict.observed, 0u);
  EXPECT_EQ(s2.normal.observed, 2u * 29u);

  // Free (observed empty) voxels on the wall do not count.
  const CoverageRates free = surface_coverage(map_with({}, wall), gt);
  EXPECT_EQ(free.strict.observed, 0u);
  EXPECT_EQ(free.normal.observed, 0u);
  // The missed voxels split by the map's state of the voxel itself: the
  // wall's 29 x 29 are free, the rest unknown.
  EXPECT_EQ(free.missed_free, 29u * 29u);
  EXPECT_EQ(free.missed_unknown, total - 29u * 29u);
  // Hits one voxel in front of the dots: normal only, so missed neither
  // way; the other wall voxels are unknown.
  const CoverageRates fr = surface_coverage(map_with(front), gt);
  EXPECT_EQ(fr.missed_free, 0u);
  EXPECT_EQ(fr.missed_unknown, total - n);
  // Hit and free voxels mixed: the states say which is which, per voxel.
  std::vector<Eigen::Vector3i> wall_free;
  for (const Eigen::Vector3i& v : wall)
    if (std::find(dots.begin(), dots.end(), v) == dots.end())
      wall_free.push_back(v);
  const std::vector<VoxelState> states =
      coverage_states(map_with(dots, wall_free), gt);
  ASSERT_EQ(states.size(), total);
  std::size_t strict = 0, missed_free = 0;
  for (std::size_t q = 0; q < states.size(); ++q) {
    const bool on_wall = gt.voxels[q].x() == 0 && gt.voxels[q].y() >= 1 &&
                         gt.voxels[q].y() <= 29;
    if (states[q] == VoxelState::kStrict) ++strict;
    if (states[q] == VoxelState::kMissedFree) {
      ++missed_free;
      EXPECT_TRUE(on_wall);
    }
    if (!on_wall) EXPECT_EQ(states[q], VoxelState::kMissedUnknown);
  }
  EXPECT_EQ(strict, n);
  EXPECT_EQ(missed_free, 29u * 29u - n);
  const CoverageRates mixed = count_coverage(states);
  EXPECT_EQ(mixed.strict.observed, n);
  EXPECT_EQ(mixed.missed_free + mixed.missed_unknown,
            mixed.normal.total - mixed.normal.observed);

  // Everything: full coverage; the map's resolution must match.
  const CoverageRates all = surface_coverage(map_with(gt.voxels), gt);
  EXPECT_EQ(all.strict.rate(), 1.0);
  EXPECT_EQ(all.normal.rate(), 1.0);
  octomap::OcTree coarse(0.1);
  EXPECT_THROW(surface_coverage(coarse, gt), Error);
  GroundTruthSurface bare = gt;
  bare.normal_steps.clear();
  EXPECT_THROW(surface_coverage(map_with(wall), bare), Error);
}

// The ground-truth voxels of `gt` off the room's four walls, and `shift`
// added to each (a map's hits displaced from the surface).
std::vector<Eigen::Vector3i> inner_voxels(const GroundTruthSurface& gt,
                                          const Eigen::Vector3i& shift) {
  std::vector<Eigen::Vector3i> out;
  for (const Eigen::Vector3i& v : gt.voxels)
    if (v.x() != 0 && v.x() != 40 && v.y() != 0 && v.y() != 30)
      out.push_back(v + shift);
  return out;
}

// A free-standing panel in the room, 2.5 m high, in the plane x = `x` for
// y in [y0, y1]; `flip` reverses its winding (the other face's normal).
TriangleMesh panel(double x, double y0, double y1, bool flip = false) {
  const V a(0, y1 - y0, 0), b(0, 0, 2.5);
  return flip ? testing::grid_rectangle(V(x, y0, 0), b, a, 1)
              : testing::grid_rectangle(V(x, y0, 0), a, b, 1);
}

TEST(Coverage, StrictAndNormalOnAnalyticSurfaces) {
  const Eigen::Vector3i none(0, 0, 0), ex(1, 0, 0), ey(0, 1, 0);
  // 1. A plane on a voxel boundary: x = 1.50 separates columns 29 and 30.
  //    The mesh puts its voxels into one of them (rounding decides which),
  //    a sensor's hits may land in the other: strict misses all of them,
  //    the normal tolerance counts all. y in [0.325, 0.575]: rows 6..11,
  //    whose edges lie on voxel centres (no rounding there).
  {
    TriangleMesh m = room();
    m.append(panel(1.50, 0.325, 0.575));
    const GroundTruthSurface gt = ground_truth_surface(m, options());
    const std::vector<Eigen::Vector3i> on = inner_voxels(gt, none);
    ASSERT_EQ(on.size(), 6u * 29u);
    const int column = on.front().x();
    ASSERT_TRUE(column == 29 || column == 30) << column;
    for (std::size_t q = 0; q < gt.voxels.size(); ++q)
      if (gt.voxels[q].x() == column && gt.voxels[q].y() != 0 &&
          gt.voxels[q].y() != 30) {
        EXPECT_EQ(gt.normal_steps[q], ex);
        EXPECT_TRUE(gt.voxels[q].y() >= 6 && gt.voxels[q].y() <= 11);
      }
    const Eigen::Vector3i across = column == 29 ? ex : Eigen::Vector3i(-ex);
    const CoverageRates exact = surface_coverage(map_with(on), gt);
    EXPECT_EQ(exact.strict.observed, 6u * 29u);
    EXPECT_EQ(exact.normal.observed, 6u * 29u);
    const CoverageRates other =
        surface_coverage(map_with(inner_voxels(gt, across)), gt);
    EXPECT_EQ(other.strict.observed, 0u);
    EXPECT_EQ(other.normal.observed, 6u * 29u);
    EXPECT_DOUBLE_EQ(other.normal.rate(),
                     6.0 * 29.0 / double(gt.voxels.size()));
    // Two voxels off: neither. One row along the panel (y + 1): strict
    // finds the 5 x 29 voxels that are hit themselves, the normal
    // tolerance no more (the 3D dilation would count all 6 x 29 and more).
    const CoverageRates two =
        surface_coverage(map_with(inner_voxels(gt, 2 * across)), gt);
    EXPECT_EQ(two.strict.observed, 0u);
    EXPECT_EQ(two.normal.observed, 0u);
    const std::vector<Eigen::Vector3i> along = inner_voxels(gt, ey);
    const CoverageRates side = surface_coverage(map_with(along), gt);
    EXPECT_EQ(side.strict.observed, 5u * 29u);
    EXPECT_EQ(side.normal.observed, 5u * 29u);
    EXPECT_EQ(dilated(gt, along), 6u * 29u);
  }
  // 2. A wall at 45 degrees: x - y = 0.01 for x in [0.41, 1.13], normal
  //    (1, -1, 0) / sqrt(2). For x in [0.05 i, 0.05 i + 0.01) it lies in
  //    row j = i - 1, else in row i: per layer the voxels (8, 8), then
  //    (i, i - 1) and (i, i) for i = 9..22 (29; both ends off the voxel
  //    boundaries), a staircase two voxels wide. Hits one diagonal step
  //    d = (1, -1, 0) off (either side) leave the staircase (j - i = -2 or
  //    -3, or 1 and 2): strict none, normal all; two steps off: none.
  {
    TriangleMesh m = room();
    m.append(testing::grid_rectangle(V(0.41, 0.40, 0), V(0.72, 0.72, 0),
                                     V(0, 0, 2.5), 1));
    const GroundTruthSurface gt = ground_truth_surface(m, options());
    const std::vector<Eigen::Vector3i> on = inner_voxels(gt, none);
    ASSERT_EQ(on.size(), 29u * 29u);
    for (const Eigen::Vector3i& v : on) {
      EXPECT_TRUE(v.y() - v.x() == 0 || v.y() - v.x() == -1) << v.transpose();
      EXPECT_TRUE(v.x() >= 8 && v.x() <= 22) << v.transpose();
    }
    const Eigen::Vector3i d(1, -1, 0);
    for (const Eigen::Vector3i& shift : {d, Eigen::Vector3i(-d)}) {
      const CoverageRates r =
          surface_coverage(map_with(inner_voxels(gt, shift)), gt);
      EXPECT_EQ(r.strict.observed, 0u) << shift.transpose();
      EXPECT_EQ(r.normal.observed, 29u * 29u) << shift.transpose();
    }
    const CoverageRates far =
        surface_coverage(map_with(inner_voxels(gt, 2 * d)), gt);
    EXPECT_EQ(far.strict.observed, 0u);
    EXPECT_EQ(far.normal.observed, 0u);
    // An axis step (1, 0, 0), half along the normal, half along the wall:
    // (i, i) moves to (i + 1, i), itself a surface voxel for i = 8..21
    // (strict: 14 a layer); (i, i - 1) to (i + 1, i - 1), the diagonal
    // neighbour of (i, i) for i = 9..22 (normal: those 14 more). Only
    // (8, 8) stays unseen, which the 3D dilation would count too.
    const std::vector<Eigen::Vector3i> sx = inner_voxels(gt, ex);
    const CoverageRates axis = surface_coverage(map_with(sx), gt);
    EXPECT_EQ(axis.strict.observed, 14u * 29u);
    EXPECT_EQ(axis.normal.observed, 28u * 29u);
    EXPECT_EQ(dilated(gt, sx), 29u * 29u);
  }
  // 3. A thin object: a 1 cm panel whose two faces (x = 1.51 and 1.52,
  //    opposite normals) share column 30. The sign-blind axis is +x, so the
  //    hits in front of either face (column 29 or 31) count under the
  //    normal tolerance; a signed mean normal would cancel to nothing.
  {
    TriangleMesh m = room();
    m.append(panel(1.51, 0.325, 0.575, true));
    m.append(panel(1.52, 0.325, 0.575));
    const GroundTruthSurface gt = ground_truth_surface(m, options());
    const std::vector<Eigen::Vector3i> on = inner_voxels(gt, none);
    ASSERT_EQ(on.size(), 6u * 29u);
    for (const Eigen::Vector3i& v : on) EXPECT_EQ(v.x(), 30);
    for (const Eigen::Vector3i& shift : {ex, Eigen::Vector3i(-ex)}) {
      const CoverageRates r =
          surface_coverage(map_with(inner_voxels(gt, shift)), gt);
      EXPECT_EQ(r.strict.observed, 0u);
      EXPECT_EQ(r.normal.observed, 6u * 29u);
    }
    const CoverageRates exact = surface_coverage(map_with(on), gt);
    EXPECT_EQ(exact.strict.observed, 6u * 29u);
  }
}

TEST(Coverage, AgreesWithSetLookupsOnRandomMaps) {
  // The room with the diagonal wall (diagonal steps), random occupied
  // voxels on and around the surface: both counts equal the reference's.
  TriangleMesh m = room();
  m.append(testing::grid_rectangle(V(0.41, 0.40, 0), V(0.7, 0.7, 0),
                                   V(0, 0, 2.5), 1));
  const GroundTruthSurface gt = ground_truth_surface(m, options());
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> off(-1, 1), pick(0, 9);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<Eigen::Vector3i> occupied;
    for (const Eigen::Vector3i& v : gt.voxels)
      if (pick(rng) < 2 + trial)
        occupied.push_back(v + Eigen::Vector3i(off(rng), off(rng), off(rng)));
    const CoverageRates got = surface_coverage(map_with(occupied), gt);
    const CoverageRates want = brute_force(gt, occupied);
    EXPECT_EQ(got.strict.observed, want.strict.observed) << trial;
    EXPECT_EQ(got.normal.observed, want.normal.observed) << trial;
    EXPECT_GT(got.normal.observed, got.strict.observed);
    EXPECT_LT(got.normal.observed, dilated(gt, occupied));
  }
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
