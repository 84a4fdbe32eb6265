// traj-opt: the discrete view selection of eq. 8 by dynamic programming
// against brute-force enumeration of all chains (same instances; the ratio
// is the DP's speed-up), and the whole step including the view evaluation
// on a partially scanned scene-gen medium scene.
//
//   build-traj/bench/bench_traj_opt

#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <random>

#include "camera/traj_opt.h"
#include "camera/view_selection.h"
#include "camera/workspace.h"
#include "core/log.h"
#include "map/scan_insertion.h"
#include "sim/depth_sim.h"
#include "sim/scene_gen.h"

namespace {

// Random candidates along a straight path (0.2 m per sample), as in the
// tests: positions within 0.1 m, angles within 0.6 rad, V in [0, 1].
ts::CandidateSets instance(int S, int C) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0), q(0.0, 1.0);
  ts::CandidateSets sets(S);
  for (int s = 0; s < S; ++s)
    for (int c = 0; c < C; ++c)
      sets[s].push_back(ts::make_candidate(
          {0.2 * s + 0.1 * u(rng), 0.1 * u(rng), 1.0 + 0.1 * u(rng)},
          0.6 * u(rng), 0.6 * u(rng), q(rng)));
  return sets;
}

ts::SelectionParams params() {
  ts::SelectionParams p;
  p.dt = 0.4;
  p.max_speed = 1.0;
  p.max_angular_speed = 3.0;
  return p;
}

void BM_SelectDp(benchmark::State& state) {
  const ts::CandidateSets sets = instance(static_cast<int>(state.range(0)),
                                          static_cast<int>(state.range(1)));
  const ts::SelectionParams p = params();
  for (auto _ : state) benchmark::DoNotOptimize(ts::select_views(sets, p));
}
BENCHMARK(BM_SelectDp)
    ->Args({6, 4})
    ->Args({7, 6})
    ->Args({30, 10})
    ->Unit(benchmark::kMicrosecond);

void BM_SelectBruteForce(benchmark::State& state) {
  const ts::CandidateSets sets = instance(static_cast<int>(state.range(0)),
                                          static_cast<int>(state.range(1)));
  const ts::SelectionParams p = params();
  for (auto _ : state)
    benchmark::DoNotOptimize(ts::select_views_brute_force(sets, p));
}
BENCHMARK(BM_SelectBruteForce)
    ->Args({6, 4})
    ->Args({7, 6})
    ->Unit(benchmark::kMicrosecond);

// A scene-gen medium scene scanned by 8 simulated Kinect frames turning on
// the spot at the start pose (every 4th pixel), so the map has known,
// occupied and unknown parts; and a 4 s path (0.3 m/s) along the start
// heading.
struct Step {
  std::unique_ptr<octomap::OcTree> tree;
  std::unique_ptr<ts::EntropyVolume> volume;
  std::unique_ptr<ts::EntropyVolume> coarse;  // 16 x 12 rays per view
  std::vector<ts::StampedPose> path;
  ts::RobotProfile robot = ts::load_robot_profile("fetch");
  ts::CameraProfile camera = ts::load_camera_profile("kinect-v1");
};

const Step& step() {
  static const Step s = [] {
    ts::set_log_level(ts::LogLevel::kError);
    Step st;
    ts::SceneOptions so;
    so.seed = 3;
    const ts::Scene scene = ts::generate_scene(ts::ScenePreset::kMedium, so);
    const ts::DepthSimulator sim(scene.mesh, st.camera);
    octomap::OcTree tree(0.05);
    const ts::Pose2D start = scene.info.start;
    for (int k = 0; k < 8; ++k) {
      ts::Pose2D b = start;
      b.yaw += k * M_PI / 4;
      const ts::Pose3D cam = ts::camera_to_world(b, st.robot.mount);
      const std::vector<float> depth = sim.render_metres(cam, {});
      octomap::Pointcloud cloud;
      const ts::CameraIntrinsics& in = st.camera.intrinsics;
      const Eigen::Isometry3d T = cam.isometry();
      for (int v = 0; v < in.height; v += 4)
        for (int u = 0; u < in.width; u += 4) {
          const float d = depth[static_cast<std::size_t>(v) * in.width + u];
          if (d <= 0) continue;
          const Eigen::Vector3d p = T * in.backproject(u, v, d);
          cloud.push_back(p.x(), p.y(), p.z());
        }
      const Eigen::Vector3d o = cam.translation;
      ts::insert_scan(tree, cloud, octomap::point3d(o.x(), o.y(), o.z()),
                      in.max_range, false);
    }
    ts::ViewQualityOptions vq;
    vq.robot_height = st.robot.height;
    st.volume = std::make_unique<ts::EntropyVolume>(tree, vq);
    vq.ray_columns = 16;
    vq.ray_rows = 12;
    st.coarse = std::make_unique<ts::EntropyVolume>(tree, vq);
    st.tree = std::make_unique<octomap::OcTree>(tree);
    for (int i = 0; i <= 40; ++i) {
      ts::Pose2D p = start;
      p.x += 0.03 * i * std::cos(start.yaw);
      p.y += 0.03 * i * std::sin(start.yaw);
      st.path.push_back({0.1 * i, ts::Pose3D::from_2d(p)});
    }
    return st;
  }();
  return s;
}

