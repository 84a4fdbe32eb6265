// Coverage rate on a scene-gen `medium` scene (seed 1), the metric explore
// evaluates every time step: computing the ground-truth surface voxels once
// (sampling, voxelising, flood fill), and surface_coverage (an OcTree search
// per ground-truth voxel, its 26 neighbours only when missed) against the
// reference way, which walks every occupied leaf of the map into a hash set
// and looks each voxel's 27-neighbourhood up there. The map: every second
// ground-truth voxel occupied one voxel off the surface, the free space of
// the band around the start observed free (so the tree is not trivially
// small).
//
//   build-recon/bench/bench_coverage

#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include <memory>
#include <unordered_set>

#include "eval/coverage.h"
#include "sim/scene_gen.h"

namespace {

struct Setup {
  ts::Scene scene;
  ts::SurfaceVoxelOptions options;
  ts::GroundTruthSurface truth;
  std::unique_ptr<octomap::OcTree> map;
};

const Setup& setup() {
  static const Setup s = [] {
    Setup s;
    ts::SceneOptions o;
    o.seed = 1;
    s.scene = ts::generate_scene(ts::ScenePreset::kMedium, o);
    s.options.start = s.scene.info.start.position();
    s.truth = ts::ground_truth_surface(s.scene.mesh, s.options);
    s.map = std::make_unique<octomap::OcTree>(0.05);
    const Eigen::Vector3d lo = s.scene.info.bbox_min,
                          hi = s.scene.info.bbox_max;
    for (double x = lo.x(); x < hi.x(); x += 0.05)
      for (double y = lo.y(); y < hi.y(); y += 0.05)
        for (double z = 0.1; z < 1.5; z += 0.05)
          s.map->updateNode(octomap::point3d(x, y, z), -1.0f);
    for (std::size_t i = 0; i < s.truth.voxels.size(); i += 2) {
      const Eigen::Vector3i& v = s.truth.voxels[i];
      s.map->updateNode(
          octomap::OcTreeKey(v.x() + 32769, v.y() + 32768, v.z() + 32768),
          3.0f);
    }
    return s;
  }();
  return s;
}

void BM_GroundTruthSurface(benchmark::State& state) {
  const Setup& s = setup();
  for (auto _ : state)
    benchmark::DoNotOptimize(
        ts::ground_truth_surface(s.scene.mesh, s.options).voxels.size());
  state.counters["voxels"] = double(s.truth.voxels.size());
}
BENCHMARK(BM_GroundTruthSurface)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SurfaceCoverage(benchmark::State& state) {
  const Setup& s = setup();
  double rate = 0.0;
  for (auto _ : state) rate = ts::surface_coverage(*s.map, s.truth, 1).rate();
  state.counters["rate"] = rate;
  state.counters["leaves"] = double(s.map->getNumLeafNodes());
}
BENCHMARK(BM_SurfaceCoverage)->Unit(benchmark::kMillisecond)->UseRealTime();

struct KeyHash {
  std::size_t operator()(const octomap::OcTreeKey& k) const {
    return (std::size_t(k[0]) << 32) ^ (std::size_t(k[1]) << 16) ^ k[2];
  }
};

// The reference: every occupied leaf (pruned leaves expanded to voxels)
// into a hash set, then the 27-neighbourhood lookups there.
void BM_ReferenceLeafSetCoverage(benchmark::State& state) {
  const Setup& s = setup();
  const octomap::OcTree& map = *s.map;
  double rate = 0.0;
  for (auto _ : state) {
    std::unordered_set<octomap::OcTreeKey, KeyHash> occupied;
    for (auto it = map.begin_leafs(), end = map.end_leafs(); it != end; ++it) {
      if (!map.isNodeOccupied(*it)) continue;
      const int size = 1 << (map.getTreeDepth() - it.getDepth());
      const octomap::OcTreeKey k = it.getIndexKey();
      for (int a = 0; a < size; ++a)
        for (int b = 0; b < size; ++b)
          for (int c = 0; c < size; ++c)
            occupied.insert(octomap::OcTreeKey(k[0] + a, k[1] + b, k[2] + c));
    }
    std::size_t seen = 0;
    for (const Eigen::Vector3i& v : s.truth.voxels) {
      bool hit = false;
      for (int dk = -1; dk <= 1 && !hit; ++dk)
        for (int dj = -1; dj <= 1 && !hit; ++dj)
          for (int di = -1; di <= 1 && !hit; ++di)
            hit = occupied.count(octomap::OcTreeKey(
                v.x() + di + 32768, v.y() + dj + 32768, v.z() + dk + 32768));
      seen += hit;
    }
    rate = double(seen) / s.truth.voxels.size();
  }
  state.counters["rate"] = rate;
}
BENCHMARK(BM_ReferenceLeafSetCoverage)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
