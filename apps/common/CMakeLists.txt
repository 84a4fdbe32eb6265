# The frame every tool shares (options, error boundary, provenance).
add_library(ts_app STATIC tool.cpp)
target_include_directories(ts_app PUBLIC ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(ts_app PUBLIC ts_core CLI11::CLI11)
