#include "io/format_table.h"

#include <sys/stat.h>

#include "core/parse.h"

namespace ts {

const std::vector<FormatEntry>& format_table() {
  static const std::vector<FormatEntry> table = {
      {".tfield", FileFormat::kTensorField, "tensor field, 1..N frames"},
      {".vfield", FileFormat::kVectorField,
       "vector field, one frame (potential or gradient field)"},
      {".yaml", FileFormat::kFloorMap, "2D floor map (ROS map_server YAML)"},
      {".yml", FileFormat::kFloorMap, "2D floor map (ROS map_server YAML)"},
      {".ot", FileFormat::kOctree, "OctoMap occupancy tree (full log-odds)"},
      {".bt", FileFormat::kOctree, "OctoMap occupancy tree (binary)"},
      {".tum", FileFormat::kTrajectory, "TUM trajectory"},
      {".txt", FileFormat::kTrajectory, "TUM trajectory"},
      {".json", FileFormat::kJson, "JSON (camera intrinsics, topology, ...)"},
      {".pcd", FileFormat::kPointCloud, "point cloud (PCD)"},
      {".ply", FileFormat::kPointCloud,
       "point cloud (PLY; a PLY with faces is a mesh)"},
      {".png", FileFormat::kDepthImage, "16-bit depth image (PNG)"},
      {".tif", FileFormat::kDepthImage, "32-bit float depth image (TIFF)"},
      {".tiff", FileFormat::kDepthImage, "32-bit float depth image (TIFF)"},
      {".csv", FileFormat::kCsv,
       "CSV table (explore timeline, key-frame constraints)"},
      // Meshes: the formats assimp reads that scenes come in.
      {".obj", FileFormat::kMesh, "triangle mesh (Wavefront OBJ)"},
      {".stl", FileFormat::kMesh, "triangle mesh (STL)"},
      {".off", FileFormat::kMesh, "triangle mesh (OFF)"},
      {".dae", FileFormat::kMesh, "triangle mesh (COLLADA)"},
      {".gltf", FileFormat::kMesh, "triangle mesh (glTF)"},
      {".glb", FileFormat::kMesh, "triangle mesh (binary glTF)"},
      {".3ds", FileFormat::kMesh, "triangle mesh (3DS)"},
      {".fbx", FileFormat::kMesh, "triangle mesh (FBX)"},
  };
  return table;
}

FileFormat format_for_path(const std::string& path) {
  // A folder is a scan log whatever its name (a folder "scans.json" too).
  struct stat st {};
  if (!path.empty() && stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    return FileFormat::kScanFolder;
  const std::string ext = file_extension(path);
  for (const FormatEntry& e : format_table())
    if (ext == e.extension) return e.format;
  return FileFormat::kUnknown;
}

const char* format_name(FileFormat format) {
  // Stable names: they appear as "format" in the JSON summaries.
  switch (format) {
    case FileFormat::kTensorField:
      return "tensor_field";
    case FileFormat::kVectorField:
      return "vector_field";
    case FileFormat::kFloorMap:
      return "floor_map";
    case FileFormat::kOctree:
      return "octree";
    case FileFormat::kTrajectory:
      return "trajectory";
    case FileFormat::kJson:
      return "json";
    case FileFormat::kPointCloud:
      return "point_cloud";
    case FileFormat::kDepthImage:
      return "depth_image";
    case FileFormat::kScanFolder:
      return "scan_folder";
    case FileFormat::kCsv:
      return "csv";
    case FileFormat::kMesh:
      return "mesh";
    case FileFormat::kUnknown:
      break;
  }
  return "unknown";
}

}  // namespace ts
