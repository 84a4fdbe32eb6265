// map-build library: up axes, option validation, and the analytic case of a
// flat wall seen from a known pose (occupied voxels exactly at the wall,
// free voxels in between, nothing behind it), plus build_map's output,
// determinism and chaining with --map-in.

#include "map/map_build.h"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>
#include <sys/stat.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "core/error.h"
#include "io/camera_intrinsics.h"
#include "io/depth_image.h"
#include "io/octomap_io.h"
#include "io/tum_trajectory.h"
#include "support/test_support.h"

namespace ts {
namespace {

using testing::TempDir;
using Key = std::tuple<int, int, int>;

constexpr double kRes = 0.1;   // metres
constexpr double kWall = 2.0;  // metres of z-depth
constexpr int kWidth = 16, kHeight = 12;
// The camera sits at a voxel centre and looks along world +x: camera z ->
// world +x, camera x -> world -y, camera y -> world -z.
const Eigen::Vector3d kCamera(0.05, 0.05, 1.05);

Pose3D camera_pose() {
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d(0, -1, 0);
  r.col(1) = Eigen::Vector3d(0, 0, -1);
  r.col(2) = Eigen::Vector3d(1, 0, 0);
  Pose3D p;
  p.translation = kCamera;
  p.rotation = Eigen::Quaterniond(r);
  return p;
}

// f = 10 px and the principal point on pixel (8, 6): at 2 m the pixels are
// 0.2 m apart and every ray ends on a voxel centre, far from voxel borders.
CameraIntrinsics wall_camera() {
  CameraIntrinsics c;
  c.width = kWidth;
  c.height = kHeight;
  c.fx = c.fy = 10.0;
  c.cx = 8.0;
  c.cy = 6.0;
  return c;
}

// A TUM RGB-D folder with `frames` identical wall frames at t = 1, 2, ...
// and a frame at t = 100 without a pose.
void make_wall_folder(const std::string& dir, int frames) {
  mkdir((dir + "/depth").c_str(), 0755);
  DepthImage d;
  d.width = kWidth;
  d.height = kHeight;
  d.raw.assign(kWidth * kHeight, static_cast<std::uint16_t>(kWall * 5000));
  std::string index;
  std::vector<StampedPose> truth;
  for (int k = 1; k <= frames; ++k) {
    const std::string name = "depth/" + std::to_string(k) + ".png";
    write_depth_png(dir + "/" + name, d);
    index += std::to_string(k) + ".0 " + name + "\n";
    truth.push_back({static_cast<double>(k), camera_pose()});
  }
  write_depth_png(dir + "/depth/lost.png", d);
  index += "100.0 depth/lost.png\n";
  testing::write_file(dir + "/depth.txt", index);
  write_tum(dir + "/groundtruth.txt", truth);
  write_intrinsics(dir + "/intrinsics.json", wall_camera());
}

Key key_of(const octomap::OcTree& tree, const Eigen::Vector3d& p) {
  const octomap::OcTreeKey k = tree.coordToKey(p.x(), p.y(), p.z());
  return {k[0], k[1], k[2]};
}

// Occupied voxels (expanded to the finest level) of `tree`.
std::set<Key> occupied(const octomap::OcTree& tree) {
  std::set<Key> out;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    EXPECT_EQ(it.getDepth(), 16u);  // a wall one voxel thick is not pruned
    const octomap::OcTreeKey k = it.getKey();
    out.insert({k[0], k[1], k[2]});
  }
  return out;
}

MapBuildOptions wall_options(const std::string& dir) {
  MapBuildOptions o;
  o.scans = dir;
  o.output = dir + "/map.ot";
  o.octree.resolution = kRes;
  return o;
}

TEST(MapBuild, UpAxisRotations) {
  const std::map<std::string, Eigen::Vector3d> up = {
      {"+z", {0, 0, 1}},  {"-z", {0, 0, -1}}, {"+y", {0, 1, 0}},
      {"-y", {0, -1, 0}}, {"+x", {1, 0, 0}},  {"-x", {-1, 0, 0}}};
  for (const auto& [name, axis] : up) {
    const Eigen::Matrix3d r = up_axis_rotation(name);
    EXPECT_EQ(r * axis, Eigen::Vector3d(0, 0, 1)) << name;
    EXPECT_NEAR((r * r.transpose() - Eigen::Matrix3d::Identity()).norm(), 0, 0)
        << name;
    EXPECT_EQ(r.determinant(), 1.0) << name;  // a rotation, not a mirror
  }
  // +y up (ICL-NUIM): the world's -z (in front of its first camera) becomes
  // the floor frame's +y.
  EXPECT_EQ(up_axis_rotation("+y") * Eigen::Vector3d(0, 0, -1),
            Eigen::Vector3d(0, 1, 0));
  EXPECT_THROW(up_axis_rotation("y"), Error);
  EXPECT_THROW(up_axis_rotation("+w"), Error);
}

TEST(MapBuild, ValidateRejectsNonsense) {
  const MapBuildOptions good = wall_options("/scans");
  EXPECT_NO_THROW(good.validate());
  auto expect_bad = [&](auto change, const std::string& option) {
    MapBuildOptions o = good;
    change(o);
    try {
      o.validate();
      FAIL() << option;
    } catch (const Error& e) {
      EXPECT_EQ(e.file(), option) << e.message();
    }
  };
  expect_bad([](auto& o) { o.octree.resolution = 0; }, "--resolution");
  expect_bad([](auto& o) { o.octree.prob_hit = 0.5; }, "--prob-hit");
  expect_bad([](auto& o) { o.octree.prob_hit = 1.0; }, "--prob-hit");
  expect_bad([](auto& o) { o.octree.prob_miss = 0.5; }, "--prob-miss");
  expect_bad([](auto& o) { o.octree.prob_miss = 0.0; }, "--prob-miss");
  expect_bad([](auto& o) { o.octree.clamp_min = 0.6; }, "--clamp-min");
  expect_bad([](auto& o) { o.octree.clamp_max = 0.4; }, "--clamp-max");
  expect_bad([](auto& o) { o.octree.clamp_max = 1.0; }, "--clamp-max");
  expect_bad([](auto& o) { o.stride = 0; }, "--stride");
  expect_bad([](auto& o) { o.association_tolerance = 0; },
             "--association-tolerance");
  expect_bad([](auto& o) { o.from = o.until = 5; }, "--from");
  expect_bad([](auto& o) { o.up_axis = "up"; }, "--up-axis");
  expect_bad(
      [](auto& o) {
        o.up_axis = "+y";
        o.has_world_to_floor = true;
      },
      "--world-to-floor");
  expect_bad([](auto& o) { o.output = "/scans/map.yaml"; }, "/scans/map.yaml");
}

TEST(MapBuild, WallAtKnownDistance) {
  TempDir dir;
  make_wall_folder(dir.path(), 1);
  const ScanLog log = ScanLog::open(dir.path());
  const MapBuildOptions o = wall_options(dir.path());
  octomap::OcTree tree(kRes);
  const MapBuildSummary s = insert_scans(log, o, tree);
  EXPECT_EQ(s.frames_used, 1u);
  ASSERT_EQ(s.skipped.size(), 1u);
  EXPECT_EQ(s.skipped[0].time, 100.0);
  EXPECT_NE(s.skipped[0].reason.find("no pose"), std::string::npos);
  EXPECT_EQ(s.points_inserted, std::size_t(kWidth * kHeight));

  // Pixel (u, v) ends at x = 0.05 + 2, y = 0.05 - (u - 8) 0.2,
  // z = 1.05 - (v - 6) 0.2: one distinct voxel per pixel.
  std::set<Key> expected;
  for (int v = 0; v < kHeight; ++v)
    for (int u = 0; u < kWidth; ++u)
      expected.insert(
          key_of(tree, {kCamera.x() + kWall, kCamera.y() - (u - 8) * 0.2,
                        kCamera.z() - (v - 6) * 0.2}));
  ASSERT_EQ(expected.size(), std::size_t(kWidth * kHeight));
  EXPECT_EQ(occupied(tree), expected);
  EXPECT_EQ(s.occupied_leaves, expected.size());
  // One hit each: log-odds of prob_hit 0.7.
  const octomap::OcTreeNode* wall =
      tree.search(kCamera.x() + kWall, kCamera.y(), kCamera.z());
  ASSERT_NE(wall, nullptr);
  EXPECT_NEAR(wall->getLogOdds(), std::log(0.7 / 0.3), 1e-6);

  // Free along the optical axis, one miss per voxel however many rays
  // crossed it; unknown behind the wall.
  for (int i = 0; i < 20; ++i) {
    const octomap::OcTreeNode* n =
        tree.search(kCamera.x() + i * kRes, kCamera.y(), kCamera.z());
    ASSERT_NE(n, nullptr) << i;
    EXPECT_FALSE(tree.isNodeOccupied(n)) << i;
    EXPECT_NEAR(n->getLogOdds(), std::log(0.4 / 0.6), 1e-6) << i;
  }
  EXPECT_EQ(tree.search(kCamera.x() + kWall + kRes, kCamera.y(), kCamera.z()),
            nullptr);

  // The summary's box: the wall's voxel cubes, in the floor frame.
  EXPECT_NEAR(s.bbox_min.x(), 2.0, 1e-9);
  EXPECT_NEAR(s.bbox_max.x(), 2.1, 1e-9);
  EXPECT_NEAR(s.bbox_min.y(), 0.05 - 7 * 0.2 - 0.05, 1e-9);
  EXPECT_NEAR(s.bbox_max.y(), 0.05 + 8 * 0.2 + 0.05, 1e-9);
  EXPECT_NEAR(s.bbox_min.z(), 1.05 - 5 * 0.2 - 0.05, 1e-9);
  EXPECT_NEAR(s.bbox_max.z(), 1.05 + 6 * 0.2 + 0.05, 1e-9);
  EXPECT_EQ(s.resolution, kRes);
}

TEST(MapBuild, MaxRangeOnlyClearsFreeSpace) {
  TempDir dir;
  make_wall_folder(dir.path(), 1);
  const ScanLog log = ScanLog::open(dir.path());
  MapBuildOptions o = wall_options(dir.path());
  o.octree.max_range = 1.0;
  octomap::OcTree tree(kRes);
  const MapBuildSummary s = insert_scans(log, o, tree);
  EXPECT_EQ(s.occupied_leaves, 0u);
  EXPECT_NE(tree.search(kCamera.x() + 0.9, kCamera.y(), kCamera.z()), nullptr);
  EXPECT_EQ(tree.search(kCamera.x() + 1.5, kCamera.y(), kCamera.z()), nullptr);

  // The camera's max_range is the default.
  CameraIntrinsics cam = wall_camera();
  cam.max_range = 1.0;
  ScanLogOptions lo;
  lo.intrinsics = cam;
  octomap::OcTree tree2(kRes);
  o.octree.max_range = -1;
  EXPECT_EQ(
      insert_scans(ScanLog::open(dir.path(), lo), o, tree2).occupied_leaves,
      0u);
  // ... and 0 overrides it with "unlimited".
  octomap::OcTree tree3(kRes);
  o.octree.max_range = 0;
  EXPECT_EQ(
      insert_scans(ScanLog::open(dir.path(), lo), o, tree3).occupied_leaves,
      std::size_t(kWidth * kHeight));
}

TEST(MapBuild, WorldToFloorMovesTheWall) {
  TempDir dir;
  make_wall_folder(dir.path(), 1);
  const ScanLog log = ScanLog::open(dir.path());
  MapBuildOptions o = wall_options(dir.path());
  o.has_world_to_floor = true;
  o.world_to_floor.translation = Eigen::Vector3d(0, 0, 1.0);  // floor 1 m lower
  octomap::OcTree tree(kRes);
  const MapBuildSummary s = insert_scans(log, o, tree);
  EXPECT_NEAR(s.bbox_min.z(), 1.05 - 5 * 0.2 - 0.05 + 1.0, 1e-9);
  const octomap::OcTreeNode* n =
      tree.search(kCamera.x() + kWall, kCamera.y(), kCamera.z() + 1.0);
  ASSERT_NE(n, nullptr);
  EXPECT_TRUE(tree.isNodeOccupied(n));

  // Up axis -x: world x (the viewing direction) becomes floor -z.
  MapBuildOptions down = wall_options(dir.path());
  down.up_axis = "-x";
  octomap::OcTree tree2(kRes);
  const MapBuildSummary s2 = insert_scans(log, down, tree2);
  EXPECT_NEAR(s2.bbox_min.z(), -2.1, 1e-9);
  EXPECT_NEAR(s2.bbox_max.z(), -2.0, 1e-9);
}

TEST(MapBuild, TimeWindowAndRepeatedFrames) {
  TempDir dir;
  make_wall_folder(dir.path(), 3);
  const ScanLog log = ScanLog::open(dir.path());
  MapBuildOptions o = wall_options(dir.path());
  o.from = 2.0;   // frames 2 and 3
  o.until = 4.0;  // the pose-less frame at 100 s is outside
  octomap::OcTree tree(kRes);
  const MapBuildSummary s = insert_scans(log, o, tree);
  EXPECT_EQ(s.frames_used, 2u);
  EXPECT_EQ(s.frames_out_of_window, 2u);
  EXPECT_TRUE(s.skipped.empty());
  const octomap::OcTreeNode* wall =
      tree.search(kCamera.x() + kWall, kCamera.y(), kCamera.z());
  ASSERT_NE(wall, nullptr);
  EXPECT_NEAR(wall->getLogOdds(), 2 * std::log(0.7 / 0.3), 1e-5);
}

TEST(MapBuild, BuildMapWritesADeterministicMapAndChains) {
  TempDir dir;
  make_wall_folder(dir.path(), 3);
  MapBuildOptions o = wall_options(dir.path());
  o.provenance = "test";
  const MapBuildSummary s = build_map(o);
  EXPECT_EQ(s.output, o.output);
  EXPECT_EQ(s.frames_used, 3u);
  const std::string first = testing::read_file(o.output);
  build_map(o);
  EXPECT_EQ(testing::read_file(o.output), first);  // byte-identical re-run

  const OctreeFile all = read_octree(o.output);
  EXPECT_EQ(all.provenance, "test");
  EXPECT_EQ(occupied(*all.tree).size(), std::size_t(kWidth * kHeight));

  // Frames [1, 2) then [2, inf) with --map-in: the same leaves as all at once
  // (the per-voxel log-odds sums are added in the same order).
  MapBuildOptions a = o, b = o;
  a.until = 2.0;
  a.output = dir.file("a.ot");
  build_map(a);
  b.from = 2.0;
  b.map_in = a.output;
  b.output = dir.file("b.ot");
  const MapBuildSummary sb = build_map(b);
  EXPECT_EQ(sb.frames_used, 2u);
  const OctreeFile chained = read_octree(b.output);
  std::map<std::tuple<int, int, int, int>, float> l1, l2;
  for (auto it = all.tree->begin_leafs(); it != all.tree->end_leafs(); ++it)
    l1[{it.getKey()[0], it.getKey()[1], it.getKey()[2],
        static_cast<int>(it.getDepth())}] = it->getLogOdds();
  for (auto it = chained.tree->begin_leafs(); it != chained.tree->end_leafs();
       ++it)
    l2[{it.getKey()[0], it.getKey()[1], it.getKey()[2],
        static_cast<int>(it.getDepth())}] = it->getLogOdds();
  EXPECT_EQ(l1, l2);

  // JSON summary.
  const auto j = nlohmann::json::parse(sb.to_json());
  EXPECT_EQ(j["frames_used"], 2);
  EXPECT_EQ(j["frames_skipped"], 1);
  EXPECT_EQ(j["skipped"][0]["file"], dir.path() + "/depth/lost.png");
  EXPECT_EQ(j["bbox"]["frame"], "floor");
  EXPECT_DOUBLE_EQ(j["bbox"]["min"][0].get<double>(), 2.0);
  EXPECT_EQ(j["output"], b.output);
  EXPECT_EQ(j.count("seconds"), 0u);

  // .bt output.
  MapBuildOptions bt = o;
  bt.output = dir.file("m.bt");
  build_map(bt);
  EXPECT_TRUE(read_octree(bt.output).binary);
}

TEST(MapBuild, BuildMapErrorsLeaveNoOutput) {
  TempDir dir;
  make_wall_folder(dir.path(), 1);
  MapBuildOptions o = wall_options(dir.path());
  o.output = dir.file("out.ot");
  // A map of another resolution.
  MapBuildOptions coarse = o;
  coarse.octree.resolution = 0.2;
  coarse.output = dir.file("coarse.ot");
  build_map(coarse);
  MapBuildOptions chained = o;
  chained.map_in = coarse.output;
  try {
    build_map(chained);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), coarse.output);
    EXPECT_NE(e.message().find("resolution of 0.2 m"), std::string::npos);
  }
  // The output would overwrite --map-in.
  MapBuildOptions same = coarse;
  same.map_in = coarse.output;
  EXPECT_THROW(build_map(same), Error);
  // Missing pieces.
  MapBuildOptions missing = o;
  missing.map_in = dir.file("none.ot");
  EXPECT_THROW(build_map(missing), Error);
  missing = o;
  missing.scans = dir.file("none");
  EXPECT_THROW(build_map(missing), Error);
  missing = o;
  missing.output = dir.file("no/folder/map.ot");
  EXPECT_THROW(build_map(missing), Error);
  EXPECT_FALSE(testing::file_exists(o.output));
  for (const std::string& name : testing::list_dir(dir.path()))
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << name;
}

}  // namespace
}  // namespace ts
