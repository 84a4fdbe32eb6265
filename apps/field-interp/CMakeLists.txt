ts_tool(field-interp ts_field)
