// TSDF integration throughput at 640 x 480 (Kinect v1 frames with noise,
// rendered once by the depth simulator in a 6 m x 5 m x 2.7 m box room,
// the camera turning on the spot 1.2 m up, 15 degrees down): TsdfFusion's
// integrate (blocks of one frame integrated in parallel, one OpenMP task
// per block) against the reference, Open3D's stock
// ScalableTSDFVolume::Integrate of the same frames (a serial loop over the
// blocks, each with its own small OpenMP region), at 1 cm and 2 cm voxels;
// plus marching-cubes mesh extraction. Each iteration fuses all 12 frames
// into a fresh volume. Report: time per frame; the ratio stock / ours.
//
//   build-recon/bench/bench_tsdf_fusion

#include <benchmark/benchmark.h>
#include <open3d/camera/PinholeCameraIntrinsic.h>
#include <open3d/geometry/RGBDImage.h>
#include <open3d/pipelines/integration/ScalableTSDFVolume.h>
#include <open3d/utility/Logging.h>

#include "io/camera_profile.h"
#include "io/robot_profile.h"
#include "recon/tsdf_fusion.h"
#include "sim/depth_sim.h"
#include "sim/sim_scenes.h"

namespace {

struct Frames {
  ts::CameraProfile camera;
  std::vector<ts::Pose3D> poses;
  std::vector<ts::DepthImage> images;
};

const Frames& frames() {
  static const Frames f = [] {
    Frames f;
    f.camera = ts::load_camera_profile("kinect-v1");
    const ts::DepthSimulator sim(ts::testing::box_room(6, 5, 2.7, 4), f.camera);
    for (int k = 0; k < 12; ++k) {
      f.poses.push_back(ts::optical_pose(Eigen::Vector3d(3.0, 2.5, 1.2),
                                         k * 2 * ts::testing::kPi / 12, 0.26));
      f.images.push_back(
          sim.render(f.poses.back(), {true, 1, std::uint64_t(k)}));
    }
    return f;
  }();
  return f;
}

void BM_TsdfFusionIntegrate(benchmark::State& state) {
  const Frames& f = frames();
  ts::TsdfOptions o;
  o.voxel_size = state.range(0) / 100.0;
  o.truncation = 4 * o.voxel_size;
  for (auto _ : state) {
    ts::TsdfFusion fusion(o);
    for (std::size_t i = 0; i < f.images.size(); ++i)
      fusion.integrate(f.images[i], f.camera.intrinsics, f.poses[i]);
    benchmark::DoNotOptimize(fusion.allocated_voxels());
  }
  state.SetItemsProcessed(state.iterations() * f.images.size());
}
BENCHMARK(BM_TsdfFusionIntegrate)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The reference: Open3D's own ScalableTSDFVolume::Integrate on the same
// (range-masked, metric) frames.
void BM_Open3DStockIntegrate(benchmark::State& state) {
  namespace o3d = open3d;
  o3d::utility::SetVerbosityLevel(o3d::utility::VerbosityLevel::Error);
  const Frames& f = frames();
  const ts::CameraIntrinsics& k = f.camera.intrinsics;
  std::vector<o3d::geometry::RGBDImage> images(f.images.size());
  for (std::size_t i = 0; i < f.images.size(); ++i) {
    images[i].depth_.Prepare(k.width, k.height, 1, 4);
    float* out = images[i].depth_.PointerAs<float>();
    for (std::size_t p = 0; p < f.images[i].raw.size(); ++p) {
      const double z = f.images[i].raw[p] / k.depth_scale;
      out[p] = z >= 0.5 && z <= 4.0 ? float(z) : 0.0f;
    }
  }
  const o3d::camera::PinholeCameraIntrinsic pk(k.width, k.height, k.fx, k.fy,
                                               k.cx, k.cy);
  const double voxel = state.range(0) / 100.0;
  for (auto _ : state) {
    o3d::pipelines::integration::ScalableTSDFVolume volume(
        voxel, 4 * voxel,
        o3d::pipelines::integration::TSDFVolumeColorType::NoColor, 16);
    for (std::size_t i = 0; i < images.size(); ++i)
      volume.Integrate(images[i], pk, f.poses[i].isometry().inverse().matrix());
    benchmark::DoNotOptimize(volume.volume_units_.size());
  }
  state.SetItemsProcessed(state.iterations() * images.size());
}
BENCHMARK(BM_Open3DStockIntegrate)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_TsdfFusionExtractMesh(benchmark::State& state) {
  const Frames& f = frames();
  ts::TsdfOptions o;
  o.voxel_size = state.range(0) / 100.0;
  o.truncation = 4 * o.voxel_size;
  ts::TsdfFusion fusion(o);
  for (std::size_t i = 0; i < f.images.size(); ++i)
    fusion.integrate(f.images[i], f.camera.intrinsics, f.poses[i]);
  std::size_t triangles = 0;
  for (auto _ : state) triangles = fusion.extract_mesh().triangles.size();
  state.counters["triangles"] = double(triangles);
  state.counters["voxels"] = double(fusion.allocated_voxels());
}
BENCHMARK(BM_TsdfFusionExtractMesh)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
