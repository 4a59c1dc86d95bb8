# rocket_microbench: Google Benchmark kernels of the controller (docs/performance.md; scripts/bench.sh micro).
# Not part of ctest. Built with the project flags of the build type (host-release: -O3, the host instruction set
# of cmake/HostArch.cmake).
# One firmware instantiation per translation unit: micro_f64 (double, N = 100), micro_f32 (float, N = 100),
# micro_sweep (double, N = 10, 25, 50, 200); micro_ipopt only when Ipopt is found.
add_executable(rocket_microbench micro_main.cpp micro_f64.cpp micro_f32.cpp micro_sweep.cpp)
target_link_libraries(rocket_microbench PRIVATE rocket_sim benchmark::benchmark rocket_warnings)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _mb_type)
target_compile_definitions(rocket_microbench PRIVATE
  ROCKET_MICROBENCH_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_mb_type}}")
if(TARGET rocket_ipopt)
  target_sources(rocket_microbench PRIVATE micro_ipopt.cpp)
  target_link_libraries(rocket_microbench PRIVATE rocket_ipopt)
endif()
