# Metrics of a run (§7.1): coverage, smoothness, travel, reconstruction.
ts_module(eval PUBLIC ts_core ts_io ts_map PRIVATE nlohmann_json::nlohmann_json)
target_sources(ts_eval PRIVATE metrics.cpp)
# area-uniform mesh samples, ground-truth surface voxels and coverage
target_sources(ts_eval PRIVATE surface_samples.cpp coverage.cpp)
# which ground-truth voxels the robot's camera can see (Embree rays of sim,
# the robot's reachable floor of plan)
target_sources(ts_eval PRIVATE observable.cpp)
target_link_libraries(ts_eval PRIVATE ts_sim ts_plan)
# path metrics: travel, time, mean absolute angular acceleration
target_sources(ts_eval PRIVATE path_metrics.cpp)
# topological conformity: pruned medial axis, skeleton path similarity
# (Bai & Latecki 2008), Hungarian assignment (topo-conformity)
target_sources(ts_eval PRIVATE skeleton_similarity.cpp)
target_link_libraries(ts_eval PRIVATE ts_topo)
# mesh accuracy / completeness (nanoflann k-d tree, exact triangle distance)
target_sources(ts_eval PRIVATE mesh_metrics.cpp)
find_package(nanoflann REQUIRED)
target_link_libraries(ts_eval PRIVATE nanoflann::nanoflann OpenMP::OpenMP_CXX)
# frame-to-model ICP RMSE (PCL registration; PCL only inside icp_rmse.cpp)
target_sources(ts_eval PRIVATE icp_rmse.cpp)
# Debian's PCLConfig.cmake drags in VTK, whose config fails without MPI's C
# language; the four libraries ICP needs are found directly instead.
find_path(TS_PCL_INCLUDE_DIR pcl/registration/icp.h PATH_SUFFIXES pcl-1.13
          REQUIRED)
foreach(component common kdtree search sample_consensus registration)
  find_library(TS_PCL_${component} pcl_${component} REQUIRED)
  target_link_libraries(ts_eval PRIVATE ${TS_PCL_${component}})
endforeach()
find_package(Boost REQUIRED)
target_include_directories(ts_eval SYSTEM PRIVATE ${TS_PCL_INCLUDE_DIR})
# GCC 12 flags Eigen's SSE loads inside PCL's SVD estimation (not our code).
set_source_files_properties(icp_rmse.cpp PROPERTIES COMPILE_OPTIONS
                            -Wno-array-bounds)
target_link_libraries(ts_eval PRIVATE Boost::headers)
