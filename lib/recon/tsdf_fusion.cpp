#include "recon/tsdf_fusion.h"

#include <open3d/camera/PinholeCameraIntrinsic.h>
#include <open3d/geometry/Image.h>
#include <open3d/geometry/RGBDImage.h>
#include <open3d/geometry/TriangleMesh.h>
#include <open3d/pipelines/integration/ScalableTSDFVolume.h>
#include <open3d/pipelines/integration/UniformTSDFVolume.h>
#include <open3d/utility/Logging.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <unordered_set>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "core/parse.h"
#include "io/camera_profile.h"
#include "io/mesh.h"
#include "io/scan_log.h"

namespace ts {

namespace {

namespace o3d = open3d;

// Blocks of 16^3 voxels: Open3D's default, a good balance between the
// per-block overhead and the empty voxels a block carries around a surface.
constexpr int kBlockResolution = 16;
// Every 4th pixel in u and v finds the blocks a frame touches (Open3D's
// depth_sampling_stride): 4 pixels are at most 3 cm apart at 4 m, far less
// than a block (16 cm at 1 cm voxels).
constexpr int kBlockSearchStride = 4;

struct BlockHash {
  std::size_t operator()(const Eigen::Vector3i& b) const {
    return (std::size_t(std::uint32_t(b.x())) * 73856093u) ^
           (std::size_t(std::uint32_t(b.y())) * 19349663u) ^
           (std::size_t(std::uint32_t(b.z())) * 83492791u);
  }
};

void check_finite(double v, const char* option) {
  if (!std::isfinite(v)) throw Error(option, "must be finite");
}

// Vertices sorted lexicographically by (x, y, z), triangles rotated so their
// smallest index comes first (winding kept) and sorted; triangles with a
// repeated index (zero area) dropped, unused vertices too.
TriangleMesh canonical_mesh(const o3d::geometry::TriangleMesh& in) {
  const std::size_t n = in.vertices_.size();
  std::vector<Eigen::Vector3f> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = in.vertices_[i].cast<float>();
  std::vector<int> used(n, 0);
  std::vector<Eigen::Vector3i> tris;
  tris.reserve(in.triangles_.size());
  for (const Eigen::Vector3i& t : in.triangles_) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    tris.push_back(t);
    for (int k = 0; k < 3; ++k) used[t[k]] = 1;
  }
  std::vector<int> order;
  for (std::size_t i = 0; i < n; ++i)
    if (used[i]) order.push_back(static_cast<int>(i));
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const Eigen::Vector3f& p = v[a];
    const Eigen::Vector3f& q = v[b];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.z() != q.z()) return p.z() < q.z();
    return a < b;
  });
  std::vector<int> new_index(n, -1);
  TriangleMesh out;
  out.vertices.reserve(order.size());
  for (int old : order) {
    new_index[old] = static_cast<int>(out.vertices.size());
    out.vertices.push_back(v[old]);
  }
  out.triangles.reserve(tris.size());
  for (const Eigen::Vector3i& t : tris) {
    Eigen::Vector3i r(new_index[t[0]], new_index[t[1]], new_index[t[2]]);
    const int first =
        (r[0] <= r[1] && r[0] <= r[2]) ? 0 : (r[1] <= r[2] ? 1 : 2);
    out.triangles.emplace_back(r[first], r[(first + 1) % 3],
                               r[(first + 2) % 3]);
  }
  std::sort(out.triangles.begin(), out.triangles.end(),
            [](const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
              return std::lexicographical_compare(a.data(), a.data() + 3,
                                                  b.data(), b.data() + 3);
            });
  return out;
}

}  // namespace

