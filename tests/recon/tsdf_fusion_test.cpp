// TSDF fusion (recon/tsdf_fusion.h) of simulated Kinect scans of a box room
// (lib/sim's Embree depth simulator, with and without the Kinect's noise):
// the fused mesh lies on the room's five faces (distance of every vertex to
// the analytic box), covers the faces the camera saw, is canonical and
// deterministic; float depth images (metres) fuse like 16-bit ones; a scan
// folder of float TIFFs without intrinsics.json fused with a named camera
// profile; the depth window and the checks on bad input.

#include "recon/tsdf_fusion.h"

#include <gtest/gtest.h>
#include <open3d/camera/PinholeCameraIntrinsic.h>
#include <open3d/geometry/RGBDImage.h>
#include <open3d/geometry/TriangleMesh.h>
#include <open3d/pipelines/integration/ScalableTSDFVolume.h>

#include <sys/stat.h>
#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.h"
#include "eval/mesh_metrics.h"
#include "io/camera_profile.h"
#include "io/depth_image.h"
#include "io/robot_profile.h"
#include "sim/depth_sim.h"
#include "sim/sim_scenes.h"
#include "support/test_support.h"

namespace ts {
namespace {

constexpr double kW = 2.5, kD = 2.0, kH = 2.0;  // the room, metres

// Distance from p to the room's surface: the floor z = 0 and the four walls,
// each a rectangle.
double box_distance(const Eigen::Vector3d& p) {
  auto rect = [](double a, double a0, double a1, double b, double b0, double b1,
                 double off) {
    const double da = std::max({a0 - a, 0.0, a - a1});
    const double db = std::max({b0 - b, 0.0, b - b1});
    return std::sqrt(da * da + db * db + off * off);
  };
  return std::min({rect(p.x(), 0, kW, p.y(), 0, kD, p.z()),
                   rect(p.x(), 0, kW, p.z(), 0, kH, p.y()),
                   rect(p.x(), 0, kW, p.z(), 0, kH, p.y() - kD),
                   rect(p.y(), 0, kD, p.z(), 0, kH, p.x()),
                   rect(p.y(), 0, kD, p.z(), 0, kH, p.x() - kW)});
}

// A turn on the spot in the room's middle at three pitches (+ = down):
// 36 frames that see the floor beyond 0.4 m and the walls to above 2 m.
const Eigen::Vector3d kCamera(1.25, 1.0, 1.1);
std::vector<Pose3D> shots() {
  std::vector<Pose3D> poses;
  for (int k = 0; k < 12; ++k)
    for (double pitch : {0.8, 0.1, -0.4})
      poses.push_back(
          optical_pose(kCamera, k * 2.0 * testing::kPi / 12, pitch));
  return poses;
}

TsdfOptions test_options() {
  TsdfOptions o;
  o.voxel_size = 0.02;  // 2 cm keeps the volume small (about 90 MB)
  o.truncation = 0.06;
  return o;
}

TriangleMesh fuse(bool noise, const TsdfOptions& options,
                  std::size_t* voxels = nullptr) {
  const CameraProfile cam = load_camera_profile("kinect-v1");
  const DepthSimulator sim(testing::box_room(kW, kD, kH, 3), cam);
  TsdfFusion fusion(options);
  const std::vector<Pose3D> poses = shots();
  for (std::size_t f = 0; f < poses.size(); ++f)
    fusion.integrate(sim.render(poses[f], {noise, 11, f}), cam.intrinsics,
                     poses[f]);
  EXPECT_EQ(fusion.frames(), poses.size());
  if (voxels) *voxels = fusion.allocated_voxels();
  return fusion.extract_mesh();
}

// Fraction of vertices within `tol` of the box and the mean distance.
std::pair<double, double> vertex_fit(const TriangleMesh& m, double tol) {
  std::size_t within = 0;
  double sum = 0.0;
  for (const Eigen::Vector3f& v : m.vertices) {
    const double d = box_distance(v.cast<double>());
    sum += d;
    within += d <= tol;
  }
  return {double(within) / m.vertices.size(), sum / m.vertices.size()};
}

// The fusions shared by several tests (each takes a second or two).
const TriangleMesh& exact_mesh(std::size_t* voxels = nullptr) {
  static std::size_t allocated = 0;
  static const TriangleMesh m = fuse(false, test_options(), &allocated);
  if (voxels) *voxels = allocated;
  return m;
}
const TriangleMesh& noisy_mesh() {
  static const TriangleMesh m = fuse(true, test_options());
  return m;
}

TEST(TsdfFusion, ExactScansOfABoxRoomLieOnTheBox) {
  std::size_t voxels = 0;
  const TriangleMesh& m = exact_mesh(&voxels);
  ASSERT_GT(m.triangles.size(), 10000u);
  EXPECT_GT(voxels, 0u);
  double worst = 0.0;
  for (const Eigen::Vector3f& v : m.vertices)
    worst = std::max(worst, box_distance(v.cast<double>()));
  const auto [within, mean] = vertex_fit(m, 0.01);
  // Exact depths: vertices within half a voxel of the faces, but corners
  // and the open wall tops are rounded by the truncated distance.
  EXPECT_GT(within, 0.99);
  EXPECT_LT(mean, 0.002);
  EXPECT_LT(worst, 0.04);
  // Completeness over what the camera saw (walls below 1.8 m, the floor
  // beyond 0.5 m from the camera's foot): within 2 cm of the mesh.
  MeshCompareOptions c;
  c.spacing = 0.02;
  c.threshold = 0.02;
  const MeshComparison cmp = compare_meshes(
      testing::box_room(kW, kD, kH, 3), m, c, [](const Eigen::Vector3d& p) {
        return p.z() < 1.8 &&
               (p.z() > 1e-6 || (p - kCamera).head<2>().norm() > 0.5);
      });
  EXPECT_GT(cmp.completeness.within, 0.98);
  EXPECT_LT(cmp.accuracy.mean, 0.002);
}

TEST(TsdfFusion, NoisyScansAverageOut) {
  const TriangleMesh& m = noisy_mesh();
  const auto [within, mean] = vertex_fit(m, 0.01);
  // Kinect noise at 1-2.3 m is 2-6 mm per frame; fused, the surface stays
  // within 1 cm almost everywhere.
  EXPECT_GT(within, 0.97);
  EXPECT_LT(mean, 0.004);
}

TEST(TsdfFusion, MeshIsCanonicalAndDeterministic) {
  const TriangleMesh& a = noisy_mesh();
  const TriangleMesh b = fuse(true, test_options());
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.triangles, b.triangles);
  for (std::size_t i = 1; i < a.vertices.size(); ++i)
    ASSERT_TRUE(std::lexicographical_compare(
        a.vertices[i - 1].data(), a.vertices[i - 1].data() + 3,
        a.vertices[i].data(), a.vertices[i].data() + 3));
  std::vector<char> used(a.vertices.size(), 0);
  for (const Eigen::Vector3i& t : a.triangles) {
    EXPECT_LT(t[0], t[1]);
    EXPECT_LT(t[0], t[2]);
    EXPECT_NE(t[1], t[2]);
    for (int k = 0; k < 3; ++k) used[t[k]] = 1;
  }
  EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0);
}

