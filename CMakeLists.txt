cmake_minimum_required(VERSION 3.16)
project(tensorscan VERSION 0.1.0 LANGUAGES CXX)

# Tensor-field guided autonomous reconstruction (Xu et al. 2017).
# Build:  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build -j2
# Every tool lands in build/bin/<tool>; scripts, Makefiles and tests rely on it.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# ccache speeds up rebuilds when present; it is never required.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# The data the tests, benchmarks and examples read is part of the checkout
# (tests/data/, each real set with its source and licence): a clone is
# complete, nothing outside the source tree is read at build or test time.
set(TS_TEST_DATA_DIR "${PROJECT_SOURCE_DIR}/tests/data")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(octomap REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)

include(cmake/tensorscan.cmake)

# libFuzzer harnesses of every reader (fuzz/, docs/fuzzing.md), into
# <build>/fuzz/. Needs clang; use a tree of its own (scripts/fuzz uses
# build-fuzz/): every library is instrumented for coverage and built with
# AddressSanitizer and UBSan, which a normal build must not be.
option(TS_FUZZ "Build the libFuzzer harnesses (clang only)" OFF)
if(TS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TS_FUZZ=ON needs clang (CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined
                      -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(lib)
add_subdirectory(apps)

option(TS_BUILD_TESTS "Build the tests" ON)
option(TS_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)
if(TS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TS_FUZZ)
  add_subdirectory(fuzz)
endif()
