ts_tool(traj-opt ts_camera)
