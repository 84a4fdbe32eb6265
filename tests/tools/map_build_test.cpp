// End-to-end runs of the real map-build binary: the ICL-NUIM frames (y up,
// negative fy), determinism of the output file, the same frames stored as
// 16-bit PGMs and as float TIFFs named by timestamp (the same map), camera
// profiles by name, and bad input through the tool frame (exit status, one
// error line, no output file), including folders without a usable frame.

#include <gtest/gtest.h>
#include <octomap/AbstractOcTree.h>
#include <octomap/OcTree.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>

#include "io/depth_image.h"
#include "io/octomap_io.h"
#include "support/test_support.h"

namespace ts {
namespace {

using testing::quote;
using testing::read_file;
using testing::run_tool;
using testing::TempDir;

const std::string kIcl = testing::data_path("real/icl_nuim_5");

// The intrinsics published with the ICL-NUIM data (README of the data).
std::string write_icl_intrinsics(const TempDir& dir) {
  const std::string path = dir.file("icl.json");
  testing::write_file(path,
                      R"({"width": 640, "height": 480, "fx": 481.2,
                          "fy": -480.0, "cx": 319.5, "cy": 239.5,
                          "depth_scale": 5000})");
  return path;
}

// No temporary files left by the atomic writer.
void expect_no_temp_files(const std::string& folder) {
  for (const std::string& name : testing::list_dir(folder))
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << name;
}

TEST(MapBuildTool, IclNuimLivingRoom) {
  TempDir dir;
  const std::string cam = write_icl_intrinsics(dir);
  const std::string out = dir.file("icl.ot");
  const std::string args = quote(kIcl) + " --intrinsics " + quote(cam) +
                           " --up-axis +y -o " + quote(out);
  const auto r = run_tool("map-build", args);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["output"], out);
  EXPECT_EQ(j["frames_used"], 5);
  EXPECT_EQ(j["frames_skipped"], 0);
  EXPECT_EQ(j["points_inserted"], 5 * 640 * 480);  // synthetic: no holes
  EXPECT_EQ(j["resolution"], 0.05);
  EXPECT_GT(j["occupied_leaves"].get<int>(), 5000);

  // The floor-frame box of the occupied voxels. The cameras of pose.txt sit
  // at world y in [-0.43, 0.23] (floor z after "+y up"), x in [-0.1, 0.31]
  // and look into a living room a few metres across: the box must span
  // 2..8 m horizontally, hold the cameras' x, and reach from a floor at
  // least 0.8 m below the lowest camera to a ceiling above the highest one,
  // a room height of 1.8..3.5 m.
  const auto& lo = j["bbox"]["min"];
  const auto& hi = j["bbox"]["max"];
  const double dx = hi[0].get<double>() - lo[0].get<double>();
  const double dy = hi[1].get<double>() - lo[1].get<double>();
  const double dz = hi[2].get<double>() - lo[2].get<double>();
  EXPECT_GT(dx, 2.0);
  EXPECT_LT(dx, 8.0);
  EXPECT_GT(dy, 2.0);
  EXPECT_LT(dy, 8.0);
  EXPECT_GT(dz, 1.8);
  EXPECT_LT(dz, 3.5);
  EXPECT_LT(lo[0].get<double>(), -0.1);
  EXPECT_GT(hi[0].get<double>(), 0.31);
  EXPECT_LT(lo[2].get<double>(), -0.43 - 0.8);
  EXPECT_GT(hi[2].get<double>(), 0.23);

  // With the up axis right, floor and ceiling are horizontal: the two most
  // populated layers of occupied voxels are the lowest and the highest one
  // (walls add about the same count to every layer). And "+y", not "-y":
  // sofa and table tops stand on the floor, so the band 0.3..1.0 m above the
  // lowest layer holds clearly more occupied voxels than the band
  // 0.3..1.0 m below the highest one (about 4400 vs 3100 here).
  const OctreeFile f = read_octree(out);
  std::map<int, int> layers;  // z key -> occupied voxels
  for (auto it = f.tree->begin_leafs(16); it != f.tree->end_leafs(); ++it)
    if (f.tree->isNodeOccupied(*it)) ++layers[it.getKey()[2]];
  ASSERT_GT(layers.size(), 20u);
  const int bottom = layers.begin()->first, top = layers.rbegin()->first;
  int larger_than_bottom = 0, larger_than_top = 0;
  for (const auto& [key, count] : layers) {
    if (key != bottom && count >= layers[bottom]) ++larger_than_bottom;
    if (key != top && count >= layers[top]) ++larger_than_top;
  }
  EXPECT_LE(larger_than_bottom, 1);
  EXPECT_LE(larger_than_top, 1);
  int near_floor = 0, near_ceiling = 0;
  for (const auto& [key, count] : layers) {
    const double above = (key - bottom) * 0.05, below = (top - key) * 0.05;
    if (above > 0.3 && above < 1.0) near_floor += count;
    if (below > 0.3 && below < 1.0) near_ceiling += count;
  }
  EXPECT_GT(near_floor, 1.2 * near_ceiling)
      << near_floor << " vs " << near_ceiling;

