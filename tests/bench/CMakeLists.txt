add_executable(bench_map_project map_project_bench.cpp)
target_link_libraries(bench_map_project PRIVATE ts_map ts_testing
                      benchmark::benchmark)
set_target_properties(bench_map_project PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${PROJECT_BINARY_DIR}/bench)
add_executable(bench_map_build map_build_bench.cpp)
target_link_libraries(bench_map_build PRIVATE ts_map ts_testing
                      benchmark::benchmark)
set_target_properties(bench_map_build PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${PROJECT_BINARY_DIR}/bench)
