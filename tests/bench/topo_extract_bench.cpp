// topo-extract speed (issue goal: <= 20 ms at 400 x 400 without the medial
// axis) on key frames built by field-build from generated floor plans of
// 200 x 160 and 400 x 400 cells at 0.05 m: outer walls, a grid of rooms
// with doors, a diagonal wall and pillars, all known (free or occupied).
// The field is built once; each iteration is one extract_topology call
// (detection on every dual square, tracing, duplicates, repair, lfs), or
// one part of it.
//
//   build/bench/bench_topo_extract [--benchmark_repetitions=5]

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>

#include "field/key_frame.h"
#include "io/floor_map.h"
#include "topo/degenerate.h"
#include "topo/free_space.h"
#include "topo/topo_graph.h"

namespace {

// A floor plan of w x h cells: walls 2 cells thick, rooms of about 4 m with
// 0.9 m doors, a diagonal wall across one room, 0.3 m pillars.
ts::FloorMap floor_plan(int w, int h) {
  ts::GridGeometry g{w, h, 0.05, {0.0, 0.0}};
  ts::FloorMap map = ts::make_floor_map(g, ts::kCellFree);
  auto wall = [&](int i, int j) {
    if (g.inside(i, j)) map.cells.at(i, j) = ts::kCellOccupied;
  };
  const int room = 80, door = 18;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const bool border = i < 2 || j < 2 || i >= w - 2 || j >= h - 2;
      const bool vwall =
          i % room < 2 && (j % room < 30 || j % room >= 30 + door);
      const bool hwall =
          j % room < 2 && (i % room < 50 || i % room >= 50 + door);
      if (border || (i > 2 && i < w - 2 && vwall) ||
          (j > 2 && j < h - 2 && hwall))
        wall(i, j);
    }
  // A diagonal wall (about 27 degrees) in the first room.
  for (int s = 0; s < 60; ++s) {
    const int i = 15 + s, j = 20 + s / 2;
    wall(i, j);
    wall(i, j + 1);
  }
  // Pillars in the middle of every second room.
  for (int rj = 0; rj * room < h; ++rj)
    for (int ri = 0; ri * room < w; ++ri) {
      if ((ri + rj) % 2) continue;
      const int ci = ri * room + 55, cj = rj * room + 55;
      for (int dj = -3; dj <= 3; ++dj)
        for (int di = -3; di <= 3; ++di) wall(ci + di, cj + dj);
    }
  return map;
}

struct Case {
  ts::FloorMap map;
  ts::TensorField field;
};

const Case& get_case(int w, int h) {
  static std::map<std::pair<int, int>, Case> cases;
  auto it = cases.find({w, h});
  if (it == cases.end()) {
    Case c;
    c.map = floor_plan(w, h);
    ts::KeyFrameOptions o;
    o.margin = 0.0;  // the field grid is the map's: exactly w x h cells
    c.field = ts::build_key_frame(c.map, o).field;
    it = cases.emplace(std::make_pair(w, h), std::move(c)).first;
  }
  return it->second;
}

void BM_TopoExtract(benchmark::State& state) {
  const Case& c = get_case(static_cast<int>(state.range(0)),
                           static_cast<int>(state.range(1)));
  ts::TopologyOptions o;
  o.medial_axis = state.range(2) != 0;
  ts::TopologyGraph g;
  for (auto _ : state) {
    g = ts::extract_topology(c.field, 0, &c.map, o);
    benchmark::DoNotOptimize(g.edges.data());
  }
  state.counters["nodes"] = static_cast<double>(g.points.size());
  state.counters["edges"] = static_cast<double>(g.edges.size());
  std::map<ts::EdgeEnd, int> ends;
  double length = 0.0;
  for (const ts::TopoEdge& e : g.edges) {
    ++ends[e.end];
    length += e.length;
  }
  for (const auto& [end, count] : ends)
    state.counters[ts::to_string(end)] = count;
  state.counters["length_m"] = length;
}
BENCHMARK(BM_TopoExtract)
    ->Args({200, 160, 0})
    ->Args({400, 400, 0})
    ->Args({400, 400, 1})
    ->ArgNames({"w", "h", "medial_axis"})
    ->Unit(benchmark::kMillisecond);

// Detection alone (every dual square).
void BM_Detect(benchmark::State& state) {
  const Case& c = get_case(static_cast<int>(state.range(0)),
                           static_cast<int>(state.range(1)));
  std::size_t points = 0;
  for (auto _ : state) {
    const auto p =
        ts::detect_degenerate_points(c.field.frames[0], c.field.grid);
    points = p.size();
    benchmark::DoNotOptimize(p.data());
  }
  state.counters["points"] = static_cast<double>(points);
}
BENCHMARK(BM_Detect)
    ->Args({200, 160})
    ->Args({400, 400})
    ->ArgNames({"w", "h"})
    ->Unit(benchmark::kMillisecond);

// The free-space parts: distance transform, and the geodesic Voronoi of the
// repair (from the nodes of the graph).
void BM_FreeSpace(benchmark::State& state) {
  const Case& c = get_case(static_cast<int>(state.range(0)),
                           static_cast<int>(state.range(1)));
  const ts::FreeSpace space(c.map);
  const ts::TopologyGraph g = ts::extract_topology(c.field, 0, &c.map, {});
  std::vector<Eigen::Vector2d> sources;
  for (const ts::DegeneratePoint& p : g.points) sources.push_back(p.position);
  for (auto _ : state) {
    const ts::Grid2D<float> d = ts::obstacle_distance(space);
    const ts::GeodesicVoronoi v = ts::geodesic_voronoi(space, sources);
    benchmark::DoNotOptimize(d.data().data());
    benchmark::DoNotOptimize(v.distance.data());
  }
}
BENCHMARK(BM_FreeSpace)
    ->Args({200, 160})
    ->Args({400, 400})
    ->ArgNames({"w", "h"})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
