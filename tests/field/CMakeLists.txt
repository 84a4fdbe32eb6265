ts_test(field space_time_test.cpp ts_field)
ts_test(field key_frame_test.cpp ts_field OpenMP::OpenMP_CXX)
ts_test(field vector_fields_test.cpp ts_field ts_topo)
