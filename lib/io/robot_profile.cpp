#include "io/robot_profile.h"

#include <cmath>
#include <utility>

#include "core/error.h"
#include "core/geometry2d.h"
#include "io/camera_profile.h"
#include "io/json_fields.h"
#include "io/open_input.h"

namespace ts {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// A [min, max] pair under `key`, each value in [lo, hi]; scaled by `unit`.
std::pair<double, double> range_at(const JsonFields& f, const char* key,
                                   double lo, double hi, double unit = 1.0) {
  const std::vector<double> v = f.numbers(key, 2, lo, hi);
  if (v[0] > v[1])
    throw Error(f.source(),
                "key '" + f.name(key) + "' must be [min, max] with min <= max");
  return {v[0] * unit, v[1] * unit};
}

CameraMount read_mount(const JsonFields& f) {
  f.reject_unknown({"position", "yaw_deg", "pitch_deg"});
  CameraMount m;
  const std::vector<double> p = f.numbers("position", 3);
  m.position = Eigen::Vector3d(p[0], p[1], p[2]);
  m.yaw = f.number("yaw_deg", -180.0, 180.0) * kDeg;
  m.pitch = f.number("pitch_deg", -90.0, 90.0) * kDeg;
  return m;
}

ArmWorkspace read_workspace(const JsonFields& f) {
  f.reject_unknown({"radius", "bearing_deg", "height", "yaw_deg", "pitch_deg"});
  ArmWorkspace w;
  std::tie(w.min_radius, w.max_radius) = range_at(f, "radius", 0.0, 1e300);
  std::tie(w.min_bearing, w.max_bearing) =
      range_at(f, "bearing_deg", -180.0, 180.0, kDeg);
  std::tie(w.min_height, w.max_height) = range_at(f, "height", 0.0, 1e300);
  std::tie(w.min_yaw, w.max_yaw) = range_at(f, "yaw_deg", -180.0, 180.0, kDeg);
  std::tie(w.min_pitch, w.max_pitch) =
      range_at(f, "pitch_deg", -90.0, 90.0, kDeg);
  if (w.max_radius <= 0.0)
    throw Error(f.source(), "key '" + f.name("radius") + "' must reach > 0 m");
  return w;
}

}  // namespace

Pose3D optical_pose(const Eigen::Vector3d& position, double yaw, double pitch) {
  // Optical axes in a z-up frame looking along +x: x right = -y,
  // y down = -z, z forward = +x.
  Eigen::Matrix3d level;
  level << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  // Pitch about +y turns the forward axis +x towards -z (down).
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
      Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix() *
      level;
  Pose3D pose;
  pose.translation = position;
  pose.rotation = Eigen::Quaterniond(r).normalized();
  return pose;
}

Pose3D CameraMount::camera_to_base() const {
  return optical_pose(position, yaw, pitch);
}

Pose3D camera_to_world(const Pose2D& base, const CameraMount& mount) {
  return Pose3D::from_isometry(Pose3D::from_2d(base).isometry() *
                               mount.camera_to_base().isometry());
}

bool ArmWorkspace::contains(const Eigen::Vector3d& p, double yaw,
                            double pitch) const {
  const double r = std::hypot(p.x(), p.y());
  // The bearing of the base centre itself is undefined; it is inside when
  // the radius range starts at 0.
  const double bearing = r > 0.0 ? std::atan2(p.y(), p.x()) : min_bearing;
  const double y = wrap_angle_pi(yaw);
  return r >= min_radius && r <= max_radius && bearing >= min_bearing &&
         bearing <= max_bearing && p.z() >= min_height && p.z() <= max_height &&
         y >= min_yaw && y <= max_yaw && pitch >= min_pitch &&
         pitch <= max_pitch;
}

RobotProfile read_robot_profile(std::istream& in, const std::string& source) {
  const nlohmann::json doc = parse_json_object(in, source, "a robot profile");
  const JsonFields f(doc, source);
  f.reject_unknown({"name", "note", "camera", "mounting", "base_radius",
                    "height", "camera_mount", "workspace",
                    "max_angular_speed_deg"});
  RobotProfile r;
  r.name = f.string("name");
  r.camera = f.string("camera");
  const std::string mounting = f.string("mounting");
  if (mounting == "fixed")
    r.mounting = CameraMounting::kFixed;
  else if (mounting == "eye_in_hand")
    r.mounting = CameraMounting::kEyeInHand;
  else
    throw Error(source,
                "key 'mounting' must be \"fixed\" or \"eye_in_hand\", "
                "got \"" +
                    mounting + "\"");
  r.base_radius = f.number("base_radius", 1e-3, 1e300);
  r.height = f.number("height", 1e-3, 1e300);
  if (f.has("max_angular_speed_deg"))
    r.max_angular_speed =
        f.number("max_angular_speed_deg", 1e-3, 720.0) * kPi / 180.0;
  r.mount = read_mount(f.object("camera_mount"));
  if (r.mount.position.z() < 0.0 || r.mount.position.z() > r.height)
    throw Error(source,
                "key 'camera_mount.position' must put the camera between the "
                "floor and the robot's height");
  if (r.mounting == CameraMounting::kEyeInHand) {
    r.workspace = read_workspace(f.object("workspace"));
    if (r.workspace->max_height > r.height)
      throw Error(source,
                  "key 'workspace.height' must not exceed the robot's "
                  "'height'");
    if (!r.workspace->contains(r.mount))
      throw Error(source,
                  "key 'camera_mount' must lie inside the arm's "
                  "'workspace'");
  } else if (f.has("workspace")) {
    throw Error(source,
                "key 'workspace' is only for mounting \"eye_in_hand\" (a "
                "fixed camera has no arm)");
  }
  return r;
}

RobotProfile read_robot_profile(const std::string& path) {
  std::ifstream in = open_input(path);
  return read_robot_profile(in, path);
}

RobotProfile load_robot_profile(const std::string& name_or_path) {
  return read_robot_profile(profile_path("robots", name_or_path));
}

}  // namespace ts
