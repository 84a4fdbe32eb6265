// map-build throughput on the real ICL-NUIM frames (640 x 480), via
// insert_scans: frames per second at pixel stride 1 and 4, into a fresh
// 0.05 m OcTree each iteration (all 5 frames per iteration).
//
//   build-b/bench/bench_map_build

#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include "core/log.h"
#include "map/map_build.h"
#include "map/scan_insertion.h"
#include "support/test_support.h"

namespace {

const ts::ScanLog& icl_log() {
  static const ts::ScanLog log = [] {
    ts::CameraIntrinsics cam;  // the data's published intrinsics
    cam.width = 640;
    cam.height = 480;
    cam.fx = 481.2;
    cam.fy = -480.0;
    cam.cx = 319.5;
    cam.cy = 239.5;
    cam.depth_scale = 5000;
    ts::ScanLogOptions options;
    options.intrinsics = cam;
    return ts::ScanLog::open(ts::testing::data_path("real/icl_nuim_5"),
                             options);
  }();
  return log;
}

void BM_InsertIclFrames(benchmark::State& state) {
  ts::set_log_level(ts::LogLevel::kError);  // no progress lines
  ts::MapBuildOptions options;
  options.stride = static_cast<int>(state.range(0));
  options.up_axis = "+y";
  const ts::ScanLog& log = icl_log();
  std::size_t frames = 0, points = 0;
  for (auto _ : state) {
    octomap::OcTree tree(options.octree.resolution);
    const ts::MapBuildSummary s = ts::insert_scans(log, options, tree);
    frames += s.frames_used;
    points += s.points_inserted;
    benchmark::DoNotOptimize(tree.size());
  }
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(frames),
                                                  benchmark::Counter::kIsRate);
  state.counters["points/s"] = benchmark::Counter(static_cast<double>(points),
                                                  benchmark::Counter::kIsRate);
}
BENCHMARK(BM_InsertIclFrames)
    ->Arg(1)
    ->Arg(4)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();

namespace {

// One ICL frame (stride 1): our parallel insert_scan against OctoMap's own
// OcTree::insertPointCloud on the same cloud, fresh tree each iteration.
octomap::Pointcloud icl_frame_cloud() {
  const ts::ScanLog& log = icl_log();
  octomap::Pointcloud cloud;
  for (const Eigen::Vector3f& p : log.load_points(0, 1))
    cloud.push_back(p.x(), p.y(), p.z());
  return cloud;
}

void BM_InsertScan(benchmark::State& state) {
  static const octomap::Pointcloud cloud = icl_frame_cloud();
  const bool reference = state.range(0) == 0;
  for (auto _ : state) {
    octomap::OcTree tree(0.05);
    if (reference)
      tree.insertPointCloud(cloud, octomap::point3d(0, 0, 0), -1, true, false);
    else
      ts::insert_scan(tree, cloud, octomap::point3d(0, 0, 0), -1, true);
    benchmark::DoNotOptimize(tree.size());
  }
  state.SetLabel(reference ? "octomap insertPointCloud" : "ts::insert_scan");
  state.counters["frames/s"] = benchmark::Counter(
      static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_InsertScan)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
