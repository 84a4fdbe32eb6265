# Tests of lib/eval and its tools.
ts_test(eval path_metrics_test.cpp ts_eval)
ts_test(eval coverage_test.cpp ts_eval ts_sim)
ts_test(eval observable_test.cpp ts_eval ts_plan)
ts_test(eval mesh_metrics_test.cpp ts_eval)
ts_test(eval timeline_csv_test.cpp ts_io)
ts_test(eval eval_tool_test.cpp ts_io nlohmann_json::nlohmann_json)
add_dependencies(test_eval_eval_tool scene-gen scan-sim map-build recon-fuse eval)
ts_test(eval skeleton_similarity_test.cpp ts_eval)
