# Model tests: generated derivatives, RK4 sensitivities/Hessian, physics, float vs double.
rocket_add_test(model_tests
  SOURCES
    test_continuous_derivatives.cpp
    test_rk4.cpp
    test_physics.cpp
    test_float_double.cpp
    test_trig.cpp)

# Speed of the discrete model (reported, never asserted): build and run
#   cmake --build <build> --target model_bench && <build>/tests/model/model_bench
find_package(benchmark QUIET)
if(benchmark_FOUND AND NOT ROCKET_SANITIZE)  # timings of a sanitizer build mean nothing
  add_executable(model_bench bench_model.cpp)
  target_link_libraries(model_bench PRIVATE rocket_warnings rocket_firmware benchmark::benchmark)
endif()
