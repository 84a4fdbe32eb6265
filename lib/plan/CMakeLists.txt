# Local and global planning: path advection, wedges, trisectors, docking,
# routing over the topology graph and termination (§4.2, §6).
ts_module(plan PUBLIC ts_core ts_io ts_map ts_topo
               PRIVATE OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)
# route-plan: minimum-cost spanning tree, accessibility, termination
target_sources(ts_plan PRIVATE route_plan.cpp)
# path-advect: RK4 pathlines, wedge stop, docking, collision handling
target_sources(ts_plan PRIVATE path_advect.cpp)
# transit: shortest drivable path to the route's target (explore's exit
# from an exhausted part of the scene)
target_sources(ts_plan PRIVATE transit.cpp)
# turn_rate: in-place turns and turn-rate limited timing of base paths
target_sources(ts_plan PRIVATE turn_rate.cpp)
# frontier: reachable floor bordering unknown space (honest termination)
target_sources(ts_plan PRIVATE frontier.cpp)
