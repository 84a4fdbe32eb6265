// route-plan speed (lib/plan/route_plan.h) on office floors at 0.05 m
// (tests/field/synthetic_floor.h: nx x 2 rooms of 5 x 4 m, doors, tables):
// a routing graph with a trisector in every room, an edge through every
// door (polyline point every 0.05 m, a sample every 0.1 m) and three open
// edges of 1.5 m per room, random gains.
//
//   build/bench/bench_route_plan
//
// BM_PlanRoute/<nx>: one whole plan_route call (contact test built from the
// map: one distance transform; accessibility of every edge; Prim; branches).
// BM_Accessible/<nx>: the contact test of every edge point with a prebuilt
// ContactTest (distance-transform bounds, exact window scan only near
// obstacles). BM_AccessibleWindowScan/<nx>: the reference, the exact
// disc-square test over every cell of each point's window, without the
// bounds (ratio in the note). Counter points = edge points tested.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <vector>

#include "field/synthetic_floor.h"
#include "plan/route_plan.h"

namespace {

constexpr double kRoomW = 5.0, kRoomH = 4.0, kWall = 0.1;

struct Scene {
  ts::FloorMap map;
  ts::TopologyGraph graph;
  std::size_t points = 0;
};

// An edge through the corner points `via` (metres) from node `from` to
// node `to` (or, to = -1, ending at the last via point): a polyline point
// every 0.05 m, a sample on every other one.
void add_edge(ts::TopologyGraph* g, int from, int to,
              std::vector<Eigen::Vector2d> via, double gain) {
  ts::TopoEdge e;
  e.id = static_cast<int>(g->edges.size());
  e.from = from;
  e.to = to;
  e.end = to >= 0 ? ts::EdgeEnd::kDegeneratePoint : ts::EdgeEnd::kUnknown;
  via.insert(via.begin(), g->points[from].position);
  if (to >= 0) via.push_back(g->points[to].position);
  e.polyline.push_back(via[0]);
  for (std::size_t v = 1; v < via.size(); ++v) {
    const Eigen::Vector2d a = via[v - 1], b = via[v];
    const int n =
        std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.05)));
    for (int k = 1; k <= n; ++k) e.polyline.push_back(a + (b - a) * k / n);
    e.length += (b - a).norm();
  }
  for (std::size_t k = 0; k < e.polyline.size(); k += 2) {
    e.samples.push_back(e.polyline[k]);
    e.sample_gain.push_back(gain);
  }
  e.mean_gain = gain;
  e.cost = 1.0 / gain;
  g->edges.push_back(e);
}

const Scene& scene_of(int nx) {
  static std::map<int, Scene> cache;
  auto it = cache.find(nx);
  if (it != cache.end()) return it->second;
  Scene s;
  const int ny = 2;
  s.map = ts::testing::office_floor(nx, ny, kRoomW, kRoomH, 0.05);
  s.graph.grid = s.map.cells.geometry();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // Room-local point (fx, fy) of room (rx, ry); fx, fy from the room's
  // lower-left wall corner (the wall is 0.1 m). The table of a room covers
  // fx in [1.185, 2.385], fy in [2.16, 2.76]; the door to the right room is
  // at fy 2.05, the one to the room above at fx 2.55 (both 0.9 m wide).
  const double px = kRoomW + kWall, py = kRoomH + kWall;
  const auto at = [&](int rx, int ry, double fx, double fy) {
    return Eigen::Vector2d(rx * px + fx, ry * py + fy);
  };
  // The trisector of a room: right of the table, level with the door.
  for (int ry = 0; ry < ny; ++ry)
    for (int rx = 0; rx < nx; ++rx) {
      ts::DegeneratePoint p;
      p.id = static_cast<int>(s.graph.points.size());
      p.type = ts::DegenerateType::kTrisector;
      p.winding = -1;
      p.position = at(rx, ry, 4.0, 2.05);
      s.graph.points.push_back(p);
    }
  // Door edges go around the next room's table, below it.
  for (int ry = 0; ry < ny; ++ry)
    for (int rx = 0; rx < nx; ++rx) {
      const int v = ry * nx + rx;
      if (rx + 1 < nx)
        add_edge(&s.graph, v, v + 1,
                 {at(rx + 1, ry, 0.8, 2.05), at(rx + 1, ry, 0.8, 1.0),
                  at(rx + 1, ry, 4.0, 1.0)},
                 0.001 + u(rng));
      if (ry + 1 < ny)
        add_edge(&s.graph, v, v + nx,
                 {at(rx, ry, 4.0, 3.5), at(rx, ry, 2.55, 3.5),
                  at(rx, ry + 1, 2.55, 1.0), at(rx, ry + 1, 4.0, 1.0)},
                 0.001 + u(rng));
      for (int k = 0; k < 3; ++k) {
        const double a = 6.283185307179586 * u(rng);
        add_edge(&s.graph, v, -1,
                 {at(rx, ry, 4.0, 2.05) +
                  1.5 * Eigen::Vector2d(std::cos(a), std::sin(a))},
                 0.001 + u(rng));
      }
    }
  for (const ts::TopoEdge& e : s.graph.edges)
    s.points += e.samples.size() + e.polyline.size();
  return cache.emplace(nx, std::move(s)).first->second;
}

