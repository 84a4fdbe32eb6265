ts_tool(path-advect ts_plan ts_app_stages)
