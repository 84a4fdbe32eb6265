ts_tool(topo-conformity ts_eval)
