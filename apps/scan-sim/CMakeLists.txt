ts_tool(scan-sim ts_sim)
