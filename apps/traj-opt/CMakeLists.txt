ts_tool(traj-opt ts_camera ts_app_stages)
