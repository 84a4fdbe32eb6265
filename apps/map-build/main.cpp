// map-build: integrates logged depth scans (or point clouds) with their camera
// poses into an OctoMap by OctoMap's ray casting, in the floor frame, and
// prints a JSON summary (frames used / skipped, points, leaves, bbox).
//
//   map-build SCANS_DIR [--camera tum-fr2|cam.json] [--map-in prev.ot]
//             [--from T0] [--until T1] -o map.ot

#include <iostream>

#include "common/stage_options.h"
#include "common/tool.h"
#include "core/parse.h"
#include "io/tum_trajectory.h"
#include "map/map_build.h"

namespace {

struct Options {
  ts::MapBuildOptions build;
  std::string world_to_floor;  // "tx,ty,tz,qx,qy,qz,qw"; empty: --up-axis

  void validate() {
    if (!world_to_floor.empty()) {
      const std::vector<double> v = ts::parse_double_list(
          world_to_floor, "--world-to-floor", "tx,ty,tz,qx,qy,qz,qw", 7);
      build.world_to_floor =
          ts::pose_from_tum_values({v[0], v[1], v[2], v[3], v[4], v[5], v[6]},
                                   "--world-to-floor", "tx,ty,tz,qx,qy,qz,qw");
      build.has_world_to_floor = true;
    }
    build.validate();
  }
};

}  // namespace

int main(int argc, char** argv) {
  ts::app::Tool tool(
      "map-build",
      "Build an OctoMap from logged scans: each depth frame is back-projected "
      "with the camera intrinsics, moved into the floor frame by its logged "
      "camera pose and the world-to-floor transform, and inserted with "
      "OctoMap's ray casting (free along each ray, occupied at its end). "
      "SCANS_DIR is a TUM RGB-D folder (depth.txt, groundtruth.txt, depth/), "
      "a depth/ + pose.txt folder (frames named by number or timestamp), "
      "depth/<timestamp> files + groundtruth.txt, or clouds.txt + "
      "groundtruth.txt; depth images are 16-bit PNG or PGM (stored value / "
      "depth_scale = metres) or 32-bit float TIFF (metres). A folder that "
      "yields no usable frame is an error. Prints a JSON summary on stdout.");
  Options o;
  ts::MapBuildOptions& b = o.build;
  CLI::App& cli = tool.cli();
  cli.option_defaults()->always_capture_default();
  cli.add_option("SCANS_DIR", b.scans, "Folder of logged scans")->required();
  cli.add_option("-o,--output", b.output,
                 "Output OctoMap: .ot (full log-odds) or .bt (binary)")
      ->required();
  cli.add_option("--camera,--intrinsics", b.intrinsics,
                 "Camera of the depth images: a built-in profile (kinect-v1, "
                 "tum-fr1, tum-fr2, tum-fr3, icl-nuim) or a profile / "
                 "intrinsics .json file; overrides SCANS_DIR/intrinsics.json");
  cli.add_option("--map-in", b.map_in,
                 "Previous map (.ot/.bt) to continue; its resolution must "
                 "equal --resolution");
  cli.add_option("--from", b.from,
                 "Insert frames with timestamp >= this (s; the simple layout "
                 "counts frames 1, 2, ...)");
  cli.add_option("--until", b.until, "Insert frames with timestamp < this (s)");
  ts::app::add_octree_options(cli, b.octree, ts::app::Spelling::kStage);
  cli.add_option("--stride", b.stride,
                 "Use every n-th depth pixel in u and v (every n-th point of "
                 "a cloud)");
  cli.add_option("--association-tolerance", b.association_tolerance,
                 "Max. |t_depth - t_pose| for pairing frames with "
                 "groundtruth poses, as TUM's associate.py (s)");
  CLI::Option* up = cli.add_option(
      "--up-axis", b.up_axis,
      "World axis that points up (+x -x +y -y +z -z); the floor frame is "
      "the world rotated so that it becomes +z");
  CLI::Option* w2f = cli.add_option(
      "--world-to-floor", o.world_to_floor,
      "Explicit world -> floor transform tx,ty,tz,qx,qy,qz,qw (m, "
      "quaternion w last) instead of --up-axis");
  up->excludes(w2f);
  cli.add_flag("--level", b.level,
               "Level the map: fit the floor plane to the scans' points "
               "(RANSAC, the lowest large near-horizontal surface), turn it "
               "to horizontal and shift it to z = 0; the summary's \"level\" "
               "gives the tilt found and the world-to-floor transform used "
               "(pass it as --world-to-floor to continue the map)");
  cli.add_option("--level-stride", b.level_stride,
                 "--level: use every n-th depth pixel in u and v for the fit");
  return tool.main(
      argc, argv, [&] { o.validate(); },
      [&] {
        b.provenance = tool.provenance();
        std::cout << ts::build_map(b).to_json() << '\n';
      });
}
