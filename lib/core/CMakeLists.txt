ts_module(core
  SOURCES error.cpp log.cpp atomic_file.cpp tensor_field.cpp parse.cpp
          version.cpp topology.cpp field_sampler.cpp plan_types.cpp
          vector_field.cpp
  PUBLIC Eigen3::Eigen)
