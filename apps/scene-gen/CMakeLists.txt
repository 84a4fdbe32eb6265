ts_tool(scene-gen ts_sim)
