// scan-sim throughput at 640 x 480 (the Kinect v1 profile, noise on):
// frames per second of DepthSimulator::render on a `medium` scene of
// scene-gen (seed 1) and on a box room tessellated into 100,000 triangles,
// with and without the PNG encoding that scan-sim adds per frame, and
// single-threaded for the speed-up of the OpenMP rows. The camera turns on
// the spot, 36 poses per turn, 1.2 m above the floor, 10 degrees down: in
// the room's middle, and at the medium scene's start pose. "CPU" is the
// process CPU time of all threads: on a loaded machine frames/s falls, CPU
// time per frame stays (2 idle cores give about 2000 / CPU-ms frames/s).
//
//   build-s2/bench/bench_scan_sim

#include <benchmark/benchmark.h>
#include <omp.h>

#include <sstream>

#include "io/camera_profile.h"
#include "io/depth_image.h"
#include "io/robot_profile.h"
#include "sim/depth_sim.h"
#include "sim/scene_gen.h"
#include "sim/sim_scenes.h"

namespace {

using ts::testing::kPi;

const ts::DepthSimulator& tessellated_room() {
  // 10 n^2 triangles with n = 100: 100,000.
  static const ts::DepthSimulator sim(ts::testing::box_room(8, 6, 2.7, 100),
                                      ts::load_camera_profile("kinect-v1"));
  return sim;
}

struct MediumScene {
  ts::Scene scene;
  ts::DepthSimulator sim;
};
const MediumScene& medium_scene() {
  static const MediumScene m = [] {
    ts::SceneOptions options;
    options.seed = 1;
    ts::Scene scene = ts::generate_scene(ts::ScenePreset::kMedium, options);
    ts::DepthSimulator sim(scene.mesh, ts::load_camera_profile("kinect-v1"));
    return MediumScene{std::move(scene), std::move(sim)};
  }();
  return m;
}

ts::Pose3D turn_pose(const Eigen::Vector2d& at, std::size_t k) {
  return ts::optical_pose({at.x(), at.y(), 1.2}, 2 * kPi * (k % 36) / 36.0,
                          10 * kPi / 180);
}

void run(benchmark::State& state, const ts::DepthSimulator& sim,
         const Eigen::Vector2d& at, bool encode) {
  std::size_t k = 0, valid = 0;
  for (auto _ : state) {
    const ts::DepthImage image = sim.render(turn_pose(at, k), {true, 1, k});
    for (std::uint16_t v : image.raw) valid += v != 0;
    if (encode) {
      std::ostringstream png;
      ts::write_depth_png(png, image);
      benchmark::DoNotOptimize(png.str().size());
    }
    benchmark::DoNotOptimize(image.raw.data());
    ++k;
  }
  state.counters["triangles"] = static_cast<double>(sim.triangle_count());
  state.counters["valid"] = static_cast<double>(valid) / (k * 640.0 * 480.0);
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(k), benchmark::Counter::kIsRate);
}

const Eigen::Vector2d kRoomMiddle(4.0, 3.0);

void BM_RenderMediumScene(benchmark::State& state) {
  const MediumScene& m = medium_scene();
  run(state, m.sim, m.scene.info.start.position(), false);
}
BENCHMARK(BM_RenderMediumScene)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_RenderAndEncodeMediumScene(benchmark::State& state) {
  const MediumScene& m = medium_scene();
  run(state, m.sim, m.scene.info.start.position(), true);
}
BENCHMARK(BM_RenderAndEncodeMediumScene)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_Render100kTriangles(benchmark::State& state) {
  run(state, tessellated_room(), kRoomMiddle, false);
}
BENCHMARK(BM_Render100kTriangles)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_Render100kTrianglesOneThread(benchmark::State& state) {
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  run(state, tessellated_room(), kRoomMiddle, false);
  omp_set_num_threads(threads);
}
BENCHMARK(BM_Render100kTrianglesOneThread)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_RenderAndEncode100kTriangles(benchmark::State& state) {
  run(state, tessellated_room(), kRoomMiddle, true);
}
BENCHMARK(BM_RenderAndEncode100kTriangles)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
BENCHMARK_MAIN();
