ts_tool(recon-fuse ts_recon)
