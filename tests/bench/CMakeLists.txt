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
add_executable(bench_field_interp field_interp_bench.cpp)
# FFTW directly too, for the transform floor (BM_TransformFloor).
find_package(PkgConfig REQUIRED)
pkg_check_modules(BENCH_FFTW3 REQUIRED IMPORTED_TARGET fftw3)
target_link_libraries(bench_field_interp PRIVATE ts_field benchmark::benchmark
                      PkgConfig::BENCH_FFTW3)
set_target_properties(bench_field_interp PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${PROJECT_BINARY_DIR}/bench)
add_executable(bench_scan_sim scan_sim_bench.cpp)
target_link_libraries(bench_scan_sim PRIVATE ts_sim ts_testing OpenMP::OpenMP_CXX
                      benchmark::benchmark)
set_target_properties(bench_scan_sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${PROJECT_BINARY_DIR}/bench)
add_executable(bench_field_build field_build_bench.cpp)
target_include_directories(bench_field_build PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_field_build PRIVATE ts_field OpenMP::OpenMP_CXX
                      benchmark::benchmark)
set_target_properties(bench_field_build PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${PROJECT_BINARY_DIR}/bench)
add_executable(bench_topo_extract topo_extract_bench.cpp)
target_link_libraries(bench_topo_extract PRIVATE ts_topo benchmark::benchmark)
set_target_properties(bench_topo_extract PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${PROJECT_BINARY_DIR}/bench)
add_executable(bench_topo_simplify topo_simplify_bench.cpp)
target_include_directories(bench_topo_simplify PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_topo_simplify PRIVATE ts_topo ts_field benchmark::benchmark)
set_target_properties(bench_topo_simplify PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${PROJECT_BINARY_DIR}/bench)
add_executable(bench_info_gain info_gain_bench.cpp)
target_link_libraries(bench_info_gain PRIVATE ts_map ts_sim benchmark::benchmark)
set_target_properties(bench_info_gain PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${PROJECT_BINARY_DIR}/bench)
add_executable(bench_traj_opt traj_opt_bench.cpp)
target_link_libraries(bench_traj_opt PRIVATE ts_camera ts_sim benchmark::benchmark)
set_target_properties(bench_traj_opt PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${PROJECT_BINARY_DIR}/bench)
add_executable(bench_route_plan route_plan_bench.cpp)
target_include_directories(bench_route_plan PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_route_plan PRIVATE ts_plan benchmark::benchmark)
set_target_properties(bench_route_plan PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${PROJECT_BINARY_DIR}/bench)
add_executable(bench_path_advect path_advect_bench.cpp)
target_link_libraries(bench_path_advect PRIVATE ts_plan ts_field ts_sim ts_testing
                      benchmark::benchmark)
set_target_properties(bench_path_advect PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${PROJECT_BINARY_DIR}/bench)
add_executable(bench_tsdf_fusion tsdf_fusion_bench.cpp)
# Open3D directly too, for the stock integration (BM_Open3DStockIntegrate).
find_package(Open3D REQUIRED)
target_link_libraries(bench_tsdf_fusion PRIVATE ts_recon ts_sim ts_testing
                      Open3D::Open3D benchmark::benchmark)
set_target_properties(bench_tsdf_fusion PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${PROJECT_BINARY_DIR}/bench)
add_executable(bench_coverage coverage_bench.cpp)
target_link_libraries(bench_coverage PRIVATE ts_eval ts_sim OpenMP::OpenMP_CXX
                      benchmark::benchmark)
set_target_properties(bench_coverage PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${PROJECT_BINARY_DIR}/bench)
