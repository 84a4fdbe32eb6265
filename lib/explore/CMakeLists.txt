# The closed loop (Algorithm 1) composed from all modules above.
ts_module(explore PUBLIC ts_core ts_io ts_map ts_field ts_topo ts_plan ts_baseline
                  ts_camera ts_sim ts_recon ts_eval
                  PRIVATE OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)
target_sources(ts_explore PRIVATE explore.cpp)
# the run folder and the step log (written whole, renamed into place)
target_sources(ts_explore PRIVATE run_folder.cpp step_log.cpp)
# the stages' state: info gain + routing, traj-opt, TSDF + coverage
target_sources(ts_explore PRIVATE explore_gain.cpp explore_camera.cpp
                                  explore_stages.cpp)
# summary.png and coverage.png (OpenCV drawing)
target_sources(ts_explore PRIVATE explore_pictures.cpp)
target_link_libraries(ts_explore PRIVATE opencv_core opencv_imgproc)
