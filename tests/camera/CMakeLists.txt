# Tests of lib/camera and its tools.
ts_test(camera view_selection_test.cpp ts_camera)
ts_test(camera rmf_test.cpp ts_camera)
ts_test(camera blind_zone_test.cpp ts_camera)
ts_test(camera traj_opt_test.cpp ts_camera)
target_include_directories(test_camera_traj_opt PRIVATE ${PROJECT_SOURCE_DIR}/tests)
ts_test(camera traj_opt_tool_test.cpp ts_camera nlohmann_json::nlohmann_json)
target_include_directories(test_camera_traj_opt_tool PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(test_camera_traj_opt_tool traj-opt)
