# QP solver tests (firmware/qp) and the QP timing executable (built, not registered as a test).

# Dense reference methods (dynamic sizes, compiled once).
add_library(qp_test_reference STATIC dense_reference.cpp)
target_link_libraries(qp_test_reference PRIVATE rocket_warnings PUBLIC rocket_firmware)

# The solvers at the sizes several tests share, compiled once (qp_test_instances.hpp). Eigen's runtime
# malloc check is compiled into them and into every test that links them (the heap-free tests arm it).
add_library(qp_test_instances STATIC
  instances/ipm_small.cpp instances/ipm_landing.cpp
  instances/partial_nb1.cpp instances/partial_nb2.cpp instances/partial_nb4.cpp instances/partial_nb5.cpp
  instances/partial_nb5_f32.cpp
  instances/full_small.cpp instances/full_small_f32.cpp instances/full_landing.cpp)
target_link_libraries(qp_test_instances PRIVATE rocket_warnings PUBLIC rocket_firmware)
target_compile_definitions(qp_test_instances PUBLIC EIGEN_RUNTIME_NO_MALLOC)
target_link_libraries(qp_test_reference PUBLIC qp_test_instances)

rocket_add_test(qp_riccati_test SOURCES test_riccati.cpp LIBS qp_test_reference)
rocket_add_test(qp_ipm_kkt_test SOURCES test_ipm_kkt.cpp LIBS qp_test_reference)
rocket_add_test(qp_ipm_landing_test SOURCES test_ipm_landing.cpp LIBS qp_test_reference)
rocket_add_test(qp_ipm_misc_test SOURCES test_ipm_misc.cpp LIBS qp_test_reference)
add_library(qp_condensing_test_support STATIC condensing_test_util.cpp)
target_link_libraries(qp_condensing_test_support PRIVATE rocket_warnings GTest::gtest PUBLIC qp_test_reference)
# Condensing tests in several translation units: template instantiation time grows faster than the code
# in one unit (docs/ci-time.md).
rocket_add_test(qp_condensing_test SOURCES test_condensing.cpp test_condensing_layout.cpp test_condensing_float.cpp
                LIBS qp_condensing_test_support)
rocket_add_test(qp_full_condensing_test SOURCES test_full_condensing.cpp test_full_condensing_structure.cpp
                LIBS qp_condensing_test_support)
rocket_add_test(qp_condensing_alloc_test SOURCES test_condensing_alloc.cpp
                LIBS qp_condensing_test_support rocket_test_alloc_counter)

# Zero-heap check: counts global operator new and, through the linker's --wrap, malloc/calloc/realloc.
rocket_add_test(qp_alloc_test SOURCES test_alloc.cpp LIBS qp_test_instances rocket_test_alloc_counter)


