# OctoMap building, floor projection (later: boundary, entropy, info gain).
ts_module(map
  SOURCES map_build.cpp scan_insertion.cpp floor_projection.cpp render_map.cpp
  PUBLIC ts_core ts_io ${OCTOMAP_LIBRARIES}
  PRIVATE OpenMP::OpenMP_CXX opencv_core opencv_imgcodecs
          nlohmann_json::nlohmann_json)
# the topology layer of render (topo.json): OpenCV drawing
target_sources(ts_map PRIVATE render_topology.cpp)
target_link_libraries(ts_map PRIVATE opencv_imgproc)
# info-gain: entropy volume and view quality (dense voxel copy, ray marching)
target_sources(ts_map PRIVATE view_quality.cpp)
# info-gain: per-sample and per-edge gains of the topology graph
target_sources(ts_map PRIVATE info_gain.cpp)
