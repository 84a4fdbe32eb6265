// scan-sim: simulated depth scans. Ray-casts a scene mesh from every camera
// pose of a trajectory with a camera profile (Kinect v1 by default: range,
// axial noise, 1/5000 m steps) and writes a TUM RGB-D folder that map-build
// reads directly. Prints a JSON summary.
//
//   scan-sim --scene SCENE_DIR|mesh --trajectory camera.tum
//            [--camera kinect-v1|profile.json] [--rate HZ] [--no-noise]
//            [--seed N] [--force] -o SCANS_DIR

#include <iostream>

#include "common/tool.h"
#include "sim/scan_sim.h"

namespace {

struct Options {
  ts::ScanSimOptions sim;
  bool no_noise = false;

  void validate() {
    sim.noise = !no_noise;
    sim.validate();
  }
};

}  // namespace

int main(int argc, char** argv) {
  ts::app::Tool tool(
      "scan-sim",
      "Simulate depth scans of a scene mesh along a camera trajectory "
      "(camera-to-world TUM poses, camera x right, y down, z forward, in the "
      "mesh's frame) with a camera profile's intrinsics, range, axial noise "
      "and 16-bit quantisation, ray-cast with Embree. Writes a TUM RGB-D "
      "folder (depth/<t>.png, depth.txt, groundtruth.txt, intrinsics.json) "
      "atomically and prints a JSON summary.");
  Options o;
  ts::ScanSimOptions& s = o.sim;
  CLI::App& cli = tool.cli();
  cli.option_defaults()->always_capture_default();
  cli.add_option("--scene", s.scene,
                 "Scene folder of scene-gen (its scene.obj or scene.ply) or "
                 "any mesh assimp reads (metres)")
      ->required();
  cli.add_option("--trajectory", s.trajectory,
                 "Camera trajectory, TUM: timestamp tx ty tz qx qy qz qw "
                 "(camera-to-world, timestamps increasing)")
      ->required();
  cli.add_option("-o,--output", s.output,
                 "Scan folder to write (must not exist or be empty)")
      ->required();
  cli.add_option("--camera", s.camera,
                 "Camera profile: a built-in name (data/cameras/<name>.json) "
                 "or a .json path");
  cli.add_option("--rate", s.rate,
                 "Frames per second: frames at t0, t0 + 1/rate, ... with poses "
                 "interpolated (lerp + slerp) along the trajectory; 0 = one "
                 "frame per trajectory pose");
  cli.add_flag("--no-noise", o.no_noise,
               "Exact depths: no axial noise (range limits and quantisation "
               "stay)");
  cli.add_option("--seed", s.seed,
                 "Seed of the depth noise (the same seed gives the same "
                 "images)")
      ->check(CLI::Validator(
          // CLI11 would wrap "-3" around to 2^64 - 3.
          [](std::string& text) {
            return text.find_first_not_of("0123456789") == std::string::npos
                       ? std::string()
                       : std::string("must be a whole number >= 0");
          },
          ""));
  cli.add_flag("--force", s.force,
               "Replace an existing scan folder (only a folder holding "
               "depth.txt is ever replaced)");
  return tool.main(
      argc, argv, [&] { o.validate(); },
      [&] {
        s.provenance = tool.provenance();
        std::cout << ts::simulate_scans(s).to_json() << '\n';
      });
}
