#pragma once
// Writing logged scans in the TUM RGB-D layout that ScanLog (scan_log.h)
// reads: depth/<timestamp>.png (16-bit, depth x depth_scale), depth.txt,
// groundtruth.txt (camera-to-world TUM trajectory) and intrinsics.json.
//
// The whole folder is atomic: frames go into a temporary folder
// "<parent>/.<name>.tmp.XXXXXX" beside the destination, which commit()
// renames into place. A failed or interrupted writer leaves no partial
// folder behind (the destructor removes the temporary one).

#include <string>
#include <vector>

#include "core/camera.h"
#include "core/pose.h"
#include "io/depth_image.h"

namespace ts {

// "<time with 6 decimals>" ("12.500000"): the timestamp text of depth.txt
// and the stem of the frame's file name, as in the TUM RGB-D benchmark.
std::string tum_timestamp(double seconds);

// The checks TumRgbdWriter's constructor makes of its destination, for a
// caller that wants to fail before expensive work: the parent folder
// exists, and `folder` is absent, an empty folder, or (with `replace`) a
// scan folder holding depth.txt. Throws ts::Error(folder, ...) otherwise.
void check_scan_folder_destination(const std::string& folder, bool replace);

class TumRgbdWriter {
 public:
  // Checks the destination and creates the temporary folder with depth/.
  // `folder` may not exist yet (its parent must) or be an empty folder.
  // With `replace`, an existing non-empty folder is replaced on commit(),
  // but only if it is itself a TUM RGB-D scan folder (holds depth.txt): a
  // mistyped -o must never delete someone's other data. `comment` lines
  // (e.g. the provenance) head depth.txt and groundtruth.txt as "# " lines.
  // Throws ts::Error(folder, ...) when the destination is not acceptable or
  // the temporary folder cannot be made.
  TumRgbdWriter(std::string folder, const CameraIntrinsics& intrinsics,
                bool replace, std::vector<std::string> comment = {});
  ~TumRgbdWriter();
  TumRgbdWriter(const TumRgbdWriter&) = delete;
  TumRgbdWriter& operator=(const TumRgbdWriter&) = delete;

  // Writes frame `depth` (size of the intrinsics) taken at `time` seconds
  // from `camera_to_world` as depth/<tum_timestamp(time)>.png. Timestamps
  // must increase by at least 1e-6 s (unique file names). Throws ts::Error.
  void add(double time, const Pose3D& camera_to_world, const DepthImage& depth);

  std::size_t frames() const { return times_.size(); }
  const std::string& folder() const { return folder_; }

  // Writes depth.txt, groundtruth.txt and intrinsics.json, then renames the
  // temporary folder to `folder`. Throws ts::Error(folder, ...) on failure
  // (nothing is left behind then; a replaced folder stays as it was).
  void commit();

 private:
  std::string folder_;
  std::string temp_;
  CameraIntrinsics intrinsics_;
  bool replace_ = false;
  std::vector<std::string> comment_;
  std::vector<double> times_;
  std::vector<StampedPose> poses_;
  bool committed_ = false;
};

}  // namespace ts
