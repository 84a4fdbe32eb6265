ts_test(topo degenerate_test.cpp ts_topo)
ts_test(topo topo_graph_test.cpp ts_topo)