// The reference: every cell of the window around p, exact disc-square test.
bool window_scan(const ts::FloorMap& map, const Eigen::Vector2d& p, double r) {
  const ts::GridGeometry& g = map.cells.geometry();
  const Eigen::Vector2i lo = g.world_to_cell(p - Eigen::Vector2d::Constant(r));
  const Eigen::Vector2i hi = g.world_to_cell(p + Eigen::Vector2d::Constant(r));
  for (int j = std::max(0, lo.y()); j <= std::min(g.height - 1, hi.y()); ++j)
    for (int i = std::max(0, lo.x()); i <= std::min(g.width - 1, hi.x()); ++i) {
      if (map.cells.at(i, j) < 65) continue;  // occupied_thresh 0.65
      const double x0 = g.origin.x() + i * g.resolution, x1 = x0 + g.resolution;
      const double y0 = g.origin.y() + j * g.resolution, y1 = y0 + g.resolution;
      const double dx = std::max({x0 - p.x(), 0.0, p.x() - x1});
      const double dy = std::max({y0 - p.y(), 0.0, p.y() - y1});
      if (dx * dx + dy * dy < r * r) return true;
    }
  return false;
}

void BM_PlanRoute(benchmark::State& state) {
  const Scene& s = scene_of(static_cast<int>(state.range(0)));
  const ts::Pose2D pose{s.graph.points[0].position.x() + 0.1,
                        s.graph.points[0].position.y(), 0.0};
  for (auto _ : state) {
    const ts::RoutePlan p =
        ts::plan_route(s.graph, s.map, pose, ts::RoutePlanOptions{});
    benchmark::DoNotOptimize(p.branch);
  }
  state.counters["points"] = static_cast<double>(s.points);
  state.counters["edges"] = static_cast<double>(s.graph.edges.size());
}

void BM_Accessible(benchmark::State& state) {
  const Scene& s = scene_of(static_cast<int>(state.range(0)));
  const ts::ContactTest test(s.map, 0.28);
  int accessible = 0;
  for (auto _ : state) {
    accessible = 0;
    for (const ts::TopoEdge& e : s.graph.edges)
      accessible += test.accessible(e);
    benchmark::DoNotOptimize(accessible);
  }
  state.counters["points"] = static_cast<double>(s.points);
  state.counters["accessible"] = accessible;
}

void BM_AccessibleWindowScan(benchmark::State& state) {
  const Scene& s = scene_of(static_cast<int>(state.range(0)));
  int accessible = 0;
  for (auto _ : state) {
    accessible = 0;
    for (const ts::TopoEdge& e : s.graph.edges) {
      bool ok = true;
      for (const Eigen::Vector2d& p : e.samples)
        ok = ok && !window_scan(s.map, p, 0.28);
      for (const Eigen::Vector2d& p : e.polyline)
        ok = ok && !window_scan(s.map, p, 0.28);
      accessible += ok;
    }
    benchmark::DoNotOptimize(accessible);
  }
  state.counters["points"] = static_cast<double>(s.points);
  state.counters["accessible"] = accessible;
}

BENCHMARK(BM_PlanRoute)->Arg(2)->Arg(8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Accessible)->Arg(2)->Arg(8)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AccessibleWindowScan)
    ->Arg(2)
    ->Arg(8)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
