# Constraint sampling, basis tensors, RBF blending (key frames, §4.1) and the
# space-time interpolation between key frames (eq. 4-5).
ts_module(field PUBLIC ts_core ts_io)
# key frames (field-build): constraint sampling, tangents, Gaussian blend
target_sources(ts_field PRIVATE key_frame.cpp)
# space-time interpolation (field-interp): DCT and CHOLMOD solves, sampling
target_sources(ts_field PRIVATE space_time.cpp)
