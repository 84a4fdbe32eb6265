// field-build speed (lib/field/key_frame.h) on rasterised office floors at
// 0.05 m: rooms of 5 m x 4 m with 0.1 m walls, doors and a table each, so
// the boundary per square metre is the same at every size and the cost per
// cell should stay flat (linear scaling). Each iteration is one
// build_key_frame call on an in-memory map: boundary cells, farthest-point
// sampling, tangent fits and the blend on the map + 0.5 m margin.
//
//   build/bench/bench_field_build [--benchmark_repetitions=5]
//
// BM_KeyFrame/<rooms x>/<rooms y>/<threads>: 3 x 1 rooms = 60 m^2 (the
// issue's scene, goal <= 5 ms), up to 20 x 10 = 4000 m^2. Counters: cells
// (field grid), constraints, s_per_cell (wall time per field cell).
// BM_Sampling (boundary, farthest-point sampling, tangents; 1000 m^2) and
// BM_Blend/<rooms x>/<rooms y> (the blend alone, one thread) split the
// work. BM_DirectBlend: the same blend by direct summation over all
// constraints per cell (tests/field/blend_reference.h), one thread: the
// reference the spatial index is measured against (ratio in the note);
// it grows with cells x constraints.

#include <benchmark/benchmark.h>
#include <omp.h>

#include <map>

#include "field/blend_reference.h"
#include "field/key_frame.h"
#include "field/synthetic_floor.h"

namespace {

const ts::FloorMap& floor_of(int nx, int ny) {
  static std::map<std::pair<int, int>, ts::FloorMap> cache;
  auto it = cache.find({nx, ny});
  if (it == cache.end())
    it = cache
             .emplace(std::pair{nx, ny},
                      ts::testing::office_floor(nx, ny, 5.0, 4.0, 0.05))
             .first;
  return it->second;
}

void per_cell(benchmark::State& state, std::size_t cells,
              std::size_t constraints) {
  state.counters["cells"] = static_cast<double>(cells);
  state.counters["constraints"] = static_cast<double>(constraints);
  // Seconds of wall time per cell (printed with an SI prefix: "95n").
  state.counters["s_per_cell"] =
      benchmark::Counter(static_cast<double>(cells),
                         benchmark::Counter::kIsIterationInvariantRate |
                             benchmark::Counter::kInvert);
}

void BM_KeyFrame(benchmark::State& state) {
  const ts::FloorMap& map = floor_of(static_cast<int>(state.range(0)),
                                     static_cast<int>(state.range(1)));
  const int threads = omp_get_max_threads();
  omp_set_num_threads(static_cast<int>(state.range(2)));
  std::size_t cells = 0, constraints = 0;
  for (auto _ : state) {
    const ts::KeyFrame key = ts::build_key_frame(map, ts::KeyFrameOptions{});
    cells = key.field.grid.size();
    constraints = key.constraints.size();
    benchmark::DoNotOptimize(key.field.frames[0].t11.data());
  }
  omp_set_num_threads(threads);
  per_cell(state, cells, constraints);
  state.counters["area_m2"] = state.range(0) * state.range(1) * 20.0;
}
BENCHMARK(BM_KeyFrame)
    ->Args({3, 1, 1})
    ->Args({3, 1, 2})
    ->Args({5, 2, 1})
    ->Args({5, 2, 2})
    ->Args({10, 5, 1})
    ->Args({10, 5, 2})
    ->Args({20, 10, 1})
    ->Args({20, 10, 2})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void BM_Sampling(benchmark::State& state) {
  const ts::FloorMap& map = floor_of(10, 5);
  std::size_t constraints = 0;
  for (auto _ : state) {
    const auto cs = ts::sample_constraints(map, ts::KeyFrameOptions{});
    constraints = cs.size();
    benchmark::DoNotOptimize(cs.data());
  }
  state.counters["constraints"] = static_cast<double>(constraints);
}
BENCHMARK(BM_Sampling)->Unit(benchmark::kMillisecond);

// One thread, like BM_DirectBlend, for the ratio.
void BM_Blend(benchmark::State& state) {
  const ts::FloorMap& map = floor_of(static_cast<int>(state.range(0)),
                                     static_cast<int>(state.range(1)));
  const ts::KeyFrameOptions options;
  const auto cs = ts::sample_constraints(map, options);
  const ts::GridGeometry grid =
      ts::key_frame_grid(map.cells.geometry(), options);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  for (auto _ : state) {
    const ts::TensorFrame f = ts::blend_constraints(cs, grid, 0.5, 30);
    benchmark::DoNotOptimize(f.t11.data());
  }
  omp_set_num_threads(threads);
  per_cell(state, grid.size(), cs.size());
}
BENCHMARK(BM_Blend)
    ->Args({3, 1})
    ->Args({5, 2})
    ->Args({10, 5})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void BM_DirectBlend(benchmark::State& state) {
  const ts::FloorMap& map = floor_of(static_cast<int>(state.range(0)),
                                     static_cast<int>(state.range(1)));
  const ts::KeyFrameOptions options;
  const auto cs = ts::sample_constraints(map, options);
  const ts::GridGeometry grid =
      ts::key_frame_grid(map.cells.geometry(), options);
  std::vector<float> t11(grid.size()), t12(grid.size());
  for (auto _ : state) {
    for (int j = 0; j < grid.height; ++j)
      for (int i = 0; i < grid.width; ++i) {
        const Eigen::Vector2d t =
            ts::testing::blend_at(cs, grid.cell_center(i, j), 0.5, 30);
        t11[grid.index(i, j)] = static_cast<float>(t.x());
        t12[grid.index(i, j)] = static_cast<float>(t.y());
      }
    benchmark::DoNotOptimize(t11.data());
  }
  per_cell(state, grid.size(), cs.size());
}
BENCHMARK(BM_DirectBlend)
    ->Args({3, 1})
    ->Args({5, 2})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
