// path-advect speed (issue goal: <= 1 ms per sub-step) on a generated
// `medium` scene (scene-gen seed 7, its ground-truth floor map) with the
// key frame of field-build held over an 11-frame sequence. Starts: 64
// random free cells at least the robot radius from every occupied cell,
// random headings; each iteration advects from the next one (default
// options: 3 sub-steps, look-ahead probe, windowed degenerate points).
//
//  - BM_AdvectSubStep: PathAdvector built once per sequence (as explore
//    runs the sub-steps m..K-1), one advect() per iteration;
//  - BM_AdvectPathCold: advect_path, the advector built every call (as the
//    path-advect tool runs: the map's classes, each frame's scale);
//  - references for the ratios, the same information the naive way:
//    BM_ReferenceFullFrameDetection: detect_degenerate_points on the four
//    whole frames one sub-step's path spans (instead of windows around
//    the pathline), BM_ReferenceDistanceTransform: the obstacle distance
//    transform of the whole map (instead of local occupied-cell searches).
//
//   build/bench/bench_path_advect [--benchmark_repetitions=5]

#include <benchmark/benchmark.h>

#include <random>

#include "plan/advect_scenes.h"
#include "plan/path_advect.h"
#include "sim/scene_gen.h"
#include "topo/degenerate.h"
#include "topo/free_space.h"

namespace {

struct Setup {
  ts::FloorMap map;
  ts::TensorField seq;
  std::vector<ts::Pose2D> starts;
};

const Setup& setup() {
  static const Setup s = [] {
    Setup out;
    ts::SceneOptions so;
    so.seed = 7;
    out.map = ts::generate_scene(ts::ScenePreset::kMedium, so).floor_map;
    out.seq =
        ts::testing::constant_sequence(ts::testing::key_frame_of(out.map));
    const ts::FreeSpace space(out.map);
    const ts::Grid2D<float> dist = ts::obstacle_distance(space);
    const ts::GridGeometry& g = out.map.cells.geometry();
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> ci(0, g.width - 1), cj(0, g.height - 1);
    std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
    // Centre distances >= radius + a cell: clear of every cell square.
    const double need = (0.28 + g.resolution) / g.resolution;
    while (out.starts.size() < 64) {
      const int i = ci(rng), j = cj(rng);
      if (out.map.cells.at(i, j) != ts::kCellFree || dist.at(i, j) < need)
        continue;
      const Eigen::Vector2d c = g.cell_center(i, j);
      out.starts.push_back({c.x(), c.y(), yaw(rng)});
    }
    return out;
  }();
  return s;
}

void BM_AdvectSubStep(benchmark::State& state) {
  const Setup& s = setup();
  const ts::PathAdvector advector(s.seq, s.map, ts::PathAdvectOptions{});
  std::size_t k = 0, poses = 0;
  for (auto _ : state) {
    const ts::AdvectedPath p =
        advector.advect(s.starts[k++ % s.starts.size()], nullptr);
    poses += p.poses.size();
    benchmark::DoNotOptimize(p.poses.data());
  }
  state.counters["poses"] =
      benchmark::Counter(double(poses) / double(state.iterations()));
  state.counters["map_cells"] = double(s.map.cells.size());
}
BENCHMARK(BM_AdvectSubStep)->Unit(benchmark::kMicrosecond);

void BM_AdvectPathCold(benchmark::State& state) {
  const Setup& s = setup();
  std::size_t k = 0;
  for (auto _ : state) {
    const ts::AdvectedPath p =
        ts::advect_path(s.seq, s.map, s.starts[k++ % s.starts.size()], nullptr,
                        ts::PathAdvectOptions{});
    benchmark::DoNotOptimize(p.poses.data());
  }
}
BENCHMARK(BM_AdvectPathCold)->Unit(benchmark::kMicrosecond);

void BM_ReferenceFullFrameDetection(benchmark::State& state) {
  const Setup& s = setup();
  for (auto _ : state)
    for (std::size_t f = 5; f <= 8; ++f)
      benchmark::DoNotOptimize(
          ts::detect_degenerate_points(s.seq.frames[f], s.seq.grid).data());
}
BENCHMARK(BM_ReferenceFullFrameDetection)->Unit(benchmark::kMicrosecond);

void BM_ReferenceDistanceTransform(benchmark::State& state) {
  const Setup& s = setup();
  const ts::FreeSpace space(s.map);
  for (auto _ : state)
    benchmark::DoNotOptimize(ts::obstacle_distance(space).data().data());
}
BENCHMARK(BM_ReferenceDistanceTransform)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
