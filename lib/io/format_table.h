#pragma once
// The one table that maps file extensions (and folders) to formats. Tools
// that accept "any artifact" (info, render) dispatch through it.

#include <string>
#include <vector>

namespace ts {

enum class FileFormat {
  kUnknown,
  kTensorField,  // .tfield
  kVectorField,  // .vfield (field-build --kind potential|gradient)
  kFloorMap,     // .yaml / .yml (map_server)
  kOctree,       // .ot / .bt
  kTrajectory,   // .tum / .txt (TUM)
  kJson,         // .json (camera intrinsics; later topology, routes ...)
  kPointCloud,   // .pcd / .ply
  kDepthImage,   // .png (16-bit depth), .tif/.tiff (float metres)
  kScanFolder,   // a folder of logged scans
  kCsv,          // .csv (explore timelines, key-frame constraints)
  kMesh,         // .obj .stl .off .dae .gltf .glb .3ds .fbx (assimp); a .ply
                 // with faces is told from a point cloud by its header
};

struct FormatEntry {
  const char* extension;  // lower case, with the dot
  FileFormat format;
  const char* description;
};

// Every known extension, for --help texts and docs.
const std::vector<FormatEntry>& format_table();

// Folder -> kScanFolder; otherwise by extension; kUnknown if none matches.
FileFormat format_for_path(const std::string& path);

// A stable snake_case name ("tensor_field", "vector_field", "floor_map", "octree",
// "trajectory", "json", "point_cloud", "depth_image", "scan_folder",
// "csv", "mesh", "unknown"): the "format" key of the JSON summaries.
const char* format_name(FileFormat format);

}  // namespace ts
