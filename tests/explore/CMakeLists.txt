# Tests of lib/explore and its tools.
ts_shell_test(explore explore_cli_test.sh)
ts_shell_test(explore replay_test.sh)
ts_test(explore explore_test.cpp ts_io nlohmann_json::nlohmann_json)
add_dependencies(test_explore_explore explore)
ts_test(explore run_folder_test.cpp ts_explore)
