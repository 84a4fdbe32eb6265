#pragma once
// Logged scans (docs/formats.md "Logged scans"): four folder layouts. Depth
// images are 16-bit PNG or PGM or 32-bit float TIFF (io/depth_image.h),
// recognised by their content.
//  1. TUM RGB-D: depth.txt ("timestamp depth/<name>.png"), groundtruth.txt
//     (TUM trajectory of the camera), depth/*.png, optional intrinsics.json.
//     Poses are associated to depth frames as TUM's associate.py does:
//     pairs closer than the tolerance, closest first, each frame and each
//     pose used once; frames without a pose keep a skip_reason (reported and
//     skipped by map-build, not an error).
//  2. Simple: depth/<number>.<ext> (ext .png, .pgm, .tif or .tiff; the
//     number a frame number or a timestamp) and pose.txt with one
//     "tx ty tz qx qy qz qw" line per frame (camera-to-world), in the order
//     of the numbers; for frames numbered from 1 the list may instead hold
//     one line per number 1..max (line n for frame n). Any other pose count
//     is an error. The number in the name is the frame's time.
//  3. Point clouds: clouds.txt ("timestamp clouds/<name>.pcd|ply", points in
//     the sensor frame) and groundtruth.txt, associated as in layout 1.
//  4. Stamped files: depth/<timestamp>.<ext> and groundtruth.txt but no
//     depth.txt; the times in the names are associated as in layout 1.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/camera.h"
#include "core/pose.h"
#include "io/depth_image.h"

namespace ts {

enum class ScanLayout { kTumRgbd, kSimple, kPointClouds, kStampedFiles };

struct ScanEntry {
  double time = 0.0;  // seconds (the number in the name for layout 2)
  std::string file;   // path of the depth image or cloud
  bool has_pose = false;
  Pose3D camera_to_world;   // valid when has_pose
  std::string skip_reason;  // why a frame has no pose
};

struct ScanLogOptions {
  std::optional<CameraIntrinsics> intrinsics;  // overrides intrinsics.json
  double association_tolerance = 0.02;         // seconds
};

// The points (camera frame, metres) of a depth image taken every `stride`
// pixels in u and v (from pixel 0, 0): invalid pixels (0) and depths below
// cam.min_range are dropped, depths beyond max_range kept (see load_points).
// Throws ts::Error(source, ...) when the image size differs from the
// intrinsics or stride < 1. explore back-projects its simulated frames with
// it, so they enter the map exactly as map-build reads them from disk.
std::vector<Eigen::Vector3f> depth_points(const DepthImage& image,
                                          const CameraIntrinsics& cam,
                                          int stride,
                                          const std::string& source);

class ScanLog {
 public:
  // Reads the index of `folder` (not the images); entries are sorted by
  // time. The option's intrinsics win over <folder>/intrinsics.json. Throws
  // ts::Error on a folder that matches no layout, has malformed index files,
  // or is a depth layout without intrinsics.
  static ScanLog open(const std::string& folder,
                      const ScanLogOptions& options = {});

  ScanLayout layout() const { return layout_; }
  const std::string& folder() const { return folder_; }
  const std::vector<ScanEntry>& entries() const { return entries_; }
  // Required for the depth layouts; throws when unknown.
  const CameraIntrinsics& intrinsics() const;
  bool has_intrinsics() const { return intrinsics_.has_value(); }

  // Points of entry `index` in the camera frame, metres. Depth pixels are
  // taken every `stride` pixels in u and v (starting at pixel 0, 0); invalid
  // pixels (0) and depths below min_range are dropped. Depths beyond
  // max_range are kept: the map builder truncates those rays (OctoMap's
  // maxrange) so they clear free space without marking an obstacle. For
  // the point-cloud layout every `stride`-th point of the file is returned.
  // Throws ts::Error naming the file when it cannot be read or a depth
  // image's size differs from the intrinsics.
  std::vector<Eigen::Vector3f> load_points(std::size_t index,
                                           int stride = 1) const;

 private:
  ScanLayout layout_ = ScanLayout::kTumRgbd;
  std::string folder_;
  std::vector<ScanEntry> entries_;
  std::optional<CameraIntrinsics> intrinsics_;
};

}  // namespace ts
