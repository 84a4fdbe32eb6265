#pragma once
// Simulated scanning (the scan-sim tool): a scene mesh, a camera trajectory
// and a camera profile become a TUM RGB-D scan folder that map-build reads.
//
// Frames. The trajectory holds camera-to-world poses (TUM, camera frame x
// right, y down, z forward) in the world frame of the mesh; scene-gen's
// meshes are in the floor frame (+z up, floor at z = 0), so their scans are
// read by map-build with its default --up-axis +z.
//
// Frame times. Without a rate every trajectory pose is one frame. With a
// rate r (Hz) the frames are taken at t0, t0 + 1/r, t0 + 2/r, ... up to the
// last pose's time, and each frame's pose is interpolated between the two
// poses around it (linear in position, slerp in rotation): a camera
// running at r Hz along the continuous motion the trajectory samples.
// Frame times are rounded to microseconds (the 6 decimals of TUM's file
// names), and the pose of a frame is taken at its rounded time, so depth.txt
// and groundtruth.txt carry the same timestamps.

#include <cstdint>
#include <string>
#include <vector>

#include "core/pose.h"

namespace ts {

// The pose at `time` seconds on `trajectory` (times strictly increasing):
// linear interpolation of the position and spherical linear interpolation
// (shortest arc) of the rotation between the poses around it; the first or
// last pose outside the trajectory's time span.
Pose3D interpolate_pose(const std::vector<StampedPose>& trajectory,
                        double time);

// The frames of a trajectory at `rate` Hz (0: one per pose), as described
// above. Throws ts::Error(source, ...) when the trajectory is empty or its
// times do not increase by at least 1e-6 s from pose to pose, naming the
// pose; and for a rate that is negative, non-finite or above 1000 Hz.
std::vector<StampedPose> frame_poses(const std::vector<StampedPose>& trajectory,
                                     double rate, const std::string& source);

// The mesh file of a --scene argument: a folder means its scene.obj, else
// its scene.ply; anything else is a mesh file itself. Throws ts::Error when
// a folder holds neither.
std::string scene_mesh_path(const std::string& scene);

struct ScanSimOptions {
  std::string scene;       // scene folder (scene.obj / scene.ply) or mesh
  std::string trajectory;  // TUM camera-to-world trajectory
  std::string camera = "kinect-v1";  // camera profile name or .json path
  double rate = 0.0;       // frames per second; 0: one per trajectory pose
  bool noise = true;       // apply the profile's depth noise
  std::uint64_t seed = 0;  // noise seed (see depth_sim.h)
  std::string output;      // scan folder to write
  bool force = false;      // replace an existing scan folder
  std::string provenance;  // written as a comment into depth.txt and
                           // groundtruth.txt

  // Throws ts::Error(<option>, ...) unless scene, trajectory, camera and
  // output are given and 0 <= rate <= 1000 (finite).
  void validate() const;
};

struct ScanSimSummary {
  std::string output;
  std::string mesh;    // the mesh file read
  std::string camera;  // the profile's name
  bool noise = true;
  std::uint64_t seed = 0;
  std::size_t triangles = 0;
  std::size_t trajectory_poses = 0;
  std::size_t frames = 0;
  double first_time = 0.0, last_time = 0.0;  // seconds, of the frames
  std::size_t pixels = 0;                    // frames x width x height
  std::size_t valid_pixels = 0;              // of which non-zero
  double seconds = 0.0;  // wall-clock time (logged, not in JSON)

  // One JSON object (without the wall-clock time, so re-runs print the
  // same text).
  std::string to_json() const;
};

// The whole tool: reads the mesh, the camera profile and the trajectory
// (all checked before anything is written), renders every frame with
// DepthSimulator (frame k, counted from 0, gets the noise of (seed, k)),
// and writes the folder through TumRgbdWriter (atomic; an existing non-empty
// folder only with force, and only if it is a scan folder). Throws
// ts::Error naming the offending file; an output folder that holds one of
// the inputs is refused.
ScanSimSummary simulate_scans(const ScanSimOptions& options);

}  // namespace ts
