# Tests of lib/plan and its tools.
ts_test(plan route_plan_test.cpp ts_plan)
ts_shell_test(plan route_plan_cli_test.sh)
ts_test(plan path_advect_test.cpp ts_plan ts_field ts_sim)
ts_shell_test(plan path_advect_cli_test.sh)
ts_test(plan path_events_json_test.cpp ts_io)
ts_test(plan path_advect_tool_test.cpp ts_plan ts_field nlohmann_json::nlohmann_json)
add_dependencies(test_plan_path_advect_tool path-advect)
