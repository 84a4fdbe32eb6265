#include "io/format_table.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "support/test_support.h"

namespace ts {
namespace {

TEST(FormatTable, EveryExtensionMapsToItsFormat) {
  const std::vector<std::pair<std::string, FileFormat>> cases = {
      {"key.tfield", FileFormat::kTensorField},
      {"gf.vfield", FileFormat::kVectorField},
      {"floor.yaml", FileFormat::kFloorMap},
      {"floor.yml", FileFormat::kFloorMap},
      {"map.ot", FileFormat::kOctree},
      {"map.bt", FileFormat::kOctree},
      {"path.tum", FileFormat::kTrajectory},
      {"groundtruth.txt", FileFormat::kTrajectory},
      {"intrinsics.json", FileFormat::kJson},
      {"cloud.pcd", FileFormat::kPointCloud},
      {"mesh.ply", FileFormat::kPointCloud},
      {"depth/0001.png", FileFormat::kDepthImage},
      {"depth/1305031102.175304.tiff", FileFormat::kDepthImage},
      {"depth/0001.TIF", FileFormat::kDepthImage},
      {"run/timeline.csv", FileFormat::kCsv},
      {"scene.obj", FileFormat::kMesh},
      {"part.STL", FileFormat::kMesh},
      {"house.glb", FileFormat::kMesh},
      {"dir.v2/FLOOR.YAML", FileFormat::kFloorMap},  // case-insensitive
      {"floor.pgm", FileFormat::kUnknown},
      {"notes.md", FileFormat::kUnknown},
      {"dir.tfield/noext", FileFormat::kUnknown},
      {"", FileFormat::kUnknown},
  };
  for (const auto& [path, format] : cases) {
    EXPECT_EQ(format_for_path(path), format) << path;
  }
  // The table lists exactly these extensions, once each.
  std::set<std::string> extensions;
  for (const FormatEntry& e : format_table()) {
    EXPECT_TRUE(extensions.insert(e.extension).second) << e.extension;
    EXPECT_EQ(format_for_path(std::string("x") + e.extension), e.format);
    EXPECT_NE(std::string(e.description), "");
  }
  EXPECT_EQ(extensions,
            (std::set<std::string>{
                ".tfield", ".vfield", ".yaml", ".yml", ".ot",  ".bt",
                ".tum",    ".txt",    ".json", ".pcd", ".ply", ".png",
                ".tif",    ".tiff",   ".csv",  ".obj", ".stl", ".off",
                ".dae",    ".gltf",   ".glb",  ".3ds", ".fbx"}));
}

TEST(FormatTable, FoldersAreScanLogs) {
  testing::TempDir dir;
  EXPECT_EQ(format_for_path(dir.path()), FileFormat::kScanFolder);
  // A folder is a scan log whatever its name says.
  const std::string odd = dir.file("scans.json");
  testing::run("mkdir " + testing::quote(odd));
  EXPECT_EQ(format_for_path(odd), FileFormat::kScanFolder);
  // A file of that name is judged by its extension.
  testing::write_file(dir.file("cam.json"), "{}");
  EXPECT_EQ(format_for_path(dir.file("cam.json")), FileFormat::kJson);
}

TEST(FormatTable, NamesAreDistinct) {
  const FileFormat all[] = {FileFormat::kUnknown,    FileFormat::kTensorField,
                            FileFormat::kFloorMap,   FileFormat::kOctree,
                            FileFormat::kTrajectory, FileFormat::kJson,
                            FileFormat::kPointCloud, FileFormat::kDepthImage,
                            FileFormat::kScanFolder, FileFormat::kCsv,
                            FileFormat::kMesh};
  std::set<std::string> names;
  for (FileFormat f : all) names.insert(format_name(f));
  EXPECT_EQ(names.size(), 11u);
  EXPECT_EQ(std::string(format_name(FileFormat::kMesh)), "mesh");
  EXPECT_EQ(std::string(format_name(FileFormat::kUnknown)), "unknown");
  EXPECT_EQ(std::string(format_name(FileFormat::kFloorMap)), "floor_map");
  EXPECT_EQ(std::string(format_name(FileFormat::kTensorField)), "tensor_field");
}

}  // namespace
}  // namespace ts
