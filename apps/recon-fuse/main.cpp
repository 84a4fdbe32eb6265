// recon-fuse: TSDF fusion of logged depth scans into a triangle mesh
// (lib/recon/tsdf_fusion.h): Open3D's voxel-hashed ScalableTSDFVolume, then
// marching cubes. Writes the mesh atomically and prints a JSON summary.
//
//   recon-fuse SCANS_DIR [--camera NAME|cam.json] [--voxel-size M]
//   [--truncation M]
//              [--min-depth M] [--max-depth M] [--frame-stride N] -o mesh.ply

#include <iostream>

#include "common/stage_options.h"
#include "common/tool.h"
#include "recon/tsdf_fusion.h"

int main(int argc, char** argv) {
  ts::app::Tool tool(
      "recon-fuse",
      "Fuse logged depth scans (TUM RGB-D or simple layout, camera-to-world "
      "poses) into a truncated signed distance function held in a "
      "voxel-hashed volume (Open3D ScalableTSDFVolume, blocks of 16^3 "
      "voxels) and extract its zero level set by marching cubes. Writes the "
      "mesh (.ply binary or .obj) in the scans' world frame and prints a "
      "JSON summary. Memory: about 48 bytes per allocated voxel.");
  ts::ReconFuseOptions o;
  CLI::App& cli = tool.cli();
  cli.option_defaults()->always_capture_default();
  cli.add_option("scans", o.scans, "Scan folder (depth images with poses)")
      ->required();
  cli.add_option("-o,--output", o.output, "Mesh to write (.ply or .obj)")
      ->required();
  cli.add_option("--camera,--intrinsics", o.camera,
                 "Camera of the depth images: a built-in profile (kinect-v1, "
                 "tum-fr1, tum-fr2, tum-fr3, icl-nuim) or a profile / "
                 "intrinsics .json file; overrides scans/intrinsics.json");
  ts::app::add_tsdf_options(cli, o.tsdf, ts::app::Spelling::kStage);
  cli.add_option("--frame-stride", o.frame_stride,
                 "Fuse every n-th frame that has a pose");
  return tool.main(
      argc, argv, [&] { o.validate(); },
      [&] {
        o.provenance = tool.provenance();
        std::cout << ts::fuse_scans(o).to_json() << '\n';
      });
}
