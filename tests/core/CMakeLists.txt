ts_test(core grid2d_test.cpp ts_core)
ts_test(core atomic_file_test.cpp ts_core)
ts_test(core parse_test.cpp ts_core)
ts_test(core field_sampler_test.cpp ts_core)
