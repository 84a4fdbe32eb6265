ts_tool(recon-fuse ts_recon ts_app_stages)