// Args: yaw samples, pitch samples, ray grid (32: 32 x 24, 16: 16 x 12);
// S = C = 10.
void BM_TrajOptStep(benchmark::State& state) {
  const Step& s = step();
  const ts::EntropyVolume& volume =
      state.range(2) == 16 ? *s.coarse : *s.volume;
  ts::TrajOptOptions o;
  o.yaw_samples = static_cast<int>(state.range(0));
  o.pitch_samples = static_cast<int>(state.range(1));
  for (auto _ : state)
    benchmark::DoNotOptimize(ts::optimise_camera_trajectory(
        s.path, volume, s.robot, s.camera, {}, o));
  state.counters["views"] = 100.0 * o.yaw_samples * o.pitch_samples;
}
BENCHMARK(BM_TrajOptStep)
    ->Args({5, 3, 32})  // the defaults
    ->Args({5, 3, 16})
    ->Args({5, 1, 16})
    ->Args({3, 1, 16})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The step without view evaluation: selection and interpolation only, on
// the candidates of a straight path (a quality-free fixed map).
void BM_SelectAndInterpolate(benchmark::State& state) {
  const ts::CandidateSets sets = instance(10, 10);
  ts::SelectionParams p = params();
  std::vector<double> times;
  std::vector<ts::StampedPose> frames;
  for (int s = 0; s < 10; ++s) times.push_back(0.4 * s);
  for (int f = 0; f <= 36; ++f) {
    ts::Pose2D b;
    b.x = 0.5 * 0.1 * f;
    frames.push_back({0.1 * f, ts::Pose3D::from_2d(b)});
  }
  for (auto _ : state) {
    const ts::Selection sel = ts::select_views(sets, p);
    std::vector<ts::CandidateView> views;
    for (int s = 0; s < 10; ++s) views.push_back(sets[s][sel.chosen[s]]);
    ts::TrajOptReport r;
    benchmark::DoNotOptimize(ts::interpolate_views(
        times, views, frames, nullptr, 10.0, 10.0, "paper", &r));
  }
}
BENCHMARK(BM_SelectAndInterpolate)->Unit(benchmark::kMicrosecond);

// One view_quality call on the same map: the unit cost of the step.
void BM_ViewQuality(benchmark::State& state) {
  const Step& s = step();
  const ts::Pose3D cam =
      ts::camera_to_world(ts::base_pose_2d(s.path[0].pose), s.robot.mount);
  for (auto _ : state)
    benchmark::DoNotOptimize(
        ts::view_quality(*s.volume, s.camera.intrinsics, cam));
}
BENCHMARK(BM_ViewQuality)->Unit(benchmark::kMicrosecond);

// best_view's branch and bound against the reference way, every view's
// quality (serial, as view_qualities runs inside traj-opt's parallel loop)
// and the first maximum: traj-opt's default 5 x 3 angles at camera
// positions 0.3 m apart along the path, 1 m high. Same results
// (map/view_quality_test BestViewIsTheExhaustiveMaximum); the ratio is the
// bound's saving.
struct Angles {
  std::vector<Eigen::Vector3d> positions;
  std::vector<double> yaws, pitches;
};
Angles angles() {
  const Step& s = step();
  Angles a;
  for (std::size_t i = 0; i < s.path.size(); i += 10)
    for (double side : {-0.2, 0.2})
      a.positions.push_back(s.path[i].pose.translation +
                            Eigen::Vector3d(0.0, side, 1.0));
  const double yaw = ts::base_pose_2d(s.path[0].pose).yaw;
  for (int k = 0; k < 5; ++k) a.yaws.push_back(yaw - 1.2 + 0.6 * k);
  a.pitches = {0.3, 0.0, 0.6};
  return a;
}

void BM_BestViewBounded(benchmark::State& state) {
  const Step& s = step();
  const Angles a = angles();
  for (auto _ : state)
    for (const Eigen::Vector3d& p : a.positions)
      benchmark::DoNotOptimize(
          ts::best_view(*s.volume, s.camera.intrinsics, p, a.yaws, a.pitches));
  state.counters["views"] = static_cast<double>(
      a.positions.size() * a.yaws.size() * a.pitches.size());
}
BENCHMARK(BM_BestViewBounded)->Unit(benchmark::kMillisecond);

void BM_BestViewExhaustive(benchmark::State& state) {
  const Step& s = step();
  const Angles a = angles();
  for (auto _ : state)
    for (const Eigen::Vector3d& p : a.positions) {
      ts::BestView best;
      best.quality = -1.0;
      for (double yaw : a.yaws)
        for (double pitch : a.pitches) {
          const double q = ts::view_quality(*s.volume, s.camera.intrinsics,
                                            ts::optical_pose(p, yaw, pitch));
          if (q > best.quality) best = {q, yaw, pitch};
        }
      benchmark::DoNotOptimize(best);
    }
}
BENCHMARK(BM_BestViewExhaustive)->Unit(benchmark::kMillisecond);

// traj-opt's volume in explore: a copy of info-gain's (the same map, another
// ray grid) against building it from the tree (the reference way).
void BM_EntropyVolumeBuild(benchmark::State& state) {
  const Step& s = step();
  ts::ViewQualityOptions vq = s.volume->options();
  for (auto _ : state) benchmark::DoNotOptimize(ts::EntropyVolume(*s.tree, vq));
}
BENCHMARK(BM_EntropyVolumeBuild)->Unit(benchmark::kMillisecond);

void BM_EntropyVolumeCopy(benchmark::State& state) {
  const Step& s = step();
  ts::ViewQualityOptions vq = s.volume->options();
  for (auto _ : state)
    benchmark::DoNotOptimize(ts::EntropyVolume(*s.coarse, vq));
}
BENCHMARK(BM_EntropyVolumeCopy)->Unit(benchmark::kMillisecond);

}  // namespace
BENCHMARK_MAIN();
