# The frame every tool shares (options, error boundary, provenance).
add_library(ts_app STATIC tool.cpp)
target_include_directories(ts_app PUBLIC ${PROJECT_SOURCE_DIR}/apps)
# TBB: the tools cap its threads (Embree, Open3D and OpenCV run on it) at
# OMP_NUM_THREADS, like OpenMP's (tool.cpp).
find_package(TBB REQUIRED)
target_link_libraries(ts_app PUBLIC ts_core CLI11::CLI11 PRIVATE TBB::tbb)
# The stage options registered once for the stage tools and explore
# (stage_options.h).
add_library(ts_app_stages STATIC stage_options.cpp)
target_link_libraries(ts_app_stages PUBLIC ts_app ts_field ts_topo ts_map ts_recon
  ts_plan ts_camera)
