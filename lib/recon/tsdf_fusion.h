#pragma once
// TSDF fusion of depth scans and mesh extraction (design.md §2 lib/recon; the
// paper fused its scans with VoxelHashing on the GPU, §6). A truncated signed
// distance function is accumulated in a voxel-hashed volume (Open3D's
// ScalableTSDFVolume: blocks of 16^3 voxels allocated where depth is seen)
// and turned into a triangle mesh by marching cubes. explore integrates its
// simulated frames one by one; the recon-fuse tool fuses a scan folder.
//
// Frames: depth images in the camera frame (x right, y down, z forward),
// poses camera-to-world in the frame of the scan folder (scene-gen scenes:
// the floor frame, z up); the mesh is in that world frame, metres.

#include <cstddef>
#include <memory>
#include <string>

#include "core/camera.h"
#include "core/mesh.h"
#include "core/pose.h"
#include "io/depth_image.h"

namespace ts {

struct TsdfOptions {
  // Voxel edge length, metres. 2 cm: room-scale fusion that keeps up with
  // exploration. Measured on a 6 m x 5 m room turned around once (12
  // Kinect frames, bench_tsdf_fusion): 1 cm allocates 20.4 M voxels
  // (~1 GB at Open3D's 48 bytes a voxel) and integrates a frame in ~0.4 s
  // on 2 cores; 2 cm allocates 5.1 M (~250 MB) at ~25 ms a frame. Flat
  // surfaces still come out within ~2 mm (tests/recon). Use 0.01 for
  // detail when memory allows.
  double voxel_size = 0.02;
  // Truncation distance of the signed distance, metres: 3 voxels, about
  // 2.3 sigma of the Kinect v1's axial noise at its 4 m range limit
  // (sigma(4 m) = 2.6 cm), so far surfaces still average inside the band.
  double truncation = 0.06;
  // Depth range used, metres (z-depth): the Kinect v1's 0.5-4 m. Pixels
  // outside (and outside the intrinsics' own min/max range when set) are
  // ignored.
  double min_depth = 0.5;
  double max_depth = 4.0;

  // Throws ts::Error(<option>, ...) unless voxel_size in [0.001, 1],
  // truncation >= voxel_size (at least one voxel, else marching cubes finds
  // no zero crossing between neighbours) and 0 <= min_depth < max_depth,
  // all finite.
  void validate() const;
};

class TsdfFusion {
 public:
  // Throws ts::Error like TsdfOptions::validate().
  explicit TsdfFusion(const TsdfOptions& options);
  ~TsdfFusion();
  TsdfFusion(TsdfFusion&&) noexcept;
  TsdfFusion& operator=(TsdfFusion&&) noexcept;

  const TsdfOptions& options() const;

  // Fuses one depth image (stored values, metres = raw / intrinsics.
  // depth_scale, 0 invalid) seen from `camera_to_world`. Throws
  // ts::Error("", ...) when the image size differs from the intrinsics' or
  // the intrinsics are invalid (fx or fy zero, depth_scale <= 0).
  void integrate(const DepthImage& depth, const CameraIntrinsics& intrinsics,
                 const Pose3D& camera_to_world);

  // Marching cubes over the allocated blocks: vertices on the zero crossings
  // of the TSDF (world frame, metres), shared between the triangles meeting
  // there. The mesh is put in a canonical order (vertices sorted by their
  // coordinates, triangles by their indices, degenerate ones removed), so
  // the same frames give the same mesh whatever the hash-table order. An
  // empty volume gives an empty mesh.
  TriangleMesh extract_mesh() const;

  std::size_t frames() const;  // integrated so far
  // Voxels allocated (blocks x 16^3): the memory the volume holds is about
  // 48 bytes per voxel.
  std::size_t allocated_voxels() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The recon-fuse tool in one call.
struct ReconFuseOptions {
  std::string scans;   // scan folder (lib/io/scan_log.h layouts with depth)
  std::string output;  // mesh: .ply (binary) or .obj
  // Optional camera overriding <scans>/intrinsics.json: a built-in profile
  // name or a profile / intrinsics file (load_camera_intrinsics).
  std::string camera;
  TsdfOptions tsdf;
  int frame_stride = 1;    // fuse every n-th frame that has a pose
  std::string provenance;  // written as the mesh header comment

  // TsdfOptions::validate(), frame_stride >= 1, scans and output given, and
  // the output ending in .ply or .obj.
  void validate() const;
};

struct ReconFuseSummary {
  std::string output;
  std::size_t frames_in_log = 0;  // entries of the scan folder
  std::size_t frames_without_pose = 0;
  std::size_t frames_fused = 0;
  std::size_t allocated_voxels = 0;
  std::size_t vertices = 0, triangles = 0;
  Eigen::Vector3d bbox_min = Eigen::Vector3d::Zero();  // of the mesh, m
  Eigen::Vector3d bbox_max = Eigen::Vector3d::Zero();

  std::string to_json() const;  // one JSON object, deterministic
};

// Reads the scan folder (intrinsics from its intrinsics.json), fuses every
// frame_stride-th frame with a pose in time order and writes the mesh
// atomically. The output's folder is checked before any fusing. Throws
// ts::Error naming the file on an unreadable folder, a point-cloud layout
// (no depth images), a depth image of the wrong size, no frame to fuse, or
// an output that would overwrite one of the folder's index files.
ReconFuseSummary fuse_scans(const ReconFuseOptions& options);

}  // namespace ts