  // OctoMap's own reader accepts the file.
  std::unique_ptr<octomap::AbstractOcTree> any(
      octomap::AbstractOcTree::read(out));
  auto* tree = dynamic_cast<octomap::OcTree*>(any.get());
  ASSERT_NE(tree, nullptr);
  EXPECT_EQ(tree->size(), f.tree->size());
  EXPECT_EQ(f.provenance.rfind("map-build ", 0), 0u) << f.provenance;

  // A re-run gives the same bytes and the same summary.
  const std::string bytes = read_file(out);
  const auto again = run_tool("map-build", args + " -q");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(read_file(out), bytes);
  EXPECT_EQ(again.out, r.out);
  EXPECT_EQ(again.err, "");  // -q: quiet
  expect_no_temp_files(dir.path());
}

TEST(MapBuildTool, StrideFour) {
  TempDir dir;
  const std::string cam = write_icl_intrinsics(dir);
  const auto r =
      run_tool("map-build", quote(kIcl) + " --intrinsics " + quote(cam) +
                                " --up-axis +y --stride 4 --resolution 0.1 "
                                "-o " +
                                quote(dir.file("s.bt")));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["points_inserted"], 5 * 160 * 120);
  EXPECT_EQ(j["resolution"], 0.1);
  EXPECT_TRUE(read_octree(dir.file("s.bt")).binary);
}