TEST(TsdfFusion, DepthWindowDropsPixels) {
  // Every pixel's z-depth lies between 0.796 and 1.890 m for these shots
  // (measured on the exact images), so a window below or above it fuses
  // nothing.
  TsdfOptions near = test_options();
  near.max_depth = 0.79;
  EXPECT_TRUE(fuse(false, near).vertices.empty());
  TsdfOptions far = test_options();
  far.min_depth = 1.9;
  EXPECT_TRUE(fuse(false, far).vertices.empty());
  // A window up to 1.3 m: nothing farther than 1.3 m / cos(37.3 deg) (the
  // half-diagonal field of view) plus the truncation from the camera, and
  // a smaller mesh than the full one.
  TsdfOptions mid = test_options();
  mid.max_depth = 1.3;
  const TriangleMesh m = fuse(false, mid);
  ASSERT_FALSE(m.vertices.empty());
  EXPECT_LT(m.vertices.size(), exact_mesh().vertices.size() * 3 / 4);
  for (const Eigen::Vector3f& v : m.vertices)
    EXPECT_LT((v.cast<double>() - kCamera).norm(), 1.3 / 0.795 + 0.06 + 0.02);
}

// The reference: Open3D's stock ScalableTSDFVolume::Integrate on the same
// range-masked frames. Our integration selects the same blocks (every 4th
// pixel, the truncation box around its point) and runs the same per-block
// update, so the meshes agree vertex for vertex.
TEST(TsdfFusion, EqualsOpen3DStockIntegration) {
  namespace o3d = open3d;
  const CameraProfile cam = load_camera_profile("kinect-v1");
  const CameraIntrinsics& k = cam.intrinsics;
  const DepthSimulator sim(testing::box_room(kW, kD, kH, 3), cam);
  const TsdfOptions options = test_options();
  TsdfFusion ours(options);
  o3d::pipelines::integration::ScalableTSDFVolume stock(
      options.voxel_size, options.truncation,
      o3d::pipelines::integration::TSDFVolumeColorType::NoColor, 16);
  const o3d::camera::PinholeCameraIntrinsic pk(k.width, k.height, k.fx, k.fy,
                                               k.cx, k.cy);
  const std::vector<Pose3D> poses = shots();
  for (std::size_t f = 0; f < poses.size(); f += 3) {
    const DepthImage image = sim.render(poses[f], {true, 3, f});
    ours.integrate(image, k, poses[f]);
    o3d::geometry::RGBDImage rgbd;
    rgbd.depth_.Prepare(k.width, k.height, 1, 4);
    float* out = rgbd.depth_.PointerAs<float>();
    for (std::size_t p = 0; p < image.raw.size(); ++p) {
      const double z = image.raw[p] / k.depth_scale;
      out[p] =
          z >= options.min_depth && z <= options.max_depth ? float(z) : 0.0f;
    }
    stock.Integrate(rgbd, pk, poses[f].isometry().inverse().matrix());
  }
  EXPECT_EQ(ours.allocated_voxels(), stock.volume_units_.size() * 4096);
  const TriangleMesh mine = ours.extract_mesh();
  const std::shared_ptr<o3d::geometry::TriangleMesh> theirs =
      stock.ExtractTriangleMesh();
  std::vector<std::array<float, 3>> a, b;
  for (const Eigen::Vector3f& v : mine.vertices)
    a.push_back({v.x(), v.y(), v.z()});
  for (const Eigen::Vector3d& v : theirs->vertices_)
    b.push_back({float(v.x()), float(v.y()), float(v.z())});
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  ASSERT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << a.size() << " vs " << b.size();
  // Open3D keeps zero-area triangles; the canonical mesh drops them.
  std::size_t degenerate = 0;
  for (const Eigen::Vector3i& t : theirs->triangles_)
    degenerate += t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
  EXPECT_EQ(mine.triangles.size(), theirs->triangles_.size() - degenerate);
}

