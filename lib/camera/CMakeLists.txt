# The camera trajectory under the robot path (§5): arm workspace, candidate
# views, exact DP view selection, Hermite splines, rotation-minimising frames.
# ts_sim for interpolate_pose / frame_poses (robot path -> output frames).
ts_module(camera PUBLIC ts_core ts_io ts_map ts_plan ts_sim
                 PRIVATE OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)
target_sources(ts_camera PRIVATE traj_opt.cpp)
# eq. 8 by dynamic programming over candidate pairs (+ brute-force reference)
target_sources(ts_camera PRIVATE view_selection.cpp)
# Hermite segments and rotation-minimising frames (double reflection)
target_sources(ts_camera PRIVATE rmf.cpp)
# the arm workspace Psi: candidate pattern, membership, projection
target_sources(ts_camera PRIVATE workspace.cpp)
# the floor a base-fixed camera cannot see around the robot (explore's
# start zone)
target_sources(ts_camera PRIVATE blind_zone.cpp)
