#pragma once
// The virtual depth camera of the simulator: ray casting a scene mesh with
// Embree 3 through the pixels of a camera profile (io/camera_profile.h),
// with the profile's range limits, axial noise and 16-bit quantisation.
//
// Model, per pixel (u, v) with pixel centres at integer coordinates:
//  1. the ray from the optical centre through (u, v) is cast into the mesh;
//     its first hit gives the true z-depth z (metres along the optical
//     axis, not the ray length), both faces of a triangle count;
//  2. no hit, z < min_range or z > max_range (max_range 0 = unlimited):
//     invalid, 0. A surface nearer than min_range still hides what is
//     behind it, as on the real sensor;
//  3. noise (when enabled and the profile has a model):
//     z' = z + sigma(z) n, n standard normal. With pixel index
//     i = v * width + u, the pixels 2m and 2m + 1 share one Box-Muller
//     transform of two uniforms hashed (counter-based) from (seed, frame,
//     m): its cosine and sine branches, two independent normals. Every
//     pixel's draw is fixed by those numbers alone, so images are identical
//     whatever the thread count or the order of rendering;
//  4. stored value round(z' * depth_scale) (1/5000 m steps for the Kinect);
//     values outside 1..65535 are invalid (0).
// Rows are rendered in parallel (OpenMP) with packets of 16 rays.

#include <cstdint>
#include <memory>
#include <vector>

#include "core/mesh.h"
#include "core/pose.h"
#include "io/camera_profile.h"
#include "io/depth_image.h"

namespace ts {

// Which noise a frame gets. `enabled` false (the default): exact depths.
struct FrameNoise {
  bool enabled = false;
  std::uint64_t seed = 0;   // the run's seed (--seed)
  std::uint64_t frame = 0;  // the frame's number within the run
};

// The two standard normal draws of pixels 2 pair and 2 pair + 1 of frame
// `frame` under `seed` (the noise of step 3 above, before scaling by
// sigma), and the draw of one pixel.
struct NormalPair {
  double even, odd;
};
NormalPair pixel_normal_pair(std::uint64_t seed, std::uint64_t frame,
                             std::uint64_t pair);
double pixel_normal(std::uint64_t seed, std::uint64_t frame,
                    std::uint64_t pixel);

class DepthSimulator {
 public:
  // Builds the ray-casting scene of `mesh` (world frame, metres) once.
  // Throws ts::Error("", ...) for a mesh without triangles, with vertex
  // indices out of range or non-finite vertices, and for an Embree failure.
  DepthSimulator(const TriangleMesh& mesh, const CameraProfile& camera);
  ~DepthSimulator();
  DepthSimulator(DepthSimulator&&) noexcept;
  DepthSimulator& operator=(DepthSimulator&&) noexcept;

  const CameraProfile& camera() const;
  std::size_t triangle_count() const;

  // The depth image seen by a camera at `camera_to_world` (camera frame x
  // right, y down, z forward; world frame of the mesh), steps 1-4 above.
  // Thread-safe: several frames may be rendered at once.
  DepthImage render(const Pose3D& camera_to_world,
                    const FrameNoise& noise) const;

  // Steps 1-3 only: z-depth in metres per pixel (row-major, top row first),
  // 0 = invalid, not quantised.
  std::vector<float> render_metres(const Pose3D& camera_to_world,
                                   const FrameNoise& noise) const;

  // The distance (metres) along each ray (origin o, unit direction d, world
  // frame) to its first hit of the mesh within (0, max_distance]; +inf for
  // none. Both faces count, as in render. `triangle` (may be null)
  // receives the index in the mesh's triangle list of the triangle hit
  // (unchanged when nothing is hit). Thread-safe.
  double first_hit(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                   double max_distance, std::size_t* triangle = nullptr) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ts
