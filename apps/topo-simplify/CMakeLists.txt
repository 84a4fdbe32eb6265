ts_tool(topo-simplify ts_topo)
