// field-interp speed, K = 10 (11 frames, paper defaults alpha = 5e3,
// omega_S = 1, omega_T = 2), on smooth synthetic key frames.
//
//  - BM_SpaceTime/<solver>/<w>/<h>: interpolate_key_frames, a new sequence
//    per call (what the tool does). dct vs cholmod on the same 64 x 64
//    system (45k unknowns) gives the speed-up; dct alone at 200 x 160 and
//    400 x 400 (goal: <= 100 ms at 400 x 400).
//  - BM_SpaceTimeReused/<w>/<h>: interpolate_key_frames_into one sequence
//    kept across calls (a loop over time steps): no fresh output pages.
//  - The floors, all counting the bytes the solve must write (11 frames x 2
//    channels x 4 bytes x cells) in bytes_per_second, so ratios of that
//    counter say how close the solve gets:
//    BM_MemoryFloor/warm: memset of those bytes into memory used before;
//    BM_MemoryFloor/fresh: the same into freshly mapped pages (first touch:
//      the page faults a new output costs; on small VMs they dominate);
//    BM_TransformFloor: the 26 2D DCTs the exact solve cannot avoid (4
//      forward: a and b of both channels; 22 inverse: every frame of both
//      channels), FFTW REDFT10/REDFT01 with FFTW_ESTIMATE as in the library.
//  - BM_FieldSampler: one T(p, t) evaluation (bilinear in space, linear in
//    time) of an 11-frame 400 x 400 sequence at scattered points and times,
//    the inner loop of path advection and topology extraction.
//
//   build/bench/bench_field_interp [--benchmark_filter=dct]
//   OMP_NUM_THREADS=1 build/bench/bench_field_interp   (one core)

#include <benchmark/benchmark.h>
#include <fftw3.h>
#include <sys/mman.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/field_sampler.h"
#include "field/space_time.h"

namespace {

constexpr int kSubSteps = 10;

ts::TensorField smooth_key(int w, int h, double phase) {
  ts::TensorField f;
  f.grid = ts::GridGeometry{w, h, 0.05, {0.0, 0.0}};
  f.times = {0.0};
  f.frames.resize(1);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const double theta =
          phase + 0.05 * i + 0.03 * j + 0.4 * std::sin(0.1 * j);
      f.frames[0].t11.push_back(static_cast<float>(std::cos(2 * theta)));
      f.frames[0].t12.push_back(static_cast<float>(std::sin(2 * theta)));
    }
  return f;
}

std::size_t output_bytes(int w, int h) {
  return static_cast<std::size_t>(kSubSteps + 1) * 2 * 4 *
         static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
}

void count_bytes(benchmark::State& state, int w, int h) {
  state.SetBytesProcessed(static_cast<int64_t>(output_bytes(w, h)) *
                          static_cast<int64_t>(state.iterations()));
  state.counters["cells"] = static_cast<double>(w) * h;
}

void BM_SpaceTime(benchmark::State& state, ts::SpaceTimeSolver solver) {
  const int w = static_cast<int>(state.range(0));
  const int h = static_cast<int>(state.range(1));
  const ts::TensorField a = smooth_key(w, h, 0.0), b = smooth_key(w, h, 1.0);
  ts::InterpOptions options;
  options.sub_steps = kSubSteps;
  options.solver = solver;
  for (auto _ : state) {
    const ts::TensorField seq = ts::interpolate_key_frames(a, b, options);
    benchmark::DoNotOptimize(seq.frames.back().t12.data());
  }
  count_bytes(state, w, h);
}
BENCHMARK_CAPTURE(BM_SpaceTime, dct, ts::SpaceTimeSolver::kDct)
    ->Args({64, 64})
    ->Args({200, 160})
    ->Args({400, 400})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SpaceTime, cholmod, ts::SpaceTimeSolver::kCholmod)
    ->Args({64, 64})
    ->Iterations(2)
    ->Unit(benchmark::kMillisecond);