// A 16-bit frame as a float image in metres (0 stays 0).
DepthImage to_metres(const DepthImage& raw, double scale) {
  DepthImage m;
  m.width = raw.width;
  m.height = raw.height;
  for (std::uint16_t v : raw.raw)
    m.metres.push_back(static_cast<float>(v / scale));
  return m;
}

TEST(TsdfFusion, FloatDepthFusesLikeSixteenBit) {
  const CameraProfile cam = load_camera_profile("kinect-v1");
  const DepthSimulator sim(testing::box_room(kW, kD, kH, 3), cam);
  TsdfFusion raw(test_options()), metric(test_options());
  const std::vector<Pose3D> poses = shots();
  for (std::size_t f = 0; f < poses.size(); f += 3) {
    const DepthImage d = sim.render(poses[f], {false, 11, f});
    raw.integrate(d, cam.intrinsics, poses[f]);
    metric.integrate(to_metres(d, cam.intrinsics.depth_scale), cam.intrinsics,
                     poses[f]);
  }
  const TriangleMesh a = raw.extract_mesh(), b = metric.extract_mesh();
  ASSERT_GT(a.vertices.size(), 1000u);
  // raw / scale and float(raw / scale) agree to a float's rounding, far
  // below a voxel: the same surface, vertex counts within 0.1 %.
  EXPECT_NEAR(double(b.vertices.size()), double(a.vertices.size()),
              0.001 * a.vertices.size());
  EXPECT_GT(vertex_fit(b, 0.01).first, 0.95);
}

