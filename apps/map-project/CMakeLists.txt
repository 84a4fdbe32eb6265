ts_tool(map-project ts_map ts_io)
