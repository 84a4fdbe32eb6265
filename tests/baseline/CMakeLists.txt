# Tests of lib/baseline (issue 16): each planner's rules on small synthetic
# maps, and the loop with each planner on a generated `small` scene.
ts_test(baseline frontier_planner_test.cpp ts_baseline)
ts_shell_test(baseline planner_cli_test.sh)
# The loop with each baseline on `small` seed 1: two runs in parallel
# (deterministic, byte-identical), strict coverage >= 90 %, no collision.
# About 2.5 min each on this 2-core machine: label loop.
add_executable(test_baseline_loop baseline_loop_test.cpp)
target_link_libraries(test_baseline_loop PRIVATE ts_testing GTest::gtest_main
                      ts_io nlohmann_json::nlohmann_json)
set_target_properties(test_baseline_loop PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${PROJECT_BINARY_DIR}/tests)
add_dependencies(test_baseline_loop explore)
foreach(planner Frontier Harmonic Potential Nbv)
  add_test(NAME baseline/loop_${planner}
           COMMAND test_baseline_loop --gtest_filter=BaselineLoop.${planner})
  set_tests_properties(baseline/loop_${planner} PROPERTIES LABELS loop
                       TIMEOUT 1200)
endforeach()
ts_test(baseline harmonic_planner_test.cpp ts_baseline)
ts_test(baseline potential_planner_test.cpp ts_baseline)
ts_test(baseline nbv_planner_test.cpp ts_baseline)
