// Coverage rate on a scene-gen `medium` scene (seed 1), the metric explore
// evaluates every time step: computing the ground-truth surface voxels once
// (sampling, voxelising, normals, flood fill), and surface_coverage (both
// rates: an OcTree search per ground-truth voxel, its two normal neighbours
// only when missed) against two references: the reference way, which walks
// every occupied leaf of the map into a hash set and looks the voxel and
// its normal neighbours up there (same answer), and the old loose figure
// (the voxel, then its 26 neighbours when missed: the 3D dilation this
// replaces). The map: half the ground-truth voxels occupied, a quarter
// occupied one voxel along their normal, a quarter missed; the free space
// of the band observed free (so the tree is not trivially small).
//
//   build-recon/bench/bench_coverage

#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include <cstdint>
#include <memory>
#include <unordered_set>
#include <vector>

#include "eval/coverage.h"
#include "sim/scene_gen.h"

namespace {

octomap::OcTreeKey key(const Eigen::Vector3i& v) {
  return octomap::OcTreeKey(v.x() + 32768, v.y() + 32768, v.z() + 32768);
}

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
    for (std::size_t i = 0; i < s.truth.voxels.size(); ++i) {
      if (i % 4 == 3) continue;
      const Eigen::Vector3i v =
          s.truth.voxels[i] +
          (i % 4 == 1 ? s.truth.normal_steps[i] : Eigen::Vector3i::Zero());
      s.map->updateNode(key(v), 3.0f);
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
  ts::CoverageRates rates;
  for (auto _ : state) rates = ts::surface_coverage(*s.map, s.truth);
  state.counters["strict"] = rates.strict.rate();
  state.counters["normal"] = rates.normal.rate();
  state.counters["leaves"] = double(s.map->getNumLeafNodes());
}
BENCHMARK(BM_SurfaceCoverage)->Unit(benchmark::kMillisecond)->UseRealTime();

bool occupied(const octomap::OcTree& map, const Eigen::Vector3i& v) {
  const octomap::OcTreeNode* node = map.search(key(v));
  return node != nullptr && map.isNodeOccupied(node);
}

// The old implementation (tolerance 1): the voxel, then its 26 neighbours.
void BM_OldDilatedCoverage(benchmark::State& state) {
  const Setup& s = setup();
  const octomap::OcTree& map = *s.map;
  double rate = 0.0;
  for (auto _ : state) {
    const std::size_t n = s.truth.voxels.size();
    std::vector<std::uint8_t> seen(n, 0);
#pragma omp parallel for schedule(dynamic, 256)
    for (std::ptrdiff_t q = 0; q < static_cast<std::ptrdiff_t>(n); ++q) {
      const Eigen::Vector3i& v = s.truth.voxels[q];
      bool hit = occupied(map, v);
      for (int dk = -1; dk <= 1 && !hit; ++dk)
        for (int dj = -1; dj <= 1 && !hit; ++dj)
          for (int di = -1; di <= 1 && !hit; ++di)
            hit = occupied(map, v + Eigen::Vector3i(di, dj, dk));
      seen[q] = hit;
    }
    std::size_t count = 0;
    for (std::uint8_t h : seen) count += h;
    rate = double(count) / n;
  }
  state.counters["dilated"] = rate;
}
BENCHMARK(BM_OldDilatedCoverage)->Unit(benchmark::kMillisecond)->UseRealTime();

struct KeyHash {
  std::size_t operator()(const octomap::OcTreeKey& k) const {
    return (std::size_t(k[0]) << 32) ^ (std::size_t(k[1]) << 16) ^ k[2];
  }
};

// The reference: every occupied leaf (pruned leaves expanded to voxels)
// into a hash set, then the voxel and its two normal neighbours there.
void BM_ReferenceLeafSetCoverage(benchmark::State& state) {
  const Setup& s = setup();
  const octomap::OcTree& map = *s.map;
  double strict = 0.0, normal = 0.0;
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
    std::size_t on = 0, near = 0;
    for (std::size_t q = 0; q < s.truth.voxels.size(); ++q) {
      const Eigen::Vector3i& v = s.truth.voxels[q];
      const Eigen::Vector3i& d = s.truth.normal_steps[q];
      const bool hit = occupied.count(key(v)) > 0;
      on += hit;
      near += hit || occupied.count(key(v + d)) || occupied.count(key(v - d));
    }
    strict = double(on) / s.truth.voxels.size();
    normal = double(near) / s.truth.voxels.size();
  }
  state.counters["strict"] = strict;
  state.counters["normal"] = normal;
}
BENCHMARK(BM_ReferenceLeafSetCoverage)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
