#include "sim/depth_sim.h"

#include <embree3/rtcore.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "core/error.h"

namespace ts {

namespace {

constexpr int kPacket = 16;  // rays per rtcIntersect16 call

// SplitMix64's finaliser: a bijective 64-bit mix with full avalanche.
std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Embree reports errors through a callback; keep the first message.
void on_embree_error(void* user, RTCError, const char* message) {
  auto* first = static_cast<std::string*>(user);
  if (first->empty()) *first = message ? message : "unknown Embree error";
}

// The measured depth of true z-depth z (metres) for the standard normal
// draw n; a (practically impossible) non-positive result is invalid, 0.
float perturbed(const DepthNoise& model, float z, double n) {
  const double m = z + model.sigma(z) * n;
  return m > 0.0 ? static_cast<float>(m) : 0.0f;
}

}  // namespace

NormalPair pixel_normal_pair(std::uint64_t seed, std::uint64_t frame,
                             std::uint64_t pair) {
  const std::uint64_t h1 = mix64(mix64(mix64(seed) ^ frame) ^ pair);
  const std::uint64_t h2 = mix64(h1 ^ 0x6a09e667f3bcc909ULL);
  constexpr double kUnit = 1.0 / 9007199254740992.0;                // 2^-53
  const double u1 = (static_cast<double>(h1 >> 11) + 1.0) * kUnit;  // (0, 1]
  const double u2 = static_cast<double>(h2 >> 11) * kUnit;          // [0, 1)
  constexpr double kTwoPi = 6.283185307179586476925;
  const double r = std::sqrt(-2.0 * std::log(u1));
  return {r * std::cos(kTwoPi * u2), r * std::sin(kTwoPi * u2)};
}

double pixel_normal(std::uint64_t seed, std::uint64_t frame,
                    std::uint64_t pixel) {
  const NormalPair n = pixel_normal_pair(seed, frame, pixel / 2);
  return pixel % 2 == 0 ? n.even : n.odd;
}

struct DepthSimulator::Impl {
  CameraProfile camera;
  std::size_t triangles = 0;
  std::string error;  // first Embree error (filled by the callback)
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
  void check(const char* what) {
    if (!error.empty() || rtcGetDeviceError(device) != RTC_ERROR_NONE)
      throw Error("", std::string("Embree failed to ") + what + ": " +
                          (error.empty() ? "error" : error));
  }
};

DepthSimulator::DepthSimulator(const TriangleMesh& mesh,
                               const CameraProfile& camera)
    : impl_(std::make_unique<Impl>()) {
  impl_->camera = camera;
  if (mesh.triangles.empty())
    throw Error("", "the scene mesh has no triangles");
  const long n = static_cast<long>(mesh.vertices.size());
  for (const Eigen::Vector3f& v : mesh.vertices)
    if (!v.allFinite())
      throw Error("", "the scene mesh has a non-finite vertex");
  for (const Eigen::Vector3i& t : mesh.triangles)
    if (t.minCoeff() < 0 || t.maxCoeff() >= n)
      throw Error("", "the scene mesh has a vertex index out of range (" +
                          std::to_string(t.minCoeff() < 0 ? t.minCoeff()
                                                          : t.maxCoeff()) +
                          " of " + std::to_string(n) + " vertices)");
  const CameraIntrinsics& c = camera.intrinsics;
  if (c.width <= 0 || c.height <= 0 || c.fx == 0.0 || c.fy == 0.0 ||
      !(c.depth_scale > 0.0))
    throw Error("", "invalid camera intrinsics for the depth simulator");

  impl_->device = rtcNewDevice("verbose=0");
  if (!impl_->device)
    throw Error("", "cannot create an Embree device (error " +
                        std::to_string(rtcGetDeviceError(nullptr)) + ")");
  rtcSetDeviceErrorFunction(impl_->device, on_embree_error, &impl_->error);

  // Robust traversal: watertight, so a ray through an edge shared by two
  // triangles never slips between them (rooms are closed at every corner).
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
      mesh.vertices.size()));
  auto* indices = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(unsigned), mesh.triangles.size()));
  if (!vertices || !indices) {
    rtcReleaseGeometry(geom);
    impl_->check("allocate the mesh buffers");
    throw Error("", "Embree failed to allocate the mesh buffers");
  }
  for (std::size_t k = 0; k < mesh.vertices.size(); ++k)
    std::memcpy(vertices + 3 * k, mesh.vertices[k].data(), 3 * sizeof(float));
  for (std::size_t k = 0; k < mesh.triangles.size(); ++k)
    for (int j = 0; j < 3; ++j)
      indices[3 * k + j] = static_cast<unsigned>(mesh.triangles[k][j]);
  rtcCommitGeometry(geom);
  rtcAttachGeometry(impl_->scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(impl_->scene);
  impl_->check("build the scene");
  impl_->triangles = mesh.triangles.size();
}

double DepthSimulator::first_hit(const Eigen::Vector3d& o,
                                 const Eigen::Vector3d& d,
                                 double max_distance,
                                 std::size_t* triangle) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = static_cast<float>(o.x());
  rh.ray.org_y = static_cast<float>(o.y());
  rh.ray.org_z = static_cast<float>(o.z());
  rh.ray.dir_x = static_cast<float>(d.x());
  rh.ray.dir_y = static_cast<float>(d.y());
  rh.ray.dir_z = static_cast<float>(d.z());
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = static_cast<float>(max_distance);
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.time = 0.0f;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID)
    return std::numeric_limits<double>::infinity();
  if (triangle) *triangle = rh.hit.primID;
  return rh.ray.tfar;
}

