# OctoMap building, floor projection (later: boundary, entropy, info gain).
ts_module(map
  SOURCES map_build.cpp scan_insertion.cpp floor_projection.cpp render_map.cpp
  PUBLIC ts_core ts_io ${OCTOMAP_LIBRARIES}
  PRIVATE OpenMP::OpenMP_CXX opencv_core opencv_imgcodecs
          nlohmann_json::nlohmann_json)
