# Constraint sampling, basis tensors, RBF blending (key frames, §4.1) and the
# space-time interpolation between key frames (eq. 4-5).
ts_module(field PUBLIC ts_core ts_io PRIVATE ts_info)
# key frames (field-build): constraint sampling, tangents, Gaussian blend
target_sources(ts_field PRIVATE key_frame.cpp)
# space-time interpolation (field-interp): DCT and CHOLMOD solves, sampling
target_sources(ts_field PRIVATE space_time.cpp)
# the vector fields of the comparison (field-build --kind potential|gradient):
# the normals' blend and the harmonic potential's Laplace solve (CHOLMOD),
# shared with the harmonic baseline
target_sources(ts_field PRIVATE vector_fields.cpp)
# FFTW 3 (double) for the DCTs of the space-time solve; CHOLMOD (SuiteSparse)
# for its sparse reference solve through Eigen's CholmodSupport.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
target_include_directories(ts_field PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(ts_field PRIVATE PkgConfig::FFTW3 ${CHOLMOD_LIBRARY}
                      OpenMP::OpenMP_CXX)
# the JSON summary of field-build
target_link_libraries(ts_field PRIVATE nlohmann_json::nlohmann_json)
