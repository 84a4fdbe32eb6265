ts_test(topo degenerate_test.cpp ts_topo)
ts_test(topo topo_graph_test.cpp ts_topo)
ts_test(topo topology_json_test.cpp ts_io nlohmann_json::nlohmann_json)
