# QP solver tests (firmware/qp) and the QP timing executable (built, not registered as a test).

# Dense reference methods (dynamic sizes, compiled once).
add_library(qp_test_reference STATIC dense_reference.cpp)
target_link_libraries(qp_test_reference PRIVATE rocket_warnings PUBLIC rocket_firmware)

rocket_add_test(qp_riccati_test SOURCES test_riccati.cpp LIBS qp_test_reference)
rocket_add_test(qp_ipm_kkt_test SOURCES test_ipm_kkt.cpp LIBS qp_test_reference)
rocket_add_test(qp_ipm_landing_test SOURCES test_ipm_landing.cpp LIBS qp_test_reference)
rocket_add_test(qp_ipm_misc_test SOURCES test_ipm_misc.cpp LIBS qp_test_reference)
rocket_add_test(qp_condensing_test SOURCES test_condensing.cpp LIBS qp_test_reference)
rocket_add_test(qp_full_condensing_test SOURCES test_full_condensing.cpp LIBS qp_test_reference)
rocket_add_test(qp_condensing_alloc_test SOURCES test_condensing_alloc.cpp LIBS qp_test_reference rocket_test_alloc_counter)

# Zero-heap check: counts global operator new and, through the linker's --wrap, malloc/calloc/realloc.
rocket_add_test(qp_alloc_test SOURCES test_alloc.cpp LIBS rocket_test_alloc_counter)

# Timing (Release): project flags, plus an AVX2/FMA build for comparison with AVX2-tuned solvers.
# Not built with sanitizers (timings there mean nothing).
if(NOT ROCKET_SANITIZE)
  add_executable(qp_timing qp_timing_main.cpp)
  target_link_libraries(qp_timing PRIVATE rocket_warnings rocket_firmware)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag("-mavx2 -mfma" ROCKET_QP_HAVE_AVX2)
  if(ROCKET_QP_HAVE_AVX2)
    add_executable(qp_timing_avx2 qp_timing_main.cpp)
    target_link_libraries(qp_timing_avx2 PRIVATE rocket_warnings rocket_firmware)
    target_compile_options(qp_timing_avx2 PRIVATE -mavx2 -mfma)
  endif()
endif()

# Condensing benchmark (Google Benchmark, Debian libbenchmark-dev; not a test). See docs/condensing.md.
find_package(benchmark QUIET)
if(benchmark_FOUND AND NOT ROCKET_SANITIZE)
  add_executable(qp_condensing_bench qp_condensing_bench.cpp qp_condensing_bench_full.cpp)
  target_link_libraries(qp_condensing_bench PRIVATE rocket_warnings rocket_firmware benchmark::benchmark)
else()
  message(STATUS "qp_condensing_bench not built (needs Google Benchmark, and a build without sanitizers)")
endif()
