# Baseline planners for the comparisons of the paper's evaluation (issue 16,
# design.md §7): the same loop (robot, sensor, OctoMap, camera optimisation,
# budgets) with only the choice of the robot's path replaced.
ts_module(baseline PUBLIC ts_core ts_io ts_map ts_plan)
# the planner interface and the factory (explore --planner)
target_sources(ts_baseline PRIVATE planner.cpp)
# frontier exploration (Yamauchi 1997; ROS explore_lite)
target_sources(ts_baseline PRIVATE frontier_planner.cpp)
