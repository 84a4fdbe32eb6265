#pragma once
// Pinhole depth-camera intrinsics and the back-projection of depth pixels.
// Camera frame: x right, y down, z forward (optical axis), metres. A negative
// fy (as in the ICL-NUIM data) flips the y axis and is valid.

#include <Eigen/Core>

namespace ts {

struct CameraIntrinsics {
  int width = 640;            // pixels
  int height = 480;           // pixels
  double fx = 525.0;          // pixels
  double fy = 525.0;          // pixels (may be negative)
  double cx = 319.5;          // pixels
  double cy = 239.5;          // pixels
  double depth_scale = 5000;  // stored 16-bit value per metre of depth
  double min_range = 0.0;     // metres; depths below are invalid
  double max_range = 0.0;     // metres; 0 means unlimited

  // Point in the camera frame of pixel (u, v) (pixel centres at integers)
  // with z-depth `depth` metres.
  Eigen::Vector3d backproject(double u, double v, double depth) const {
    return {(u - cx) * depth / fx, (v - cy) * depth / fy, depth};
  }
};

}  // namespace ts
