// topo-simplify per operation (§4.3) on the key frame of a 60 m^2 room
// (10 x 6 m, rotated by 17 degrees, 0.05 m cells, field-build defaults):
// one pair cancellation (Laplacian fill, verified), one move (warp,
// verified), the whole rule set, and one topology extraction for scale
// (each round of topo-simplify extracts the graph once).
//
//   build/bench/bench_topo_simplify

#include <benchmark/benchmark.h>

#include <cmath>
#include <stdexcept>

#include "field/key_frame.h"
#include "field/synthetic_floor.h"
#include "topo/field_edit.h"
#include "topo/topo_graph.h"
#include "topo/topo_simplify.h"

namespace ts {
namespace {

struct Room {
  FloorMap map;
  TensorField field;
  TopologyGraph graph;
  int wedge = -1, trisector = -1;  // the closest cancellable pair
  // Moves of 0.3 m done by each method (found by trying every wedge in 8
  // directions): [0] Laplacian (another point in the warp's support), [1]
  // warp.
  int moved[2] = {-1, -1};
  Eigen::Vector2d target[2];
};

const Room& room() {
  static const Room r = [] {
    Room x;
    x.map = testing::room_map(10.0, 6.0, 17.0 * M_PI / 180.0, 0.1, 0.05);
    x.field = build_key_frame(x.map, KeyFrameOptions()).field;
    x.graph = extract_topology(x.field, 0, &x.map, TopologyOptions());
    double best = INFINITY;
    for (const DegeneratePoint& p : x.graph.points) {
      if (p.winding != 1) continue;
      const std::vector<double> d = skeleton_distances(x.graph, p.id);
      for (const DegeneratePoint& q : x.graph.points)
        if (q.winding == -1 && d[q.id] < p.lfs + q.lfs && d[q.id] < best) {
          best = d[q.id];
          x.wedge = p.id;
          x.trisector = q.id;
        }
    }
    if (x.wedge < 0) throw std::runtime_error("the room has no close pair");
    for (const DegeneratePoint& p : x.graph.points)
      for (int k = 0; k < 8 && p.winding == 1; ++k) {
        const double angle = k * M_PI / 4;
        const Eigen::Vector2d q =
            p.position +
            0.3 * Eigen::Vector2d(std::cos(angle), std::sin(angle));
        TensorField f = x.field;
        const EditOutcome out =
            move_degenerate_point(f, 0, p, q, EditOptions());
        const int m = out.method == "warp" ? 1 : 0;
        if (out.done && x.moved[m] < 0) {
          x.moved[m] = p.id;
          x.target[m] = q;
        }
      }
    return x;
  }();
  return r;
}

void BM_CancelPair(benchmark::State& state) {
  const Room& r = room();
  EditOutcome out;
  for (auto _ : state) {
    state.PauseTiming();
    TensorField f = r.field;
    state.ResumeTiming();
    out = cancel_degenerate_pair(f, 0, r.graph.points[r.wedge],
                                 r.graph.points[r.trisector], EditOptions());
    benchmark::DoNotOptimize(f.frames[0].t11.data());
  }
  if (!out.done) state.SkipWithError(out.reason.c_str());
  state.counters["region_cells"] = static_cast<double>(out.cells);
  state.counters["iterations"] = out.iterations;
  state.counters["grid_cells"] = static_cast<double>(r.field.grid.size());
}
BENCHMARK(BM_CancelPair)->Unit(benchmark::kMillisecond);

void BM_MovePoint(benchmark::State& state) {
  const Room& r = room();
  const int m = static_cast<int>(state.range(0));
  if (r.moved[m] < 0) {
    state.SkipWithError("no such move in the room");
    return;
  }
  EditOutcome out;
  for (auto _ : state) {
    state.PauseTiming();
    TensorField f = r.field;
    state.ResumeTiming();
    out = move_degenerate_point(f, 0, r.graph.points[r.moved[m]], r.target[m],
                                EditOptions());
    benchmark::DoNotOptimize(f.frames[0].t11.data());
  }
  if (!out.done) state.SkipWithError(out.reason.c_str());
  state.SetLabel(out.method);
  state.counters["region_cells"] = static_cast<double>(out.cells);
  state.counters["landing_error_cells"] = out.landing_error;
}
BENCHMARK(BM_MovePoint)
    ->ArgName("warp")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond);

void BM_SimplifyAllRules(benchmark::State& state) {
  const Room& r = room();
  SimplifyResult out;
  for (auto _ : state) {
    out = simplify_topology(r.field, r.map, nullptr, SimplifyOptions());
    benchmark::DoNotOptimize(out.field.frames[0].t11.data());
  }
  int done = 0;
  for (const SimplifyReportEntry& e : out.report.operations) done += e.done;
  state.counters["points_before"] = out.report.before.points;
  state.counters["points_after"] = out.report.after.points;
  state.counters["operations_done"] = done;
  state.counters["rounds"] = out.report.rounds;
}
BENCHMARK(BM_SimplifyAllRules)->Unit(benchmark::kMillisecond);

void BM_ExtractTopology(benchmark::State& state) {
  const Room& r = room();
  for (auto _ : state) {
    TopologyGraph g = extract_topology(r.field, 0, &r.map, TopologyOptions());
    benchmark::DoNotOptimize(g.points.data());
  }
  state.counters["points"] = static_cast<double>(r.graph.points.size());
}
BENCHMARK(BM_ExtractTopology)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ts

BENCHMARK_MAIN();