TEST(TsdfFusion, FloatTiffFolderWithANamedCamera) {
  const CameraProfile cam = load_camera_profile("kinect-v1");
  const DepthSimulator sim(testing::box_room(kW, kD, kH, 3), cam);
  testing::TempDir dir;
  mkdir(dir.file("depth").c_str(), 0755);
  std::string poses_txt;
  const std::vector<Pose3D> poses = shots();
  int n = 0;
  for (std::size_t f = 0; f < poses.size(); f += 6) {
    ++n;
    write_depth_image(dir.file("depth/" + std::to_string(n) + ".tiff"),
                      to_metres(sim.render(poses[f], {false, 11, f}),
                                cam.intrinsics.depth_scale));
    const Pose3D& p = poses[f];
    char line[256];
    std::snprintf(
        line, sizeof line, "%.17g %.17g %.17g %.17g %.17g %.17g %.17g\n",
        p.translation.x(), p.translation.y(), p.translation.z(), p.rotation.x(),
        p.rotation.y(), p.rotation.z(), p.rotation.w());
    poses_txt += line;
  }
  testing::write_file(dir.file("pose.txt"), poses_txt);
  ReconFuseOptions o;
  o.scans = dir.path();
  o.output = dir.file("mesh.ply");
  o.tsdf = test_options();
  // No intrinsics.json: the camera must be named.
  EXPECT_THROW(fuse_scans(o), Error);
  EXPECT_FALSE(testing::file_exists(o.output));
  o.camera = "kinect-v1";
  const ReconFuseSummary s = fuse_scans(o);
  EXPECT_EQ(s.frames_fused, static_cast<std::size_t>(n));
  EXPECT_GT(s.vertices, 1000u);
  // The box room's extent: x in [0, 2.5], y in [0, 2], floor at 0.
  EXPECT_NEAR(s.bbox_min.z(), 0.0, 0.05);
  EXPECT_NEAR(s.bbox_min.x(), 0.0, 0.05);
  EXPECT_NEAR(s.bbox_max.x(), kW, 0.05);
}

TEST(TsdfFusion, RejectsBadInput) {
  TsdfOptions o = test_options();
  o.voxel_size = 0.0;
  EXPECT_THROW(TsdfFusion{o}, Error);
  o = test_options();
  o.truncation = 0.01;  // below the voxel size
  EXPECT_THROW(TsdfFusion{o}, Error);
  o = test_options();
  o.max_depth = o.min_depth;
  EXPECT_THROW(TsdfFusion{o}, Error);

  TsdfFusion fusion(test_options());
  CameraIntrinsics k;
  DepthImage wrong;
  wrong.width = 320;
  wrong.height = 240;
  wrong.raw.assign(320 * 240, 5000);
  EXPECT_THROW(fusion.integrate(wrong, k, Pose3D{}), Error);
  DepthImage right;
  right.width = 640;
  right.height = 480;
  right.raw.assign(640 * 480, 5000);
  k.fx = 0.0;
  EXPECT_THROW(fusion.integrate(right, k, Pose3D{}), Error);
  EXPECT_EQ(fusion.frames(), 0u);
  EXPECT_TRUE(fusion.extract_mesh().vertices.empty());
}

}  // namespace
}  // namespace ts
