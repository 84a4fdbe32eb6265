ts_tool(info ts_io ts_info)
