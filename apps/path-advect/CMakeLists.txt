ts_tool(path-advect ts_plan)
