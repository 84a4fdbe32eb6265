#pragma once
// Camera profiles (docs/formats.md "Camera and robot profiles"): the
// intrinsics of a depth camera plus what a simulator needs to imitate it, a
// name and a depth-noise model, in one JSON object. The intrinsics keys are
// those of camera_intrinsics.h (so a profile is also a valid intrinsics
// file); a profile additionally requires "name", "depth_scale",
// "min_range", "max_range" and "noise":
//   {"name": "kinect-v1", "width": 640, ..., "max_range": 4.0,
//    "noise": {"type": "axial_quadratic", "a": 0.0012, "b": 0.0019,
//              "z0": 0.4}}
// Built-in profiles live in data/cameras/<name>.json of the source tree.

#include <istream>
#include <ostream>
#include <string>

#include "core/camera.h"

namespace ts {

// Noise of the measured depth along the optical axis. "none": exact depths;
// "axial_quadratic": zero-mean Gaussian noise with standard deviation
// sigma(z) = a + b (z - z0)^2 metres at z-depth z metres (the Kinect v1
// model of Nguyen et al. 2012, docs/design.md §4).
struct DepthNoise {
  enum class Type { kNone, kAxialQuadratic };
  Type type = Type::kNone;
  double a = 0.0;   // metres
  double b = 0.0;   // 1 / metre
  double z0 = 0.0;  // metres

  // Standard deviation in metres at z-depth `z` metres (0 for kNone).
  double sigma(double z) const {
    return type == Type::kNone ? 0.0 : a + b * (z - z0) * (z - z0);
  }
};

struct CameraProfile {
  std::string name;  // e.g. "kinect-v1"
  CameraIntrinsics intrinsics;
  DepthNoise noise;
};

// Reads a profile. Every key is required (the intrinsics' optional keys
// depth_scale, min_range and max_range too, since a simulator must know its
// range), and "noise" needs "type" plus, for axial_quadratic, "a" >= 0,
// "b" >= 0 and a finite "z0". Throws ts::Error(source, ...) naming the
// missing or invalid key ("noise.a" for keys of the noise object). Unknown
// keys (e.g. "note") are ignored, as in intrinsics files.
CameraProfile read_camera_profile(std::istream& in, const std::string& source);
CameraProfile read_camera_profile(const std::string& path);

// Writes name, the intrinsics keys (in write_intrinsics' order), then noise.
void write_camera_profile(std::ostream& out, const CameraProfile& profile);
void write_camera_profile(const std::string& path,
                          const CameraProfile& profile);

// The file a profile argument names. An argument containing '/' or ending
// in ".json" is a path and returned unchanged; anything else is the name of
// a built-in profile, <source>/data/<kind>/<name>.json, where kind is
// "cameras" or "robots". Throws ts::Error(name_or_path, ...) listing the
// built-in names when no such built-in profile exists.
std::string profile_path(const std::string& kind,
                         const std::string& name_or_path);

// read_camera_profile(profile_path("cameras", name_or_path)).
CameraProfile load_camera_profile(const std::string& name_or_path);

// The intrinsics of a built-in camera profile (kinect-v1, tum-fr1, tum-fr2,
// tum-fr3, icl-nuim, ...) or of a file, which may be a full profile or a
// plain intrinsics file: read_intrinsics(profile_path("cameras", ...)).
// For the tools that only back-project depth (map-build, recon-fuse).
CameraIntrinsics load_camera_intrinsics(const std::string& name_or_path);

}  // namespace ts
