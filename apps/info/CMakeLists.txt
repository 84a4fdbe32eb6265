ts_tool(info ts_io)
