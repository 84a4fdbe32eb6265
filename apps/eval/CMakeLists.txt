ts_tool(eval ts_eval)