void TsdfOptions::validate() const {
  check_finite(voxel_size, "--voxel-size");
  check_finite(truncation, "--truncation");
  check_finite(min_depth, "--min-depth");
  check_finite(max_depth, "--max-depth");
  if (voxel_size < 0.001 || voxel_size > 1.0)
    throw Error("--voxel-size",
                "must be in [0.001, 1] m, got " + format_double(voxel_size));
  if (truncation < voxel_size)
    throw Error("--truncation", "must be at least the voxel size (" +
                                    format_double(voxel_size) + " m), got " +
                                    format_double(truncation));
  if (min_depth < 0.0)
    throw Error("--min-depth", "must be >= 0, got " + format_double(min_depth));
  if (max_depth <= min_depth)
    throw Error("--max-depth", "must be greater than --min-depth (" +
                                   format_double(min_depth) + "), got " +
                                   format_double(max_depth));
}

struct TsdfFusion::Impl {
  TsdfOptions options;
  std::unique_ptr<o3d::pipelines::integration::ScalableTSDFVolume> volume;
  std::size_t frames = 0;
  // Per-pixel ray length per unit z-depth of the last intrinsics used.
  std::shared_ptr<o3d::geometry::Image> distance_multiplier;
  CameraIntrinsics multiplier_intrinsics;
};

TsdfFusion::TsdfFusion(const TsdfOptions& options)
    : impl_(std::make_unique<Impl>()) {
  options.validate();
  // Open3D logs to stdout; stdout is for data, so keep it to real errors
  // (which it also throws).
  o3d::utility::SetVerbosityLevel(o3d::utility::VerbosityLevel::Error);
  impl_->options = options;
  impl_->volume =
      std::make_unique<o3d::pipelines::integration::ScalableTSDFVolume>(
          options.voxel_size, options.truncation,
          o3d::pipelines::integration::TSDFVolumeColorType::NoColor,
          kBlockResolution);
}

TsdfFusion::~TsdfFusion() = default;
TsdfFusion::TsdfFusion(TsdfFusion&&) noexcept = default;
TsdfFusion& TsdfFusion::operator=(TsdfFusion&&) noexcept = default;

const TsdfOptions& TsdfFusion::options() const { return impl_->options; }
std::size_t TsdfFusion::frames() const { return impl_->frames; }

std::size_t TsdfFusion::allocated_voxels() const {
  return impl_->volume->volume_units_.size() *
         static_cast<std::size_t>(kBlockResolution * kBlockResolution *
                                  kBlockResolution);
}

