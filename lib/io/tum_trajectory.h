#pragma once
// TUM trajectories: one pose a line, "timestamp tx ty tz qx qy qz qw"
// (seconds, metres, unit quaternion, the pose maps the moving frame into the
// world), '#' comment lines. Written with exactly 8 columns so evo reads it.

#include <array>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "core/pose.h"

namespace ts {

// Each non-comment, non-blank line must have 8 finite numbers and a
// non-zero quaternion (normalised on reading). Errors name the line.
std::vector<StampedPose> read_tum(std::istream& in, const std::string& source);
std::vector<StampedPose> read_tum(const std::string& path);

// `comment` lines (may be empty) are written first, each prefixed by "# ".
// Numbers are written in fixed notation with 9 decimals (nanoseconds,
// nanometres), so a written file reads back within 1e-9.
void write_tum(std::ostream& out, const std::vector<StampedPose>& poses,
               const std::vector<std::string>& comment = {});
void write_tum(const std::string& path, const std::vector<StampedPose>& poses,
               const std::vector<std::string>& comment = {});

// The pose of the seven TUM values "tx ty tz qx qy qz qw" (metres, quaternion
// with w last, as in the files and in --world-to-floor). The quaternion is
// normalised; a zero (or near-zero, norm < 1e-9) quaternion throws
// ts::Error(source, "<what>: ...").
Pose3D pose_from_tum_values(const std::array<double, 7>& values,
                            const std::string& source, const std::string& what);

}  // namespace ts
