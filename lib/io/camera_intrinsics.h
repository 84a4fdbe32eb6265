#pragma once
// Camera intrinsics as JSON: {"width", "height", "fx", "fy", "cx", "cy",
// "depth_scale", "min_range", "max_range"} (docs/formats.md). Unknown keys
// (e.g. a simulator's noise model) are ignored by this reader.

#include <istream>
#include <ostream>
#include <string>

#include "core/camera.h"

namespace ts {

// width, height, fx, fy, cx, cy are required; depth_scale (5000), min_range
// (0) and max_range (0 = unlimited) are optional. Throws ts::Error naming the
// key on a missing or nonsensical value (fx = 0, width <= 0, ...).
CameraIntrinsics read_intrinsics(std::istream& in, const std::string& source);
CameraIntrinsics read_intrinsics(const std::string& path);

void write_intrinsics(std::ostream& out, const CameraIntrinsics& camera);
void write_intrinsics(const std::string& path, const CameraIntrinsics& camera);

}  // namespace ts