void TsdfFusion::integrate(const DepthImage& depth,
                           const CameraIntrinsics& intrinsics,
                           const Pose3D& camera_to_world) {
  if (depth.width != intrinsics.width || depth.height != intrinsics.height)
    throw Error("", "depth image is " + std::to_string(depth.width) + "x" +
                        std::to_string(depth.height) +
                        " but the intrinsics are " +
                        std::to_string(intrinsics.width) + "x" +
                        std::to_string(intrinsics.height));
  if (depth.pixels() !=
      static_cast<std::size_t>(depth.width) * std::size_t(depth.height))
    throw Error("", "depth image holds the wrong number of pixels");
  if (intrinsics.fx == 0.0 || intrinsics.fy == 0.0 ||
      !(intrinsics.depth_scale > 0.0))
    throw Error("",
                "invalid intrinsics (fx, fy must be non-zero and "
                "depth_scale > 0)");
  // The depth window: the options' range within the sensor's own.
  const TsdfOptions& o = impl_->options;
  const double lo = std::max(o.min_depth, intrinsics.min_range);
  const double hi = intrinsics.max_range > 0.0
                        ? std::min(o.max_depth, intrinsics.max_range)
                        : o.max_depth;
  o3d::geometry::RGBDImage rgbd;
  rgbd.depth_.Prepare(depth.width, depth.height, 1, 4);
  float* out = rgbd.depth_.PointerAs<float>();
  for (std::size_t i = 0; i < depth.pixels(); ++i) {
    // metres (raw / depth_scale, or a float image's value); 0 = none
    const double z = depth.depth_m(i, intrinsics.depth_scale);
    out[i] = (z != 0.0 && z >= lo && z <= hi) ? static_cast<float>(z) : 0.0f;
  }
  const o3d::camera::PinholeCameraIntrinsic k(
      intrinsics.width, intrinsics.height, intrinsics.fx, intrinsics.fy,
      intrinsics.cx, intrinsics.cy);
  const CameraIntrinsics& mk = impl_->multiplier_intrinsics;
  if (!impl_->distance_multiplier || mk.width != intrinsics.width ||
      mk.height != intrinsics.height || mk.fx != intrinsics.fx ||
      mk.fy != intrinsics.fy || mk.cx != intrinsics.cx ||
      mk.cy != intrinsics.cy) {
    impl_->distance_multiplier =
        o3d::geometry::Image::CreateDepthToCameraDistanceMultiplierFloatImage(
            k);
    impl_->multiplier_intrinsics = intrinsics;
  }
  // Open3D's extrinsic maps world points into the camera frame.
  const Eigen::Isometry3d camera_to_world_t = camera_to_world.isometry();
  const Eigen::Matrix4d world_to_camera = camera_to_world_t.inverse().matrix();

  // The blocks within the truncation distance of the frame's points (what
  // ScalableTSDFVolume::Integrate does), in a sorted, fixed order.
  auto& volume = *impl_->volume;
  const double unit = volume.volume_unit_length_;
  const double trunc = o.truncation;
  std::unordered_set<Eigen::Vector3i, BlockHash> touched;
  for (int v = 0; v < depth.height; v += kBlockSearchStride)
    for (int u = 0; u < depth.width; u += kBlockSearchStride) {
      const float z = out[std::size_t(v) * depth.width + u];
      if (z <= 0.0f) continue;
      const Eigen::Vector3d p =
          camera_to_world_t * intrinsics.backproject(u, v, z);
      const Eigen::Vector3i lo =
          ((p.array() - trunc) / unit).floor().cast<int>();
      const Eigen::Vector3i hi =
          ((p.array() + trunc) / unit).floor().cast<int>();
      for (int x = lo.x(); x <= hi.x(); ++x)
        for (int y = lo.y(); y <= hi.y(); ++y)
          for (int zz = lo.z(); zz <= hi.z(); ++zz) touched.emplace(x, y, zz);
    }
  std::vector<Eigen::Vector3i> blocks(touched.begin(), touched.end());
  std::sort(blocks.begin(), blocks.end(),
            [](const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
              return std::lexicographical_compare(a.data(), a.data() + 3,
                                                  b.data(), b.data() + 3);
            });
  std::vector<o3d::pipelines::integration::UniformTSDFVolume*> units;
  units.reserve(blocks.size());
  for (const Eigen::Vector3i& b : blocks) {
    auto& slot = volume.volume_units_[b];
    if (!slot.volume_) {
      slot.volume_ =
          std::make_shared<o3d::pipelines::integration::UniformTSDFVolume>(
              unit, kBlockResolution, trunc,
              o3d::pipelines::integration::TSDFVolumeColorType::NoColor,
              b.cast<double>() * unit);
      slot.index_ = b;
    }
    units.push_back(slot.volume_.get());
  }
  // One block per task: every voxel is updated by exactly one block, so the
  // result does not depend on the schedule. (Open3D's own loop runs one
  // small OpenMP region per block, which mostly waits on a busy machine.)
  const o3d::geometry::Image& multiplier = *impl_->distance_multiplier;
  std::string failure;
#pragma omp parallel for schedule(dynamic, 4)
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(units.size());
       ++i) {
    try {
      units[i]->IntegrateWithDepthToCameraDistanceMultiplier(
          rgbd, k, world_to_camera, multiplier);
    } catch (const std::exception& e) {
#pragma omp critical(ts_tsdf_failure)
      failure = e.what();
    }
  }
  if (!failure.empty()) throw Error("", "TSDF integration failed: " + failure);
  ++impl_->frames;
}

