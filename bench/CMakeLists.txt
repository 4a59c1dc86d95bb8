# Measurement programs: they print figures (docs/performance.md, docs/qp-solver.md, docs/condensing.md,
# docs/design.md, docs/figures.md), they test nothing. Not built with sanitizers: timings and instruction
# counts there mean nothing.
if(ROCKET_SANITIZE)
  return()
endif()

# Instructions per control tick under callgrind (scripts/callgrind-tick.sh): the flight controller as
# `rocketsim bench` runs it (host_sim/bench/).
add_executable(rocket_callgrind_tick callgrind_tick.cpp)
target_link_libraries(rocket_callgrind_tick PRIVATE rocket_bench rocket_warnings)

# The IPM and the Riccati recursion on the test problems of tests/qp (Release, the project's host flags:
# cmake/HostArch.cmake).
add_executable(qp_timing qp_timing_main.cpp)
target_link_libraries(qp_timing PRIVATE rocket_warnings rocket_firmware)

# Full-mode SQP cold starts across the landing envelope (docs/design.md, "The SQP").
add_executable(full_sqp_cold_starts full_sqp_cold_starts.cpp)
target_link_libraries(full_sqp_cold_starts PRIVATE rocket_warnings rocket_firmware)

find_package(benchmark QUIET)
if(benchmark_FOUND)
  # Speed of the discrete model.
  add_executable(model_bench model_bench.cpp)
  target_link_libraries(model_bench PRIVATE rocket_warnings rocket_firmware benchmark::benchmark)
  # The condensing QP solvers against the Riccati IPM (docs/condensing.md).
  add_executable(qp_condensing_bench condensing/qp_condensing_bench.cpp condensing/qp_condensing_bench_full.cpp)
  target_link_libraries(qp_condensing_bench PRIVATE rocket_warnings rocket_firmware benchmark::benchmark)
  # The controller's kernels, the horizon sweep and Ipopt on the same OCP (scripts/bench.sh micro).
  add_subdirectory(microbench)
else()
  message(STATUS "bench: model_bench, qp_condensing_bench and rocket_microbench not built (needs Google Benchmark)")
endif()
