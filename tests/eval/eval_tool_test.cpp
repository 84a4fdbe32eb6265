// recon-fuse and eval end to end with the real binaries on a generated
// scene: scene-gen --preset small -> a camera turning on the spot at the
// start pose -> scan-sim (Kinect v1 with noise) -> map-build and recon-fuse
// -> a run folder (plus a synthetic sinusoidal robot path with a known
// angular acceleration and a two-row timeline) -> eval. Asserts the
// metrics' values and their determinism, and the bad-input paths of both
// tools: one error line, the exit status, no output, inputs untouched.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "io/mesh.h"
#include "io/point_cloud.h"
#include "io/robot_profile.h"
#include "io/scene_info.h"
#include "io/timeline_csv.h"
#include "io/tum_trajectory.h"
#include "support/test_support.h"

namespace ts {
namespace {

using testing::file_exists;
using testing::quote;
using testing::read_file;
using testing::run_tool;
using testing::TempDir;

// y = A sin(k x) at dx/dt = v: 2 A k^3 v^2 / pi (eval/path_metrics.h).
constexpr double kA = 0.3, kK = 2.0 * M_PI / 2.0, kV = 0.25;

struct Fixture {
  TempDir dir;
  std::string scene, run;
  nlohmann::json fuse_summary;

  Fixture() {
    scene = dir.file("scene");
    run = dir.file("run");
    auto ok = [](const testing::CommandResult& r, const char* what) {
      if (r.status != 0) ADD_FAILURE() << what << ": " << r.err;
      return r;
    };
    ok(run_tool("scene-gen", "--preset small --seed 4 -q -o " + quote(scene)),
       "scene-gen");
    const SceneInfo info = read_scene_info(scene + "/scene.json");
    testing::run("mkdir -p " + quote(run));
    // The camera turns once on the spot at the start, 1 m up, 12 degrees
    // down, at 45 degrees per second (2 Hz: 22.5 degrees apart).
    std::vector<StampedPose> camera;
    for (int i = 0; i <= 16; ++i) {
      const double yaw = info.start.yaw + i * M_PI / 8.0;
      camera.push_back(
          {0.5 * i,
           optical_pose(Eigen::Vector3d(info.start.x, info.start.y, 1.0), yaw,
                        12.0 * M_PI / 180.0)});
    }
    write_tum(run + "/camera.tum", camera);
    // The robot path: a sinusoid (not the camera's motion; eval does not
    // relate the two) with a known angular acceleration, 3 periods.
    std::vector<StampedPose> path;
    const double period = 2.0 * M_PI / (kK * kV);
    for (int i = 0; i <= 1200; ++i) {
      const double t = 3.0 * period * i / 1200.0;
      StampedPose p;
      p.time = t;
      p.pose.translation =
          Eigen::Vector3d(kV * t, kA * std::sin(kK * kV * t), 0);
      path.push_back(p);
    }
    write_tum(run + "/path.tum", path);
    std::vector<TimelineRow> rows(2);
    rows[0].time_s = 4;
    rows[0].coverage = 0.1;
    rows[0].degenerate_points = 4;
    rows[0].wedges = 3;
    rows[0].trisectors = 1;
    rows[0].field_ms = 100;
    rows[1].step = 1;
    rows[1].time_s = 8;
    rows[1].coverage = 0.2;
    rows[1].degenerate_points = 6;
    rows[1].wedges = 4;
    rows[1].trisectors = 2;
    rows[1].field_ms = 300;
    write_timeline(run + "/timeline.csv", rows, "test");
    ok(run_tool("scan-sim", "--scene " + quote(scene) + " --trajectory " +
                                quote(run + "/camera.tum") +
                                " --rate 2 --seed 5 -q -o " +
                                quote(run + "/scans")),
       "scan-sim");
    ok(run_tool("map-build",
                quote(run + "/scans") + " -q -o " + quote(run + "/map.ot")),
       "map-build");
    const testing::CommandResult f =
        ok(run_tool("recon-fuse", quote(run + "/scans") +
                                      " --voxel-size 0.03 --truncation 0.09"
                                      " -q -o " +
                                      quote(run + "/mesh.ply")),
           "recon-fuse");
    fuse_summary = nlohmann::json::parse(f.out);
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

TEST(ReconFuseTool, FusesTheScansIntoAMeshOfTheScene) {
  Fixture& f = fixture();
  const nlohmann::json& s = f.fuse_summary;
  EXPECT_EQ(s["frames_fused"], 17);
  EXPECT_EQ(s["frames_in_log"], 17);
  EXPECT_GT(s["triangles"].get<int>(), 10000);
  const TriangleMesh mesh = read_mesh(f.run + "/mesh.ply");
  EXPECT_EQ(mesh.triangles.size(), s["triangles"].get<std::size_t>());
  // Byte-identical on a second run into the same path (the provenance,
  // which names the output, is in the header).
  const std::string det = f.dir.file("det.ply");
  const std::string args = quote(f.run + "/scans") +
                           " --voxel-size 0.03 --truncation 0.09 -q -o " +
                           quote(det);
  ASSERT_EQ(run_tool("recon-fuse", args).status, 0);
  const std::string first = read_file(det);
  ASSERT_EQ(run_tool("recon-fuse", args).status, 0);
  EXPECT_TRUE(first == read_file(det));  // (no gtest diff of 7 MB strings)
  EXPECT_NE(first.find("comment recon-fuse"), std::string::npos);
  // Every 4th frame: fewer frames, a different (smaller) volume.
  const testing::CommandResult strided = run_tool(
      "recon-fuse", quote(f.run + "/scans") +
                        " --voxel-size 0.03 --truncation 0.09 --frame-stride 4"
                        " -q -o " +
                        quote(f.dir.file("strided.ply")));
  ASSERT_EQ(strided.status, 0) << strided.err;
  EXPECT_EQ(nlohmann::json::parse(strided.out)["frames_fused"], 5);
}

TEST(EvalTool, MetricsOfTheRun) {
  Fixture& f = fixture();
  const std::string out = f.dir.file("metrics.json");
  const testing::CommandResult r = run_tool(
      "eval", "--scene " + quote(f.scene) + " --run " + quote(f.run) +
                  " --resample-dt 0.05 --sample-spacing 0.04 -o " + quote(out));
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json m = nlohmann::json::parse(read_file(out));
  EXPECT_EQ(nlohmann::json::parse(r.out), m);
  EXPECT_EQ(m["format"], "tensorscan-metrics");
  // One turn on the spot sees a good part, never all, of a small scene.
  const double coverage = m["coverage"]["rate"];
  EXPECT_GT(coverage, 0.1);
  EXPECT_LT(coverage, 0.9);
  EXPECT_GT(m["coverage"]["ground_truth_voxels"].get<int>(), 1000);
  EXPECT_EQ(m["coverage"]["resolution_m"], 0.05);
  // The normal tolerance adds the hits one voxel in front of or behind the
  // surface (noise, walls on voxel boundaries): more, over the same voxels.
  const nlohmann::json& cn = m["coverage_normal_tolerance"];
  EXPECT_EQ(cn["ground_truth_voxels"], m["coverage"]["ground_truth_voxels"]);
  EXPECT_GT(cn["rate"].get<double>(), coverage);
  EXPECT_LT(cn["rate"].get<double>(), 0.95);
  EXPECT_EQ(cn["observed_voxels"].get<double>() /
                cn["ground_truth_voxels"].get<double>(),
            cn["rate"].get<double>());
  EXPECT_EQ(m["coverage"].count("tolerance_voxels"), 0u);
  // The two-row timeline (coverage 0.1, 0.2) reaches neither 90 nor 99 %.
  for (const char* key :
       {"time_to_90_s", "travel_to_90_m", "time_to_99_s", "travel_to_99_m"})
    EXPECT_TRUE(m["coverage"][key].is_null()) << key;
  EXPECT_EQ(m["timeline"]["coverage"], nlohmann::json({0.1, 0.2}));
  // Its rows leave coverage_normal unmeasured (-1): nulls.
  EXPECT_EQ(m["timeline"]["coverage_normal_tolerance"],
            nlohmann::json::parse("[null, null]"));
  // The sinusoid's analytic angular acceleration and its length.
  const double expected = 2.0 * kA * kK * kK * kK * kV * kV / M_PI;
  EXPECT_NEAR(m["path"]["mean_abs_angular_acceleration_rad_s2"].get<double>(),
              expected, 0.01 * expected);
  EXPECT_NEAR(m["path"]["scanning_time_s"].get<double>(),
              3.0 * 2.0 * M_PI / (kK * kV), 1e-6);
  // Camera: 16 rotations on the spot, no travel.
  EXPECT_EQ(m["camera"]["poses"], 17);
  EXPECT_NEAR(m["camera"]["travel_m"].get<double>(), 0.0, 1e-9);
  // The fused mesh lies on the scene (Kinect noise, 3 cm voxels).
  const nlohmann::json& acc = m["reconstruction"]["accuracy"];
  EXPECT_GT(acc["within_fraction"].get<double>(), 0.97);
  EXPECT_LT(acc["median_m"].get<double>(), 0.01);
  // Completeness over the ground-truth voxels is bounded by what one turn
  // saw, and close to the coverage.
  const double complete =
      m["reconstruction"]["completeness"]["within_fraction"];
  EXPECT_GT(complete, 0.5 * coverage);
  EXPECT_LT(complete, 0.95);
  // Frame-to-model ICP: frames placed at their true poses agree with the
  // model to the noise level.
  EXPECT_EQ(m["icp"]["frames"], 17);
  EXPECT_LT(m["icp"]["mean_rmse_m"].get<double>(), 0.02);
  EXPECT_GT(m["icp"]["mean_inlier_fraction"].get<double>(), 0.9);
  EXPECT_LT(m["icp"]["mean_translation_m"].get<double>(), 0.02);
  // The timeline's curves and compute times.
  EXPECT_EQ(m["timeline"]["steps"], 2);
  EXPECT_EQ(m["timeline"]["degenerate_points"], nlohmann::json({4, 6}));
  EXPECT_EQ(m["timeline"]["compute"]["field"]["mean_ms"], 200.0);
  EXPECT_EQ(m["timeline"]["compute"]["field"]["max_ms"], 300.0);
  // Deterministic: the same text again; --no-icp drops the ICP block.
  const std::string first = read_file(out);
  const testing::CommandResult again =
      run_tool("eval", "--scene " + quote(f.scene) + " --run " + quote(f.run) +
                           " --resample-dt 0.05 --sample-spacing 0.04 -q -o " +
                           quote(out));
  ASSERT_EQ(again.status, 0);
  EXPECT_TRUE(read_file(out) == first);
  const testing::CommandResult no_icp =
      run_tool("eval", "--scene " + quote(f.scene) + " --run " + quote(f.run) +
                           " --no-icp --sample-spacing 0.04 -q -o " +
                           quote(f.dir.file("n.json")) + " --missed " +
                           quote(f.dir.file("missed.ply")));
  ASSERT_EQ(no_icp.status, 0);
  const nlohmann::json n = nlohmann::json::parse(no_icp.out);
  EXPECT_TRUE(n["icp"].is_null());
  // The missed voxels: those neither rate counts, split by the map's state;
  // --missed writes their centres, one point each.
  const std::size_t missed_free = n["coverage_missed"]["free_voxels"];
  const std::size_t missed_unknown = n["coverage_missed"]["unknown_voxels"];
  EXPECT_EQ(missed_free + missed_unknown,
            n["coverage_normal_tolerance"]["ground_truth_voxels"]
                    .get<std::size_t>() -
                n["coverage_normal_tolerance"]["observed_voxels"]
                    .get<std::size_t>());
  EXPECT_GT(missed_unknown, 100u);  // one turn on the spot
  // Strict over the voxels Fetch's camera can see (the run has no
  // run.json: the default robot): part of the ground truth, and every
  // strict-observed voxel but a handful among them.
  const nlohmann::json& co = n["coverage_observable"];
  EXPECT_EQ(co["robot"], "fetch");
  const std::size_t observable = co["observable_voxels"];
  EXPECT_LE(observable, n["coverage"]["ground_truth_voxels"].get<std::size_t>());
  EXPECT_GT(observable, n["coverage"]["ground_truth_voxels"].get<std::size_t>() / 2);
  EXPECT_LE(co["observed_voxels"].get<std::size_t>(),
            n["coverage"]["observed_voxels"].get<std::size_t>());
  EXPECT_GE(co["observed_voxels"].get<double>(),
            0.99 * n["coverage"]["observed_voxels"].get<double>());
  EXPECT_GT(co["base_positions"].get<int>(), 10);
  // The observable voxels the strict rate misses, by state, add up; most
  // of them after one turn on the spot were never reached by a ray.
  const nlohmann::json& om = co["missed"];
  const std::size_t om_unknown = om["unknown_voxels"];
  EXPECT_EQ(om["normal_only_voxels"].get<std::size_t>() +
                om["free_voxels"].get<std::size_t>() + om_unknown,
            observable - co["observed_voxels"].get<std::size_t>());
  EXPECT_LE(om_unknown, missed_unknown);
  EXPECT_GT(om_unknown, 0u);
  const testing::CommandResult quick =
      run_tool("eval", "--scene " + quote(f.scene) + " --run " + quote(f.run) +
                           " --no-icp --no-observable --sample-spacing 0.04 "
                           "-q -o " + quote(f.dir.file("q.json")));
  ASSERT_EQ(quick.status, 0);
  EXPECT_TRUE(nlohmann::json::parse(quick.out)["coverage_observable"].is_null());
  const PointList missed = read_point_cloud(f.dir.file("missed.ply"));
  EXPECT_EQ(missed.size(), missed_free + missed_unknown);
  for (const Eigen::Vector3f& p : missed) {  // centres inside the band
    EXPECT_GT(p.z(), 0.05f);
    EXPECT_LT(p.z(), 1.5f + 0.025f);
  }
}

// A copy of the run folder without the scans, with one file changed.
std::string broken_run(Fixture& f, const std::string& name,
                       const std::string& file, const std::string& content) {
  const std::string dir = f.dir.file(name);
  testing::run("mkdir -p " + quote(dir) + " && cp " + quote(f.run) + "/*.* " +
               quote(dir));
  if (content.empty())
    testing::run("rm " + quote(dir + "/" + file));
  else
    testing::write_file(dir + "/" + file, content);
  return dir;
}

void expect_error(const testing::CommandResult& r, int status,
                  const std::string& prefix, const std::string& needle) {
  EXPECT_EQ(r.status, status) << r.err;
  EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(EvalTool, TimeAndTravelToNinetyAndNinetyNinePercent) {
  // A timeline crossing 90 % at its third step and 99 % at its fifth.
  Fixture& f = fixture();
  const std::string run = broken_run(f, "t90", "timeline.csv", "x");
  std::vector<TimelineRow> rows(6);
  const double coverage[] = {0.3, 0.8, 0.9, 0.95, 0.991, 0.999};
  for (int i = 0; i < 6; ++i) {
    rows[i].step = i;
    rows[i].time_s = 10.0 + 4.0 * i;
    rows[i].travel_m = 1.5 * i;
    rows[i].coverage = coverage[i];
    rows[i].coverage_normal = i == 0 ? -1.0 : 0.5 * (1.0 + coverage[i]);
  }
  write_timeline(run + "/timeline.csv", rows, "test");
  const std::string out = f.dir.file("t90.json");
  const testing::CommandResult r = run_tool(
      "eval", "--scene " + quote(f.scene) + " --run " + quote(run) +
                  " --no-icp --sample-spacing 0.04 -q -o " + quote(out));
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json m = nlohmann::json::parse(read_file(out));
  const nlohmann::json& c = m["coverage"];
  EXPECT_EQ(c["time_to_90_s"], 18.0);  // >= 0.9 at step 2
  EXPECT_EQ(c["travel_to_90_m"], 3.0);
  EXPECT_EQ(c["time_to_99_s"], 26.0);  // 0.991 at step 4
  EXPECT_EQ(c["travel_to_99_m"], 6.0);
  // The normal-tolerance series: null where the row did not measure it.
  const nlohmann::json& normal = m["timeline"]["coverage_normal_tolerance"];
  ASSERT_EQ(normal.size(), 6u);
  EXPECT_TRUE(normal[0].is_null());
  for (int i = 1; i < 6; ++i)
    EXPECT_EQ(normal[i].get<double>(), 0.5 * (1.0 + coverage[i])) << i;
}

TEST(EvalTool, BadInput) {
  Fixture& f = fixture();
  const std::string out = f.dir.file("bad.json");
  auto eval = [&](const std::string& run, const std::string& extra = "") {
    return run_tool("eval", "--scene " + quote(f.scene) + " --run " +
                                quote(run) + " " + extra + " -o " + quote(out));
  };
  const std::string no_map = broken_run(f, "no_map", "map.ot", "");
  expect_error(eval(no_map), 1, "eval: error: " + no_map + "/map.ot:",
               "missing from the run folder");
  const std::string bad_timeline =
      broken_run(f, "bad_timeline", "timeline.csv", "time,coverage\n1,2\n");
  expect_error(
      eval(bad_timeline), 1,
      "eval: error: " + bad_timeline + "/timeline.csv:", "expected the header");
  const std::string bad_path = broken_run(f, "bad_path", "path.tum",
                                          "1 0 0 0 0 0 0 1\n0 1 0 0 0 0 0 1\n");
  expect_error(eval(bad_path), 1, "eval: error: " + bad_path + "/path.tum:",
               "is before the previous pose");
  const std::string bad_map =
      broken_run(f, "bad_map", "map.ot", "# Octomap OcTree file\nid OcTree\n");
  expect_error(eval(bad_map), 1, "eval: error: " + bad_map + "/map.ot:", "");
  EXPECT_FALSE(file_exists(out));
  // A scene folder without scene.json.
  expect_error(run_tool("eval", "--scene " + quote(f.run) + " --run " +
                                    quote(f.run) + " -o " + quote(out)),
               1, "eval: error: " + f.run + "/scene.json:", "");
  // Never over an input; a missing output folder fails before the work.
  const std::string path_before = read_file(f.run + "/path.tum");
  expect_error(
      run_tool("eval", "--scene " + quote(f.scene) + " --run " + quote(f.run) +
                           " -o " + quote(f.run + "/path.tum")),
      1, "eval: error: " + f.run + "/path.tum:", "");
  EXPECT_EQ(read_file(f.run + "/path.tum"), path_before);
  expect_error(
      run_tool("eval", "--scene " + quote(f.scene) + " --run " + quote(f.run) +
                           " -o " + quote(f.dir.file("nowhere/m.json"))),
      1, "eval: error: " + f.dir.file("nowhere/m.json") + ":", "");
  // Usage errors.
  EXPECT_EQ(run_tool("eval", "--run " + quote(f.run) + " -o x.json").status, 2);
  EXPECT_EQ(eval(f.run, "--resample-dt 0").status, 2);
  EXPECT_EQ(eval(f.run, "--icp-frames 0").status, 2);
  EXPECT_EQ(eval(f.run, "--missed missed.txt").status, 2);
  // The Chebyshev tolerance option is gone (both rates are always given).
  EXPECT_EQ(eval(f.run, "--coverage-tolerance 1").status, 2);
  EXPECT_FALSE(file_exists(out));
}

TEST(ReconFuseTool, BadInput) {
  Fixture& f = fixture();
  const std::string out = f.dir.file("bad.ply");
  expect_error(
      run_tool("recon-fuse", quote(f.dir.file("none")) + " -o " + quote(out)),
      1, "recon-fuse: error: " + f.dir.file("none"), "");
  expect_error(run_tool("recon-fuse", quote(f.run + "/scans") + " -o " +
                                          quote(f.dir.file("nowhere/m.ply"))),
               1, "recon-fuse: error: " + f.dir.file("nowhere/m.ply") + ":",
               "");
  EXPECT_EQ(run_tool("recon-fuse", quote(f.run + "/scans") +
                                       " --voxel-size 0 -o " + quote(out))
                .status,
            2);
  EXPECT_EQ(run_tool("recon-fuse", quote(f.run + "/scans") +
                                       " --truncation 0.001 -o " + quote(out))
                .status,
            2);
  EXPECT_EQ(run_tool("recon-fuse", quote(f.run + "/scans") + " -o " +
                                       quote(f.dir.file("m.txt")))
                .status,
            2);
  // A corrupt depth image: the error names it, nothing is written.
  const std::string scans = f.dir.file("scans_copy");
  testing::run("cp -r " + quote(f.run + "/scans") + " " + quote(scans));
  const std::string first =
      testing::run("ls " + quote(scans + "/depth") + " | head -1").out;
  const std::string png = scans + "/depth/" + first.substr(0, first.size() - 1);
  testing::write_file(png, "not a png");
  expect_error(run_tool("recon-fuse", quote(scans) + " -o " + quote(out)), 1,
               "recon-fuse: error: " + png + ":", "");
  EXPECT_FALSE(file_exists(out));
}

}  // namespace
}  // namespace ts
