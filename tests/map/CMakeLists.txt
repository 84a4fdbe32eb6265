ts_test(map floor_projection_test.cpp ts_map)
ts_test(map map_build_test.cpp ts_map nlohmann_json::nlohmann_json)
ts_test(map scan_insertion_test.cpp ts_map ts_io)