TriangleMesh TsdfFusion::extract_mesh() const {
  if (impl_->volume->volume_units_.empty()) return {};
  const std::shared_ptr<o3d::geometry::TriangleMesh> mesh =
      impl_->volume->ExtractTriangleMesh();
  return canonical_mesh(*mesh);
}

void ReconFuseOptions::validate() const {
  tsdf.validate();
  if (frame_stride < 1)
    throw Error("--frame-stride",
                "must be >= 1, got " + std::to_string(frame_stride));
  if (scans.empty()) throw Error("SCANS_DIR", "is required");
  if (output.empty()) throw Error("--output", "is required");
  const std::string ext = file_extension(output);
  if (ext != ".ply" && ext != ".obj")
    throw Error(output, "the mesh output must end in .ply or .obj");
}

std::string ReconFuseSummary::to_json() const {
  nlohmann::ordered_json j;
  j["output"] = output;
  j["frames_in_log"] = frames_in_log;
  j["frames_without_pose"] = frames_without_pose;
  j["frames_fused"] = frames_fused;
  j["allocated_voxels"] = allocated_voxels;
  j["vertices"] = vertices;
  j["triangles"] = triangles;
  j["bbox_min"] = {bbox_min.x(), bbox_min.y(), bbox_min.z()};
  j["bbox_max"] = {bbox_max.x(), bbox_max.y(), bbox_max.z()};
  return j.dump();
}

ReconFuseSummary fuse_scans(const ReconFuseOptions& options) {
  options.validate();
  ScanLogOptions log_options;
  if (!options.camera.empty())
    log_options.intrinsics = load_camera_intrinsics(options.camera);
  const ScanLog log = ScanLog::open(options.scans, log_options);
  if (log.layout() == ScanLayout::kPointClouds)
    throw Error(options.scans,
                "holds point clouds; TSDF fusion needs depth images");
  const std::string& dir = log.folder();
  check_not_input(options.output,
                  {dir + "/depth.txt", dir + "/groundtruth.txt",
                   dir + "/pose.txt", dir + "/intrinsics.json"});
  for (const ScanEntry& e : log.entries())
    check_not_input(options.output, {e.file});
  // Opened now so that a missing or read-only folder fails before fusing.
  AtomicFile out(options.output);

  ReconFuseSummary s;
  s.output = options.output;
  s.frames_in_log = log.entries().size();
  TsdfFusion fusion(options.tsdf);
  const CameraIntrinsics& k = log.intrinsics();
  std::size_t with_pose = 0;
  for (const ScanEntry& e : log.entries()) {
    if (!e.has_pose) {
      ++s.frames_without_pose;
      continue;
    }
    if (with_pose++ % static_cast<std::size_t>(options.frame_stride) != 0)
      continue;
    const DepthImage depth = read_depth_image(e.file);
    try {
      fusion.integrate(depth, k, e.camera_to_world);
    } catch (const Error& err) {
      throw Error(e.file, err.what());
    }
    ++s.frames_fused;
  }
  if (s.frames_fused == 0)
    throw Error(options.scans, "no frame with a pose to fuse");
  const TriangleMesh mesh = fusion.extract_mesh();
  s.allocated_voxels = fusion.allocated_voxels();
  s.vertices = mesh.vertices.size();
  s.triangles = mesh.triangles.size();
  if (!mesh.vertices.empty()) {
    Eigen::Vector3f lo = mesh.vertices[0], hi = mesh.vertices[0];
    for (const Eigen::Vector3f& v : mesh.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    s.bbox_min = lo.cast<double>();
    s.bbox_max = hi.cast<double>();
  } else {
    log_warning(options.scans + ": the fused volume holds no surface");
  }
  const std::string comment =
      options.provenance + "\nTSDF mesh in the scans' world frame, metres";
  if (file_extension(options.output) == ".obj")
    write_obj(out.stream(), mesh, comment);
  else
    write_mesh_ply(out.stream(), mesh, comment);
  out.commit();
  return s;
}

}  // namespace ts
