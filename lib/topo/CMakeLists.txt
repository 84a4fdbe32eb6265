# Degenerate points, separatrices, the topology graph (topo-extract) and
# topological control of key frames (topo-simplify, §4.3).
ts_module(topo PUBLIC ts_core ts_io ts_field)
# topo-extract: detection, separatrix tracing, graph, repair, lfs
target_sources(ts_topo PRIVATE degenerate.cpp separatrix.cpp topo_graph.cpp)
# topo-extract of a .vfield: critical points and saddle separatrices
target_sources(ts_topo PRIVATE vector_topology.cpp)
# topo-extract: free space of the floor map (distance, shortest paths,
# medial axis by OpenCV's distance transform and ximgproc thinning)
target_sources(ts_topo PRIVATE free_space.cpp)
target_link_libraries(ts_topo PRIVATE opencv_core opencv_imgproc opencv_ximgproc)
# topo-simplify: moving and cancelling degenerate points
target_sources(ts_topo PRIVATE topo_simplify.cpp)
# topo-simplify: local field edits (Laplacian fill, move, cancel, verify)
target_sources(ts_topo PRIVATE field_edit.cpp)
