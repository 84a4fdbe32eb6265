ts_tool(info ts_map ts_io)