// Runs the tool expecting `status`, a single "map-build: error: " line
// containing `needle`, empty stdout and no file at `output`.
void expect_failure(const std::string& args, int status,
                    const std::string& needle, const std::string& output) {
  const auto r = run_tool("map-build", args);
  EXPECT_EQ(r.status, status) << args << "\n" << r.err;
  EXPECT_EQ(r.err.rfind("map-build: error: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(testing::file_exists(output)) << output;
}

TEST(MapBuildTool, BadInput) {
  TempDir dir;
  const std::string cam = write_icl_intrinsics(dir);
  const std::string out = dir.file("m.ot");
  const std::string icl = quote(kIcl) + " --intrinsics " + quote(cam);

  expect_failure(quote(dir.file("missing")) + " -o " + quote(out), 1,
                 "scan folder does not exist", out);
  // A TUM RGB-D folder whose groundtruth has a 7-column line.
  const std::string tum = dir.file("tum");
  mkdir(tum.c_str(), 0755);
  mkdir((tum + "/depth").c_str(), 0755);
  testing::write_file(tum + "/depth.txt", "1.0 depth/1.png\n");
  testing::write_file(tum + "/groundtruth.txt",
                      "# ts tx ty tz qx qy qz qw\n1.0 0 0 0 0 0 1\n");
  expect_failure(
      quote(tum) + " --intrinsics " + quote(cam) + " -o " + quote(out), 1,
      "groundtruth.txt: line 2: expected 8 columns", out);
  expect_failure(quote(tum) + " -o " + quote(out), 1, "no camera intrinsics",
                 out);
  expect_failure(icl + " --up-axis +y --map-in " + quote(dir.file("none.ot")) +
                     " -o " + quote(out),
                 1, "none.ot: cannot open", out);
  expect_failure(icl + " -o " + quote(dir.file("no/folder/m.ot")), 1,
                 "does not exist", dir.file("no/folder/m.ot"));
  expect_failure(quote(kIcl) + " --intrinsics " + quote(dir.file("none.json")) +
                     " -o " + quote(out),
                 1, "none.json", out);
  // Usage errors: exit 2.
  expect_failure(icl + " --resolution 0 -o " + quote(out), 2, "--resolution",
                 out);
  expect_failure(icl + " --prob-hit 0.3 -o " + quote(out), 2, "--prob-hit",
                 out);
  expect_failure(icl + " --up-axis +w -o " + quote(out), 2, "+w", out);
  expect_failure(icl + " --world-to-floor 1,2,3 -o " + quote(out), 2,
                 "--world-to-floor", out);
  expect_failure(icl + " -o " + quote(dir.file("m.png")), 2, ".ot", out);
  expect_failure(icl + " --from 3 --until 2 -o " + quote(out), 2, "--from",
                 out);
  EXPECT_EQ(run_tool("map-build", icl).status, 2);  // no -o
  EXPECT_EQ(run_tool("map-build", icl +
                                      " --up-axis +y --world-to-floor "
                                      "0,0,0,0,0,0,1 -o " +
                                      quote(out))
                .status,
            2);
  EXPECT_FALSE(testing::file_exists(out));
  const auto help = run_tool("map-build", "--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("--association-tolerance"), std::string::npos);
  expect_no_temp_files(dir.path());
}

// The ICL-NUIM frames copied into `folder` as depth/<name>.<ext>, written
// by `convert`, with the data's pose.txt.
void copy_icl(
    const std::string& folder, const std::function<std::string(int)>& name,
    const std::function<void(const std::string&, const DepthImage&)>& write) {
  mkdir(folder.c_str(), 0755);
  mkdir((folder + "/depth").c_str(), 0755);
  for (int k = 1; k <= 5; ++k)
    write(folder + "/depth/" + name(k),
          read_depth_png(kIcl + "/depth/" + std::to_string(k) + ".png"));
  testing::write_file(folder + "/pose.txt", read_file(kIcl + "/pose.txt"));
}

nlohmann::json build(const std::string& scans, const std::string& out,
                     const std::string& camera = "icl-nuim") {
  const auto r = run_tool("map-build", quote(scans) + " --camera " + camera +
                                           " --up-axis +y --stride 4 "
                                           "--resolution 0.1 -q -o " +
                                           quote(out));
  EXPECT_EQ(r.status, 0) << r.err;
  return r.status == 0 ? nlohmann::json::parse(r.out) : nlohmann::json();
}

TEST(MapBuildTool, PgmAndFloatTiffLogsGiveThePngMap) {
  TempDir dir;
  // 16-bit PGMs named 1.pgm ... 5.pgm (the layout of many SLAM tutorials).
  copy_icl(
      dir.file("pgm"), [](int k) { return std::to_string(k) + ".pgm"; },
      [](const std::string& path, const DepthImage& d) {
        write_depth_image(path, d);
      });
  // Float TIFFs in metres, named by timestamp (30 Hz from t0).
  copy_icl(
      dir.file("tiff"),
      [](int k) {
        char name[64];
        std::snprintf(name, sizeof name, "1341847980.%06d.tiff",
                      (k - 1) * 33333);
        return std::string(name);
      },
      [](const std::string& path, const DepthImage& d) {
        DepthImage m;
        m.width = d.width;
        m.height = d.height;
        for (std::uint16_t v : d.raw)
          m.metres.push_back(static_cast<float>(v / 5000.0));
        write_depth_image(path, m);
      });
  const nlohmann::json png = build(kIcl, dir.file("png.bt"));
  const nlohmann::json pgm = build(dir.file("pgm"), dir.file("pgm.bt"));
  const nlohmann::json tiff = build(dir.file("tiff"), dir.file("tiff.bt"));
  ASSERT_FALSE(png.is_null());
  ASSERT_FALSE(pgm.is_null());
  ASSERT_FALSE(tiff.is_null());
  for (const auto* j : {&png, &pgm, &tiff}) {
    EXPECT_EQ((*j)["frames_used"], 5);
    EXPECT_EQ((*j)["points_inserted"], 5 * 160 * 120);
  }
  // The same stored values: the same tree, voxel for voxel.
  const OctreeFile a = read_octree(dir.file("png.bt"));
  const OctreeFile b = read_octree(dir.file("pgm.bt"));
  EXPECT_TRUE(*a.tree == *b.tree);
  EXPECT_EQ(pgm["occupied_leaves"], png["occupied_leaves"]);
  // Metres rounded to float32 move a point by < 1 um: at most a voxel or
  // two of the ~2000 may change sides.
  EXPECT_NEAR(tiff["occupied_leaves"].get<double>(),
              png["occupied_leaves"].get<double>(), 2.0);
  EXPECT_NEAR(tiff["leaves"].get<double>(), png["leaves"].get<double>(), 8.0);

  // --camera takes a built-in name or a file: the profile file gives the
  // same map as its name.
  const nlohmann::json by_file =
      build(kIcl, dir.file("file.bt"),
            quote(testing::source_path("data/cameras/icl-nuim.json")));
  EXPECT_EQ(by_file["occupied_leaves"], png["occupied_leaves"]);
  EXPECT_TRUE(*read_octree(dir.file("file.bt")).tree == *a.tree);
}

TEST(MapBuildTool, LevelPutsTheFloorAtZeroAndReportsTheTilt) {
  TempDir dir;
  // The ICL frames with +y up turned a further 3 degrees about x: the world
  // -> floor rotation is R_x(93 deg), quaternion (sin 46.5, 0, 0, cos 46.5).
  const std::string tilted = quote(kIcl) +
                             " --camera icl-nuim --world-to-floor "
                             "0,0,0,0.725374371,0,0,0.688354576 -q";
  auto r = run_tool("map-build",
                    tilted + " --level -o " + quote(dir.file("level.bt")));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j["level"].is_object()) << r.out;
  // 3 degrees applied, the floor itself within a degree of level.
  EXPECT_NEAR(j["level"]["tilt_deg"].get<double>(), 3.0, 1.0);
  EXPECT_LT(j["level"]["floor_z"].get<double>(), -0.8);
  // Levelled: the floor voxels are the lowest, at z = 0.
  EXPECT_NEAR(j["bbox"]["min"][2].get<double>(), 0.0, 0.1);
  // map-project with its default floor (z = 0) needs no --floor-z now, and
  // finds the floor where --level put it.
  const auto p = run_tool("map-project", quote(dir.file("level.bt")) +
                                             " --floor auto -q -o " +
                                             quote(dir.file("f.yaml")));
  ASSERT_EQ(p.status, 0) << p.err;
  const auto f = nlohmann::json::parse(p.out)["floor"];
  EXPECT_NEAR(f["floor_z"].get<double>(), 0.0, 0.06);
  EXPECT_LT(f["tilt_deg"].get<double>(), 1.0);
  // The reported transform continues the map in the same frame.
  r = run_tool("map-build",
               quote(kIcl) +
                   " --camera icl-nuim -q "
                   "--world-to-floor " +
                   j["level"]["world_to_floor"].get<std::string>() + " -o " +
                   quote(dir.file("again.bt")));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NEAR(nlohmann::json::parse(r.out)["occupied_leaves"].get<double>(),
              j["occupied_leaves"].get<double>(),
              0.005 * j["occupied_leaves"].get<double>());
  EXPECT_TRUE(nlohmann::json::parse(r.out)["level"].is_null());
}

TEST(MapBuildTool, NoUsableFrameIsAnError) {
  TempDir dir;
  const std::string out = dir.file("m.ot");
  // -q: warnings about the skipped files stay out of the one error line.
  const std::string cam = " -q --camera icl-nuim -o " + quote(out);
  // depth/ holds nothing named by a number.
  const std::string named = dir.file("named");
  mkdir(named.c_str(), 0755);
  mkdir((named + "/depth").c_str(), 0755);
  testing::write_file(named + "/depth/frame_a.png",
                      read_file(kIcl + "/depth/1.png"));
  testing::write_file(named + "/pose.txt", read_file(kIcl + "/pose.txt"));
  expect_failure(quote(named) + cam, 1,
                 "holds no depth frame named <number>.png, .pgm, .tif or "
                 ".tiff",
                 out);
  // A TUM folder whose only frame has no pose within the tolerance.
  const std::string tum = dir.file("tum");
  mkdir(tum.c_str(), 0755);
  mkdir((tum + "/depth").c_str(), 0755);
  testing::write_file(tum + "/depth/a.png", read_file(kIcl + "/depth/1.png"));
  testing::write_file(tum + "/depth.txt", "1.0 depth/a.png\n");
  testing::write_file(tum + "/groundtruth.txt", "5.0 0 0 0 0 0 0 1\n");
  expect_failure(quote(tum) + cam, 1,
                 "no usable frame: 1 frames, 1 without a pose (no pose in "
                 "groundtruth.txt within 0.02 s)",
                 out);
  // A time window that misses the log, even with a map to continue.
  expect_failure(quote(kIcl) + " --from 100" + cam, 1,
                 "no usable frame: 5 frames, 5 outside --from/--until", out);
  // Four poses for five frames numbered 1..5.
  const std::string four = dir.file("four");
  copy_icl(
      four, [](int k) { return std::to_string(k) + ".png"; },
      [](const std::string& path, const DepthImage& d) {
        write_depth_png(path, d);
      });
  std::string poses = read_file(kIcl + "/pose.txt");
  poses.resize(poses.rfind('\n', poses.size() - 2) + 1);  // drop line 5
  testing::write_file(four + "/pose.txt", poses);
  expect_failure(quote(four) + cam, 1,
                 "pose.txt: holds 4 poses, but depth/ holds 5 frames "
                 "numbered 1 to 5: the pose list matches no frame list",
                 out);
  // An unknown profile name.
  expect_failure(quote(kIcl) + " -q --camera tum-fr9 -o " + quote(out), 1,
                 "tum-fr9: no built-in profile of that name", out);
  expect_no_temp_files(dir.path());
  const auto help = run_tool("map-build", "--help");
  EXPECT_NE(help.out.find("--camera"), std::string::npos);
  EXPECT_NE(help.out.find("tum-fr2"), std::string::npos);
}

}  // namespace
}  // namespace ts
