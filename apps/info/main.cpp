// info: prints a JSON summary of any artifact (floor map, OctoMap, tensor
// field, trajectory, camera intrinsics, point cloud, depth image, scan
// folder); the keys of each are in docs/formats.md "JSON summaries".
//
//   info FILE...     one file: one object; several: an array of objects

#include <iostream>
#include <vector>

#include "common/tool.h"
#include "info/artifact_info.h"

namespace {

struct Options {
  std::vector<std::string> inputs;  // files or scan folders, any format
  void validate() const {}          // CLI11 enforces at least one input
};

}  // namespace

int main(int argc, char** argv) {
  ts::app::Tool tool("info",
                     "Print a JSON summary of each artifact on stdout: one "
                     "object for one file, an array of objects (in argument "
                     "order) for several. The format is chosen by extension "
                     "(a folder is a scan log).");
  Options o;
  tool.cli()
      .add_option("inputs", o.inputs,
                  "Artifacts: .yaml .ot .bt .tfield .tum .txt .json .pcd "
                  ".ply .png .tif .csv, meshes (.obj .stl .off .dae .gltf "
                  ".glb .3ds .fbx, a .ply with faces) or a scan folder")
      ->required();
  return tool.main(
      argc, argv, [&] { o.validate(); },
      [&] { std::cout << ts::artifacts_info(o.inputs) << '\n'; });
}
