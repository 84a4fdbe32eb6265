# Helpers shared by every module, tool and test.

# ts_module(<name> [SOURCES ...] [PUBLIC ...] [PRIVATE ...])
# One static library per module of docs/design.md §2; headers are included as
# "<module>/<file>.h" from lib/. More sources may be added afterwards with
# target_sources(ts_<name> PRIVATE ...), one line per component.
function(ts_module name)
  cmake_parse_arguments(M "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(ts_${name} STATIC ${M_SOURCES})
  target_include_directories(ts_${name} PUBLIC ${PROJECT_SOURCE_DIR}/lib)
  target_link_libraries(ts_${name} PUBLIC ${M_PUBLIC} PRIVATE ${M_PRIVATE})
  target_compile_definitions(ts_${name} PRIVATE
    TS_VERSION="${PROJECT_VERSION}")
  add_library(tensorscan::${name} ALIAS ts_${name})
endfunction()

# ts_tool(<tool> <libraries...>): apps/<tool>/main.cpp -> build/bin/<tool>.
function(ts_tool tool)
  add_executable(${tool} main.cpp)
  target_link_libraries(${tool} PRIVATE ts_app ${ARGN})
endfunction()

# ts_test(<module> <file_test.cpp> [libraries...]): one GoogleTest binary,
# registered with ctest as <module>/<name> so `ctest -R <module>/` works.
function(ts_test module file)
  get_filename_component(stem ${file} NAME_WE)
  string(REGEX REPLACE "_test$" "" short ${stem})
  set(target test_${module}_${short})
  add_executable(${target} ${file})
  target_link_libraries(${target} PRIVATE ts_testing GTest::gtest_main ${ARGN})
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY
    ${PROJECT_BINARY_DIR}/tests)
  add_test(NAME ${module}/${short} COMMAND ${target})
endfunction()

# ts_shell_test(<module> <script.sh>): an end-to-end test of the real binaries.
function(ts_shell_test module script)
  get_filename_component(stem ${script} NAME_WE)
  string(REGEX REPLACE "_test$" "" short ${stem})
  add_test(NAME ${module}/${short}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script})
  set_tests_properties(${module}/${short} PROPERTIES ENVIRONMENT
    "TS_BIN=${PROJECT_BINARY_DIR}/bin;TS_DATA=${TS_TEST_DATA_DIR};TS_SOURCE=${PROJECT_SOURCE_DIR};TS_LIB_SH=${PROJECT_SOURCE_DIR}/tests/e2e/lib.sh")
endfunction()
