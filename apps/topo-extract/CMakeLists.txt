ts_tool(topo-extract ts_topo)
