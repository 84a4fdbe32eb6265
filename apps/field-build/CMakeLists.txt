ts_tool(field-build ts_field ts_app_stages)
