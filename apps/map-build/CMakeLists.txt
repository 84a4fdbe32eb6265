ts_tool(map-build ts_map ts_io ts_app_stages)
