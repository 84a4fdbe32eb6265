// Floor projection speed on the real geb079 scan (428k leaves, 0.08 m;
// 780 x 300 cells at 0.05 m). The tree is read once; each iteration is one
// project_floor call (leaf iteration over the band + cell marking).
//
//   build/bench/bench_map_project [--benchmark_repetitions=5]

#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include "io/octomap_io.h"
#include "map/floor_projection.h"
#include "support/test_support.h"

namespace {

const ts::OctreeFile& geb079() {
  static const ts::OctreeFile file =
      ts::read_octree(ts::testing::data_path("real/octomap_geb079/geb079.bt"));
  return file;
}

void BM_ProjectGeb079(benchmark::State& state) {
  const octomap::OcTree& tree = *geb079().tree;
  ts::ProjectionOptions options;
  options.resolution = state.range(0) / 1000.0;  // mm -> m
  std::size_t cells = 0;
  for (auto _ : state) {
    const ts::FloorMap map = ts::project_floor(tree, options);
    cells = map.cells.size();
    benchmark::DoNotOptimize(map.cells.data().data());
  }
  state.counters["cells"] = static_cast<double>(cells);
  state.counters["leaves"] = static_cast<double>(tree.getNumLeafNodes());
}
BENCHMARK(BM_ProjectGeb079)->Arg(50)->Arg(20)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
