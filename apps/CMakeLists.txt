add_subdirectory(common)
# One folder per tool; each holds only main.cpp (options -> one library call).
foreach(tool map-build map-project info render field-build field-interp
             scene-gen scan-sim topo-extract topo-simplify info-gain
             route-plan path-advect traj-opt recon-fuse eval explore
             topo-conformity)
  add_subdirectory(${tool})
endforeach()
