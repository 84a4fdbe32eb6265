ts_tool(topo-simplify ts_topo ts_app_stages)
