ts_tool(topo-extract ts_topo ts_app_stages)
