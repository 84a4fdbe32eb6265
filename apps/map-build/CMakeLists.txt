ts_tool(map-build ts_map ts_io)
