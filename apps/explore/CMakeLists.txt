ts_tool(explore ts_explore)
