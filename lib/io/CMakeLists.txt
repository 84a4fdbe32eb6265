# Every file format, one file per format (docs/formats.md).
ts_module(io
  SOURCES tfield.cpp floor_map.cpp tum_trajectory.cpp camera_intrinsics.cpp
          depth_image.cpp point_cloud.cpp octomap_io.cpp format_table.cpp
          scan_log.cpp mesh_assimp.cpp mesh_write.cpp artifact_info.cpp
  PUBLIC ts_core
  PRIVATE ${OCTOMAP_LIBRARIES} opencv_core opencv_imgcodecs
          nlohmann_json::nlohmann_json)
target_include_directories(ts_io PUBLIC ${OCTOMAP_INCLUDE_DIRS})
