ts_test(sim depth_sim_test.cpp ts_sim OpenMP::OpenMP_CXX)
ts_test(sim scan_sim_test.cpp ts_sim nlohmann_json::nlohmann_json)
ts_test(sim scene_gen_test.cpp ts_sim)
ts_test(sim house_expo_test.cpp ts_sim nlohmann_json::nlohmann_json)
