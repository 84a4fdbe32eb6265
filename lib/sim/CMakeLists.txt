# Scene generation, mesh loading, depth ray casting, robot models.
ts_module(sim PUBLIC ts_core ts_io ts_map)
# scene-gen: procedural scenes and HouseExpo plans
target_sources(ts_sim PRIVATE scene_gen.cpp house_expo.cpp)
# scan-sim: Embree depth ray casting, noise, trajectories -> TUM RGB-D
target_sources(ts_sim PRIVATE depth_sim.cpp scan_sim.cpp)
