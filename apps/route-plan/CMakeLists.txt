ts_tool(route-plan ts_plan)
