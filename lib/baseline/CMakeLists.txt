# Baseline planners for the comparisons of the paper's evaluation (issue 16,
# design.md §7): the same loop (robot, sensor, OctoMap, camera optimisation,
# budgets) with only the choice of the robot's path replaced.
ts_module(baseline PUBLIC ts_core ts_io ts_map ts_plan PRIVATE ts_field)
# the planner interface and the factory (explore --planner)
target_sources(ts_baseline PRIVATE planner.cpp)
# frontier exploration (Yamauchi 1997; ROS explore_lite)
target_sources(ts_baseline PRIVATE frontier_planner.cpp)
# potential field with random-walk escapes (Khatib 1986)
target_sources(ts_baseline PRIVATE potential_planner.cpp)
# receding-horizon next-best-view RRT (Bircher et al. 2016; nbvplanner)
target_sources(ts_baseline PRIVATE nbv_planner.cpp)
# harmonic potential exploration (Shade & Newman 2011): the Laplace solve
# (CHOLMOD) is lib/field's solve_laplace_dirichlet, which the gradient
# field of field-build --kind gradient shares
target_sources(ts_baseline PRIVATE harmonic_planner.cpp)
