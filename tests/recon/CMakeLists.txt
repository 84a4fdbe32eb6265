# Tests of lib/recon and its tools.
# Open3D directly too: the stock ScalableTSDFVolume is the reference.
find_package(Open3D REQUIRED)
ts_test(recon tsdf_fusion_test.cpp ts_recon ts_sim ts_eval Open3D::Open3D)
