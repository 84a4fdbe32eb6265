# Degenerate points, separatrices, the topology graph (topo-extract) and
# topological control of key frames (topo-simplify, §4.3).
ts_module(topo PUBLIC ts_core ts_io ts_field)
# topo-extract: detection, separatrix tracing, graph, repair, lfs
target_sources(ts_topo PRIVATE degenerate.cpp separatrix.cpp topo_graph.cpp)
# topo-simplify: moving and cancelling degenerate points
target_sources(ts_topo PRIVATE topo_simplify.cpp)