void BM_SpaceTimeReused(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0));
  const int h = static_cast<int>(state.range(1));
  const ts::TensorField a = smooth_key(w, h, 0.0), b = smooth_key(w, h, 1.0);
  ts::InterpOptions options;
  options.sub_steps = kSubSteps;
  ts::TensorField seq;
  for (auto _ : state) {
    ts::interpolate_key_frames_into(a, b, options, seq);
    benchmark::DoNotOptimize(seq.frames.back().t12.data());
  }
  count_bytes(state, w, h);
}
BENCHMARK(BM_SpaceTimeReused)
    ->Args({64, 64})
    ->Args({200, 160})
    ->Args({400, 400})
    ->Unit(benchmark::kMillisecond);

void BM_MemoryFloor(benchmark::State& state, bool fresh) {
  const int w = static_cast<int>(state.range(0));
  const int h = static_cast<int>(state.range(1));
  const std::size_t bytes = output_bytes(w, h);
  std::vector<char> warm(fresh ? 0 : bytes);
  for (auto _ : state) {
    if (fresh) {
      void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE,
                     MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if (p == MAP_FAILED) {
        state.SkipWithError("mmap failed");
        break;
      }
      std::memset(p, 1, bytes);
      benchmark::DoNotOptimize(p);
      benchmark::ClobberMemory();
      munmap(p, bytes);
    } else {
      std::memset(warm.data(), 1, bytes);
      benchmark::DoNotOptimize(warm.data());
      benchmark::ClobberMemory();
    }
  }
  count_bytes(state, w, h);
}
BENCHMARK_CAPTURE(BM_MemoryFloor, warm, false)
    ->Args({200, 160})
    ->Args({400, 400})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MemoryFloor, fresh, true)
    ->Args({200, 160})
    ->Args({400, 400})
    ->Unit(benchmark::kMillisecond);

void BM_TransformFloor(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0));
  const int h = static_cast<int>(state.range(1));
  const std::size_t n = static_cast<std::size_t>(w) * h;
  double* in = fftw_alloc_real(n);
  double* out = fftw_alloc_real(n);
  const unsigned flags = FFTW_ESTIMATE | FFTW_DESTROY_INPUT;
  fftw_plan forward =
      fftw_plan_r2r_2d(h, w, in, out, FFTW_REDFT10, FFTW_REDFT10, flags);
  fftw_plan inverse =
      fftw_plan_r2r_2d(h, w, in, out, FFTW_REDFT01, FFTW_REDFT01, flags);
  for (std::size_t f = 0; f < n; ++f) in[f] = std::cos(0.01 * f);
  for (auto _ : state) {
    for (int t = 0; t < 4; ++t) fftw_execute(forward);
    for (int t = 0; t < 2 * (kSubSteps + 1); ++t) fftw_execute(inverse);
    benchmark::DoNotOptimize(out);
  }
  fftw_destroy_plan(forward);
  fftw_destroy_plan(inverse);
  fftw_free(in);
  fftw_free(out);
  count_bytes(state, w, h);
}
BENCHMARK(BM_TransformFloor)
    ->Args({64, 64})
    ->Args({200, 160})
    ->Args({400, 400})
    ->Unit(benchmark::kMillisecond);

void BM_FieldSampler(benchmark::State& state) {
  const ts::TensorField seq = ts::interpolate_key_frames(
      smooth_key(400, 400, 0.0), smooth_key(400, 400, 1.0), {});
  const ts::FieldSampler sampler(seq);
  // A fixed pseudo-random walk over the field (20 m x 20 m, 4 s).
  std::vector<Eigen::Vector3d> queries;
  std::uint32_t x = 12345;
  auto next = [&] {
    x = x * 1664525u + 1013904223u;
    return (x >> 8) / 16777216.0;
  };
  for (int q = 0; q < 4096; ++q)
    queries.emplace_back(20.0 * next(), 20.0 * next(), 4.0 * next());
  std::size_t q = 0;
  double sum = 0.0;
  for (auto _ : state) {
    const Eigen::Vector3d& p = queries[q++ & 4095];
    sum += sampler.major_direction(p.head<2>(), p.z()).x();
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FieldSampler);

}  // namespace

BENCHMARK_MAIN();
