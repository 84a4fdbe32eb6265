ts_tool(explore ts_explore ts_app_stages)
