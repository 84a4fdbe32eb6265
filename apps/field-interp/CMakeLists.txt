ts_tool(field-interp ts_field ts_app_stages)
