# Every file format, one file per format (docs/formats.md).
ts_module(io
  SOURCES tfield.cpp floor_map.cpp image_guard.cpp tum_trajectory.cpp camera_intrinsics.cpp
          depth_image.cpp point_cloud.cpp octomap_io.cpp format_table.cpp
          scan_log.cpp mesh_assimp.cpp mesh_check.cpp mesh_write.cpp
          scene_info.cpp house_expo.cpp
          camera_profile.cpp robot_profile.cpp scan_log_write.cpp
  PUBLIC ts_core
  PRIVATE ${OCTOMAP_LIBRARIES} opencv_core opencv_imgcodecs
          nlohmann_json::nlohmann_json)
target_include_directories(ts_io PUBLIC ${OCTOMAP_INCLUDE_DIRS})
# Meshes are read through assimp (mesh_assimp.cpp); built-in camera and
# robot profiles are found in the source tree's data/ (camera_profile.cpp).
find_package(assimp REQUIRED)
target_link_libraries(ts_io PRIVATE assimp::assimp)
target_compile_definitions(ts_io PRIVATE TS_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# key-frame constraints CSV (field-build --constraints)
target_sources(ts_io PRIVATE constraints_csv.cpp)
# topology graphs, topo.json (topo-extract; info-gain adds the gains)
target_sources(ts_io PRIVATE topology_json.cpp)
# topo-simplify's report (operations done and refused, counts)
target_sources(ts_io PRIVATE simplify_report.cpp)
# route-plan's route.json
target_sources(ts_io PRIVATE route_json.cpp)
# path-advect's events.json
target_sources(ts_io PRIVATE path_events_json.cpp)
# explore run timelines, timeline.csv (explore writes, eval reads)
target_sources(ts_io PRIVATE timeline_csv.cpp)
# traj-opt's report (energies, selected views, limits, measured speeds)
target_sources(ts_io PRIVATE traj_opt_report.cpp)
