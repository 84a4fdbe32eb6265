find_package(GTest REQUIRED)

# Test support: temp folders, data and tool paths through compile definitions.
add_library(ts_testing STATIC support/test_support.cpp)
target_include_directories(ts_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ts_testing PUBLIC GTest::gtest)
target_compile_definitions(ts_testing PUBLIC
  TS_TEST_DATA_DIR="${TS_TEST_DATA_DIR}"
  TS_TEST_BIN_DIR="${PROJECT_BINARY_DIR}/bin"
  TS_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(map)
add_subdirectory(field)
add_subdirectory(sim)
add_subdirectory(topo)
add_subdirectory(plan)
add_subdirectory(baseline)
add_subdirectory(camera)
add_subdirectory(recon)
add_subdirectory(eval)
add_subdirectory(explore)
add_subdirectory(tools)
add_subdirectory(workflow)

if(TS_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
