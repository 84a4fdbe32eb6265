# Scene generation, mesh loading, depth ray casting, robot models.
ts_module(sim PUBLIC ts_core ts_io ts_map)
# scene-gen: procedural scenes, HouseExpo plans and map_server maps
target_sources(ts_sim PRIVATE scene_gen.cpp house_expo.cpp floor_map_scene.cpp)
# explore --scene mesh without --start: floor, ground truth and start by
# ray casting
target_sources(ts_sim PRIVATE mesh_floor.cpp)
# scan-sim: Embree depth ray casting, noise, trajectories -> TUM RGB-D
target_sources(ts_sim PRIVATE depth_sim.cpp scan_sim.cpp)
# Embree 3 casts the depth rays (only depth_sim.cpp includes it); OpenMP
# renders the rows of a frame in parallel.
find_package(embree 3 REQUIRED)
target_link_libraries(ts_sim PRIVATE embree OpenMP::OpenMP_CXX)
target_link_libraries(ts_sim PRIVATE nlohmann_json::nlohmann_json)
# scene-gen: shared geometry, furniture and the scene assembly
target_sources(ts_sim PRIVATE scene_geometry.cpp furniture.cpp scene_build.cpp)
target_link_libraries(ts_sim PRIVATE opencv_core opencv_imgproc)