DepthSimulator::~DepthSimulator() = default;
DepthSimulator::DepthSimulator(DepthSimulator&&) noexcept = default;
DepthSimulator& DepthSimulator::operator=(DepthSimulator&&) noexcept = default;

const CameraProfile& DepthSimulator::camera() const { return impl_->camera; }
std::size_t DepthSimulator::triangle_count() const { return impl_->triangles; }

std::vector<float> DepthSimulator::render_metres(
    const Pose3D& camera_to_world, const FrameNoise& noise) const {
  const CameraIntrinsics& c = impl_->camera.intrinsics;
  const DepthNoise& model = impl_->camera.noise;
  const bool noisy = noise.enabled && model.type != DepthNoise::Type::kNone;
  const int width = c.width, height = c.height;
  std::vector<float> depth(static_cast<std::size_t>(width) * height, 0.0f);

  // The ray of pixel (u, v) has direction R ((u - cx)/fx, (v - cy)/fy, 1):
  // its camera z component is 1, so Embree's hit distance t is the z-depth.
  const Eigen::Matrix3f r =
      camera_to_world.rotation.normalized().toRotationMatrix().cast<float>();
  const Eigen::Vector3f origin = camera_to_world.translation.cast<float>();
  // Hits beyond max_range are invalid anyway: stop the rays there.
  const float tfar = c.max_range > 0.0 ? static_cast<float>(c.max_range)
                                       : std::numeric_limits<float>::infinity();
  const float min_range = static_cast<float>(c.min_range);
  RTCScene scene = impl_->scene;

#pragma omp parallel for schedule(dynamic, 2)
  for (int v = 0; v < height; ++v) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    const float y = static_cast<float>((v - c.cy) / c.fy);
    const Eigen::Vector3f row_dir = y * r.col(1) + r.col(2);
    float* out = &depth[static_cast<std::size_t>(v) * width];
    for (int u0 = 0; u0 < width; u0 += kPacket) {
      alignas(64) int valid[kPacket];
      alignas(64) RTCRayHit16 rh;
      for (int k = 0; k < kPacket; ++k) {
        const int u = u0 + k;
        valid[k] = u < width ? -1 : 0;
        const float x = static_cast<float>((u - c.cx) / c.fx);
        const Eigen::Vector3f d = row_dir + x * r.col(0);
        rh.ray.org_x[k] = origin.x();
        rh.ray.org_y[k] = origin.y();
        rh.ray.org_z[k] = origin.z();
        rh.ray.dir_x[k] = d.x();
        rh.ray.dir_y[k] = d.y();
        rh.ray.dir_z[k] = d.z();
        rh.ray.tnear[k] = 0.0f;
        rh.ray.tfar[k] = tfar;
        rh.ray.time[k] = 0.0f;
        rh.ray.mask[k] = 0xFFFFFFFFu;
        rh.ray.id[k] = static_cast<unsigned>(k);
        rh.ray.flags[k] = 0;
        rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
      }
      rtcIntersect16(valid, scene, &context, &rh);
      for (int k = 0; k < kPacket && u0 + k < width; ++k) {
        if (rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) continue;
        const float z = rh.ray.tfar[k];
        if (z >= min_range) out[u0 + k] = z;
      }
      if (!noisy) continue;
      // Pixel pairs (2m, 2m + 1) share one Box-Muller transform; a pair
      // split across two packets (odd widths) draws each half alone, with
      // the same result.
      for (int k = 0; k < kPacket && u0 + k < width; ++k) {
        const std::uint64_t pixel =
            static_cast<std::uint64_t>(v) * static_cast<std::uint64_t>(width) +
            static_cast<std::uint64_t>(u0 + k);
        float& d = out[u0 + k];
        if (pixel % 2 == 0 && k + 1 < kPacket && u0 + k + 1 < width) {
          float& next = out[u0 + k + 1];
          if (d != 0.0f || next != 0.0f) {
            const NormalPair n =
                pixel_normal_pair(noise.seed, noise.frame, pixel / 2);
            if (d != 0.0f) d = perturbed(model, d, n.even);
            if (next != 0.0f) next = perturbed(model, next, n.odd);
          }
          ++k;
        } else if (d != 0.0f) {
          d = perturbed(model, d, pixel_normal(noise.seed, noise.frame, pixel));
        }
      }
    }
  }
  return depth;
}

DepthImage DepthSimulator::render(const Pose3D& camera_to_world,
                                  const FrameNoise& noise) const {
  const CameraIntrinsics& c = impl_->camera.intrinsics;
  const std::vector<float> metres = render_metres(camera_to_world, noise);
  DepthImage image;
  image.width = c.width;
  image.height = c.height;
  image.raw.assign(metres.size(), 0);
  for (std::size_t k = 0; k < metres.size(); ++k) {
    if (metres[k] <= 0.0f) continue;
    const double raw =
        std::round(static_cast<double>(metres[k]) * c.depth_scale);
    if (raw >= 1.0 && raw <= 65535.0)
      image.raw[k] = static_cast<std::uint16_t>(raw);
  }
  return image;
}

}  // namespace ts
