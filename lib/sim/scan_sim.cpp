#include "sim/scan_sim.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/log.h"
#include "core/parse.h"
#include "io/camera_profile.h"
#include "io/mesh.h"
#include "io/scan_log_write.h"
#include "io/tum_trajectory.h"
#include "sim/depth_sim.h"

namespace ts {

namespace {

namespace fs = std::filesystem;

constexpr double kMaxRate = 1000.0;  // Hz; keeps rounded times distinct

// Microseconds: the resolution of TUM timestamps in file names.
double round_to_microseconds(double t) { return std::round(t * 1e6) / 1e6; }

// Throws unless no input lies inside the output folder: --force replaces
// that folder, which must never delete an input.
void check_inputs_outside(const std::string& output,
                          const std::vector<std::string>& inputs) {
  std::error_code ec;
  const fs::path out = fs::weakly_canonical(output, ec);
  if (ec) return;
  for (const std::string& input : inputs) {
    const fs::path in = fs::weakly_canonical(input, ec);
    if (ec) continue;
    auto o = out.begin(), i = in.begin();
    for (; o != out.end() && i != in.end() && *o == *i; ++o, ++i) {
    }
    if (o == out.end())
      throw Error(output, "the output folder holds the input " + input +
                              "; choose another output folder");
  }
}

}  // namespace

Pose3D interpolate_pose(const std::vector<StampedPose>& trajectory,
                        double time) {
  if (trajectory.empty()) throw Error("", "empty trajectory");
  if (time <= trajectory.front().time) return trajectory.front().pose;
  if (time >= trajectory.back().time) return trajectory.back().pose;
  const auto next = std::upper_bound(
      trajectory.begin(), trajectory.end(), time,
      [](double t, const StampedPose& p) { return t < p.time; });
  const StampedPose& b = *next;
  const StampedPose& a = *(next - 1);
  const double s = (time - a.time) / (b.time - a.time);
  Pose3D p;
  p.translation = (1.0 - s) * a.pose.translation + s * b.pose.translation;
  p.rotation =
      a.pose.rotation.normalized().slerp(s, b.pose.rotation.normalized());
  return p;
}

std::vector<StampedPose> frame_poses(const std::vector<StampedPose>& trajectory,
                                     double rate, const std::string& source) {
  if (!(rate >= 0.0) || !(rate <= kMaxRate))
    throw Error("--rate", "must be between 0 and 1000 frames per second");
  if (trajectory.empty()) throw Error(source, "the trajectory has no poses");
  for (std::size_t k = 1; k < trajectory.size(); ++k)
    if (!(round_to_microseconds(trajectory[k].time) >=
          round_to_microseconds(trajectory[k - 1].time) + 0.5e-6))
      throw Error(source, "pose " + std::to_string(k + 1) +
                              " (t = " + format_double(trajectory[k].time) +
                              " s) does not come at least 1e-6 s after pose " +
                              std::to_string(k) +
                              " (t = " + format_double(trajectory[k - 1].time) +
                              " s); timestamps must increase");
  std::vector<StampedPose> frames;
  if (rate == 0.0) {
    for (const StampedPose& p : trajectory)
      frames.push_back({round_to_microseconds(p.time), p.pose});
    return frames;
  }
  const double t0 = trajectory.front().time, t1 = trajectory.back().time;
  // t0 + k / rate, not a running sum, so rounding errors do not add up.
  for (std::size_t k = 0;; ++k) {
    const double t = t0 + static_cast<double>(k) / rate;
    if (t > t1 + 1e-9) break;
    const double stamp = round_to_microseconds(t);
    frames.push_back({stamp, interpolate_pose(trajectory, stamp)});
  }
  return frames;
}

std::string scene_mesh_path(const std::string& scene) {
  std::error_code ec;
  if (!fs::is_directory(scene, ec)) return scene;
  for (const char* name : {"scene.obj", "scene.ply"}) {
    const std::string path = scene + "/" + name;
    if (fs::exists(path, ec)) return path;
  }
  throw Error(scene, "scene folder holds neither scene.obj nor scene.ply");
}

void ScanSimOptions::validate() const {
  if (scene.empty()) throw Error("--scene", "a scene folder or mesh is needed");
  if (trajectory.empty())
    throw Error("--trajectory", "a camera trajectory (TUM) is needed");
  if (camera.empty()) throw Error("--camera", "a camera profile is needed");
  if (output.empty()) throw Error("--output", "an output folder is needed");
  if (!(rate >= 0.0) || !(rate <= kMaxRate))
    throw Error("--rate", "must be between 0 and 1000 frames per second");
}

std::string ScanSimSummary::to_json() const {
  nlohmann::ordered_json j;
  j["output"] = output;
  j["mesh"] = mesh;
  j["triangles"] = triangles;
  j["camera"] = camera;
  j["noise"] = noise;
  j["seed"] = seed;
  j["trajectory_poses"] = trajectory_poses;
  j["frames"] = frames;
  if (frames > 0)
    j["time"] = {{"first", first_time}, {"last", last_time}};
  else
    j["time"] = nullptr;
  j["valid_pixel_fraction"] =
      pixels > 0 ? static_cast<double>(valid_pixels) / pixels : 0.0;
  return j.dump(2);
}

ScanSimSummary simulate_scans(const ScanSimOptions& options) {
  options.validate();
  const auto start = std::chrono::steady_clock::now();
  ScanSimSummary s;
  s.output = options.output;
  s.noise = options.noise;
  s.seed = options.seed;

  // Everything is read and checked before the output folder is touched.
  s.mesh = scene_mesh_path(options.scene);
  check_inputs_outside(options.output, {s.mesh, options.trajectory});
  check_scan_folder_destination(options.output, options.force);
  const TriangleMesh mesh = read_mesh(s.mesh);
  const CameraProfile camera = load_camera_profile(options.camera);
  s.camera = camera.name;
  const std::vector<StampedPose> trajectory = read_tum(options.trajectory);
  s.trajectory_poses = trajectory.size();
  const std::vector<StampedPose> frames =
      frame_poses(trajectory, options.rate, options.trajectory);

  std::unique_ptr<DepthSimulator> sim;
  try {
    sim = std::make_unique<DepthSimulator>(mesh, camera);
  } catch (const Error& e) {
    throw Error(s.mesh, e.what());
  }
  s.triangles = sim->triangle_count();

  std::vector<std::string> comment;
  if (!options.provenance.empty())
    comment.push_back("provenance: " + options.provenance);
  TumRgbdWriter writer(options.output, camera.intrinsics, options.force,
                       comment);
  log_info("scene " + s.mesh + ": " + std::to_string(s.triangles) +
           " triangles; " + std::to_string(frames.size()) + " frames with " +
           camera.name + (options.noise ? "" : " (no noise)"));
  Progress progress("rendering frames", frames.size(), 100);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const DepthImage image =
        sim->render(frames[k].pose, FrameNoise{options.noise, options.seed, k});
    s.pixels += image.raw.size();
    s.valid_pixels += static_cast<std::size_t>(
        std::count_if(image.raw.begin(), image.raw.end(),
                      [](std::uint16_t v) { return v != 0; }));
    writer.add(frames[k].time, frames[k].pose, image);
    progress.step();
  }
  progress.finish();
  writer.commit();
  s.frames = frames.size();
  s.first_time = frames.front().time;
  s.last_time = frames.back().time;
  s.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  log_info("wrote " + std::to_string(s.frames) + " frames to " + s.output +
           " in " + format_double(std::round(s.seconds * 100) / 100) + " s");
  return s;
}

}  // namespace ts
