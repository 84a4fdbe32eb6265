ts_tool(render ts_map ts_io)
