# libFuzzer harnesses, one per reader (docs/fuzzing.md). Built only with
# -DTS_FUZZ=ON in a clang tree of its own (scripts/fuzz: build-fuzz/); the
# libraries get -fsanitize=fuzzer-no-link,address,undefined from the top
# CMakeLists, the harnesses link libFuzzer's main. Binaries: <build>/fuzz/.

set(TS_FUZZ_HARNESSES
  tfield floor_map tum scan_index intrinsics camera_profile robot_profile
  topology_json route_json path_events_json scene_json metrics_json
  house_expo constraints_csv timeline_csv depth_image pcd ply octree mesh mesh_other)

# The reader table (fuzz_readers.cpp), shared with tests/io's regression
# test of the saved findings.
add_library(ts_fuzz_readers STATIC fuzz_readers.cpp)
target_link_libraries(ts_fuzz_readers PUBLIC ts_io ts_info ${OCTOMAP_LIBRARIES})

foreach(h ${TS_FUZZ_HARNESSES})
  add_executable(fuzz_${h} harness.cpp)
  target_compile_definitions(fuzz_${h} PRIVATE TS_FUZZ_READER="${h}")
  target_link_libraries(fuzz_${h} PRIVATE ts_fuzz_readers)
  target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${h} PROPERTIES RUNTIME_OUTPUT_DIRECTORY
    ${PROJECT_BINARY_DIR}/fuzz)
endforeach()

# The seed corpora, written at build time into <build>/fuzz/seeds/<harness>/
# from the repository's real files and the project's writers.
add_executable(fuzz_make_seeds make_seeds.cpp)
# assimp's exporters write the seeds of the formats we do not write.
find_package(assimp REQUIRED)
target_link_libraries(fuzz_make_seeds PRIVATE ts_io ts_info ${OCTOMAP_LIBRARIES}
  assimp::assimp)
target_compile_definitions(fuzz_make_seeds PRIVATE
  TS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(fuzz_make_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY
  ${PROJECT_BINARY_DIR}/fuzz)
add_custom_target(fuzz_seeds ALL
  COMMAND fuzz_make_seeds ${PROJECT_BINARY_DIR}/fuzz/seeds
  DEPENDS fuzz_make_seeds
  COMMENT "fuzz seed corpora")
string(REPLACE ";" " " TS_FUZZ_HARNESS_LIST "${TS_FUZZ_HARNESSES}")
file(WRITE ${PROJECT_BINARY_DIR}/fuzz/harnesses.txt "${TS_FUZZ_HARNESS_LIST}\n")
