ts_tool(field-build ts_field)
