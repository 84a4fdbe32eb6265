# TSDF fusion of depth scans and mesh extraction (Open3D voxel hashing).
ts_module(recon PUBLIC ts_core ts_io PRIVATE nlohmann_json::nlohmann_json)
target_sources(ts_recon PRIVATE tsdf_fusion.cpp)
# Debian's libopen3d-dev (0.16): Open3D::Open3D, headers only in tsdf_fusion.cpp.
find_package(Open3D REQUIRED)
target_link_libraries(ts_recon PRIVATE Open3D::Open3D)
target_link_libraries(ts_recon PRIVATE OpenMP::OpenMP_CXX)
