ts_tool(info-gain ts_map)
