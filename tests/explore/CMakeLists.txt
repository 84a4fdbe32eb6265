# Tests of lib/explore and its tools.
ts_shell_test(explore explore_cli_test.sh)
ts_shell_test(explore replay_test.sh)
ts_shell_test(explore interrupt_test.sh)
ts_test(explore explore_test.cpp ts_io nlohmann_json::nlohmann_json)
add_dependencies(test_explore_explore explore)
ts_test(explore run_folder_test.cpp ts_explore)
# The loop on the test scenes (issue 13), one ctest per scene, label loop.
add_executable(test_explore_loop loop_test.cpp)
target_link_libraries(test_explore_loop PRIVATE ts_testing GTest::gtest_main
                      ts_io nlohmann_json::nlohmann_json)
set_target_properties(test_explore_loop PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${PROJECT_BINARY_DIR}/tests)
add_dependencies(test_explore_loop explore scene-gen)
foreach(scene Small1 Small2 Small3 Medium7 Large3 HouseExpo)
  add_test(NAME explore/loop_${scene}
           COMMAND test_explore_loop --gtest_filter=Loop.${scene})
  set_tests_properties(explore/loop_${scene} PROPERTIES LABELS loop
                       TIMEOUT 1800)
endforeach()
