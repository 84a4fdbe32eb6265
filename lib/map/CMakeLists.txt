# OctoMap building, floor projection (later: boundary, entropy, info gain).
ts_module(map
  SOURCES map_build.cpp scan_insertion.cpp floor_projection.cpp render_map.cpp
  PUBLIC ts_core ts_io ${OCTOMAP_LIBRARIES}
  PRIVATE ts_info OpenMP::OpenMP_CXX opencv_core opencv_imgcodecs
          nlohmann_json::nlohmann_json)
# the topology layer of render (topo.json): OpenCV drawing
target_sources(ts_map PRIVATE render_topology.cpp)
target_link_libraries(ts_map PRIVATE opencv_imgproc)
# info-gain: entropy volume and view quality (dense voxel copy, ray marching)
target_sources(ts_map PRIVATE view_quality.cpp)
# info-gain: per-sample and per-edge gains of the topology graph
target_sources(ts_map PRIVATE info_gain.cpp)
# map-project --floor auto: RANSAC floor plane (PCL only inside
# floor_estimate.cpp). Debian's PCLConfig.cmake drags in VTK (see lib/eval),
# so the two libraries are found directly.
target_sources(ts_map PRIVATE floor_estimate.cpp)
find_path(TS_PCL_INCLUDE_DIR pcl/sample_consensus/ransac.h
          PATH_SUFFIXES pcl-1.13 REQUIRED)
foreach(component common sample_consensus)
  find_library(TS_PCL_${component} pcl_${component} REQUIRED)
  target_link_libraries(ts_map PRIVATE ${TS_PCL_${component}})
endforeach()
find_package(Boost REQUIRED)
target_include_directories(ts_map SYSTEM PRIVATE ${TS_PCL_INCLUDE_DIR})
target_link_libraries(ts_map PRIVATE Boost::headers)
