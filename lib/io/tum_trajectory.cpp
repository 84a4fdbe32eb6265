#include "io/tum_trajectory.h"

#include <cstdio>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/parse.h"
#include "io/open_input.h"

namespace ts {

Pose3D pose_from_tum_values(const std::array<double, 7>& v,
                            const std::string& source,
                            const std::string& what) {
  Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);  // Eigen takes w first
  const double norm = q.norm();
  if (!(norm > 1e-9))
    throw Error(source, what + ": the quaternion (qx qy qz qw) is zero");
  Pose3D pose;
  pose.translation = Eigen::Vector3d(v[0], v[1], v[2]);
  pose.rotation = Eigen::Quaterniond(q.coeffs() / norm);
  return pose;
}

std::vector<StampedPose> read_tum(std::istream& in, const std::string& source) {
  static const char* const kNames[8] = {"timestamp", "tx", "ty", "tz",
                                        "qx",        "qy", "qz", "qw"};
  std::vector<StampedPose> poses;
  for_each_record(
      in, source, 8, "timestamp tx ty tz qx qy qz qw",
      [&](const std::vector<std::string>& fields, const std::string& where) {
        double values[8];
        for (int k = 0; k < 8; ++k)
          values[k] = parse_double(fields[k], source, where + " " + kNames[k]);
        StampedPose stamped;
        stamped.time = values[0];
        stamped.pose =
            pose_from_tum_values({values[1], values[2], values[3], values[4],
                                  values[5], values[6], values[7]},
                                 source, where);
        poses.push_back(stamped);
      });
  return poses;
}

std::vector<StampedPose> read_tum(const std::string& path) {
  std::ifstream in = open_input(path);
  return read_tum(in, path);
}

void write_tum(std::ostream& out, const std::vector<StampedPose>& poses,
               const std::vector<std::string>& comment) {
  for (const std::string& c : comment) {
    std::string one_line = c;
    for (char& ch : one_line)
      if (ch == '\n' || ch == '\r') ch = ' ';
    out << "# " << one_line << '\n';
  }
  // snprintf with "%.9f" is locale-independent for the "C" locale the tools
  // run in, and gives the same text on every run.
  char buf[256];
  for (const StampedPose& p : poses) {
    const Eigen::Quaterniond q = p.pose.rotation.normalized();
    std::snprintf(buf, sizeof(buf), "%.9f %.9f %.9f %.9f %.9f %.9f %.9f %.9f\n",
                  p.time, p.pose.translation.x(), p.pose.translation.y(),
                  p.pose.translation.z(), q.x(), q.y(), q.z(), q.w());
    out << buf;
  }
}

void write_tum(const std::string& path, const std::vector<StampedPose>& poses,
               const std::vector<std::string>& comment) {
  write_atomic(path,
               [&](std::ostream& out) { write_tum(out, poses, comment); });
}

}  // namespace ts
