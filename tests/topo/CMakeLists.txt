ts_test(topo degenerate_test.cpp ts_topo)
ts_test(topo topo_graph_test.cpp ts_topo nlohmann_json::nlohmann_json)
ts_test(topo topo_simplify_test.cpp ts_topo nlohmann_json::nlohmann_json)
target_include_directories(test_topo_topo_simplify PRIVATE ${PROJECT_SOURCE_DIR}/tests)
ts_test(topo topology_json_test.cpp ts_io nlohmann_json::nlohmann_json)
ts_test(topo rotation_test.cpp ts_topo)
# One end-to-end run of the tools on a turned room.
add_dependencies(test_topo_rotation field-build topo-extract)
ts_test(topo vector_topology_test.cpp ts_topo)
