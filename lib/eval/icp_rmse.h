#pragma once
// Reconstruction quality as the RMSE of frame-to-model ICP (§7.1, after
// Choi et al. 2015): how well each logged depth frame, placed at its logged
// pose, agrees with the fused model.
//
// Our exact procedure: the model is the vertex set of the fused mesh
// (mesh.ply, world frame). A frame's points are its depth pixels taken
// every `pixel_stride` pixels in u and v (invalid and out-of-range depths
// dropped), moved into the world by the frame's logged camera-to-world
// pose. PCL's point-to-point ICP (correspondences within
// `max_correspondence` metres, at most `max_iterations` iterations) then
// refines that placement against the model. The frame's RMSE is
// sqrt(mean d^2) over its aligned points whose nearest model vertex lies
// within `max_correspondence` (the inliers). Up to `frames` frames with a
// pose are used, evenly spaced over the log (first and last included).

#include <cstddef>

#include "core/mesh.h"
#include "io/scan_log.h"

namespace ts {

struct IcpOptions {
  int frames = 20;                   // frames evaluated (evenly spaced)
  int pixel_stride = 8;              // depth pixel stride in u and v
  double max_correspondence = 0.05;  // metres
  int max_iterations = 30;
  // Throws ts::Error(<option>, ...) unless frames >= 1, pixel_stride >= 1,
  // max_correspondence > 0 and max_iterations >= 1.
  void validate() const;
};

struct IcpResult {
  std::size_t frames = 0;             // frames evaluated
  double mean_rmse = 0.0;             // metres, mean over the frames
  double max_rmse = 0.0;              // metres
  double mean_inlier_fraction = 0.0;  // aligned points with a model vertex
                                      // within max_correspondence
  double mean_translation = 0.0;      // ICP's correction of the pose, m
  double mean_rotation_deg = 0.0;     // and its rotation angle, degrees
};

// Throws ts::Error naming the frame's file when a depth image cannot be
// read, and ts::Error(log folder) when the log holds no frame with a pose or
// the model has no vertices.
IcpResult frame_to_model_icp(const ScanLog& log, const TriangleMesh& model,
                             const IcpOptions& options);

}  // namespace ts
